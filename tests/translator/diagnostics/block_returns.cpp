// A return inside a block would return from the program function; a slave cannot.
#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
#pragma mssp block guarded
  {
    if (s.x > 5) return;
    s.x = 1;
  }
}

int main() {}

// CHECK: {{.*}}block_returns.cpp:11:18: error: block 'guarded' uses 'return'; a block runs to its end on a slave, so control cannot leave it early: set a state field and test it in the program function's control flow
