// Where a line crosses a box's wall: the angular sector of its direction is the one atan2
// gives (the grid's definition), also for directions on and within rounding of a sector's
// bound, where regionAt's pseudo-angle hands the decision back to atan2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hierarchy/virtual_walls.h"

namespace radiosity::testing {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Box 1, the unit cube, with one virtual patch per wall and m x m angular regions.
Hierarchy unitBox(int m) {
  Hierarchy h;
  h.boxes.resize(2);
  h.boxes[1].lo = {0, 0, 0};
  h.boxes[1].hi = {1, 1, 1};
  h.vpGrid = 1;
  h.arGrid = m;
  assignRegions(h);
  return h;
}

// The sector of a crossing of the low x wall (tangent axes y, z) by the angular grid's
// definition: m equal sectors of the azimuth from the y axis, the direction taken on the +x side.
int sectorByDefinition(const Vec3& direction, int m) {
  const double sign = direction.x < 0 ? -1 : 1;
  double azimuth = std::atan2(sign * direction.z, sign * direction.y);
  if (azimuth < 0) azimuth += kTwoPi;
  return std::clamp(static_cast<int>(std::floor(azimuth / kTwoPi * m)), 0, m - 1);
}

int sectorOfRegion(const Hierarchy& h, std::int32_t region) { return (region - h.boxes[1].firstRegion) % h.arGrid; }

TEST(VirtualWalls, SectorsAreAtan2sOnBesideAndBetweenTheirBounds) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (const int m : {1, 3, 8, 64}) {
    const Hierarchy h = unitBox(m);
    std::vector<Vec3> directions = {{1, 0, 0}, {-1, 0, 0}, {0.5, -0.0, 0.3}, {0.5, 0.0, -0.0}, {-0.5, -0.3, -0.0}};
    for (int j = 0; j < m; ++j)
      for (const double offset : {0.0, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6}) {
        const double azimuth = kTwoPi * j / m + offset;
        for (const double normal : {0.6, -0.6})
          directions.push_back({normal, 0.8 * std::cos(azimuth), 0.8 * std::sin(azimuth)});
      }
    for (int k = 0; k < 20000; ++k) directions.push_back({uniform(random), uniform(random), uniform(random)});
    for (const Vec3& d : directions)
      EXPECT_EQ(sectorOfRegion(h, regionAt(h, 1, 0, {0, 0.5, 0.5}, d)), sectorByDefinition(d, m))
          << "m " << m << ", direction " << d.x << " " << d.y << " " << d.z;
  }
}

}  // namespace
}  // namespace radiosity::testing
