#include "hierarchy/transmittance.h"

#include <algorithm>
#include <functional>

#include "hierarchy/virtual_walls.h"

namespace radiosity {
namespace {

// The centre and direction of every region of one box, for distances between its regions.
struct BoxFrames {
  const Hierarchy& h;
  const SubsceneBox& b;
  std::vector<Vec3> centre, direction;
  double size;

  BoxFrames(const Hierarchy& hierarchy, std::int32_t box)
      : h(hierarchy), b(hierarchy.boxes[box]), centre(b.regionCount), direction(b.regionCount),
        size(length(b.hi - b.lo)) {
    for (std::int32_t i = 0; i < b.regionCount; ++i) regionFrame(h, b.firstRegion + i, centre[i], direction[i]);
  }
  // Distance of the virtual patches relative to the box size, plus the angle between the cells.
  double distance(std::int32_t r, std::int32_t s) const {
    const std::int32_t i = r - b.firstRegion, j = s - b.firstRegion;
    return length(centre[i] - centre[j]) / size + (1 - dot(direction[i], direction[j])) / 2;
  }
};

// Regions of the box that satisfy `usable`, nearest to `region` first: those over the same
// virtual patch, or (none there) on the same wall, or on the whole box.
std::vector<std::int32_t> nearestUsable(const BoxFrames& frames, std::int32_t region, size_t count,
                                        const std::function<bool(std::int32_t)>& usable) {
  const SubsceneBox& b = frames.b;
  const std::int32_t perWall = frames.h.regionsPerWall(), perVp = frames.h.arGrid * frames.h.arGrid;
  const std::int32_t local = region - b.firstRegion;
  const std::int32_t wallStart = b.firstRegion + local / perWall * perWall;
  const std::int32_t vpStart = b.firstRegion + local / perVp * perVp;
  for (auto [first, last] : {std::pair{vpStart, vpStart + perVp}, {wallStart, wallStart + perWall},
                             {b.firstRegion, b.firstRegion + b.regionCount}}) {
    std::vector<std::pair<double, std::int32_t>> found;
    for (std::int32_t r = first; r < last; ++r)
      if (usable(r)) found.push_back({frames.distance(region, r), r});
    if (found.empty()) continue;
    const size_t keep = std::min(count, found.size());
    std::partial_sort(found.begin(), found.begin() + static_cast<long>(keep), found.end());
    std::vector<std::int32_t> nearest;
    for (size_t i = 0; i < keep; ++i) nearest.push_back(found[i].second);
    return nearest;
  }
  return {};
}

}  // namespace

void transmittanceOfLevel(std::int32_t level, const std::vector<std::vector<Hop>>& rows,
                          const Hierarchy& hierarchy, const RegionCrossings& crossings, const RegionTables& tables) {
  const auto& [entering, leaving] = crossings;
  const auto& [directWeight, transmittance, incomingTarget, outgoingTarget] = tables;
  for (const auto& row : rows)
    for (size_t i = 0; i < row.size(); ++i)
      if (row[i].source == HopSource::Entry && hierarchy.boxes[row[i].subscene].level == level)
        directWeight[row[i].from] += directWeightFrom(row, i, transmittance);

  for (std::int32_t box = 1; box < static_cast<std::int32_t>(hierarchy.boxes.size()); ++box) {
    const SubsceneBox& b = hierarchy.boxes[box];
    if (b.level != level) continue;
    const std::int32_t first = b.firstRegion, last = b.firstRegion + b.regionCount;
    const BoxFrames frames(hierarchy, box);
    auto crossed = [&](std::int32_t r) { return entering[r] > 0; };
    auto hitsSomething = [&](std::int32_t r) { return entering[r] - directWeight[r] > 1e-9 * entering[r]; };
    auto parentLeaves = [&](std::int32_t r) { return leaving[r] > 0; };
    for (std::int32_t r = first; r < last; ++r) {
      if (b.empty) {
        transmittance[r] = 1;
      } else if (crossed(r)) {
        transmittance[r] = directWeight[r] / entering[r];
      } else {
        const auto nearest = nearestUsable(frames, r, 4, crossed);
        double sum = 0;
        for (std::int32_t n : nearest) sum += directWeight[n] / entering[n];
        transmittance[r] = nearest.empty() ? 1 : sum / double(nearest.size());
      }
    }
    for (std::int32_t r = first; r < last; ++r) {
      if (hitsSomething(r)) {
        incomingTarget[r] = r;
      } else {
        const auto nearest = b.empty || transmittance[r] >= 1 ? std::vector<std::int32_t>{}
                                                               : nearestUsable(frames, r, 1, hitsSomething);
        incomingTarget[r] = nearest.empty() ? -1 : nearest[0];
      }
      if (parentLeaves(r)) {
        outgoingTarget[r] = r;
      } else {
        const auto nearest = nearestUsable(frames, r, 1, parentLeaves);
        outgoingTarget[r] = nearest.empty() ? -1 : nearest[0];
      }
    }
  }
}

}  // namespace radiosity
