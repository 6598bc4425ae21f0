// Hard cases stay numerically stable: rho near 1, tiny patches, lines through edges and
// vertices or grazing a wall, and long sums in double.
#include <gtest/gtest.h>

#include <numeric>

#include "embree_scene.h"
#include "line_casting.h"
#include "mesh.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

// rho = 0.99 leaves rho^k unshot after k bounces; the stop must come from the unshot power.
TEST(Stability, CubeAtReflectanceNearOneConverges) {
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    SolverOptions options;
    options.lines = 300000;
    options.patchArea = 10;
    options.unshot = mode;
    const Solution solution = solve(unitCube(0.99), options);
    const RunSummary& s = solution.summary;
    EXPECT_LT(s.unshotPowerLeft, options.tolerance * s.emittedPower);
    for (const auto& b : solution.radiosity) EXPECT_TRUE(std::isfinite(b[0]));
    EXPECT_NEAR(solution.radiosity[0][0], 17.36227, 0.02 * 17.36227);
    EXPECT_NEAR(solution.radiosity[1][0], 16.52743, 0.02 * 16.52743);
    if (mode == UnshotMode::Deferred) {
      EXPECT_GT(s.iterations, 459);  // one bounce per iteration
    }
  }
}

// A 1 mm^2 patch lying on the floor of the unit cube: few or no lines cross it. It must get a
// finite, plausible radiosity and leave the large patches' answer alone.
TEST(Stability, TinyPatchBesideLargeOnes) {
  Scene scene = unitCube(0.5);
  const int tiny = addMaterial(scene, "tiny", 0.5, 0);
  addFace(scene, {{0.3, 1e-4, 0.3}, {0.301, 1e-4, 0.3}, {0.301, 1e-4, 0.301}, {0.3, 1e-4, 0.301}}, {0, 1, 0}, tiny);
  SolverOptions options;
  options.lines = 1000000;
  options.patchArea = 10;
  const Solution solution = solve(scene, options);
  ASSERT_EQ(solution.patches.size(), 7u);
  EXPECT_NEAR(solution.patches[6].area, 1e-6, 1e-12);
  const double b = solution.radiosity[6][0];
  EXPECT_TRUE(std::isfinite(b));
  EXPECT_GE(b, 0);
  EXPECT_LT(b, 1.0);  // it sees the ceiling and walls (B ~ 0.18) and reflects half
  EXPECT_NEAR(solution.radiosity[0][0], 1.090909, 0.01);
  EXPECT_NEAR(solution.radiosity[1][0], 0.181746, 0.01 * 0.181746 * 5);
  EXPECT_TRUE(std::isfinite(solution.summary.strandedPower));
}

struct ClosedTriangleBox {
  std::vector<Patch> patches;
  EmbreeScene bvh;
  explicit ClosedTriangleBox(double patchArea) : patches(meshScene(unitCube(0.5, true), patchArea)), bvh(patches) {}
};

void expectNoLeak(const ClosedTriangleBox& box, const Line& line, size_t expectedTransfers) {
  std::vector<Transfer> transfers;
  appendTransfers(box.bvh, box.patches, line, 1e-6, transfers);
  EXPECT_EQ(transfers.size(), expectedTransfers);
  for (const Transfer& t : transfers) EXPECT_NE(t.to, kNowhere) << "leak from patch " << t.from;
}

Line lineThrough(const Vec3& a, const Vec3& b) {
  const Vec3 d = normalize(b - a);
  return {a - d * 2, d, length(b - a) + 4};
}

// Lines through the shared diagonal edge of two triangles, through a vertex where six triangles
// of three faces meet, and through the edge of a 4 x 4 grid of patches: each enters and leaves
// the box exactly once and both transfers land.
TEST(Stability, LinesThroughSharedEdgesAndVerticesDoNotLeak) {
  const ClosedTriangleBox coarse(10);
  expectNoLeak(coarse, lineThrough({0.5, 0, 0.5}, {0.5, 1, 0.5}), 2);     // through the diagonals' midpoints
  expectNoLeak(coarse, lineThrough({0, 0, 0}, {1, 1, 1}), 2);             // corner to corner
  expectNoLeak(coarse, lineThrough({0.25, 0, 0.25}, {0.75, 1, 0.75}), 2);  // along a diagonal plane
  const ClosedTriangleBox fine(1.0 / 32);
  expectNoLeak(fine, lineThrough({0.25, 0, 0.5}, {0.75, 1, 0.5}), 2);
  expectNoLeak(fine, lineThrough({0.5, 0.5, 0}, {0.5, 0.5, 1}), 2);
}

// A line grazing a wall just inside the box, and one lying in the plane of a wall: no transfer
// may escape; the one in the wall's plane sees the wall edge-on and crosses only the end walls.
TEST(Stability, GrazingLinesDoNotLeak) {
  const ClosedTriangleBox box(1.0 / 16);
  expectNoLeak(box, lineThrough({1e-6, 0.3, 0}, {1e-6, 0.7, 1}), 2);
  expectNoLeak(box, lineThrough({0.3, 1e-7, 0}, {0.6, 1e-7, 1}), 2);
}

// Many random lines through a closed box of triangles: every transfer lands.
TEST(Stability, ClosedBoxOfTrianglesHasNoLeakForAMillionLines) {
  const ClosedTriangleBox box(1.0 / 64);
  const BoundingSphere sphere = boundingSphere(box.patches);
  const auto transfers = castLines(box.bvh, box.patches, sphere, 11, 0, 1000000);
  size_t leaks = 0;
  for (const Transfer& t : transfers) leaks += t.to == kNowhere;
  EXPECT_EQ(leaks, 0u);
  EXPECT_EQ(transfers.size() % 2, 0u);  // in and out
}

// 10^8 exchanges of a share that binary cannot represent: double keeps the sum exact to 1e-8.
TEST(Stability, HundredMillionExchangesDoNotDrift) {
  const std::vector<Transfer> transfers(10000000, Transfer{0, 1});
  const std::vector<double> share = {0.1, 0.0};
  const std::vector<double> reflectance = {1.0, 0.7};
  std::vector<double> received = {0.0, 0.0};
  for (int pass = 0; pass < 10; ++pass) shootDeferred(transfers, {share, 1}, {reflectance, 1}, {received, 1});
  const double exact = 1e8 * 0.1 * 0.7;
  EXPECT_NEAR(received[1], exact, 1e-8 * exact);
  float drifting = 0;  // what a float accumulator would give, to show the test can tell
  for (int i = 0; i < 100000000; ++i) drifting += 0.07f;
  EXPECT_GT(std::abs(drifting - exact), 1e-2 * exact);
}

}  // namespace
}  // namespace radiosity::testing
