// A break inside a block that leaves the program function's loop around it.
#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
  for (int round = 0; round < 3; ++round) {
#pragma mssp block grow
    {
      if (s.x > 2) break;
      s.x += 1;
    }
  }
}

int main() {}

// CHECK: {{.*}}block_breaks_loop.cpp:12:20: error: block 'grow' has a 'break' that leaves it; a block runs to its end on a slave, so control cannot leave it early: set a state field and test it in the program function's control flow
