#include "power_exchange.h"

#include <algorithm>
#include <numeric>

namespace radiosity {

std::vector<double> shareDivisors(ShareBy rule, const std::vector<double>& crossings,
                                  const std::vector<Patch>& patches, double lines,
                                  const BoundingSphere& sphere) {
  std::vector<double> divisors(patches.size());
  for (size_t p = 0; p < patches.size(); ++p)
    divisors[p] = crossings[p] == 0                         ? 0
                  : rule == ShareBy::ActualCrossings ? crossings[p]
                                                     : expectedCrossings(lines, patches[p].area, sphere);
  return divisors;
}

std::vector<double> sharesPerCrossing(const std::vector<double>& unshot, const std::vector<double>& divisors,
                                      int channels, double& stranded) {
  std::vector<double> shares(unshot.size());
  for (size_t i = 0; i < unshot.size(); ++i) {
    const double divisor = divisors[i / channels];
    if (divisor > 0) shares[i] = unshot[i] / divisor;
    else stranded += unshot[i];
  }
  return shares;
}

void shootDeferred(const std::vector<Transfer>& transfers, const std::vector<double>& sharePerCrossing,
                   const std::vector<double>& reflectance, int channels, std::vector<double>& received) {
  for (const Transfer& t : transfers) {
    if (t.to == kNowhere) continue;
    const size_t from = size_t(t.from) * channels, to = size_t(t.to) * channels;
    for (int c = 0; c < channels; ++c) received[to + c] += reflectance[to + c] * sharePerCrossing[from + c];
  }
}

double absorbReceived(std::vector<double>& received, std::vector<double>& power, std::vector<double>& unshot) {
  double left = 0;
  for (size_t i = 0; i < received.size(); ++i) {
    power[i] += received[i];
    unshot[i] = received[i];
    left += received[i];
    received[i] = 0;
  }
  return left;
}

double shootImmediate(const std::vector<std::vector<Transfer>>& bundles, const std::vector<double>& sharePerCrossing,
                      const std::vector<double>& divisors, const std::vector<double>& reflectance, int channels,
                      std::vector<double>& unshot, std::vector<double>& power) {
  std::vector<double> fresh(unshot.size(), 0.0);
  for (const auto& transfers : bundles)
    for (const Transfer& t : transfers) {
      const double freshFraction = std::min(1.0, 1 / divisors[t.from]);
      const size_t from = size_t(t.from) * channels, to = size_t(t.to) * channels;
      for (int c = 0; c < channels; ++c) {
        const double freshShare = fresh[from + c] * freshFraction;
        fresh[from + c] -= freshShare;
        if (t.to == kNowhere) continue;
        const double reflected = reflectance[to + c] * (sharePerCrossing[from + c] + freshShare);
        fresh[to + c] += reflected;
        power[to + c] += reflected;
      }
    }
  unshot = std::move(fresh);
  return std::accumulate(unshot.begin(), unshot.end(), 0.0);
}

}  // namespace radiosity
