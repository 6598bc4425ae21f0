// Heat spreading through a square plate, N x N points stored flat (t[i * n + j]: row i,
// column j), relaxed by Jacobi sweeps until the largest change falls below a tolerance: the
// grid as a scientist writes it, rows in the outer loop, columns in the inner one. msspc
// partitions both loops by rows of the outer index: a slave keeps the rows it computes and
// receives only the row above and the row below its own from the others.
//   plate [N] [MAX_SWEEPS]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Plate {
  int n = 0;
  int max_sweeps = 0;
  double tolerance = 0;
  std::vector<double> t, next;  // temperatures, n * n, and the next sweep's
  double change = 0;            // the largest |next - t| of the last sweep
  int sweeps = 0;
};

#pragma mssp program
void relax(Plate& s) {
  const int n = s.n;
  do {
#pragma mssp block start_sweep
    s.change = 0;
#pragma mssp parallel_for sweep reduce(max: change)
    for (int i = 1; i < n - 1; ++i) {
      for (int j = 1; j < n - 1; ++j) {
        int k = i * n + j;
        s.next[k] = 0.25 * (s.t[k - 1] + s.t[k + 1] + s.t[k - n] + s.t[k + n]);
        s.change = std::max(s.change, std::fabs(s.next[k] - s.t[k]));
      }
    }
#pragma mssp parallel_for copy_back
    for (int i = 0; i < n; ++i) {
      if (i == 0 || i == n - 1) continue;  // the edges stay as they are
      for (int j = 0; j < n; ++j) s.t[i * n + j] = s.next[i * n + j];
    }
#pragma mssp block count
    {
      s.sweeps += 1;
      if (s.sweeps % 25 == 0) std::printf("sweep %d: largest change %.6g\n", s.sweeps, s.change);
    }
  } while (s.change > s.tolerance && s.sweeps < s.max_sweeps);
}

int main(int argc, char** argv) {
  Plate s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 64;
  s.max_sweeps = argc > 2 ? std::atoi(argv[2]) : 100;
  s.tolerance = 1e-4;
  if (s.n < 3 || s.max_sweeps < 1) {
    std::fprintf(stderr, "plate: need N >= 3 and MAX_SWEEPS >= 1\n");
    return 2;
  }
  const int n = s.n;
  s.t.assign(n * n, 0.0);
  for (int j = 0; j < n; ++j) s.t[j] = 100.0;                                   // a hot edge
  for (int i = 0; i < n; ++i) s.t[i * n] = 50.0 * i / (n - 1);                  // a warm side
  s.next = s.t;
  relax(s);
  double sum = 0;
  for (double v : s.t) sum += v;
  std::printf("sweeps %d\n", s.sweeps);
  std::printf("change %a\n", s.change);
  std::printf("sum %a\n", sum);
  std::printf("centre %a\n", s.t[(n / 2) * n + n / 2]);
  return 0;
}
