// The MP procedure of the paper's Fig. 5 without recursion: every stored line of every
// subscene is swept once per direction, and along it power moves between what the line meets
// (followed as the hops the lines were compiled into, line_hops.h).
//   - A patch whose front faces the travel absorbs what arrives (rho of it is reflected);
//     one whose back faces it stops the power, and then shoots its own share onwards.
//   - An inner box passes T_R of what arrives and takes the rest as incoming power of the
//     region R where the line enters it; it adds the outgoing power of the region where the
//     line leaves it, shared among the parent's lines that leave there.
//   - At its own near wall a line of a box starts with the region's incoming power, shared
//     among the box's lines that meet something from there (the fraction that crosses the box
//     untouched was passed on by the parent line: it is dropped at the far wall); at its far
//     wall what it carries becomes outgoing power of the region there.
// Power per patch and per region is a ColourTable (colour_table.h). Patch shares are per unit of line weight (a crossing by a line of box S carries share times
// S's line weight), so subscenes of different densities shoot consistently.
#pragma once

#include <vector>

#include "hierarchy/line_hops.h"
#include "power_exchange.h"

namespace radiosity {

// Per patch: the summed line weight of its crossings (actual), or its area when crossed at all
// (expected: a patch of area A is crossed by lines of total weight A on average).
std::vector<double> subsceneShareDivisors(ShareBy rule, const std::vector<double>& crossingWeight,
                                          const std::vector<Patch>& patches);

// Per region: the lines that can shoot its incoming power (entering lines that meet
// something), and its outgoing power (parent lines leaving there).
std::vector<double> incomingDivisors(const std::vector<double>& entering, const std::vector<double>& directWeight);

// What region power is shot along (the tables set by transmittanceOfLevel).
struct RegionRouting {
  const std::vector<double>& transmittance;
  const std::vector<std::int32_t>& incomingTarget;
  const std::vector<std::int32_t>& outgoingTarget;
};

// Power in the three places it is kept: per patch, and per angular region the power coming
// into a box there (incoming) and going out of it (outgoing). Shares of an iteration (read),
// or what arrives during it (written).
template <class Table>
struct HierarchyPower {
  Table patch, incoming, outgoing;
};

// Deferred form, one row of hops: shoots the shares of this iteration and adds what arrives
// to `received` (patches: times rho; regions: as it comes). Power deposited in a region that
// nothing can shoot from is added to `stranded`.
void exchangeDeferred(const std::vector<Hop>& hops, const Hierarchy& hierarchy, const RegionRouting& routing,
                      const HierarchyPower<ConstColours>& shares, ConstColours reflectance,
                      const HierarchyPower<Colours>& received, double& stranded);

// The divisors the immediate form shoots fresh arrivals with: patches, incoming and outgoing
// regions (fixed fraction 1/divisor per later crossing, as in the flat immediate form).
struct FreshDivisors {
  const std::vector<double>& patch;
  const std::vector<double>& incoming;
  const std::vector<double>& outgoing;
};

// Immediate form, one iteration over all rows in line order: the shares of the iteration are
// shot as in the deferred form, and power arriving during the iteration is shot again by later
// lines. What is still fresh at the end becomes the next iteration's unshot power (patches and
// regions); returns it, all channels. `power` gains every reflected watt.
double exchangeImmediate(const std::vector<std::vector<Hop>>& rows, const Hierarchy& hierarchy,
                         const RegionRouting& routing, const FreshDivisors& divisors,
                         const HierarchyPower<ConstColours>& shares, ConstColours reflectance,
                         const HierarchyPower<Colours>& unshot, Colours power, double& stranded);

// Deferred form, end of an iteration: received power (patches and regions) becomes unshot,
// patches' received power is added to their reflected power. Returns the unshot power left.
double absorbHierarchical(const HierarchyPower<Colours>& received, Colours power, const HierarchyPower<Colours>& unshot);

}  // namespace radiosity
