// The hierarchy of subscenes: axis-aligned boxes nested in one another, built bottom-up by
// clustering the scene's objects. Box 0 is the whole scene (no walls); every other box has six
// virtual walls, each cut into vpGrid x vpGrid virtual patches, and the hemisphere over each
// virtual patch cut into arGrid x arGrid angular regions. Everything is indices and plain
// numbers, so the hierarchy can live in the solver's state and travel between nodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "patch.h"

namespace radiosity {

struct Scene;

struct SubsceneBox {
  // The padded box (box 0: the scene's bounds, padded so that no face lies on it); its lines
  // are drawn on its surface.
  Vec3 lo, hi;
  std::int32_t parent = -1;  // -1 for box 0
  std::int32_t level = 0;    // 0 for the whole scene, 1 for its inner boxes, ...
  std::int32_t firstChild = 0, childCount = 0;  // into Hierarchy::children
  std::int32_t firstRegion = 0, regionCount = 0;
  std::int64_t firstLine = 0, lineCount = 0;    // its lines in the global numbering
  double lineWeight = 0;      // area measure one of its lines stands for: lineMeasure(lo, hi) / lineCount
  std::int32_t patchCount = 0;  // patches whose centroid is in it and in none of its inner boxes
  double typicalPatchArea = 0;  // of those patches: their mean area (0: none)
  bool empty = false;           // nothing inside: transmittance 1, no line cast
};

struct Hierarchy {
  std::vector<SubsceneBox> boxes;      // parents before children (ordered by level)
  std::vector<std::int32_t> children;  // each box's inner boxes, contiguous
  std::int32_t vpGrid = 4, arGrid = 8;
  std::int32_t levels = 1;             // levels of boxes, the whole scene included
  std::int32_t regionCount = 0;
  std::int64_t lineCount = 0;

  std::int32_t regionsPerWall() const { return vpGrid * vpGrid * arGrid * arGrid; }
  // The box a global region index belongs to (boxes' region ranges are in box order).
  std::int32_t boxOfRegion(std::int32_t region) const;
  // The subscene a global line index belongs to.
  std::int32_t subsceneOfLine(std::int64_t line) const;
};

// An inner box given by hand (tests): its bounds as they are (no padding) and its parent box
// (0: the whole scene; boxes listed parents first).
struct BoxSpec {
  Vec3 lo, hi;
  std::int32_t parent = 0;
};

// What --hierarchy asked for: off (flat), auto (the solver decides) or a number of levels.
struct HierarchyRequest {
  enum class Mode { Off, Auto, Levels } mode = Mode::Off;
  int levels = 0;  // Mode::Levels: levels including the whole scene (1 = flat)
  // The grids given (--vp-grid, --ar-grid), or 0: both 0, they are sized by the line budget
  // (sizeRegionGrids); one 0, it takes its fixed default. The fixed defaults were measured at
  // 1e6 lines: on the Cornell box (--patch-area 0.002) the error was 0.178 with 2 x 2 virtual
  // patches and 4 x 4 regions, 0.073 with 4 and 8, 0.063 with 8 and 8 (flat: 0.051); on the
  // office 0.070, 0.067, 0.070.
  int vpGrid = 0;
  int arGrid = 0;
  bool gridsByBudget() const { return vpGrid == 0 && arGrid == 0; }
  int vpGridOrDefault() const { return vpGrid > 0 ? vpGrid : 4; }
  int arGridOrDefault() const { return arGrid > 0 ? arGrid : 8; }
  // How --lines is shared among subscenes (see shareLines).
  enum class Sharing { Density, Patches, Need } sharing = Sharing::Need;
};

// The decision and the hierarchy it led to; flat when the scene does not call for one.
struct HierarchyPlan {
  bool hierarchical = false;
  std::string reason;  // why (for the run summary)
  Hierarchy hierarchy;
};

// Clusters the scene's objects (OBJ o/g; connected components of polygons when there is a
// single object) bottom-up into boxes: objects not flat and smaller than 70 % of the scene on every axis
// are clusterable, those whose padded boxes touch form a box of level `levels - 1`; each
// further level merges the closest pairs of the level below. Boxes are padded so no virtual
// wall lies on a real face, and grown until siblings do not overlap.
HierarchyPlan planHierarchy(const Scene& scene, const std::vector<Patch>& patches, const HierarchyRequest& request);

// A hierarchy from explicit boxes (each must lie inside its parent; siblings must not
// overlap): for tests of transmittance and of the exchange through virtual walls.
Hierarchy hierarchyFromBoxes(const std::vector<Patch>& patches, const std::vector<BoxSpec>& boxes, int vpGrid,
                             int arGrid);

// Numbers the regions of boxes 1, 2, ... in box order for the hierarchy's grids (vpGrid, arGrid).
void assignRegions(Hierarchy& hierarchy);

// Shares `lines` among the non-empty subscenes (the top box takes the rounding remainder):
//  - Density: in proportion to the measure M of the lines crossing each box (half its
//    surface, lineMeasure), so a patch is crossed by as many lines per unit area wherever it is;
//  - Patches: in proportion to sqrt(M n), n the patches a subscene holds plus the virtual
//    patches of its inner boxes. With a patch's relative variance 1 / (density x area), the
//    area-weighted mean square error is sum n_S / d_S, and for a given number of lines
//    (sum d_S M_S) it is least when d_S is proportional to sqrt(n_S / M_S);
//  - Need: each box's density d_S is the top's times sqrt(a_0 / a_S), a_S the mean area of the
//    patches it holds (a box holding none takes its parent's). The area-weighted mean square
//    error above is least for d_S ~ sqrt(n_S / M_S), and n_S ~ A_S / a_S where A_S, the area the
//    box holds, grows with M_S; the room's walls, which hold their area in few patches, no
//    longer count the boxes' virtual patches as patches of their own (on the gallery at 3e5
//    lines: error on the objects' 5 cm cells 0.099, patches 0.100; with (a_0 / a_S)^0.75
//    0.100, with a_0 / a_S 0.116: the room starves).
void shareLines(Hierarchy& hierarchy, std::int64_t lines, HierarchyRequest::Sharing sharing);

// The rule in words, for the run summary: "density: ...", "patches: ...", "need: ...".
std::string sharingRule(HierarchyRequest::Sharing sharing);

}  // namespace radiosity
