// Radiosity at the vertices of the meshed scene: what the image and the exported meshes
// interpolate across each patch. The solver gives one value per patch, which on a scanned mesh
// (every triangle a patch, each crossed by few lines) shows every triangle's own noise; the
// area-weighted mean over the patches around a vertex smooths that out where the surface is
// smooth, while a crease (or a change of material) keeps its edge.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "patch.h"
#include "vec3.h"

namespace radiosity {

// Faces meeting at a vertex at this angle or less are shaded as one surface. 30 degrees
// smooths a sphere of 80 triangles (18 to 22 degrees between neighbours) and keeps
// a box's edges (90 degrees) and most bevels (45) sharp.
constexpr double kDefaultCreaseAngleDegrees = 30;

// One vertex of the smoothed mesh. A position where faces meet across a crease has one vertex
// per side (per smoothing group), each with the radiosity of its own side.
struct MeshVertex {
  Vec3 position;
  std::array<double, 3> radiosity{};  // W/m^2, per channel, like Solution::radiosity
};

// One patch of the solution as indices into VertexMesh::vertices, in the patch's corner order
// (counter-clockwise from the front); `count` is 3 or 4, and a triangle repeats its last index
// as Patch repeats its last corner.
struct MeshFace {
  std::array<std::int32_t, 4> vertex{};
  std::int32_t count = 0;
};

// The solution as an indexed mesh: face i is patch i.
struct VertexMesh {
  std::vector<MeshVertex> vertices;
  std::vector<MeshFace> faces;
};

// Welds the patches' corners by position (within 1e-7 of the scene's size, so corners computed
// from two polygons' own edges still meet) and, at each position, puts two patches in the same
// smoothing group when they have the same material and their normals are within
// `creaseAngleDegrees` (0 to 180) of each other, directly or through other patches there. Each
// group becomes one vertex, whose radiosity is the area-weighted mean of its patches'.
// Patches of different materials never share a vertex: radiosity jumps where reflectance or
// emission does (a lamp set into a ceiling), and smoothing there would blur the jump.
VertexMesh vertexRadiosity(const std::vector<Patch>& patches, const std::vector<std::array<double, 3>>& radiosity,
                           double creaseAngleDegrees = kDefaultCreaseAngleDegrees);

// The radiosity at `x`, a point of face `face`: barycentric in the face's triangle that holds x
// (a quad is the triangles 0 1 2 and 0 2 3, as the glTF export cuts it).
std::array<double, 3> interpolatedRadiosity(const VertexMesh& mesh, std::int32_t face, const Vec3& x);

}  // namespace radiosity
