// The Drossel-Schwabl forest-fire automaton on an N x N torus: an empty cell grows a tree with
// probability GROW, a tree next to a burning tree catches fire, a tree is struck by
// lightning with probability LIGHTNING, and a burning tree burns down to an empty cell. The
// random numbers are counter-based (a hash of seed, step and cell), so every build draws the
// same ones. The grid is one flat array; per step the burning and living trees are counted.
//   forest [N] [STEPS]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

enum Cell : std::uint8_t { kEmpty = 0, kTree = 1, kFire = 2 };

#pragma mssp state
struct Forest {
  int n = 0;
  int steps = 0;
  std::uint64_t seed = 2024;
  double grow = 0.03;
  double lightning = 2e-6;
  std::vector<std::uint8_t> cells;  // cells[i * n + j]
  std::vector<std::uint8_t> next;
  long trees = 0;        // summed over all steps
  long fires = 0;        // summed over all steps
  long peak_fires = 0;
  long fires_now = 0;
};

static double chance(std::uint64_t seed, std::uint64_t step, std::uint64_t cell) {
  std::uint64_t z = seed ^ (step * 0xD1B54A32D192ED03ull) ^ (cell * 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 32)) * 0xD6E8FEB86659FD93ull;
  z = (z ^ (z >> 32)) * 0xD6E8FEB86659FD93ull;
  z ^= z >> 32;
  return (z >> 11) * 0x1.0p-53;
}

#pragma mssp program
void burn(Forest& s) {
  const int n = s.n;
  const int cells = n * n;
  for (int step = 0; step < s.steps; ++step) {
#pragma mssp block start_step
    s.fires_now = 0;
#pragma mssp parallel_for update chunk(8192) reduce(+: trees, fires, fires_now)
    for (int k = 0; k < cells; ++k) {
      const int i = k / n, j = k % n;
      const int up = ((i + n - 1) % n) * n + j, down = ((i + 1) % n) * n + j;
      const int left = i * n + (j + n - 1) % n, right = i * n + (j + 1) % n;
      std::uint8_t c = s.cells[k];
      if (c == kFire) {
        c = kEmpty;
      } else if (c == kTree) {
        const bool neighbour_burns =
            s.cells[up] == kFire || s.cells[down] == kFire || s.cells[left] == kFire || s.cells[right] == kFire;
        if (neighbour_burns || chance(s.seed, step, k) < s.lightning) c = kFire;
      } else if (chance(s.seed, step, k) < s.grow) {
        c = kTree;
      }
      s.next[k] = c;
      if (c == kTree) s.trees += 1;
      if (c == kFire) {
        s.fires += 1;
        s.fires_now += 1;
      }
    }
#pragma mssp block record
    {
      if (s.fires_now > s.peak_fires) s.peak_fires = s.fires_now;
      s.cells.swap(s.next);
    }
  }
}

int main(int argc, char** argv) {
  Forest s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 768;
  s.steps = argc > 2 ? std::atoi(argv[2]) : 250;
  if (s.n < 3 || s.steps < 0) {
    std::fprintf(stderr, "forest: need N >= 3 and STEPS >= 0\n");
    return 2;
  }
  s.cells.assign(s.n * s.n, kEmpty);
  for (int k = 0; k < s.n * s.n; ++k)
    if (chance(s.seed, ~0ull, k) < 0.5) s.cells[k] = kTree;
  s.next = s.cells;

  const auto started = std::chrono::steady_clock::now();
  burn(s);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;

  long living = 0, burning = 0;
  std::uint64_t hash = 1469598103934665603ull;
  for (std::uint8_t c : s.cells) {
    living += c == kTree;
    burning += c == kFire;
    hash = (hash ^ c) * 1099511628211ull;
  }
  std::printf("n %d steps %d\n", s.n, s.steps);
  std::printf("tree-steps %ld fire-steps %ld peak fires %ld\n", s.trees, s.fires, s.peak_fires);
  std::printf("at the end: trees %ld burning %ld grid hash %016llx\n", living, burning,
              static_cast<unsigned long long>(hash));
  std::printf("time_seconds: %.3f\n", elapsed.count());
  return 0;
}
