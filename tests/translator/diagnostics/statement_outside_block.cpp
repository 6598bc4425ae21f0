#include <cstdio>

#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { s.x = 1; }
  std::printf("%f\n", s.x);
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}statement_outside_block.cpp:12:3: error: this call of 'printf' is outside any block in the program function; the program function holds only control flow (if, switch, for, while, do over locals and state scalars), locals and blocks: put it in a '#pragma mssp block', or move it out of the program function
