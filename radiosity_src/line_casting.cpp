#include "line_casting.h"

#include <algorithm>
#include <cmath>

namespace radiosity {

void mergeCoincident(std::vector<Crossing>& crossings, const std::vector<Patch>& patches, double tolerance) {
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& a, const Crossing& b) { return a.distance < b.distance; });
  size_t out = 0;
  for (size_t begin = 0; begin < crossings.size();) {
    size_t end = begin + 1;
    while (end < crossings.size() && crossings[end].distance - crossings[end - 1].distance <= tolerance) ++end;
    const Crossing* arriving = nullptr;
    const Crossing* leaving = nullptr;
    for (size_t k = begin; k < end; ++k) {
      const Crossing*& slot = crossings[k].leavesFront ? leaving : arriving;
      if (!slot) slot = &crossings[k];
    }
    const bool leavingFirst = arriving && leaving && leaving->distance < arriving->distance &&
                              dot(patches[arriving->patch].normal, patches[leaving->patch].normal) > -0.5;
    const Crossing keepArriving = arriving ? *arriving : Crossing{};
    const Crossing keepLeaving = leaving ? *leaving : Crossing{};
    if (leaving && leavingFirst) crossings[out++] = keepLeaving;
    if (arriving) crossings[out++] = keepArriving;
    if (leaving && !leavingFirst) crossings[out++] = keepLeaving;
    begin = end;
  }
  crossings.resize(out);
}

void appendTransfers(const EmbreeScene& bvh, const std::vector<Patch>& patches, const Line& line,
                     double tolerance, std::vector<Transfer>& transfers) {
  thread_local std::vector<RayHit> hits;
  thread_local std::vector<Crossing> crossings;
  hits.clear();
  bvh.allHits(line.origin, line.direction, line.length, hits);
  crossings.clear();
  for (const auto& hit : hits) {
    const double facing = dot(patches[hit.patch].normal, line.direction);
    if (facing != 0) crossings.push_back({hit.distance, hit.patch, facing > 0});
  }
  mergeCoincident(crossings, patches, tolerance);
  for (size_t i = 0; i < crossings.size(); ++i) {
    const Crossing& c = crossings[i];
    std::int32_t to = kNowhere;
    if (c.leavesFront) {
      if (i + 1 < crossings.size() && !crossings[i + 1].leavesFront) to = crossings[i + 1].patch;
    } else if (i > 0 && crossings[i - 1].leavesFront) {
      to = crossings[i - 1].patch;
    }
    transfers.push_back({c.patch, to});
  }
}

std::vector<Transfer> castLines(const EmbreeScene& bvh, const std::vector<Patch>& patches,
                                const BoundingSphere& sphere, std::uint64_t seed,
                                std::int64_t firstLine, std::int64_t count) {
  // The row grows in a scratch vector kept from one bundle to the next and is returned at its
  // final size. Grown anew by doubling in every bundle, its smaller steps came from the top of
  // glibc's heap, which was given back to the system after each bundle or kept, depending on
  // what the run had freed before: on the office (1e6 lines) --hierarchy off took 6929 minor
  // page faults and cast in 0.31 s, auto running flat (the same bits) 4011 and 0.28 s.
  thread_local std::vector<Transfer> row;
  row.clear();
  const double tolerance = 1e-6 * sphere.radius;
  for (std::int64_t k = firstLine; k < firstLine + count; ++k)
    appendTransfers(bvh, patches, globalLine(sphere, seed, static_cast<std::uint64_t>(k)), tolerance, row);
  return std::vector<Transfer>(row.begin(), row.end());
}

void countCrossings(const std::vector<Transfer>& transfers, std::vector<double>& crossings) {
  for (const auto& t : transfers) crossings[t.from] += 1;
}

}  // namespace radiosity
