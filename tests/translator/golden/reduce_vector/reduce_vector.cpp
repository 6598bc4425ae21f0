// A histogram: reduce(+) of a std::vector<double> and of a std::array, element by element.
#include <array>
#include <cstdio>
#include <vector>

#pragma mssp state
struct Histogram {
  std::vector<int> samples;
  std::vector<double> bins;
  std::array<double, 2> parity{};
  long count = 0;
};

#pragma mssp program
void histogram(Histogram& s) {
#pragma mssp parallel_for tally chunk(100) reduce(+: bins, parity, count)
  for (int i = 0; i < static_cast<int>(s.samples.size()); ++i) {
    const int sample = s.samples[i];
    s.bins[sample % 10] += 1.0;
    s.parity[sample % 2] += 0.5;
    s.count += 1;
  }
}

int main() {
  Histogram s;
  for (int i = 0; i < 1000; ++i) s.samples.push_back((i * 7) % 13);
  s.bins.assign(10, 0.0);
  histogram(s);
  std::printf("%g %g %ld\n", s.bins[3], s.parity[1], s.count);
}
