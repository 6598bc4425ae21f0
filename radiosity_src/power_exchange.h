// Moving power along stored transfers: the multipath iterations, in both forms. Per-patch
// power is a ColourTable over the state's flat vectors.
#pragma once

#include <vector>

#include "colour_table.h"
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

// Deferred form, step 1: the power each crossing of an item (a patch, or a region of the
// hierarchy) carries this iteration (unshot / divisor), in unshot's layout. Unshot power on
// items that cannot shoot (divisor 0) is added to `stranded`.
std::vector<double> sharesPerCrossing(ConstColours unshot, const std::vector<double>& divisors, double& stranded);

// Deferred form, step 2 (one bundle of lines; bundles are independent): adds rho_to * share_from
// to received[to] for every transfer that lands.
void shootDeferred(const std::vector<Transfer>& transfers, ConstColours sharePerCrossing, ConstColours reflectance,
                   Colours received);

// Deferred form, step 3: received power becomes the next iteration's unshot power and is added
// to the patches' reflected power. Returns the unshot power left (all channels).
double absorbReceived(std::vector<double>& received, std::vector<double>& power, std::vector<double>& unshot);

// Immediate form, one iteration over all bundles in line order. The unshot power at the start
// of the iteration is shot as in the deferred form (sharePerCrossing); what a patch receives
// during the iteration is shot again by the lines that cross it later, each crossing taking
// the fraction 1/divisor of it, so late arrivals are spread over many lines rather than loaded
// onto the last few. What is still fresh at the end becomes the next iteration's unshot power,
// which is returned (all channels).
double shootImmediate(const std::vector<std::vector<Transfer>>& bundles, ConstColours sharePerCrossing,
                      const std::vector<double>& divisors, ConstColours reflectance, Colours unshot, Colours power);

}  // namespace radiosity
