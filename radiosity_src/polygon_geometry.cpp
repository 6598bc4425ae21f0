#include "polygon_geometry.h"

#include <algorithm>
#include <cmath>

namespace radiosity {
namespace {

constexpr double kPlanarTolerance = 1e-6;

Vec3 centroidOf(const std::vector<Vec3>& corners) {
  Vec3 sum;
  for (const auto& c : corners) sum += c;
  return sum / static_cast<double>(corners.size());
}

double sizeOf(const std::vector<Vec3>& corners) {
  double size = 0;
  for (size_t i = 0; i < corners.size(); ++i)
    size = std::max(size, length(corners[(i + 1) % corners.size()] - corners[i]));
  return size;
}

// Twice the signed area of triangle abc projected on the plane with normal n.
double orientedArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  return dot(cross(b - a, c - a), n);
}

bool insideTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  return orientedArea(a, b, p, n) >= 0 && orientedArea(b, c, p, n) >= 0 &&
         orientedArea(c, a, p, n) >= 0;
}

}  // namespace

Vec3 newellNormal(const std::vector<Vec3>& corners) {
  Vec3 n;
  for (size_t i = 0; i < corners.size(); ++i) n += cross(corners[i], corners[(i + 1) % corners.size()]);
  return n;
}

double polygonArea(const std::vector<Vec3>& corners) { return 0.5 * length(newellNormal(corners)); }

bool hasNoArea(const std::vector<Vec3>& corners) {
  Vec3 twiceArea;  // Newell's normal of the corners taken from the first
  double longestEdge = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Vec3& next = corners[(i + 1) % corners.size()];
    twiceArea += cross(corners[i] - corners[0], next - corners[0]);
    longestEdge = std::max(longestEdge, length(next - corners[i]));
  }
  return 0.5 * length(twiceArea) <= 1e-14 * longestEdge * longestEdge;
}

double relativeNonPlanarity(const std::vector<Vec3>& corners) {
  const Vec3 n = newellNormal(corners);
  const double len = length(n);
  if (len == 0) return 0;
  const Vec3 unit = n / len;
  const Vec3 centre = centroidOf(corners);
  double worst = 0;
  for (const auto& c : corners) worst = std::max(worst, std::abs(dot(c - centre, unit)));
  return worst / sizeOf(corners);
}

bool isConvexPlanar(const std::vector<Vec3>& corners) {
  if (relativeNonPlanarity(corners) > kPlanarTolerance) return false;
  const Vec3 n = newellNormal(corners);
  const size_t count = corners.size();
  for (size_t i = 0; i < count; ++i)
    if (orientedArea(corners[i], corners[(i + 1) % count], corners[(i + 2) % count], n) <= 0)
      return false;
  return true;
}

std::vector<std::array<Vec3, 3>> triangulate(const std::vector<Vec3>& corners) {
  const Vec3 n = newellNormal(corners);
  std::vector<Vec3> remaining = corners;
  std::vector<std::array<Vec3, 3>> triangles;
  while (remaining.size() > 3) {
    const size_t count = remaining.size();
    size_t ear = count;
    for (size_t i = 0; i < count && ear == count; ++i) {
      const Vec3& a = remaining[(i + count - 1) % count];
      const Vec3& b = remaining[i];
      const Vec3& c = remaining[(i + 1) % count];
      if (orientedArea(a, b, c, n) <= 0) continue;  // reflex corner
      bool empty = true;
      for (size_t k = 0; k < count && empty; ++k)
        if (k != i && k != (i + 1) % count && k != (i + count - 1) % count)
          empty = !insideTriangle(remaining[k], a, b, c, n);
      if (empty) ear = i;
    }
    // Self-intersecting input has no ear: fall back to cutting the first corner.
    if (ear == count) ear = 0;
    triangles.push_back({remaining[(ear + count - 1) % count], remaining[ear], remaining[(ear + 1) % count]});
    remaining.erase(remaining.begin() + static_cast<long>(ear));
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

}  // namespace radiosity
