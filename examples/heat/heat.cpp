// Heat diffusion along a rod: Jacobi sweeps until the total change of a sweep falls under a
// tolerance. The sweep reads neighbours (cells[i - 1 .. i + 1]), adds its change into a
// reduce(+) field, and the loop condition reads that field while it is still being computed.
//   heat [CELLS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Rod {
  std::vector<double> cells;
  std::vector<double> next;
  double change = 0;
  int sweeps = 0;
  int max_sweeps = 0;
};

static double relaxed(double left, double middle, double right) {
  return middle + 0.45 * (left - 2.0 * middle + right);
}

#pragma mssp program
void diffuse(Rod& s) {
  const double tolerance = 2.5;  // total change of one sweep, summed over the rod
  const int n = static_cast<int>(s.cells.size());
  do {
#pragma mssp block start_sweep speculate(sweeps: stride)
    {
      s.change = 0;
      s.sweeps += 1;
    }
#pragma mssp parallel_for sweep chunk(256) reduce(+: change)
    for (int i = 1; i < n - 1; ++i) {
      s.next[i] = relaxed(s.cells[i - 1], s.cells[i], s.cells[i + 1]);
      s.change += std::fabs(s.next[i] - s.cells[i]);
    }
#pragma mssp parallel_for copy_back chunk(256)
    for (int i = 1; i < n - 1; ++i) {
      s.cells[i] = s.next[i];
    }
  } while (s.change > tolerance && s.sweeps < s.max_sweeps);
}

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 2000;
  if (cells < 3) {
    std::fprintf(stderr, "heat: need at least 3 cells, got %d\n", cells);
    return 2;
  }
  Rod rod;
  rod.cells.assign(cells, 0.0);
  rod.cells.front() = 100.0;  // a hot end and a cold end, held fixed
  rod.next = rod.cells;
  rod.max_sweeps = 400;
  diffuse(rod);
  double heat = 0;
  for (double c : rod.cells) heat += c;
  std::printf("sweeps %d\n", rod.sweeps);
  std::printf("reduced change %a\n", rod.change);  // a reduce(+): same bits for any K
  std::printf("cells[1] %.17g cells[10] %.17g cells[100] %.17g\n", rod.cells[1], rod.cells[10], rod.cells[100]);
  std::printf("heat %.17g\n", heat);
  return 0;
}
