// Conway's Game of Life on an N x N torus: the eight neighbours wrap around the edges, written
// the way a first draft does (the row above is `(i + n - 1) % n`), the grid double-buffered
// with std::swap. The population is summed every step; the start is a counter-based hash.
//   life [N] [STEPS]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#pragma mssp state
struct Torus {
  int n = 0;
  int steps = 0;
  std::vector<std::uint8_t> alive, next;  // [i * n + j]
  long population = 0;                    // of the last step
  long population_sum = 0;                // over all steps
};

#pragma mssp program
void evolve(Torus& s) {
  const int n = s.n;
  const int cells = n * n;
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp block clear
    s.population = 0;
#pragma mssp parallel_for generation reduce(+: population)
    for (int k = 0; k < cells; ++k) {
      const int i = k / n, j = k % n;
      const int up = (i + n - 1) % n, down = (i + 1) % n;
      const int left = (j + n - 1) % n, right = (j + 1) % n;
      const int neighbours = s.alive[up * n + left] + s.alive[up * n + j] + s.alive[up * n + right] +
                             s.alive[i * n + left] + s.alive[i * n + right] +
                             s.alive[down * n + left] + s.alive[down * n + j] + s.alive[down * n + right];
      const bool lives = neighbours == 3 || (neighbours == 2 && s.alive[k]);
      s.next[k] = lives ? 1 : 0;
      if (lives) s.population += 1;
    }
#pragma mssp block tally
    {
      s.population_sum += s.population;
      std::swap(s.alive, s.next);
    }
  }
}

int main(int argc, char** argv) {
  Torus s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 64;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 40;
  if (s.n < 1 || s.steps < 0) {
    std::fprintf(stderr, "life: need N >= 1 and STEPS >= 0\n");
    return 2;
  }
  const std::size_t cells = static_cast<std::size_t>(s.n) * s.n;
  for (std::size_t k = 0; k < cells; ++k) {
    std::uint64_t z = (k + 1) * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 31)) * 0xBF58476D1CE4E5B9ull;
    s.alive.push_back(static_cast<std::uint8_t>((z >> 61) < 3));  // about 3 in 8 alive
  }
  s.next.assign(cells, 0);
  evolve(s);
  std::uint64_t hash = 1469598103934665603ull;
  for (std::uint8_t c : s.alive) hash = (hash ^ c) * 1099511628211ull;
  std::printf("n %d steps %d population %ld summed %ld hash %016llx\n", s.n, s.steps, s.population,
              s.population_sum, static_cast<unsigned long long>(hash));
  return 0;
}
