#include <algorithm>
#include <cmath>

#include "mesh.h"
#include "polygon_geometry.h"
#include "scene.h"

namespace radiosity {
namespace {

Patch makePatch(const std::array<Vec3, 4>& corners, int cornerCount, const Polygon& from, int polygon) {
  Patch patch;
  patch.corners = corners;
  patch.cornerCount = cornerCount;
  // Newell's normal and the centroid of the corners, without a heap copy of them (a scanned
  // mesh makes a million patches).
  Vec3 n, sum;
  for (int i = 0; i < cornerCount; ++i) {
    n += cross(corners[i], corners[(i + 1) % cornerCount]);
    sum += corners[i];
  }
  patch.area = 0.5 * length(n);
  patch.normal = normalize(n);
  patch.centroid = sum / cornerCount;
  patch.material = from.material;
  patch.polygon = polygon;
  patch.object = from.object;
  return patch;
}

Vec3 bilinear(const std::vector<Vec3>& q, double u, double v) {
  return q[0] * ((1 - u) * (1 - v)) + q[1] * (u * (1 - v)) + q[2] * (u * v) + q[3] * ((1 - u) * v);
}

// Grid sizes nu x nv whose largest cell is within maxArea (cells of a non-parallelogram differ).
// In doubles, so that estimatedPatchCount can count a grid too large for an int.
std::array<double, 2> quadGrid(const std::vector<Vec3>& q, double maxArea) {
  const double side = std::sqrt(maxArea);
  double nu = std::max(1.0, std::ceil(std::max(length(q[1] - q[0]), length(q[2] - q[3])) / side));
  double nv = std::max(1.0, std::ceil(std::max(length(q[3] - q[0]), length(q[2] - q[1])) / side));
  for (;;) {
    double largest = 0;
    for (double u : {0.0, 1.0 - 1.0 / nu})
      for (double v : {0.0, 1.0 - 1.0 / nv})
        largest = std::max(largest, polygonArea({bilinear(q, u, v), bilinear(q, u + 1.0 / nu, v),
                                                 bilinear(q, u + 1.0 / nu, v + 1.0 / nv),
                                                 bilinear(q, u, v + 1.0 / nv)}));
    if (largest <= maxArea) return {nu, nv};
    ++nu;
    ++nv;
  }
}

// Cuts per side of a triangle of this area: n^2 similar triangles of area at most maxArea.
double triangleCuts(double area, double maxArea) { return std::max(1.0, std::ceil(std::sqrt(area / maxArea))); }

void meshQuad(const Polygon& polygon, int index, double maxArea, std::vector<Patch>& out) {
  const auto& q = polygon.corners;
  const auto grid = quadGrid(q, maxArea);
  const int nu = static_cast<int>(grid[0]), nv = static_cast<int>(grid[1]);
  for (int cell = 0; cell < nu * nv; ++cell) {
    const double u0 = double(cell % nu) / nu, u1 = double(cell % nu + 1) / nu;
    const double v0 = double(cell / nu) / nv, v1 = double(cell / nu + 1) / nv;
    out.push_back(makePatch({bilinear(q, u0, v0), bilinear(q, u1, v0), bilinear(q, u1, v1), bilinear(q, u0, v1)},
                            4, polygon, index));
  }
}

// Triangle abc cut into n^2 triangles on the barycentric grid P(i,j) = a + i(b-a)/n + j(c-a)/n:
// cell k < n(n+1)/2 is an upward triangle, the rest point down; all keep abc's orientation.
void meshTriangle(const std::array<Vec3, 3>& t, const Polygon& polygon, int index, double maxArea,
                  std::vector<Patch>& out) {
  const double area = 0.5 * length(cross(t[1] - t[0], t[2] - t[0]));
  if (area <= 0) return;  // collinear corners of a degenerate ear
  const int n = static_cast<int>(triangleCuts(area, maxArea));
  const Vec3 du = (t[1] - t[0]) / n, dv = (t[2] - t[0]) / n;
  auto at = [&](int i, int j) { return t[0] + du * i + dv * j; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i) {
      out.push_back(makePatch({at(i, j), at(i + 1, j), at(i, j + 1), at(i, j + 1)}, 3, polygon, index));
      if (i + j + 2 <= n)
        out.push_back(makePatch({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), at(i, j + 1)}, 3, polygon, index));
    }
}

bool cutAsQuadGrid(const Polygon& polygon) {
  return polygon.corners.size() == 4 && isConvexPlanar(polygon.corners);
}

// Calls `use` with each triangle of a polygon that is not cut as a quad grid: a triangle as it
// is (most faces of a scanned mesh: no ear clipping, no allocation), anything else ear-clipped.
template <class Use>
void forEachTriangle(const Polygon& polygon, Use&& use) {
  const auto& c = polygon.corners;
  if (c.size() == 3) {
    use(std::array<Vec3, 3>{c[0], c[1], c[2]});
    return;
  }
  for (const auto& t : triangulate(c)) use(t);
}

}  // namespace

double estimatedPatchCount(const Scene& scene, double maxPatchArea) {
  double count = 0;
  for (const Polygon& polygon : scene.polygons) {
    if (cutAsQuadGrid(polygon)) {
      const auto [nu, nv] = quadGrid(polygon.corners, maxPatchArea);
      count += nu * nv;
    } else {
      forEachTriangle(polygon, [&](const std::array<Vec3, 3>& t) {
        const double area = 0.5 * length(cross(t[1] - t[0], t[2] - t[0]));
        if (area > 0) count += std::pow(triangleCuts(area, maxPatchArea), 2);
      });
    }
  }
  return count;
}

std::vector<Patch> meshScene(const Scene& scene, double maxPatchArea) {
  std::vector<Patch> patches;
  // Counted first (cheaply), so that a million patches are not copied as the vector grows.
  patches.reserve(static_cast<size_t>(estimatedPatchCount(scene, maxPatchArea)));
  for (size_t p = 0; p < scene.polygons.size(); ++p) {
    const Polygon& polygon = scene.polygons[p];
    const int index = static_cast<int>(p);
    if (cutAsQuadGrid(polygon)) {
      meshQuad(polygon, index, maxPatchArea, patches);
    } else {
      forEachTriangle(polygon, [&](const std::array<Vec3, 3>& t) { meshTriangle(t, polygon, index, maxPatchArea, patches); });
    }
  }
  return patches;
}

}  // namespace radiosity
