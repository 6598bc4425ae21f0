// Steepest descent for the 2-D Poisson problem on an N x N grid stored flat (u[i * n + j]):
// the stencil reads neighbours a row away (u[k - n], u[k + n]), once through a helper that gets
// the vector and the index, once written out in the loop with the row length from the state.
// The runtime sees both as partitioned reads with a halo of one row, not as whole reads.
//   stencil [N] [STEPS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Grid {
  int n = 0;
  int steps = 0;
  std::vector<double> b, u, r, ar;  // right-hand side, solution, residual, A r
  double rr = 0;   // r.r
  double rar = 0;  // r.(A r)
  double step = 0;
  int done = 0;
};

// (A v)[k] for the 5-point Laplacian, zero outside the grid.
static double laplacian(const std::vector<double>& v, int n, int k) {
  const int i = k / n, j = k % n;
  double sum = 4.0 * v[k];
  if (i > 0) sum -= v[k - n];
  if (i < n - 1) sum -= v[k + n];
  if (j > 0) sum -= v[k - 1];
  if (j < n - 1) sum -= v[k + 1];
  return sum;
}

#pragma mssp program
void descend(Grid& s) {
  const int cells = s.n * s.n;
  while (s.done < s.steps) {
#pragma mssp block clear
    {
      s.rr = 0;
      s.rar = 0;
    }
    // r = b - A u, through the helper; chunk(): runs of whole chunks on each slave.
#pragma mssp parallel_for residual chunk(500) reduce(+: rr)
    for (int k = 0; k < cells; ++k) {
      s.r[k] = s.b[k] - laplacian(s.u, s.n, k);
      s.rr += s.r[k] * s.r[k];
    }
    // A r written out, the row length read from the state.
#pragma mssp parallel_for apply reduce(+: rar)
    for (int k = 0; k < cells; ++k) {
      const int i = k / s.n, j = k % s.n;
      double sum = 4.0 * s.r[k];
      if (i > 0) sum -= s.r[k - s.n];
      if (i < s.n - 1) sum -= s.r[k + s.n];
      if (j > 0) sum -= s.r[k - 1];
      if (j < s.n - 1) sum -= s.r[k + 1];
      s.ar[k] = sum;
      s.rar += s.r[k] * sum;
    }
#pragma mssp block length
    {
      s.step = s.rar > 0 ? s.rr / s.rar : 0;
      s.done += 1;
    }
#pragma mssp parallel_for move
    for (int k = 0; k < cells; ++k) s.u[k] += s.step * s.r[k];
  }
}

int main(int argc, char** argv) {
  Grid s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 64;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 20;
  if (s.n < 2 || s.steps < 1) {
    std::fprintf(stderr, "stencil: need N >= 2 and STEPS >= 1\n");
    return 2;
  }
  const int cells = s.n * s.n;
  s.b.resize(cells);
  for (int k = 0; k < cells; ++k) s.b[k] = 1.0 + 0.5 * std::sin(0.01 * k);
  s.u.assign(cells, 0.0);
  s.r = s.u;
  s.ar = s.u;
  descend(s);
  double sum = 0;
  for (double v : s.u) sum += v;
  std::printf("steps %d\n", s.done);
  std::printf("reduced rr %a\n", s.rr);
  std::printf("reduced u_sum %a\n", sum);
  std::printf("reduced u_center %a\n", s.u[(s.n / 2) * s.n + s.n / 2]);
  std::printf("reduced u_corner %a\n", s.u[s.n + 1]);
  return 0;
}
