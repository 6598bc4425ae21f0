// Stored lines of the hierarchy compiled into the hops an iteration follows. A line's elements
// (subscene_lines.h) are what it meets in order; an iteration sweeps each line both ways and,
// along each direction, power goes from a source (a patch's front, the subscene's own wall where
// the line enters, an inner box where it leaves) to a sink (a patch's front, the far own wall,
// an inner box, or nowhere: a patch's back or the end of a top line). A hop is one source and
// the sink its power reaches, resolved for its direction at cast time, so an iteration does one
// step per hop, as the flat solver does one per transfer, instead of visiting every element
// twice and deciding per visit what it means in that direction. Elements that move no power in
// a direction (a patch reached with nothing carried) leave no hop.
//
// Power through an inner box continues: the box's sink takes (1 - T) of what arrives, and the
// next hop, of source Through, carries on T of it with the box's outgoing power added.
#pragma once

#include <cstdint>
#include <vector>

#include "hierarchy/subscene_hierarchy.h"
#include "hierarchy/subscene_lines.h"

namespace radiosity {

enum class HopSource : std::uint8_t {
  Patch = 0,     // from: the patch whose front shoots along the line (nothing else is carried)
  Entry = 1,     // from: the region of the subscene's own wall where the line enters it
  Outgoing = 2,  // from: the region of an inner box's wall where the line leaves it, nothing carried into it
  Through = 3,   // from: the same, after the previous hop's Box sink: what passed the box goes on
};

enum class HopSink : std::uint8_t {
  Patch = 0,    // to: the patch whose front receives the power
  Nowhere = 1,  // the power meets a patch's back or leaves the scene: it is lost, as in the flat solver
  Wall = 2,     // to: the region of the subscene's own wall where the line leaves it
  Box = 3,      // to: the region of an inner box where the line enters it; the next hop is Through
  // Source Entry only. to: the first patch in from the wall, which faces it: the entry's power
  // lands there, then the patch shoots back out through the same region (`from`). The two hops
  // of a box line's end that its two directions make there, done as one: half the hops of a
  // box line are such ends, and the patch and region are fetched once.
  PatchThenWall = 4,
};

// 12 bytes, where whole fields took 16: an iteration reads every hop, and the rows are most of
// what casting writes to fresh pages.
struct Hop {
  std::int32_t from;              // a patch or a region, by `source`
  std::int32_t to;                // a patch or a region, by `sink`; -1 for Nowhere
  std::int32_t subscene : 26;     // the line's subscene: its line weight (kMaxHopSubscenes)
  HopSource source : 2;
  HopSink sink : 3;
  std::uint8_t leavesSolid : 1;  // Box sink: the line leaves the box inside a solid, so T = 0 (see InsideFlags)
};
static_assert(sizeof(Hop) == 12, "a hop's subscene, source, sink and flag share one word");
constexpr std::size_t kMaxHopSubscenes = std::size_t{1} << 25;

// The hops of a row of stored lines (castSubsceneLines' order), each line forward then backward,
// its ends facing a patch merged into PatchThenWall hops where the first of the two was.
std::vector<Hop> compileHops(const std::vector<LineElement>& elements);

// What casting sums up for the divisors and the transmittance (countSubsceneCrossings).
struct CastTallies {
  std::vector<double>& crossingWeight;
  std::vector<double>& entering;
  std::vector<double>& leaving;
  std::vector<double>& directWeight;
};

// The hops of global lines [firstLine, firstLine + count), compiled line by line as they are
// cast: compileHops(castSubsceneLines(...)) and countSubsceneCrossings of those elements, without
// the bundle's row of elements in between (written, copied out and read twice: on the gallery at
// 1e6 lines the casting took 0.560 s with it, 0.532 s without).
std::vector<Hop> castSubsceneHops(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                  const Hierarchy& hierarchy, std::uint64_t seed, std::int64_t firstLine,
                                  std::int64_t count, const CastTallies& tallies);

// For the hop at `entry` (source Entry): the weight its line carries across the subscene to
// the far own wall untouched, the product of the transmittances of the inner boxes it passes,
// or 0 when it meets a patch or a solid first.
double directWeightFrom(const std::vector<Hop>& hops, size_t entry, const std::vector<double>& transmittance);

}  // namespace radiosity
