// The program a user writes, as the sequential original (g++ ignores the pragmas):
// a walk whose bias is speculated and often wrong, a loop exit the master must predict, and a
// parallel_for with a partitioned read-modify-write and two reductions, one of them a vector
// big enough that its partial sums stay on the slaves and are combined there.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <mssp/progress.h>

#pragma mssp state
struct Walk {
  std::int64_t limit = 0;
  std::int64_t counter = 0;
  double bias = 0;
  std::vector<double> cells;
  double total = 0;
  std::vector<double> spectrum;  // kSpectrumBins: 5 KB, above kKeptPartialBytes
};

constexpr std::int64_t kSpectrumBins = 640;

// The bias grows by an irregular step: a stride predictor is wrong about one time in three.
// Each step is reported: the master must show the reports of committed runs only, in order.
inline void advance_bias(Walk& s) {
  s.bias += (s.counter % 3 == 0) ? 1.5 : 0.25;
  s.counter += 1;
  mssp::report_progress("walking", s.counter, s.limit);
}

inline double relaxed_cell(double cell, double bias, std::int64_t j, std::int64_t round) {
  return 0.5 * cell + std::sin(bias + 0.01 * static_cast<double>(j) + static_cast<double>(round));
}

// Each iteration reads what the previous one wrote: no speculation can help.
inline void settle_total(Walk& s, std::int64_t k) { s.total = 0.5 * s.total + s.cells[k]; }

#pragma mssp program
inline void walk(Walk& s) {
  std::int64_t round = 0;
  const std::int64_t n = static_cast<std::int64_t>(s.cells.size());
  while (s.counter < s.limit) {
#pragma mssp block advance speculate(bias: stride, counter: stride)
    advance_bias(s);
#pragma mssp parallel_for relax chunk(8) reduce(+: total, spectrum) speculate(bias: stride)
    for (std::int64_t j = 0; j < n; ++j) {
      s.cells[j] = relaxed_cell(s.cells[j], s.bias, j, round);
      s.total += s.cells[j];
      s.spectrum[(j * 7 + round) % kSpectrumBins] += s.cells[j];
    }
    ++round;
  }
#pragma mssp sequential_for settle
  for (std::int64_t k = 0; k < 4 && k < n; ++k) settle_total(s, k);
}
