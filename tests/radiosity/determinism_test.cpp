// Results are reproducible: the same seed gives the same bits; any split of the lines gives
// the same lines.
#include <gtest/gtest.h>

#include <cstring>

#include "embree_scene.h"
#include "line_casting.h"
#include "mesh.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

Scene roomWithBox() {
  Scene scene;
  scene.source = "room";
  const int wall = addMaterial(scene, "wall", 0.7, 0);
  const int floor = addMaterial(scene, "floor", 0.4, 1);
  addRoom(scene, {0, 0, 0}, {2, 1, 1.5}, floor, wall);
  addSolidBox(scene, {0.5, 0, 0.5}, {1, 0.5, 1}, wall);
  return scene;
}

bool sameBits(const Solution& a, const Solution& b) {
  return a.radiosity.size() == b.radiosity.size() &&
         std::memcmp(a.radiosity.data(), b.radiosity.data(), a.radiosity.size() * sizeof a.radiosity[0]) == 0;
}

TEST(Determinism, SameSeedSameBits) {
  SolverOptions options;
  options.lines = 100000;
  options.patchArea = 0.1;
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    options.unshot = mode;
    const Solution a = solve(roomWithBox(), options);
    const Solution b = solve(roomWithBox(), options);
    EXPECT_TRUE(sameBits(a, b));
    options.seed = 2;
    EXPECT_FALSE(sameBits(a, solve(roomWithBox(), options)));
    options.seed = 1;
  }
}

TEST(Determinism, SplitLinesAreTheSameLines) {
  const auto patches = meshScene(roomWithBox(), 0.1);
  const EmbreeScene bvh(patches);
  const BoundingSphere sphere = boundingSphere(patches);
  const auto whole = castLines(bvh, patches, sphere, 5, 0, 10000);
  std::vector<Transfer> pieces;
  for (auto [first, count] : {std::pair{0, 1}, {1, 2999}, {3000, 4000}, {7000, 3000}}) {
    const auto part = castLines(bvh, patches, sphere, 5, first, count);
    pieces.insert(pieces.end(), part.begin(), part.end());
  }
  ASSERT_EQ(whole.size(), pieces.size());
  EXPECT_EQ(std::memcmp(whole.data(), pieces.data(), whole.size() * sizeof(Transfer)), 0);
}

// The immediate form runs the lines in order whatever their bundling: the same bits.
TEST(Determinism, BundleSizeDoesNotChangeTheImmediateAnswer) {
  SolverOptions options;
  options.lines = 50000;
  options.patchArea = 0.1;
  options.linesPerBundle = 16384;
  const Solution a = solve(roomWithBox(), options);
  options.linesPerBundle = 1000;
  const Solution b = solve(roomWithBox(), options);
  EXPECT_TRUE(sameBits(a, b));
}

}  // namespace
}  // namespace radiosity::testing
