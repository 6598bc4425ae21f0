#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block twice
  { s.x = 1; }
#pragma mssp block twice
  { s.x = 2; }
}

int main() {}

// CHECK: {{.*}}duplicate_block_name.cpp:10:20: error: a second block named 'twice'; block names identify blocks in the runtime's tables and traces: rename one
