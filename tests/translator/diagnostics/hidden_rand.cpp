// rand() in a parallel_for: one generator per process, so each slave draws its own sequence.
#include <cstdlib>
#include <vector>

#pragma mssp state
struct S {
  int n = 8;
  std::vector<double> noise;
};

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for sample
  for (int i = 0; i < s.n; ++i) {
    s.noise[i] = std::rand() / double(RAND_MAX);
  }
}

int main() {
  S s;
  s.noise.resize(s.n);
  std::srand(7);
  run(s);
}

// CHECK: {{.*}}hidden_rand.cpp:15:18: error: parallel_for 'sample' calls 'rand', which keeps one generator per process: each slave draws its own sequence, and an instance run again after a squash draws new numbers: use a counter-based generator keyed by the iteration, e.g. Random123 (Philox) with a seed from the state and the loop index as the counter: every node then draws what the sequential run draws
// CHECK-NOT: error:
