// What people write first: a switch in the program body (the master runs it as a chain of
// tests, falling through as C++ does), range-for and switch inside blocks (ordinary code),
// pointers to const and const references into fields (reads), and a speculate() that can
// never fire (the loop's bound reads the field: the master waits for it before issuing), and
// an assignment a 'continue' may skip, which reads what it writes.
#include <vector>

enum class Phase { Warm, Run, Cool };

#pragma mssp state
struct Sim {
  std::vector<double> v, out;
  Phase phase = Phase::Warm;
  int mode = 0;
  int count = 0;
  double total = 0;
};

static double sum3(const double* p) { return p[0] + p[1] + p[2]; }

#pragma mssp program
void run(Sim& s) {
  for (int round = 0; round < 4; ++round) {
    switch (s.phase) {
      case Phase::Warm:
#pragma mssp block warm
        for (double& x : s.v) x += 1;
        break;
      case Phase::Run:
#pragma mssp block spin
        {
          double sum = 0;
          for (auto x : s.v) sum += x;
          s.total = sum;
        }
        // falls through
      default:
#pragma mssp block cool
        s.phase = s.total > 100 ? Phase::Cool : Phase::Run;
    }
#pragma mssp block step
    switch (s.mode) {
      case 0: s.mode = 1; break;
      default: s.mode = 0;
    }
  }
  // An element a 'continue' may skip keeps its value: the write reads it too.
#pragma mssp parallel_for mark_even
  for (int i = 0; i < 4; ++i) {
    if (i % 2) continue;
    s.out[i] = 1;
  }
#pragma mssp parallel_for views speculate(count: last)
  for (int i = 0; i < s.count; ++i) {
    const double* p = &s.v[0];
    const double* q = s.v.data();
    const std::vector<double>& all = s.v;
    s.out[i] = (p[i] + q[i] + sum3(&s.v[0]) + all.front()) / s.count;
  }
}

int main() {
  Sim s;
  s.v = {1, 2, 3, 4};
  s.out.assign(4, 0.0);
  s.count = 4;
  run(s);
  return s.out[0] > 0 ? 0 : 1;
}
