// Jacobi sweeps for the steady temperature of a square plate: N x N points, the top edge held
// at 100, the other edges at 0. Each sweep averages the four neighbours into the other array
// and sums how much the points moved; stops when that sum falls under the tolerance or after
// MAX_SWEEPS sweeps (two per iteration: t -> next, next -> t). The plate is kept by rows.
//   jacobi [N] [MAX_SWEEPS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Plate {
  int n = 0;
  int max_sweeps = 0;
  double tolerance = 1e-3;
  std::vector<std::vector<double>> t;  // t[i][j], by rows
  std::vector<std::vector<double>> next;
  double moved = 0;          // sum of |change| over the second sweep of an iteration
  int sweeps = 0;
};

#pragma mssp program
void relax(Plate& s) {
  const int n = s.n;
  do {
#pragma mssp parallel_for forward chunk(16)
    for (int i = 1; i < n - 1; ++i)
      for (int j = 1; j < n - 1; ++j)
        s.next[i][j] = 0.25 * (s.t[i - 1][j] + s.t[i + 1][j] + s.t[i][j - 1] + s.t[i][j + 1]);
#pragma mssp block count
    {
      s.moved = 0;
      s.sweeps += 2;
    }
#pragma mssp parallel_for backward chunk(16) reduce(+: moved)
    for (int i = 1; i < n - 1; ++i)
      for (int j = 1; j < n - 1; ++j) {
        const double v = 0.25 * (s.next[i - 1][j] + s.next[i + 1][j] + s.next[i][j - 1] + s.next[i][j + 1]);
        s.moved += std::fabs(v - s.t[i][j]);
        s.t[i][j] = v;
      }
  } while (s.moved > s.tolerance && s.sweeps < s.max_sweeps);
}

int main(int argc, char** argv) {
  Plate s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 500;
  s.max_sweeps = argc > 2 ? std::atoi(argv[2]) : 6000;
  if (s.n < 3 || s.max_sweeps < 2) {
    std::fprintf(stderr, "jacobi: need N >= 3 and MAX_SWEEPS >= 2\n");
    return 2;
  }
  s.t.assign(s.n, std::vector<double>(s.n, 0.0));
  s.t[0].assign(s.n, 100.0);
  s.next = s.t;

  const auto started = std::chrono::steady_clock::now();
  relax(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  double heat = 0;
  for (const auto& row : s.t)
    for (double v : row) heat += v;
  const int m = s.n / 2;
  std::printf("n %d sweeps %d\n", s.n, s.sweeps);
  std::printf("reduced moved %a\n", s.moved);
  std::printf("t[mid][mid] %.17g t[1][mid] %.17g t[mid][1] %.17g\n", s.t[m][m], s.t[1][m], s.t[m][1]);
  std::printf("heat %.17g\n", heat);
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
