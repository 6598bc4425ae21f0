// The built-in gallery (scenes/gallery.obj): two scanned meshes on plinths in a closed room.
// It loads with a material on every face, each mesh triangle becomes one patch, and a short
// solve accounts for the emitted power and lights the meshes.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "scene.h"
#include "solver.h"
#include "vertex_radiosity.h"

namespace radiosity {
namespace {

// The meshes' triangles as scenes/gallery/README.md gives them.
const std::map<std::string, int> kMeshTriangles = {{"spot", 5856}, {"teapot", 6320}};

int objectIndex(const Scene& scene, const std::string& name) {
  for (size_t o = 0; o < scene.objectNames.size(); ++o)
    if (scene.objectNames[o] == name) return static_cast<int>(o);
  return -1;
}

TEST(Gallery, LoadsEveryMeshWithItsOwnMaterial) {
  const Scene scene = loadScene(resolveScenePath("gallery"));
  EXPECT_EQ(scene.facesWithDefaultMaterial, 0);
  EXPECT_TRUE(scene.camera.has_value());
  for (const auto& [name, triangles] : kMeshTriangles) {
    const int object = objectIndex(scene, name);
    ASSERT_GE(object, 0) << name;
    int faces = 0;
    for (const Polygon& polygon : scene.polygons)
      if (polygon.object == object) {
        ++faces;
        EXPECT_EQ(polygon.corners.size(), 3u);
        EXPECT_EQ(scene.materials[polygon.material].name, name);
      }
    EXPECT_EQ(faces + scene.droppedDegenerateFaces, triangles) << name;
    EXPECT_GE(faces, triangles - 10) << name;
  }
}

// Every mesh triangle is far under --patch-area, so it is one patch. Every surface reflects
// (rho > 0), so the power that arrived at a patch is its reflected power over rho; in a closed
// room it is all the power shot: the emitted power plus the reflected power shot on, i.e. all
// of it but the unshot and stranded rest. What the scene loses is what reaches the back of a
// one-sided face: inside the teapot, through its lid and spout, a small part.
TEST(Gallery, ShortSolveAccountsForThePowerAndLightsTheMeshes) {
  const Scene scene = loadScene(resolveScenePath("gallery"));
  SolverOptions options;
  options.lines = 100000;
  const Solution solution = solve(scene, options);
  const RunSummary& s = solution.summary;

  std::map<int, int> patchesOfObject;
  for (const Patch& p : solution.patches) ++patchesOfObject[p.object];
  for (const auto& [name, triangles] : kMeshTriangles)
    EXPECT_EQ(patchesOfObject[objectIndex(scene, name)], triangles - scene.droppedDegenerateFaces) << name;
  EXPECT_EQ(s.patches, static_cast<std::int64_t>(solution.patches.size()));
  EXPECT_GT(s.patches, 15000);

  double arrived = 0, reflected = 0, emittedFromPatches = 0;
  for (size_t p = 0; p < solution.patches.size(); ++p) {
    const Patch& patch = solution.patches[p];
    const Material& m = scene.materials[patch.material];
    for (int c = 0; c < 3; ++c) {
      const double power = (solution.radiosity[p][c] - m.emission[c]) * patch.area;
      ASSERT_GT(m.reflectance[c], 0);
      arrived += power / m.reflectance[c];
      reflected += power;
      emittedFromPatches += m.emission[c] * patch.area;
    }
  }
  EXPECT_NEAR(emittedFromPatches, s.emittedPower, 1e-9 * s.emittedPower);
  const double shot = s.emittedPower + reflected - s.unshotPowerLeft - s.strandedPower;
  EXPECT_LE(arrived, shot * (1 + 1e-9));
  EXPECT_GT(arrived, 0.99 * shot);  // lost at the backs of faces: under 1 %
  EXPECT_LT(s.unshotPowerLeft, options.tolerance * s.emittedPower);

  // The meshes are lit: their area-weighted mean is a good part of the walls' (not black).
  std::map<std::string, double> weighted, area;
  for (size_t p = 0; p < solution.patches.size(); ++p) {
    const Patch& patch = solution.patches[p];
    const std::string& name = scene.objectNames[static_cast<size_t>(patch.object)];
    const std::string group = kMeshTriangles.count(name) ? name : name.rfind("wall_", 0) == 0 ? "walls" : "";
    if (group.empty()) continue;
    const auto& b = solution.radiosity[p];
    weighted[group] += patch.area * (0.2126 * b[0] + 0.7152 * b[1] + 0.0722 * b[2]);
    area[group] += patch.area;
  }
  const double walls = weighted["walls"] / area["walls"];
  EXPECT_GT(walls, 0.1);  // about 0.39 W/m^2: 36 W a channel over 167 m^2 of room
  for (const auto& [name, triangles] : kMeshTriangles) {
    EXPECT_GT(weighted[name] / area[name], 0.2 * walls) << name;
    EXPECT_LT(weighted[name] / area[name], 20 * walls) << name;
  }

  // Smooth meshes shade smoothly: at the default crease angle Spot's triangles share one vertex
  // per position (2930 in the file) but at its few sharp edges, not one vertex per corner.
  const VertexMesh mesh = vertexRadiosity(solution.patches, solution.radiosity, kDefaultCreaseAngleDegrees);
  std::set<std::int32_t> spotVertices;
  const int spot = objectIndex(scene, "spot");
  for (size_t p = 0; p < solution.patches.size(); ++p)
    if (solution.patches[p].object == spot)
      for (int c = 0; c < 3; ++c) spotVertices.insert(mesh.faces[p].vertex[c]);
  EXPECT_GE(spotVertices.size(), 2930u);
  EXPECT_LT(spotVertices.size(), 3300u);
}

}  // namespace
}  // namespace radiosity
