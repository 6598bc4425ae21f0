// A vibrating square membrane, fixed at its edges: the 2-D wave equation u_tt = c^2 (u_xx + u_yy)
// in leapfrog steps over three grids (the previous, current and next displacement), rotated
// after each step with std::swap, the way double buffering is written. Plucked by a Gaussian
// bump off the centre; every 20 steps the discrete energy is summed.
//   wave [N] [STEPS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#pragma mssp state
struct Membrane {
  int n = 0;
  int steps = 0;
  double courant2 = 0.2;  // (c dt / dx)^2, below the 0.5 of stability in 2-D
  std::vector<double> previous, current, next;  // displacement, [i * n + j]
  std::vector<double> energies;                 // every 20 steps
  double energy = 0;
};

#pragma mssp program
void vibrate(Membrane& s) {
  const int n = s.n;
  const int cells = n * n;
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp parallel_for leapfrog
    for (int k = 0; k < cells; ++k) {
      const int i = k / n, j = k % n;
      if (i == 0 || j == 0 || i == n - 1 || j == n - 1) {
        s.next[k] = 0;
      } else {
        const double laplacian = s.current[k - 1] + s.current[k + 1] + s.current[k - n] + s.current[k + n] - 4 * s.current[k];
        s.next[k] = 2 * s.current[k] - s.previous[k] + s.courant2 * laplacian;
      }
    }
#pragma mssp block rotate
    {
      std::swap(s.previous, s.current);
      std::swap(s.current, s.next);
    }
    if (step % 20 == 19) {
#pragma mssp block clear_energy
      s.energy = 0;
#pragma mssp parallel_for measure chunk(4096) reduce(+: energy)
      for (int k = 0; k < cells; ++k) {
        const double velocity = s.current[k] - s.previous[k];
        s.energy += velocity * velocity + s.courant2 * s.current[k] * s.current[k];
      }
#pragma mssp block record
      s.energies.push_back(s.energy);
    }
  }
}

int main(int argc, char** argv) {
  Membrane s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 1000;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 2000;
  if (s.n < 3 || s.steps < 1) {
    std::fprintf(stderr, "wave: need N >= 3 and STEPS >= 1\n");
    return 2;
  }
  const std::size_t cells = static_cast<std::size_t>(s.n) * s.n;
  s.current.assign(cells, 0.0);
  const double h = 1.0 / (s.n - 1);
  for (int i = 1; i < s.n - 1; ++i)
    for (int j = 1; j < s.n - 1; ++j) {
      const double x = i * h - 0.4, y = j * h - 0.55;
      s.current[static_cast<std::size_t>(i) * s.n + j] = std::exp(-(x * x + y * y) / 0.004);
    }
  s.previous = s.current;  // at rest
  s.next.assign(cells, 0.0);

  const auto started = std::chrono::steady_clock::now();
  vibrate(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  std::printf("n %d steps %d measurements %zu\n", s.n, s.steps, s.energies.size());
  // Sums of floating-point reductions: the same bits for any number of slaves.
  if (!s.energies.empty()) {
    std::printf("reduced energy_first %a\n", s.energies.front());
    std::printf("reduced energy_last %a\n", s.energies.back());
  }
  std::printf("displacement_centre %a\n", s.current[static_cast<std::size_t>(s.n / 2) * s.n + s.n / 2]);
  std::printf("displacement_probe %a\n", s.current[static_cast<std::size_t>(s.n / 5) * s.n + s.n / 3]);
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
