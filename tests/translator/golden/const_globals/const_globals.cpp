// What is not hidden state and keeps translating: const and constexpr globals read by the
// blocks (directly, through a const pointer and in a helper), a helper's static const
// table, a block-local random engine seeded from the iteration, rand_r with a local seed,
// and timing with std::chrono::steady_clock.
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

constexpr std::array<double, 4> kWeights = {0.125, 0.25, 0.5, 1.0};
const double kScale = 3.0;
const double* const kFirstWeight = &kWeights[0];

namespace table {
constexpr int kOffsets[] = {1, 2, 3, 5, 8};
}

#pragma mssp state
struct S {
  int n = 16;
  std::vector<double> v;
  double seconds = 0;
  long drawn = 0;
};

double weighted(int i) {
  static const double kBias[] = {0.5, -0.5};
  return kWeights[i % 4] * kScale + kBias[i % 2] + table::kOffsets[i % 5];
}

#pragma mssp program
void run(S& s) {
#pragma mssp parallel_for fill reduce(+: seconds, drawn)
  for (int i = 0; i < s.n; ++i) {
    const auto started = std::chrono::steady_clock::now();
    std::mt19937 engine(static_cast<unsigned>(i));  // seeded by the iteration: the same on every node
    unsigned seed = static_cast<unsigned>(i);
    s.drawn += rand_r(&seed) % 2 + static_cast<long>(engine() % 2);
    s.v[i] = weighted(i) + *kFirstWeight;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started;
    s.seconds += elapsed.count();
  }
}

int main() {
  S s;
  s.v.resize(s.n);
  run(s);
  double sum = 0;
  for (double x : s.v) sum += x;
  std::printf("%g %ld\n", sum, s.drawn);
  return 0;
}
