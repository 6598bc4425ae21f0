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

std::vector<double> sharesPerCrossing(ConstColours unshot, const std::vector<double>& divisors, double& stranded) {
  std::vector<double> shareValues(unshot.valueCount());
  const Colours shares(shareValues, unshot.channels());
  for (size_t i = 0; i < unshot.items(); ++i)
    for (int c = 0; c < unshot.channels(); ++c) {
      if (divisors[i] > 0) shares[i][c] = unshot[i][c] / divisors[i];
      else stranded += unshot[i][c];
    }
  return shareValues;
}

void shootDeferred(const std::vector<Transfer>& transfers, ConstColours sharePerCrossing, ConstColours reflectance,
                   Colours received) {
  for (const Transfer& t : transfers) {
    if (t.to == kNowhere) continue;
    const auto share = sharePerCrossing[t.from];
    const auto rho = reflectance[t.to];
    const auto into = received[t.to];
    for (int c = 0; c < received.channels(); ++c) into[c] += rho[c] * share[c];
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

namespace {

// The channel count is a template parameter so that the per-channel loops unroll, as in the
// hierarchy's ledgers (a loop over a run-time count of 1 or 3 was vectorised behind alias
// checks of every table, and the immediate iterations took 1.2 to 1.3 times as long).
template <int kChannels>
void shootImmediateWith(const std::vector<std::vector<Transfer>>& bundles, ConstColours sharePerCrossing,
                        const std::vector<double>& divisors, ConstColours reflectance, Colours fresh, Colours power) {
  for (const auto& transfers : bundles)
    for (const Transfer& t : transfers) {
      const double freshFraction = std::min(1.0, 1 / divisors[t.from]);
      const auto freshFrom = fresh[t.from];
      if (t.to == kNowhere) {  // what the line takes escapes or meets a back
        for (int c = 0; c < kChannels; ++c) freshFrom[c] -= freshFrom[c] * freshFraction;
        continue;
      }
      const auto share = sharePerCrossing[t.from];
      const auto rho = reflectance[t.to];
      const auto freshTo = fresh[t.to];
      const auto powerTo = power[t.to];
      for (int c = 0; c < kChannels; ++c) {
        const double freshShare = freshFrom[c] * freshFraction;
        freshFrom[c] -= freshShare;
        const double reflected = rho[c] * (share[c] + freshShare);
        freshTo[c] += reflected;
        powerTo[c] += reflected;
      }
    }
}

}  // namespace

double shootImmediate(const std::vector<std::vector<Transfer>>& bundles, ConstColours sharePerCrossing,
                      const std::vector<double>& divisors, ConstColours reflectance, Colours unshot, Colours power) {
  std::vector<double> freshValues(unshot.valueCount(), 0.0);
  const Colours fresh(freshValues, unshot.channels());
  if (unshot.channels() == 1) shootImmediateWith<1>(bundles, sharePerCrossing, divisors, reflectance, fresh, power);
  else shootImmediateWith<3>(bundles, sharePerCrossing, divisors, reflectance, fresh, power);
  std::copy(freshValues.begin(), freshValues.end(), unshot.values());
  return std::accumulate(freshValues.begin(), freshValues.end(), 0.0);
}

}  // namespace radiosity
