// Simulate only what the scene calls for, and prove the skipped work is not done.
#include <gtest/gtest.h>

#include "test_scenes.h"

namespace radiosity::testing {
namespace {

SolverOptions smallRun() {
  SolverOptions options;
  options.lines = 20000;
  options.patchArea = 0.1;
  return options;
}

TEST(Effects, NoEmitterIsAnError) {
  Scene scene;
  scene.source = "dark.obj";
  const int wall = addMaterial(scene, "wall", 0.5, 0);
  addRoom(scene, {0, 0, 0}, {1, 1, 1}, wall, wall);
  try {
    solve(scene, smallRun());
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "dark.obj: no face emits light (give some material a Ke > 0): nothing to solve");
  }
}

TEST(Effects, ZeroReflectanceMeansDirectLightOnlyAndNoLines) {
  Scene scene;
  scene.source = "black room";
  const int black = addMaterial(scene, "black", 0, 0);
  const int lamp = addMaterial(scene, "lamp", 0, 2);
  addRoom(scene, {0, 0, 0}, {1, 1, 1}, lamp, black);
  const Solution solution = solve(scene, smallRun());
  const RunSummary& s = solution.summary;
  EXPECT_EQ(s.linesCast, 0);
  EXPECT_EQ(s.transfersStored, 0);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.castSeconds, 0);
  EXPECT_EQ(s.iterationSeconds, 0);
  EXPECT_GT(s.firstShotRays, 0);
  for (size_t p = 0; p < solution.patches.size(); ++p)
    EXPECT_EQ(solution.radiosity[p][0], solution.patches[p].material == lamp ? 2.0 : 0.0);
  EXPECT_NE(s.effects[1].find("multipath skipped"), std::string::npos);
}

TEST(Effects, GreyMaterialsAreSolvedInOneChannel) {
  SolverOptions options = smallRun();
  options.tolerance = 1e-12;  // stop after the same number of iterations in both runs
  options.maxIterations = 6;
  const Solution grey = solve(unitCube(0.5), options);
  EXPECT_EQ(grey.summary.channels, 1);
  for (const auto& b : grey.radiosity) {
    EXPECT_EQ(b[0], b[1]);
    EXPECT_EQ(b[1], b[2]);
  }

  Scene coloured = unitCube(0.5);
  coloured.materials[0].reflectance = {0.5, 0.4, 0.3};
  const Solution rgb = solve(coloured, options);
  EXPECT_EQ(rgb.summary.channels, 3);
  // The red channel sees the same reflectance as the grey scene: the same numbers, bit for bit.
  for (size_t p = 0; p < rgb.radiosity.size(); ++p) EXPECT_EQ(rgb.radiosity[p][0], grey.radiosity[p][0]);
  EXPECT_LT(rgb.radiosity[1][2], rgb.radiosity[1][0]);
}

}  // namespace
}  // namespace radiosity::testing
