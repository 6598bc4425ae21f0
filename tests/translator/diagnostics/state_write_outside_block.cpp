#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
  s.x = 2;
#pragma mssp block first
  { s.x += 1; }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}state_write_outside_block.cpp:8:3: error: this write of state field 'x' (state is written only by blocks) is outside any block in the program function; the program function holds only control flow (if, switch, for, while, do over locals and state scalars), locals and blocks: put it in a '#pragma mssp block', or move it out of the program function
