#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.y = 1; }
}

int main() {}

// CHECK: {{.*}}does_not_compile.cpp:9:7: error: no member named 'y' in 'S'
