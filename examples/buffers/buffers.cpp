// Buffers swapped the ways people write it, each of which the runtime must get right:
//   - ping-pong smoothing, `std::swap(s.a, s.b)` alone in a block (a rename on every process);
//   - the same outside any block, in the program function's own code, under a `while` whose
//     test reads a reduced field (a predicted branch the swap must wait for);
//   - a rotation of three buffers by two swaps in one block;
//   - a swap in a block that also reads one of the fields (the fields then move whole);
//   - a swap of two vectors of different lengths.
//   buffers [N] [ROUNDS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#pragma mssp state
struct Buffers {
  int n = 0;
  int rounds = 0;
  std::vector<double> a, b;             // ping-pong
  std::vector<double> old, now, fresh;  // rotated
  std::vector<double> short_one, long_one;
  double change = 1;  // summed over the last smoothing
  double probe = 0;
  int sweeps = 0;
};


#pragma mssp program
void run(Buffers& s) {
  const int n = s.n;
  for (int round = 0; round < s.rounds; ++round) {
#pragma mssp parallel_for smooth chunk(64)
    for (int k = 0; k < n; ++k) s.b[k] = k == 0 || k == n - 1 ? s.a[k] : 0.25 * s.a[k - 1] + 0.5 * s.a[k] + 0.25 * s.a[k + 1];
#pragma mssp block flip
    std::swap(s.a, s.b);
#pragma mssp parallel_for advance
    for (int k = 0; k < n; ++k) s.fresh[k] = 0.5 * (s.now[k] + s.old[k]) + 1e-3 * s.a[k];
#pragma mssp block rotate
    {
      std::swap(s.old, s.now);
      s.now.swap(s.fresh);
    }
#pragma mssp block look_then_swap
    {
      s.probe += s.short_one[0];
      std::swap(s.short_one, s.long_one);
    }
    if (round % 3 == 0) std::swap(s.long_one, s.short_one);
  }
  while (s.change > 1e-9 && s.sweeps < 400) {
#pragma mssp block clear
    s.change = 0;
#pragma mssp parallel_for relax chunk(50) reduce(+: change)
    for (int k = 0; k < n; ++k) {
      s.b[k] = k == 0 || k == n - 1 ? s.a[k] : 0.5 * (s.a[k - 1] + s.a[k + 1]);
      s.change += std::fabs(s.b[k] - s.a[k]);
    }
    std::swap(s.a, s.b);
#pragma mssp block count
    s.sweeps += 1;
  }
}

int main(int argc, char** argv) {
  Buffers s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 300;
  s.rounds = argc > 2 ? std::atoi(argv[2]) : 9;
  if (s.n < 3 || s.rounds < 0) {
    std::fprintf(stderr, "buffers: need N >= 3 and ROUNDS >= 0\n");
    return 2;
  }
  for (int k = 0; k < s.n; ++k) {
    s.a.push_back(k % 7 == 0 ? 1.0 : 0.0);
    s.old.push_back(std::sin(k * 0.1));
    s.now.push_back(std::cos(k * 0.1));
  }
  s.b.assign(s.n, -1.0);
  s.fresh.assign(s.n, -2.0);
  s.short_one.assign(3, 0.5);
  s.long_one.assign(s.n, 2.0);
  run(s);
  double sum_a = 0, sum_now = 0, sum_old = 0;
  for (int k = 0; k < s.n; ++k) sum_a += s.a[k], sum_now += s.now[k], sum_old += s.old[k];
  std::printf("sweeps %d\n", s.sweeps);
  std::printf("reduced change %a\n", s.change);
  std::printf("a %a b[1] %a now %a old %a fresh[2] %a\n", sum_a, s.b[1], sum_now, sum_old, s.fresh[2]);
  std::printf("short %zu long %zu probe %a\n", s.short_one.size(), s.long_one.size(), s.probe);
  return 0;
}
