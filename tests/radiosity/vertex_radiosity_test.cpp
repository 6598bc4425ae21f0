// Vertex radiosity (vertex_radiosity.h): smooth where the surface is smooth, one value per side
// of a crease, area-weighted, and the barycentric interpolation the PNG draws with.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "mesh.h"
#include "test_scenes.h"
#include "vertex_radiosity.h"

namespace radiosity {
namespace {

using testing::addMaterial;
using testing::addSolidBox;

// The unit sphere as an icosahedron whose triangles are each cut in four `subdivisions` times,
// the new corners pushed out onto the sphere: 20 4^n triangles, 10 4^n + 2 corners.
Scene icosphere(int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : v) p = normalize(p);
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [at, inserted] = middle.insert({key, int(v.size())});
      if (inserted) v.push_back(normalize((v[a] + v[b]) * 0.5));
      return at->second;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.insert(finer.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    faces = finer;
  }
  Scene scene;
  scene.source = "icosphere";
  addMaterial(scene, "grey", 0.5, 0);
  for (const auto& f : faces) scene.polygons.push_back({{v[f[0]], v[f[1]], v[f[2]]}, 0, 0});  // outward
  return scene;
}

TEST(VertexRadiosity, ConstantOnASphereOfConstantRadiosity) {
  const Scene scene = icosphere(3);
  const std::vector<Patch> patches = meshScene(scene, 1.0);  // one patch per triangle
  ASSERT_EQ(patches.size(), 1280u);
  const std::array<double, 3> b = {0.37, 1.91, 123.4};
  const VertexMesh mesh = vertexRadiosity(patches, std::vector<std::array<double, 3>>(patches.size(), b));
  // The sphere is smooth at 30 degrees (neighbours are 3 to 6 degrees apart): one vertex per
  // corner of the icosphere, not one per side.
  EXPECT_EQ(mesh.vertices.size(), 642u);
  ASSERT_EQ(mesh.faces.size(), patches.size());
  for (const MeshVertex& vertex : mesh.vertices) {
    EXPECT_NEAR(length(vertex.position), 1.0, 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(vertex.radiosity[k], b[k], 1e-12 * b[k]);
  }
  // Interpolated anywhere in a face, still the same value.
  const Patch& p = patches[17];
  const Vec3 inside = (p.corners[0] * 0.2 + p.corners[1] * 0.3 + p.corners[2] * 0.5);
  const auto at = interpolatedRadiosity(mesh, 17, inside);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(at[k], b[k], 1e-12 * b[k]);
}

TEST(VertexRadiosity, SmoothVertexIsTheAreaWeightedMean) {
  // A triangle of area 0.5 (B = 2) and a unit square (B = 5) sharing the edge x = 1: the two
  // vertices on it get (0.5 * 2 + 1 * 5) / 1.5 = 4.
  Scene scene;
  addMaterial(scene, "grey", 0.5, 0);
  scene.polygons.push_back({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 0, 0});                 // area 0.5
  scene.polygons.push_back({{{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}, 0, 0});      // area 1
  const std::vector<Patch> patches = meshScene(scene, 10.0);
  ASSERT_EQ(patches.size(), 2u);
  const VertexMesh mesh = vertexRadiosity(patches, {{2, 2, 2}, {5, 5, 5}});
  ASSERT_EQ(mesh.vertices.size(), 5u);  // (0,0) (1,0) (1,1) (2,0) (2,1)
  for (const MeshVertex& v : mesh.vertices) {
    const double expected = v.position.x == 0 ? 2 : v.position.x == 1 ? 4 : 5;
    EXPECT_NEAR(v.radiosity[0], expected, 1e-12) << v.position.x << " " << v.position.y;
  }
  // Halfway along the triangle's bottom edge, from (0,0) (B = 2) to (1,0) (B = 4): 3.
  EXPECT_NEAR(interpolatedRadiosity(mesh, 0, {0.5, 0, 0})[0], 3.0, 1e-12);
  // In the quad's second triangle (corners 0 2 3: (1,0) (2,1) (1,1), B = 4 5 4) at (1.25, 0.75):
  // weights 0.25 0.25 0.5.
  EXPECT_NEAR(interpolatedRadiosity(mesh, 1, {1.25, 0.75, 0})[0], 4.25, 1e-12);
}

// The solid unit cube cut into patches of at most 0.05, each face i with radiosity 1 + i.
struct CubeCase {
  Scene scene;
  std::vector<Patch> patches;
  std::vector<std::array<double, 3>> radiosity;
  CubeCase() {
    addMaterial(scene, "grey", 0.5, 0);
    addSolidBox(scene, {0, 0, 0}, {1, 1, 1}, 0);
    patches = meshScene(scene, 0.05);
    for (const Patch& p : patches) {
      const double b = 1 + p.polygon;
      radiosity.push_back({b, 2 * b, 3 * b});
    }
  }
};

TEST(VertexRadiosity, CreaseAngleKeepsTheFacesOfACubeDistinct) {
  const CubeCase cube;
  ASSERT_GT(cube.patches.size(), 6u * 16);  // each face a grid: its inner vertices are averaged too
  const VertexMesh mesh = vertexRadiosity(cube.patches, cube.radiosity);  // 30 degrees
  for (size_t i = 0; i < cube.patches.size(); ++i) {
    const MeshFace& face = mesh.faces[i];
    ASSERT_EQ(face.count, 4);
    for (int c = 0; c < 4; ++c) {
      const MeshVertex& v = mesh.vertices[face.vertex[c]];
      EXPECT_NEAR(length(v.position - cube.patches[i].corners[c]), 0, 1e-15);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(v.radiosity[k], cube.radiosity[i][k], 1e-12 * cube.radiosity[i][k]);
    }
  }
  // Each of the 8 corners of the cube has one vertex per face meeting there.
  int atCubeCorners = 0;
  for (const MeshVertex& v : mesh.vertices)
    atCubeCorners += (v.position.x == 0 || v.position.x == 1) && (v.position.y == 0 || v.position.y == 1) &&
                     (v.position.z == 0 || v.position.z == 1);
  EXPECT_EQ(atCubeCorners, 24);
}

TEST(VertexRadiosity, AWideCreaseAngleSmoothsTheCubeCorners) {
  const CubeCase cube;
  // At 100 degrees the three faces at a corner (90 degrees apart) are one surface: the corner
  // gets the area-weighted mean of the three patches there (all of equal area).
  const VertexMesh mesh = vertexRadiosity(cube.patches, cube.radiosity, 100);
  int atCubeCorners = 0;
  for (const MeshVertex& v : mesh.vertices) {
    if ((v.position.x != 0 && v.position.x != 1) || (v.position.y != 0 && v.position.y != 1) ||
        (v.position.z != 0 && v.position.z != 1))
      continue;
    ++atCubeCorners;
    // The faces of addRoom: 0 y=0, 1 y=1, 2 x=0, 3 x=1, 4 z=0, 5 z=1; radiosity 1 + face.
    const double mean = ((1 + (v.position.y == 1)) + (3 + (v.position.x == 1)) + (5 + (v.position.z == 1))) / 3.0;
    EXPECT_NEAR(v.radiosity[0], mean, 1e-12);
    EXPECT_NEAR(v.radiosity[2], 3 * mean, 1e-12);
  }
  EXPECT_EQ(atCubeCorners, 8);
}

TEST(VertexRadiosity, MaterialsNeverShareAVertex) {
  // A lamp quad set into a ceiling, coplanar and sharing an edge: flat, but the edge stays hard.
  Scene scene;
  addMaterial(scene, "ceiling", 0.5, 0);
  addMaterial(scene, "lamp", 0, 10);
  scene.polygons.push_back({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 0, 0});
  scene.polygons.push_back({{{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}, 1, 0});
  const std::vector<Patch> patches = meshScene(scene, 10.0);
  const VertexMesh mesh = vertexRadiosity(patches, {{0.2, 0.2, 0.2}, {10, 10, 10}}, 180);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  for (int c = 0; c < 4; ++c) {
    EXPECT_DOUBLE_EQ(mesh.vertices[mesh.faces[0].vertex[c]].radiosity[0], 0.2);
    EXPECT_DOUBLE_EQ(mesh.vertices[mesh.faces[1].vertex[c]].radiosity[0], 10);
  }
}

}  // namespace
}  // namespace radiosity
