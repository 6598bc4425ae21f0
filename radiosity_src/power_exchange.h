// Moving power along stored transfers: the multipath iterations, in both forms.
// Arrays of per-patch power are laid out patch-major: value (patch p, channel c) at p*channels+c.
#pragma once

#include <vector>

#include "line_casting.h"

namespace radiosity {

// How a patch's unshot power is split among the lines that leave it.
enum class ShareBy : int {
  ActualCrossings = 0,    // by the number of stored lines that did cross it: less noise, conserves power
  ExpectedCrossings = 1,  // by N A / (2 pi R^2), the paper's forecast: unbiased, noisier
};

// Per-patch divisor of the unshot power; zero where the patch cannot shoot (no line crossed it).
std::vector<double> shareDivisors(ShareBy rule, const std::vector<double>& crossings,
                                  const std::vector<Patch>& patches, double lines,
                                  const BoundingSphere& sphere);

// Deferred form, step 1: the power each crossing of a patch carries this iteration (unshot /
// divisor). Unshot power on patches that cannot shoot is added to `stranded`.
std::vector<double> sharesPerCrossing(const std::vector<double>& unshot, const std::vector<double>& divisors,
                                      int channels, double& stranded);

// Deferred form, step 2 (one bundle of lines; bundles are independent): adds rho_to * share_from
// to received[to] for every transfer that lands.
void shootDeferred(const std::vector<Transfer>& transfers, const std::vector<double>& sharePerCrossing,
                   const std::vector<double>& reflectance, int channels, std::vector<double>& received);

// Deferred form, step 3: received power becomes the next iteration's unshot power and is added
// to the patches' reflected power. Returns the unshot power left (all channels).
double absorbReceived(std::vector<double>& received, std::vector<double>& power, std::vector<double>& unshot);

// Immediate form, one iteration over all bundles in line order: each crossing of a patch shoots
// the fraction 1/divisor of the patch's current unshot power, and what a patch receives is shot
// again by the lines that cross it later (a fixed fraction per crossing, so no single line ever
// carries a patch's whole late arrivals). Unshot power on patches that cannot shoot is moved to
// `stranded`. Returns the unshot power left.
double shootImmediate(const std::vector<std::vector<Transfer>>& bundles, const std::vector<double>& divisors,
                      const std::vector<double>& reflectance, int channels, std::vector<double>& unshot,
                      std::vector<double>& power, double& stranded);

}  // namespace radiosity
