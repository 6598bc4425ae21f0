// Global lines of uniform density: an isotropic direction and a point uniform on the disk of
// the scene's bounding sphere across it. Every patch of area A is then crossed by
// N A / (2 pi R^2) of N lines on average, whatever its position and orientation.
#pragma once

#include <cstdint>
#include <vector>

#include "patch.h"
#include "scene.h"

namespace radiosity {

struct BoundingSphere {
  Vec3 centre;
  double radius = 0;
};

BoundingSphere boundingSphere(const std::vector<Patch>& patches);
// The same sphere from the scene's polygons, before they are meshed.
BoundingSphere boundingSphere(const std::vector<Polygon>& polygons);

struct Line {
  Vec3 origin;  // on the sphere, entering it
  Vec3 direction;
  double length;  // the chord through the whole sphere
};

Line globalLine(const BoundingSphere& sphere, std::uint64_t seed, std::uint64_t index);

// The number of the N lines expected to cross a patch of this area.
inline double expectedCrossings(double lines, double area, const BoundingSphere& sphere) {
  constexpr double kTwoPi = 6.283185307179586;
  return lines * area / (kTwoPi * sphere.radius * sphere.radius);
}

}  // namespace radiosity
