// What a run is refused on before it starts: the resources it would need, estimated before
// meshing and casting, and a camera that cannot render.
#include <gtest/gtest.h>

#include <utility>

#include "mesh.h"
#include "patch.h"
#include "run_resources.h"
#include "scene.h"
#include "solver.h"

namespace radiosity {
namespace {

// The estimate is what refuses a run, so it must not fall short of the real count; and if it
// ran far above it would refuse runs that fit.
TEST(ResourceEstimate, PatchCountMatchesTheMeshing) {
  for (const char* name : {"cornell_box", "office", "cube"}) {
    const Scene scene = loadScene(resolveScenePath(name));
    for (double area : {0.05, 0.003, 0.0004}) {
      const double estimated = estimatedPatchCount(scene, area);
      const double meshed = double(meshScene(scene, area).size());
      EXPECT_GE(estimated, 0.97 * meshed) << name << " at " << area;
      EXPECT_LE(estimated, 1.03 * meshed) << name << " at " << area;
    }
  }
}

TEST(ResourceEstimate, StoredCrossingsMatchTheLinesCast) {
  for (const char* name : {"cornell_box", "office"}) {
    const Scene scene = loadScene(resolveScenePath(name));
    SolverOptions options;
    options.lines = 100000;
    options.maxIterations = 1;
    const ResourceEstimate need = estimateResources(scene, options, 0);
    const double stored = double(solve(scene, options).summary.transfersStored);
    EXPECT_NEAR(need.storedCrossings, stored, 0.05 * stored) << name;
    EXPECT_GT(need.bytes, 8 * stored) << name;
  }
}

TEST(ResourceEstimate, RegionsAreThoseTheHierarchyLaysOut) {
  const Scene office = loadScene(resolveScenePath("office"));
  SolverOptions options;
  options.lines = 10000;
  options.maxIterations = 1;
  options.hierarchy.mode = HierarchyRequest::Mode::Levels;  // auto runs the office flat
  options.hierarchy.levels = 2;
  ResourceEstimate need = estimateResources(office, options, 0);
  const double flatBytes = need.bytes;
  PreparedScene prepared = prepareScene(office, options);
  addHierarchyRegions(need, office, prepared.plan, options);
  const HierarchySummary laidOut = solve(office, options, std::move(prepared)).summary.hierarchy;
  ASSERT_TRUE(laidOut.hierarchical);
  EXPECT_EQ(need.regions, laidOut.regions);
  EXPECT_GT(need.bytes, flatBytes + 100 * need.regions);
}

TEST(ResourceEstimate, TooMuchIsRefusedWithTheNumbers) {
  ResourceEstimate need;
  need.patches = 1e6;
  need.storedCrossings = 2e9;
  need.bytes = 40e9;
  try {
    requireResources(need, {16e9, "MemAvailable"});
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "the run needs about 40.0 GB of memory (1e+06 patches, 2e+09 stored line crossings) but 16.0 GB is "
                 "available (MemAvailable): raise --patch-area or lower --lines");
  }
  EXPECT_NO_THROW(requireResources(need, {41e9, "MemAvailable"}));
  need.patches = 3e9;  // more than a 32-bit index can name, however much memory there is
  EXPECT_THROW(requireResources(need, {1e15, "MemAvailable"}), InputError);
  need.patches = 1e6;
  need.regions = 3e9;
  EXPECT_THROW(requireResources(need, {1e15, "MemAvailable"}), InputError);
}

TEST(ResourceEstimate, SomeMemoryIsAvailable) {
  const AvailableMemory available = availableMemory();
  EXPECT_GT(available.bytes, 0);
  EXPECT_FALSE(available.source.empty());
}

Camera lookingFrom(const Vec3& eye, const Vec3& target) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  return camera;
}

TEST(CheckedCamera, AVerticalViewWithoutAnUpGetsOne) {
  const Camera down = checkedCamera(lookingFrom({0, 5, 0}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(down.up.z, -1);
  EXPECT_DOUBLE_EQ(down.up.y, 0);
  const Camera up = checkedCamera(lookingFrom({0, -5, 0}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(up.up.z, 1);
  const Camera level = checkedCamera(lookingFrom({0, 0, 5}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(level.up.y, 1);  // left as it was
}

TEST(CheckedCamera, WhatCannotRenderIsRefusedWithWhere) {
  const auto message = [](const Camera& camera, bool upGiven) {
    try {
      checkedCamera(camera, upGiven, "scene.obj:3");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(lookingFrom({0, 5, 0}, {0, 0, 0}), true),
            "scene.obj:3: the camera's up vector lies along its view direction");
  EXPECT_EQ(message(lookingFrom({1, 2, 3}, {1, 2, 3}), false), "scene.obj:3: the camera's eye and target are the same point");
  Camera wide = lookingFrom({0, 0, 5}, {0, 0, 0});
  wide.verticalFovDegrees = 180;
  EXPECT_EQ(message(wide, false), "scene.obj:3: the camera's field of view must lie in (0, 180) degrees");
  Camera noUp = lookingFrom({0, 0, 5}, {0, 0, 0});
  noUp.up = {0, 0, 0};
  EXPECT_EQ(message(noUp, true), "scene.obj:3: the camera's up vector is zero");
}

}  // namespace
}  // namespace radiosity
