// Form factors of Howell's catalogue, measured through a single bounce (first shot) and
// through the global lines' transfers.
#include <gtest/gtest.h>

#include "embree_scene.h"
#include "line_casting.h"
#include "mesh.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

struct TwoPlates {
  Scene scene;
  double receiverArea, emitterArea;
};

// Receiver (rho = 1) on z = 0 facing +z, a x b; emitter (E = 1, rho = 0) at z = c facing -z.
TwoPlates parallelPlates(double a, double b, double c) {
  TwoPlates plates;
  Scene& s = plates.scene;
  s.source = "parallel plates";
  const int receiver = addMaterial(s, "receiver", 1, 0);
  const int emitter = addMaterial(s, "emitter", 0, 1);
  addFace(s, {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}}, {0, 0, 1}, receiver);
  addFace(s, {{0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}}, {0, 0, -1}, emitter);
  plates.receiverArea = plates.emitterArea = a * b;
  return plates;
}

// Receiver w x l on the floor (y = 0, facing +y), emitter h x l on the wall x = 0 facing +x,
// sharing the edge along z.
TwoPlates perpendicularPlates(double w, double h, double l) {
  TwoPlates plates;
  Scene& s = plates.scene;
  s.source = "perpendicular plates";
  const int receiver = addMaterial(s, "receiver", 1, 0);
  const int emitter = addMaterial(s, "emitter", 0, 1);
  addFace(s, {{0, 0, 0}, {w, 0, 0}, {w, 0, l}, {0, 0, l}}, {0, 1, 0}, receiver);
  addFace(s, {{0, 0, 0}, {0, h, 0}, {0, h, l}, {0, 0, l}}, {1, 0, 0}, emitter);
  plates.receiverArea = w * l;
  plates.emitterArea = h * l;
  return plates;
}

// B_receiver = rho F(receiver -> emitter) E with rho = E = 1; one patch per plate.
void expectSingleBounce(const TwoPlates& plates, double formFactorReceiverToEmitter, std::int64_t rays) {
  SolverOptions options;
  options.lines = rays;
  options.patchArea = 1e9;
  options.seed = 7;
  const Solution solution = solve(plates.scene, options);
  ASSERT_EQ(solution.patches.size(), 2u);
  const double measured = solution.radiosity[0][0];
  // The first shot estimates F(emitter -> receiver) from `rays` rays; reciprocity gives ours.
  const double Fer = formFactorReceiverToEmitter * plates.receiverArea / plates.emitterArea;
  const double sigma = formFactorSigma(Fer, double(rays)) * plates.emitterArea / plates.receiverArea;
  EXPECT_NEAR(measured, formFactorReceiverToEmitter, 5 * sigma);
  EXPECT_LT(std::abs(measured - formFactorReceiverToEmitter), 0.01 * formFactorReceiverToEmitter);
}

TEST(FormFactor, ParallelUnitSquaresAtDistanceOne) {
  EXPECT_NEAR(parallelRectanglesFormFactor(1, 1, 1), 0.1998249, 1e-7);
  expectSingleBounce(parallelPlates(1, 1, 1), 0.1998249, 400000);
}

TEST(FormFactor, ParallelUnitSquaresAtDistanceTwo) {
  expectSingleBounce(parallelPlates(1, 1, 2), 0.068590, 800000);
}

TEST(FormFactor, ParallelTwoByOneAtDistanceOne) {
  expectSingleBounce(parallelPlates(2, 1, 1), 0.285875, 400000);
}

TEST(FormFactor, PerpendicularUnitSquares) {
  EXPECT_NEAR(perpendicularRectanglesFormFactor(1, 1, 1), 0.2000438, 1e-7);
  expectSingleBounce(perpendicularPlates(1, 1, 1), 0.2000438, 400000);
}

TEST(FormFactor, PerpendicularWidthOneHeightTwo) {
  EXPECT_NEAR(perpendicularRectanglesFormFactor(1, 2, 1), 0.232853, 1e-6);
  expectSingleBounce(perpendicularPlates(1, 2, 1), 0.232853, 400000);
}

TEST(FormFactor, PerpendicularWidthTwoHeightOne) {
  expectSingleBounce(perpendicularPlates(2, 1, 1), 0.116426, 400000);
}

// The global lines themselves: of the lines leaving plate 0's front, a fraction F lands on plate 1.
TEST(FormFactor, GlobalLinesLandInProportionToTheFormFactor) {
  const TwoPlates plates = parallelPlates(1, 1, 1);
  const auto patches = meshScene(plates.scene, 1e9);
  const EmbreeScene bvh(patches);
  const BoundingSphere sphere = boundingSphere(patches);
  const auto transfers = castLines(bvh, patches, sphere, 3, 0, 2000000);
  double leaving = 0, landing = 0;
  for (const Transfer& t : transfers)
    if (t.from == 0) {
      leaving += 1;
      landing += t.to == 1;
    }
  EXPECT_NEAR(leaving, expectedCrossings(2e6, 1, sphere), 5 * std::sqrt(leaving));
  EXPECT_NEAR(landing / leaving, 0.1998249, 5 * formFactorSigma(0.1998249, leaving));
}

}  // namespace
}  // namespace radiosity::testing
