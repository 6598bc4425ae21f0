// Running maxima and minima as a scientist writes them: the hottest and coldest cell of a
// field, the largest change per row band, the smallest positive value, several reduce()
// clauses on one loop, each with its own operation.
//   extremes [N] [PASSES]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Field {
  int n = 0;
  int passes = 0;
  std::vector<double> t;
  double hottest = 0;
  double coldest = 0;
  double smallest_positive = 0;
  double total = 0;
  std::vector<double> band_peak;  // per band of rows: the largest |t|
  int pass = 0;
};

#pragma mssp program
void scan(Field& s) {
  const int bands = static_cast<int>(s.band_peak.size());
  while (s.pass < s.passes) {
#pragma mssp block reset
    {
      s.hottest = -1e300;
      s.coldest = 1e300;
      s.smallest_positive = 1e300;
      s.total = 0;
      std::fill(s.band_peak.begin(), s.band_peak.end(), 0.0);
    }
#pragma mssp parallel_for stats chunk(777) reduce(max: hottest, band_peak) reduce(min: coldest, smallest_positive) reduce(+: total)
    for (int k = 0; k < s.n; ++k) {
      const double v = s.t[k];
      s.hottest = std::max(s.hottest, v);
      if (v < s.coldest) s.coldest = v;
      if (v > 0) s.smallest_positive = std::fmin(s.smallest_positive, v);
      const int band = k * bands / s.n;
      s.band_peak[band] = std::max(std::fabs(v), s.band_peak[band]);
      s.total += v;
    }
#pragma mssp parallel_for evolve
    for (int k = 0; k < s.n; ++k) s.t[k] = std::sin(1.3 * s.t[k] + 0.001 * k + s.pass);
#pragma mssp block next
    s.pass += 1;
  }
}

int main(int argc, char** argv) {
  Field s;
  s.n = argc > 1 ? std::atoi(argv[1]) : 100000;
  s.passes = argc > 2 ? std::atoi(argv[2]) : 5;
  if (s.n < 1 || s.passes < 1) {
    std::fprintf(stderr, "extremes: need N >= 1 and PASSES >= 1\n");
    return 2;
  }
  s.t.resize(s.n);
  for (int k = 0; k < s.n; ++k) s.t[k] = std::cos(0.37 * k);
  s.band_peak.assign(8, 0.0);
  scan(s);
  std::printf("hottest %a coldest %a smallest_positive %a\n", s.hottest, s.coldest, s.smallest_positive);
  std::printf("reduced total %a\n", s.total);
  for (double peak : s.band_peak) std::printf("band %a\n", peak);
  return 0;
}
