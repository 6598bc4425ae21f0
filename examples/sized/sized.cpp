// Smoothing a noisy signal until it settles, written the way people write loops first: no
// chunk() anywhere, so the runtime sizes every parallel_for's instances. Each pass smooths the
// signal (a partitioned write reading neighbours), sums how much it moved (a scalar reduce) and
// builds a histogram of the values (a vector reduce of 4 KB and more, added in tree order);
// the loop condition reads the sum while it is still being computed.
//   sized [SAMPLES] [BINS]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#pragma mssp state
struct Signal {
  std::vector<double> samples;
  std::vector<double> smoothed;
  std::vector<double> histogram;  // weights of the smoothed values, by bin
  double moved = 0;
  int passes = 0;
};

// A reproducible noise value for sample i: a counter-based hash, not rand().
static double noise(std::uint64_t i) {
  std::uint64_t z = i * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53 - 0.5;
}

#pragma mssp program
void settle(Signal& s) {
  const int n = static_cast<int>(s.samples.size());
  const int bins = static_cast<int>(s.histogram.size());
  do {
#pragma mssp block start_pass
    {
      s.moved = 0;
      s.passes += 1;
      for (double& h : s.histogram) h = 0;
    }
#pragma mssp parallel_for smooth reduce(+: moved, histogram)
    for (int i = 1; i < n - 1; ++i) {
      const double value = 0.25 * s.samples[i - 1] + 0.5 * s.samples[i] + 0.25 * s.samples[i + 1];
      s.smoothed[i] = value;
      s.moved += std::fabs(value - s.samples[i]) * 1e-3;
      const int bin = static_cast<int>((value + 1.0) * 0.5 * bins);
      s.histogram[bin < 0 ? 0 : bin >= bins ? bins - 1 : bin] += 1.0 / (1.0 + std::fabs(value));
    }
#pragma mssp parallel_for copy_back
    for (int i = 1; i < n - 1; ++i) {
      s.samples[i] = s.smoothed[i];
    }
  } while (s.moved > 0.08 && s.passes < 60);
}

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 200000;
  const int bins = argc > 2 ? std::atoi(argv[2]) : 1024;
  if (samples < 3 || bins < 1) {
    std::fprintf(stderr, "sized: need at least 3 samples and 1 bin, got %d and %d\n", samples, bins);
    return 2;
  }
  Signal s;
  s.samples.resize(samples);
  for (int i = 0; i < samples; ++i) s.samples[i] = 0.5 * std::sin(i * 1e-3) + noise(i);
  s.smoothed = s.samples;
  s.histogram.assign(bins, 0.0);
  settle(s);
  double total = 0;
  for (double v : s.samples) total += v;
  std::printf("passes %d\n", s.passes);
  std::printf("reduced moved %a\n", s.moved);
  for (int b = 0; b < bins; b += bins / 4 + 1) std::printf("reduced histogram[%d] %a\n", b, s.histogram[b]);
  std::printf("samples[1] %.17g samples[%d] %.17g\n", s.samples[1], samples / 2, s.samples[samples / 2]);
  std::printf("total %.17g\n", total);
  return 0;
}
