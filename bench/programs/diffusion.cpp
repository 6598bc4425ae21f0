// Heat diffusion on an N x N plate, explicit Euler steps of the 5-point Laplacian, the edges held
// at 0 and a hot square in the middle at the start. Each step writes the new field into a
// second grid, copies it back while summing the heat that is left, and records that sum: the
// first draft a physicist writes before thinking about double buffering.
//   diffusion [N] [STEPS]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Plate {
  int n = 0;
  int steps = 0;
  double rate = 0.2;  // diffusivity * dt / dx^2, below the 0.25 of stability
  std::vector<double> u, next;  // u[i * n + j]
  std::vector<double> heat;     // the heat left after each step
  double total = 0;
};

#pragma mssp program
void diffuse(Plate& s) {
  const int n = s.n;
  const int cells = n * n;
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp parallel_for explicit_step
    for (int k = 0; k < cells; ++k) {
      const int i = k / n, j = k % n;
      if (i == 0 || j == 0 || i == n - 1 || j == n - 1) {
        s.next[k] = 0;
      } else {
        s.next[k] = s.u[k] + s.rate * (s.u[k - 1] + s.u[k + 1] + s.u[k - n] + s.u[k + n] - 4 * s.u[k]);
      }
    }
#pragma mssp block clear_total
    s.total = 0;
#pragma mssp parallel_for copy_back reduce(+: total)
    for (int k = 0; k < cells; ++k) {
      s.u[k] = s.next[k];
      s.total += s.next[k];
    }
#pragma mssp block record
    s.heat[step] = s.total;
  }
}

int main(int argc, char** argv) {
  Plate s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 600;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 1500;
  if (s.n < 3 || s.steps < 1) {
    std::fprintf(stderr, "diffusion: need N >= 3 and STEPS >= 1\n");
    return 2;
  }
  s.u.assign(static_cast<std::size_t>(s.n) * s.n, 0.0);
  s.next = s.u;
  s.heat.assign(s.steps, 0.0);
  for (int i = s.n / 3; i < 2 * s.n / 3; ++i)
    for (int j = s.n / 3; j < 2 * s.n / 3; ++j) s.u[static_cast<std::size_t>(i) * s.n + j] = 1.0;

  const auto started = std::chrono::steady_clock::now();
  diffuse(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  std::printf("n %d steps %d\n", s.n, s.steps);
  // Sums of floating-point reductions: the same bits for any number of slaves.
  std::printf("reduced heat_first %a\n", s.heat.front());
  std::printf("reduced heat_last %a\n", s.heat.back());
  std::printf("centre %a\n", s.u[static_cast<std::size_t>(s.n / 2) * s.n + s.n / 2]);
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
