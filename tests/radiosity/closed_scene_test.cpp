// Closed scenes with exact answers: the six-patch unit cube, the white world, energy balance.
#include <gtest/gtest.h>

#include "line_casting.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

struct CubeRow {
  double rho, floor, ceiling, side;
};

// Patch order of unitCube(): floor, ceiling, then the four sides.
void expectCube(const CubeRow& row, UnshotMode mode, std::int64_t lines) {
  SolverOptions options;
  options.lines = lines;
  options.patchArea = 10;  // one patch per face
  options.unshot = mode;
  options.tolerance = 1e-6;
  const Solution solution = solve(unitCube(row.rho), options);
  ASSERT_EQ(solution.patches.size(), 6u);
  // Each face is left by about N/(2 pi R^2) lines (R = 0.866); the answer's relative error is of
  // the order of a form factor's, sqrt((1 - F) / (F n)), times the gain 1/(1 - rho) of the bounces.
  const double crossings = double(lines) / (2 * M_PI * 0.75 * 1.001 * 1.001);
  const double relative = 5 * std::sqrt((1 - 0.2) / (0.2 * crossings)) / (1 - row.rho);
  EXPECT_NEAR(solution.radiosity[0][0], row.floor, relative * row.floor);
  EXPECT_NEAR(solution.radiosity[1][0], row.ceiling, relative * row.ceiling);
  for (int side = 2; side < 6; ++side) EXPECT_NEAR(solution.radiosity[side][0], row.side, relative * row.side);
}

TEST(UnitCube, HalfReflectanceImmediate) { expectCube({0.5, 1.090909, 0.181746, 0.181836}, UnshotMode::Immediate, 1000000); }
TEST(UnitCube, HalfReflectanceDeferred) { expectCube({0.5, 1.090909, 0.181746, 0.181836}, UnshotMode::Deferred, 1000000); }
TEST(UnitCube, EightTenthsImmediate) { expectCube({0.8, 1.551724, 0.689551, 0.689681}, UnshotMode::Immediate, 1000000); }
TEST(UnitCube, EightTenthsDeferred) { expectCube({0.8, 1.551724, 0.689551, 0.689681}, UnshotMode::Deferred, 1000000); }

TEST(WhiteWorld, EveryPatchHasRadiosityOne) {
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    SolverOptions options;
    options.lines = 1000000;
    options.patchArea = 0.25;
    options.unshot = mode;
    options.tolerance = 1e-5;
    const Solution solution = solve(whiteWorld(), options);
    expectRadiosityOneEverywhere(solution, options);
  }
}

// Closed, uniform rho: sum A B = emitted / (1 - rho). With shares split by the actual crossings
// and nothing escaping, every watt shot lands, so the identity holds to rounding once the power
// still to be reflected (rho/(1 - rho) of the unshot and stranded power) is added back.
// Two crossings closer than the tolerance: the order they keep decides where the power goes.
std::vector<Crossing> merged(const Vec3& leavingNormal, const Vec3& arrivingNormal) {
  std::vector<Patch> patches(2);
  patches[0].normal = leavingNormal;
  patches[1].normal = arrivingNormal;
  std::vector<Crossing> crossings = {{1.0 + 1e-7, 1, false}, {1.0, 0, true}};
  mergeCoincident(crossings, patches, 1e-6);
  return crossings;
}

// A line cutting a room's corner from outside leaves one wall's front and then lands on the
// next wall's front, 1e-7 further: what the first wall shoots along it reaches the second
// (the arriving one first, it left the room and a closed room lost power: 5e-6 of it over
// 2e5 lines of the hierarchy's closed-scene test).
TEST(EnergyBalance, ALineCuttingACornerKeepsItsOrder) {
  const auto c = merged({-1, 0, 0}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].patch, 0);
  EXPECT_TRUE(c[0].leavesFront);
  EXPECT_EQ(c[1].patch, 1);
}

// Two faces back to back (a box standing on the floor) exchange nothing, whichever Embree
// found first: the arriving one comes first.
TEST(EnergyBalance, FacesInContactExchangeNothing) {
  const auto c = merged({0, -1, 0}, {0, 1, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].patch, 1);
  EXPECT_FALSE(c[0].leavesFront);
  EXPECT_EQ(c[1].patch, 0);
}

TEST(EnergyBalance, ClosedSceneKeepsEveryWatt) {
  Scene scene;
  scene.source = "closed room";
  const double rho = 0.6;
  const int wall = addMaterial(scene, "wall", rho, 0);
  const int floor = addMaterial(scene, "floor", rho, 2);
  addRoom(scene, {0, 0, 0}, {3, 2, 2.5}, floor, wall);
  addSolidBox(scene, {1, 0.3, 1}, {2, 0.8, 1.6}, wall);
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    SolverOptions options;
    options.lines = 300000;
    options.patchArea = 0.1;
    options.unshot = mode;
    const Solution solution = solve(scene, options);
    const RunSummary& s = solution.summary;
    const double emitted = 2 * 3 * 2.5;
    ASSERT_NEAR(s.emittedPower, emitted, 1e-12);
    const double stillToCome = rho * (s.unshotPowerLeft + s.strandedPower) / (1 - rho);
    EXPECT_NEAR(totalReflectedPlusEmitted(solution) + stillToCome, emitted / (1 - rho), 1e-9 * emitted);
    EXPECT_LT(s.unshotPowerLeft, options.tolerance * emitted);
  }
}

}  // namespace
}  // namespace radiosity::testing
