// A convergence loop (a branch on a value being computed) around a parallel_for and a block.
#include <cmath>
#include <cstdio>
#include <vector>

#pragma mssp state
struct Relax {
  std::vector<double> x;
  std::vector<double> next;
  double change = 1.0;
  int sweeps = 0;
};

#pragma mssp program
void relax(Relax& s) {
  const double tolerance = 1e-9;
  const int n = static_cast<int>(s.x.size());
  while (s.change > tolerance) {
#pragma mssp parallel_for sweep chunk(16) reduce(+: change)
    for (int i = 0; i < n; ++i) {
      s.next[i] = 0.5 * s.x[i];
      s.change += std::fabs(s.next[i] - s.x[i]);
    }
#pragma mssp block commit
    {
      s.x.swap(s.next);
      s.sweeps += 1;
    }
  }
}

int main() {
  Relax s;
  s.x.assign(64, 1.0);
  s.next.assign(64, 0.0);
  relax(s);
  std::printf("%d\n", s.sweeps);
}
