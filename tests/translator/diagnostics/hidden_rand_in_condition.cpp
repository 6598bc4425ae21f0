// rand() in the program function's control flow: the master may evaluate the condition
// again after a misprediction, and would draw another number.
#include <cstdlib>

#pragma mssp state
struct S {
  double x = 0;
};

#pragma mssp program
void run(S& s) {
  while (s.x < 10 && std::rand() % 4 != 0) {
#pragma mssp block step
    s.x += 1;
  }
}

int main() {
  S s;
  run(s);
}

// CHECK: {{.*}}hidden_rand_in_condition.cpp:12:22: error: the program function's control flow calls 'rand', which keeps one generator per process: each slave draws its own sequence, and an instance run again after a squash draws new numbers; the master may evaluate this expression again after a misprediction: use a counter-based generator keyed by the iteration, e.g. Random123
// CHECK-NOT: error:
