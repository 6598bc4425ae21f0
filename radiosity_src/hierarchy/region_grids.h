// Virtual-patch and angular grids sized by the line budget. Power crosses a virtual wall in
// two steps, each averaged over a region: a box's own lines take what its parent's lines
// deposited in the region where they enter, and the parent's lines take what the box's lines
// deposited where they leave. The parent's lines are the few (on the gallery at 3e5 lines,
// 2 % of the room's lines cross a box), so with a fixed grid of 4 x 4 virtual patches and
// 8 x 8 angles a region held about 2 of them at 3e5 lines and 6 at 1e6: the power the room
// sends to an object came through a handful of lines per region, which no sharing of lines
// among subscenes can make up for. Coarser regions average over more directions and places
// (a bias), finer ones hold fewer lines (noise); the grids are sized so that a region holds
// about kParentLinesPerRegion of its parent's crossings.
#pragma once

#include "hierarchy/subscene_hierarchy.h"

namespace radiosity {

// Measured on the gallery (error on the objects' 5 cm cells, seeds 1 and 2, first shot the
// same): at 1e5 lines 0.179 with the fixed 4 x 8, 0.143 with 2 x 8, 0.137 with 2 x 4, 0.134
// with 1 x 4; at 3e5 lines 0.094, 0.084, 0.083, and 0.089 with 1 x 4; at 1e6 lines 0.053,
// 0.054, 0.054, and 0.054 with 3 x 6. The rule picks 1 x 4, 2 x 4 and 2 x 8 there.
constexpr double kParentLinesPerRegion = 20;

// The expected number of crossings of box b's walls by its parent's lines (two per line that
// crosses it), from the lines shared (after shareLines).
double parentCrossings(const Hierarchy& hierarchy, std::int32_t box);

// Sets the hierarchy's grids (after shareLines) and numbers its regions again: the finest of
// 1 x 4, 2 x 4, 2 x 8, 4 x 8, 4 x 16, ... (virtual patches per side x angular cells per side,
// refined alternately) whose regions per box hold kParentLinesPerRegion of the parent's
// crossings, for the median of the non-empty boxes (the grids are the same for all boxes);
// 1 x 4 at the least.
void sizeRegionGrids(Hierarchy& hierarchy);

}  // namespace radiosity
