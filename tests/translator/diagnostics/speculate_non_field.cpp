#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first speculate(y: stride)
  { s.x = s.x + 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}speculate_non_field.cpp:8:36: error: speculate() names 'y', which is not a field of the state struct 'S'; name a state field the block reads
