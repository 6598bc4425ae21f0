#include "first_shot.h"

#include <algorithm>
#include <cmath>

#include "random_stream.h"

namespace radiosity {
namespace {

std::int64_t raysBefore(double cdf, std::int64_t rays) {
  return static_cast<std::int64_t>(std::ceil(cdf * double(rays) - 0.5));
}

// A point uniform on the patch: one of its two triangles by area, then uniform in it.
Vec3 pointOn(const Patch& p, double u, double v) {
  const Vec3& a = p.corners[0];
  Vec3 b = p.corners[1], c = p.corners[2];
  if (p.cornerCount == 4) {
    const double first = 0.5 * length(cross(p.corners[1] - a, p.corners[2] - a)) / p.area;
    if (u < first) {
      u /= first;
    } else {
      u = (u - first) / (1 - first);
      b = p.corners[2];
      c = p.corners[3];
    }
  }
  const double s = std::sqrt(u);
  return a * (1 - s) + b * (s * (1 - v)) + c * (s * v);
}

Vec3 cosineDirection(const Vec3& n, double u, double v) {
  constexpr double kTwoPi = 6.283185307179586;
  Vec3 b1, b2;
  orthonormalBasis(n, b1, b2);
  const double r = std::sqrt(u);
  return b1 * (r * std::cos(kTwoPi * v)) + b2 * (r * std::sin(kTwoPi * v)) + n * std::sqrt(std::max(0.0, 1 - u));
}

}  // namespace

EmitterTable tabulateEmitters(const std::vector<Patch>& patches, ConstColours emission, std::int64_t rays) {
  EmitterTable table;
  double total = 0;
  for (size_t p = 0; p < patches.size(); ++p) {
    double power = 0;
    for (int c = 0; c < emission.channels(); ++c) power += emission[p][c] * patches[p].area;
    if (power <= 0) continue;
    total += power;
    table.patch.push_back(static_cast<std::int32_t>(p));
    table.cdf.push_back(total);
  }
  for (double& c : table.cdf) c /= total;
  if (!table.cdf.empty()) table.cdf.back() = 1;
  std::int64_t before = 0;
  for (double c : table.cdf) {
    const std::int64_t upTo = raysBefore(c, rays);
    table.rays.push_back(upTo - before);
    before = upTo;
  }
  return table;
}

void shootFromEmitters(const FirstShotScene& scene, const RayRange& rays, Colours received) {
  const std::vector<Patch>& patches = scene.patches;
  const EmitterTable& emitters = scene.emitters;
  const double offset = 1e-7 * scene.sphere.radius;
  for (std::int64_t r = rays.first; r < rays.first + rays.count; ++r) {
    const double stratum = (double(r) + 0.5) / double(rays.total);
    const size_t s = std::min<size_t>(
        std::upper_bound(emitters.cdf.begin(), emitters.cdf.end(), stratum) - emitters.cdf.begin(),
        emitters.cdf.size() - 1);
    const std::int32_t source = emitters.patch[s];
    const Patch& from = patches[source];
    const auto u = uniform4(rays.seed, RandomStream::FirstShot, static_cast<std::uint64_t>(r));
    const Vec3 origin = pointOn(from, u[0], u[1]) + from.normal * offset;
    const Vec3 direction = cosineDirection(from.normal, u[2], u[3]);
    const RayHit hit = scene.bvh.firstHit(origin, direction, 4 * scene.sphere.radius);
    if (hit.patch < 0 || dot(patches[hit.patch].normal, direction) >= 0) continue;  // escaped, or a back
    const auto into = received[hit.patch];
    const auto rho = scene.reflectance[hit.patch];
    const auto emitted = scene.emission[source];
    for (int c = 0; c < received.channels(); ++c)
      into[c] += rho[c] * emitted[c] * from.area / double(emitters.rays[s]);
  }
}

}  // namespace radiosity
