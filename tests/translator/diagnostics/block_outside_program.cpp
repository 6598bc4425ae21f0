#pragma mssp state
struct S {
  double x = 0;
};

void helper(S& s) {
#pragma mssp block misplaced
  { s.x = 2; }
}

#pragma mssp program
void run(S& s) {
#pragma mssp block first
  { helper(s); }
}

int main() {}

// CHECK: {{.*}}block_outside_program.cpp:8:3: error: '#pragma mssp block' annotates a statement outside the program function; blocks live in the function marked '#pragma mssp program': move the statement there or call this function from a block
