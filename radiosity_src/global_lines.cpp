#include "global_lines.h"

#include <algorithm>
#include <cmath>

#include "random_stream.h"

namespace radiosity {

namespace {

// The sphere around the box of the points `forEachPoint` visits, with a little slack so no point
// touches the sphere, where lines start.
template <typename ForEachPoint>
BoundingSphere sphereAround(const ForEachPoint& forEachPoint) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  forEachPoint([&](const Vec3& c) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  });
  BoundingSphere sphere;
  sphere.centre = (lo + hi) * 0.5;
  forEachPoint([&](const Vec3& c) { sphere.radius = std::max(sphere.radius, length(c - sphere.centre)); });
  sphere.radius *= 1.001;
  return sphere;
}

}  // namespace

BoundingSphere boundingSphere(const std::vector<Patch>& patches) {
  return sphereAround([&](const auto& visit) {
    for (const auto& p : patches)
      for (const auto& c : p.corners) visit(c);
  });
}

BoundingSphere boundingSphere(const std::vector<Polygon>& polygons) {
  return sphereAround([&](const auto& visit) {
    for (const auto& p : polygons)
      for (const auto& c : p.corners) visit(c);
  });
}

namespace {

Line lineFromUniforms(const BoundingSphere& sphere, const std::array<double, 4>& u) {
  constexpr double kTwoPi = 6.283185307179586;
  const double z = 1 - 2 * u[0];
  const double ring = std::sqrt(std::max(0.0, 1 - z * z));
  const Vec3 direction{ring * std::cos(kTwoPi * u[1]), ring * std::sin(kTwoPi * u[1]), z};
  Vec3 b1, b2;
  orthonormalBasis(direction, b1, b2);
  const double r = sphere.radius * std::sqrt(u[2]);
  const double angle = kTwoPi * u[3];
  const Vec3 onDisk = sphere.centre + b1 * (r * std::cos(angle)) + b2 * (r * std::sin(angle));
  return {onDisk - direction * sphere.radius, direction, 2 * sphere.radius};
}

}  // namespace

Line globalLine(const BoundingSphere& sphere, std::uint64_t seed, std::uint64_t index) {
  return lineFromUniforms(sphere, uniform4(seed, RandomStream::GlobalLines, index));
}

}  // namespace radiosity
