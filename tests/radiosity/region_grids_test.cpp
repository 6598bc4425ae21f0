// Virtual-patch and angular grids sized by the line budget: regions hold about 20 of the
// parent's crossings, grids given by hand are kept.
#include <gtest/gtest.h>

#include "hierarchy/region_grids.h"
#include "mesh.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

// A room 4 x 3 x 4 with a solid box 1 x 1 x 1 boxed by hand (half surfaces 40 and 3).
Hierarchy roomWithOneBox(const std::vector<Patch>& patches, std::int64_t lines) {
  Hierarchy h = hierarchyFromBoxes(patches, {{{1.4, 0.4, 1.4}, {2.6, 1.6, 2.6}, 0}}, 4, 8);
  shareLines(h, lines, HierarchyRequest::Sharing::Density);
  sizeRegionGrids(h);
  return h;
}

TEST(RegionGrids, RegionsHoldAboutTwentyParentCrossingsAtEveryBudget) {
  Scene scene;
  const int m = addMaterial(scene, "m", 0.5, 1);
  addRoom(scene, {0, 0, 0}, {4, 3, 4}, m, m);
  addSolidBox(scene, {1.5, 0.5, 1.5}, {2.5, 1.5, 2.5}, m);
  const std::vector<Patch> patches = meshScene(scene, 0.5);
  // A box of half surface 3 x 1.2^2 = 4.32 in a room of 40.1 (padded a little), lines shared
  // by density: the room has 90.3 % of them, and each crosses the box's walls 2 x 4.32 / 40.1
  // times on average, so a budget of N lines wants N x 0.1943 / 20 regions per box: 97 at 1e4
  // (1 x 4 has 96), 972 at 1e5 (2 x 4: 384), 9717 at 1e6 (4 x 8: 6144).
  const std::vector<std::pair<std::int64_t, std::pair<int, int>>> expected = {
      {10000, {1, 4}}, {100000, {2, 4}}, {300000, {2, 8}}, {1000000, {4, 8}}, {10000000, {4, 16}}};
  for (const auto& [lines, grid] : expected) {
    const Hierarchy h = roomWithOneBox(patches, lines);
    EXPECT_EQ(std::pair(h.vpGrid, h.arGrid), grid) << lines << " lines";
    const double perBox = 6.0 * h.regionsPerWall();
    EXPECT_EQ(h.regionCount, perBox);
    EXPECT_EQ(h.boxes[1].firstRegion, 0);
    EXPECT_EQ(h.boxes[1].regionCount, perBox);
    const double perRegion = parentCrossings(h, 1) / perBox;
    // The next finer grid has 4 times the regions: it would hold under 20.
    if (grid != std::pair(1, 4)) {
      EXPECT_GE(perRegion, kParentLinesPerRegion) << lines << " lines";
    }
    EXPECT_LT(perRegion, 4 * kParentLinesPerRegion) << lines << " lines";
  }
}

// Grids given on the command line are kept; one given alone keeps the other's default.
TEST(RegionGrids, GridsGivenByHandAreKept) {
  const Scene gallery = loadScene(resolveScenePath("gallery"));
  for (const auto& [vp, ar, wantVp, wantAr] :
       {std::tuple{3, 0, 3, 8}, std::tuple{0, 5, 4, 5}, std::tuple{2, 2, 2, 2}, std::tuple{0, 0, 1, 4}}) {
    SolverOptions options;
    options.lines = 20000;
    options.hierarchy.mode = HierarchyRequest::Mode::Auto;
    options.hierarchy.vpGrid = vp;
    options.hierarchy.arGrid = ar;
    const HierarchySummary h = solve(gallery, options).summary.hierarchy;
    ASSERT_TRUE(h.hierarchical) << h.reason;
    EXPECT_EQ(h.vpGrid, wantVp) << vp << " x " << ar;
    EXPECT_EQ(h.arGrid, wantAr) << vp << " x " << ar;
    EXPECT_EQ(h.regions, h.boxes * 6 * wantVp * wantVp * wantAr * wantAr);
  }
}

}  // namespace
}  // namespace radiosity::testing
