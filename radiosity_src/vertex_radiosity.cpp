#include "vertex_radiosity.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "global_lines.h"

namespace radiosity {
namespace {

// One corner of one patch, under its welded position. Sorting these brings every corner at a
// position together (a sort, not a map: a scanned mesh has millions of corners).
struct Corner {
  std::array<long long, 3> position;  // in quanta of the scene's size
  std::int32_t patch = 0;
  std::int32_t corner = 0;

  bool operator<(const Corner& o) const {
    return std::tie(position, patch, corner) < std::tie(o.position, o.patch, o.corner);
  }
};

// Union-find over the few patches at one position (their indices in the run of corners), kept
// from one position to the next so that a million positions do not cost a million allocations.
struct Groups {
  std::vector<std::size_t> parent;
  void reset(std::size_t n) {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
  }
  std::size_t root(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[root(a)] = root(b); }
};

}  // namespace

VertexMesh vertexRadiosity(const std::vector<Patch>& patches, const std::vector<std::array<double, 3>>& radiosity,
                           double creaseAngleDegrees) {
  if (radiosity.size() != patches.size()) throw std::logic_error("vertexRadiosity: one radiosity per patch");
  VertexMesh mesh;
  mesh.faces.resize(patches.size());
  if (patches.empty()) return mesh;
  const double quantum = 1e-7 * boundingSphere(patches).radius;
  // Normals exactly apart by the crease angle count as within it, and the patches of one flat
  // polygon (normals equal but for rounding) always smooth together, even at 0 degrees.
  const double cosLimit = std::cos(creaseAngleDegrees * M_PI / 180) - 1e-12;

  std::vector<Corner> corners;
  corners.reserve(4 * patches.size());
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const Patch& p = patches[i];
    mesh.faces[i].count = p.cornerCount;
    for (int c = 0; c < p.cornerCount; ++c) {
      const Vec3& v = p.corners[c];
      corners.push_back({{std::llround(v.x / quantum), std::llround(v.y / quantum), std::llround(v.z / quantum)},
                         std::int32_t(i), c});
    }
  }
  // Vertices are numbered in 32 bits, as the exports store them.
  if (corners.size() > std::size_t(INT32_MAX)) throw std::runtime_error("vertexRadiosity: more than 2^31 - 1 corners");
  std::sort(corners.begin(), corners.end());

  Groups groups;
  std::vector<std::int32_t> vertexOfRoot;
  std::vector<double> areaOfVertex;  // of vertex first + v, at the position at hand
  for (std::size_t begin = 0, end; begin < corners.size(); begin = end) {
    end = begin;
    while (end < corners.size() && corners[end].position == corners[begin].position) ++end;
    const std::size_t n = end - begin;
    groups.reset(n);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        const Patch& pa = patches[corners[begin + a].patch];
        const Patch& pb = patches[corners[begin + b].patch];
        if (pa.material == pb.material && dot(pa.normal, pb.normal) >= cosLimit) groups.join(a, b);
      }
    // One vertex per group, numbered in the order the groups' first corners come.
    const std::size_t first = mesh.vertices.size();
    vertexOfRoot.assign(n, -1);
    areaOfVertex.clear();
    for (std::size_t a = 0; a < n; ++a) {
      const Corner& corner = corners[begin + a];
      std::int32_t& vertex = vertexOfRoot[groups.root(a)];
      if (vertex < 0) {
        vertex = std::int32_t(mesh.vertices.size());
        mesh.vertices.push_back({patches[corner.patch].corners[corner.corner], {}});
        areaOfVertex.push_back(0);
      }
      mesh.faces[corner.patch].vertex[corner.corner] = vertex;
      // A patch that touches the position twice (a degenerate quad) is counted once.
      if (a > 0 && corners[begin + a - 1].patch == corner.patch) continue;
      const double area = patches[corner.patch].area;
      for (int k = 0; k < 3; ++k) mesh.vertices[vertex].radiosity[k] += area * radiosity[corner.patch][k];
      areaOfVertex[std::size_t(vertex) - first] += area;
    }
    for (std::size_t v = 0; v < areaOfVertex.size(); ++v)
      for (double& b : mesh.vertices[first + v].radiosity) b /= areaOfVertex[v];
  }
  for (MeshFace& face : mesh.faces)
    for (int c = face.count; c < 4; ++c) face.vertex[c] = face.vertex[face.count - 1];
  return mesh;
}

namespace {

// Barycentric weights of x in triangle abc (x in its plane).
std::array<double, 3> barycentric(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double area = dot(n, n);
  const double wa = dot(cross(c - b, x - b), n) / area;
  const double wb = dot(cross(a - c, x - c), n) / area;
  return {wa, wb, 1 - wa - wb};
}

}  // namespace

std::array<double, 3> interpolatedRadiosity(const VertexMesh& mesh, std::int32_t face, const Vec3& x) {
  const MeshFace& f = mesh.faces[face];
  auto at = [&](int c) -> const MeshVertex& { return mesh.vertices[f.vertex[c]]; };
  int second = 1, third = 2;
  std::array<double, 3> w = barycentric(x, at(0).position, at(1).position, at(2).position);
  if (f.count == 4 && std::min({w[0], w[1], w[2]}) < 0) {
    second = 2;
    third = 3;
    w = barycentric(x, at(0).position, at(2).position, at(3).position);
  }
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k)
    out[k] = w[0] * at(0).radiosity[k] + w[1] * at(second).radiosity[k] + w[2] * at(third).radiosity[k];
  return out;
}

}  // namespace radiosity
