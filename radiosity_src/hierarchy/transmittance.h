// Transmittance per angular region, T_R = n_d / n: of the n lines of a box entering it through
// region R (not counting those that meet a patch from behind first: see LineElement::inside),
// the weight n_d that crosses the box without meeting a patch (a line crossing a
// deeper box counts that box's transmittance, so levels are done deepest first). Where no line
// entered (n = 0) T is interpolated from the nearest regions that have lines. A box with
// nothing inside has T = 1 and casts no line.
//
// Also the regions power is actually shot from: power deposited where no line can carry it
// on (no line of the box hits anything from there, or no parent line leaves there) moves to
// the nearest region that has such lines, so no watt is lost to an empty region.
#pragma once

#include <cstdint>
#include <vector>

#include "hierarchy/subscene_hierarchy.h"
#include "hierarchy/line_hops.h"

namespace radiosity {

// What the lines of the boxes counted per angular region: weight entering the box there and
// weight of its parent's lines leaving there.
struct RegionCrossings {
  const std::vector<double>& entering;
  const std::vector<double>& leaving;
};

// The tables set level by level: the weight crossing each region's box without meeting a patch,
// the transmittance, and the regions power deposited there is shot from (-1: none).
struct RegionTables {
  std::vector<double>& directWeight;
  std::vector<double>& transmittance;
  std::vector<std::int32_t>& incomingTarget;
  std::vector<std::int32_t>& outgoingTarget;
};

// The regions of the boxes at `level`: accumulates `directWeight` from their lines (rows of
// hops, any order), then sets their transmittance and shooting targets. Needs the
// transmittances of deeper levels.
void transmittanceOfLevel(std::int32_t level, const std::vector<std::vector<Hop>>& rows,
                          const Hierarchy& hierarchy, const RegionCrossings& crossings, const RegionTables& tables);

}  // namespace radiosity
