// Conjugate gradients for the 2-D Poisson problem -u'' = f on the unit square, u = 0 on the
// boundary, on N x N interior points. The 5-point stencil is applied matrix-free; the dot
// products are reduce(+) fields. Stops when |r| / |b| < 1e-8 or after MAX_ITERATIONS.
//   cg [N] [MAX_ITERATIONS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Poisson {
  int n = 0;
  int max_iterations = 0;
  double tolerance = 1e-8;
  std::vector<double> b, x, r, p, q;  // q = A p
  double bb = 0;                      // b.b
  double rr = 0;                      // r.r
  double rr_new = 0;
  double pq = 0;                      // p.(A p)
  double alpha = 0;
  double beta = 0;
  int iterations = 0;
};

// (A u)[idx] for the 5-point Laplacian (times h^2), zero outside the grid.
static double laplacian(const std::vector<double>& u, int n, int idx) {
  const int i = idx / n, j = idx % n;
  double sum = 4.0 * u[idx];
  if (i > 0) sum -= u[idx - n];
  if (i < n - 1) sum -= u[idx + n];
  if (j > 0) sum -= u[idx - 1];
  if (j < n - 1) sum -= u[idx + 1];
  return sum;
}

#pragma mssp program
void solve(Poisson& s) {
  const int n = s.n;
  const int cells = n * n;
#pragma mssp parallel_for start chunk(4096) reduce(+: bb)
  for (int k = 0; k < cells; ++k) {
    s.x[k] = 0;
    s.r[k] = s.b[k];
    s.p[k] = s.b[k];
    s.bb += s.b[k] * s.b[k];
  }
#pragma mssp block first_residual
  s.rr = s.bb;
  while (s.iterations < s.max_iterations && s.rr > s.tolerance * s.tolerance * s.bb) {
#pragma mssp block clear_sums
    {
      s.pq = 0;
      s.rr_new = 0;
    }
#pragma mssp parallel_for apply reduce(+: pq)
    for (int k = 0; k < cells; ++k) {
      s.q[k] = laplacian(s.p, n, k);
      s.pq += s.p[k] * s.q[k];
    }
#pragma mssp block step_length
    s.alpha = s.rr / s.pq;
#pragma mssp parallel_for update chunk(4096) reduce(+: rr_new)
    for (int k = 0; k < cells; ++k) {
      s.x[k] += s.alpha * s.p[k];
      s.r[k] -= s.alpha * s.q[k];
      s.rr_new += s.r[k] * s.r[k];
    }
#pragma mssp block next_direction
    {
      s.beta = s.rr_new / s.rr;
      s.rr = s.rr_new;
      s.iterations += 1;
    }
#pragma mssp parallel_for direction
    for (int k = 0; k < cells; ++k) {
      s.p[k] = s.r[k] + s.beta * s.p[k];
    }
  }
}

int main(int argc, char** argv) {
  Poisson s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 450;
  s.max_iterations = argc > 2 ? std::atoi(argv[2]) : 100000;
  if (s.n < 2 || s.max_iterations < 1) {
    std::fprintf(stderr, "cg: need N >= 2 and MAX_ITERATIONS >= 1\n");
    return 2;
  }
  const int cells = s.n * s.n;
  const double h = 1.0 / (s.n + 1);
  s.b.resize(cells);
  for (int i = 0; i < s.n; ++i)
    for (int j = 0; j < s.n; ++j) {
      const double x = (j + 1) * h, y = (i + 1) * h;
      s.b[i * s.n + j] = h * h * (1.0 + 10.0 * x * y * y);  // f, scaled by h^2
    }
  s.x.assign(cells, 0.0);
  s.r = s.x;
  s.p = s.x;
  s.q = s.x;

  const auto started = std::chrono::steady_clock::now();
  solve(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  double sum = 0, peak = 0;
  for (double v : s.x) {
    sum += v;
    peak = std::fmax(peak, v);
  }
  std::printf("n %d iterations %d\n", s.n, s.iterations);
  // Values that depend on the reductions' rounding: the same bits for any number of slaves.
  std::printf("reduced relative_residual %a\n", std::sqrt(s.rr / s.bb));
  std::printf("reduced solution_sum %a\n", sum);
  std::printf("reduced solution_peak %a\n", peak);
  std::printf("reduced solution_center %a\n", s.x[(s.n / 2) * s.n + s.n / 2]);
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
