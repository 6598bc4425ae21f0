#include "hierarchy/region_grids.h"

#include <algorithm>
#include <vector>

#include "hierarchy/virtual_walls.h"

namespace radiosity {

double parentCrossings(const Hierarchy& hierarchy, std::int32_t box) {
  const SubsceneBox& b = hierarchy.boxes[box];
  const SubsceneBox& parent = hierarchy.boxes[b.parent];
  return 2 * double(parent.lineCount) * lineMeasure(b.lo, b.hi) / lineMeasure(parent.lo, parent.hi);
}

void sizeRegionGrids(Hierarchy& hierarchy) {
  std::vector<double> crossings;
  for (std::int32_t b = 1; b < static_cast<std::int32_t>(hierarchy.boxes.size()); ++b)
    if (!hierarchy.boxes[b].empty) crossings.push_back(parentCrossings(hierarchy, b));
  int vp = 1, ar = 4;
  if (!crossings.empty()) {
    std::nth_element(crossings.begin(), crossings.begin() + crossings.size() / 2, crossings.end());
    const double regionsWanted = crossings[crossings.size() / 2] / kParentLinesPerRegion;
    for (int finer = 1;; ++finer) {
      const int nextVp = finer % 2 == 1 ? 2 * vp : vp, nextAr = finer % 2 == 0 ? 2 * ar : ar;
      if (nextAr > 64 || 6.0 * nextVp * nextVp * nextAr * nextAr > regionsWanted) break;
      vp = nextVp;
      ar = nextAr;
    }
  }
  hierarchy.vpGrid = vp;
  hierarchy.arGrid = ar;
  assignRegions(hierarchy);
}

}  // namespace radiosity
