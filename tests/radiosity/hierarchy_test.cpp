// The hierarchy of subscenes: agreement with the flat solver, the white world, conservation of
// power across virtual walls, transmittances, and the hard cases (tiny subscenes, deep
// hierarchies, regions no line crosses).
#include <gtest/gtest.h>

#include <cstring>

#include "embree_scene.h"
#include "hierarchy/line_hops.h"
#include "hierarchy/subscene_lines.h"
#include "hierarchy/transmittance.h"
#include "hierarchy/virtual_walls.h"
#include "mesh.h"
#include "test_scenes.h"

namespace radiosity::testing {
namespace {

SolverOptions hierarchical(int levels, std::int64_t lines) {
  SolverOptions options;
  options.lines = lines;
  options.hierarchy.mode = HierarchyRequest::Mode::Levels;
  options.hierarchy.levels = levels;
  return options;
}

// A room lit by its floor, with perSide x perSide separated clusters of two boxes floating over
// it, one a little above the other (nothing touches: the flat solver conserves power exactly
// there, so every watt missing would be the hierarchy's).
Scene separatedClusters(int perSide, double rho) {
  Scene scene;
  scene.source = "separated clusters";
  const int wall = addMaterial(scene, "wall", rho, 0);
  const int floor = addMaterial(scene, "floor", rho, 1);
  addRoom(scene, {0, 0, 0}, {4, 3, 4}, floor, wall);
  const double step = 4.0 / perSide;
  for (int i = 0; i < perSide; ++i)
    for (int j = 0; j < perSide; ++j) {
      const double x = (i + 0.3) * step, z = (j + 0.3) * step, w = 0.4 * step;
      const double lift = 0.1, gap = 0.01;
      addSolidBox(scene, {x, lift, z}, {x + w, lift + 0.4 * w, z + w}, wall);
      addSolidBox(scene, {x + 0.2 * w, lift + 0.4 * w + gap, z + 0.2 * w}, {x + 0.8 * w, lift + 0.9 * w, z + 0.8 * w},
                  wall);
    }
  return scene;
}

// The solid box [lo, hi] with each face cut into n x n quads (one polygon each): a box of
// small patches in a room of large ones, what lines shared by need are for.
void addTessellatedSolidBox(Scene& scene, const Vec3& lo, const Vec3& hi, int n, int material) {
  const size_t first = scene.polygons.size();
  addSolidBox(scene, lo, hi, material);
  const std::vector<Polygon> faces(scene.polygons.begin() + static_cast<long>(first), scene.polygons.end());
  scene.polygons.resize(first);
  for (const Polygon& face : faces) {
    const auto& c = face.corners;
    auto at = [&](double u, double v) { return c[0] + (c[1] - c[0]) * u + (c[3] - c[0]) * v; };
    const Vec3 facing = cross(c[1] - c[0], c[2] - c[0]);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u0 = double(i) / n, u1 = double(i + 1) / n, v0 = double(j) / n, v1 = double(j + 1) / n;
        addFace(scene, {at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)}, facing, material);
      }
  }
}

// A room lit by its floor with two finely cut solid boxes floating in it (patches about 30
// times smaller than the room's at --patch-area 0.2).
Scene finelyCutBoxes(double rho, double emission) {
  Scene scene;
  scene.source = "finely cut boxes";
  const int wall = addMaterial(scene, "wall", rho, emission);
  const int floor = addMaterial(scene, "floor", rho, emission > 0 ? emission : 1);
  addRoom(scene, {0, 0, 0}, {4, 3, 4}, floor, wall);
  addTessellatedSolidBox(scene, {0.8, 0.5, 0.8}, {1.6, 1.3, 1.6}, 10, wall);
  addTessellatedSolidBox(scene, {2.4, 1.0, 2.2}, {3.2, 1.6, 3.0}, 10, wall);
  return scene;
}

// Lines per unit of measure in box `box` against the top box's.
double relativeDensity(const HierarchySummary& h, int box) {
  auto density = [&](int b) { return double(h.subscenes[b].lines) / lineMeasure(h.subscenes[b].lo, h.subscenes[b].hi); };
  return density(box) / density(0);
}

// Per polygon: area-weighted mean radiosity and area.
std::vector<std::pair<double, double>> perPolygon(const Solution& solution, size_t polygons) {
  std::vector<std::pair<double, double>> sums(polygons);
  for (size_t p = 0; p < solution.patches.size(); ++p) {
    auto& s = sums[solution.patches[p].polygon];
    s.first += solution.patches[p].area * solution.radiosity[p][0];
    s.second += solution.patches[p].area;
  }
  for (auto& s : sums) s.first /= s.second;
  return sums;
}

// Closed scene, uniform rho: what was reflected plus what is still to come equals E / (1 - rho).
void expectPowerConserved(const Scene& scene, double rho, double emitted, const SolverOptions& options) {
  const Solution solution = solve(scene, options);
  const RunSummary& s = solution.summary;
  ASSERT_TRUE(s.hierarchy.hierarchical) << s.hierarchy.reason;
  const double stillToCome = rho * (s.unshotPowerLeft + s.strandedPower) / (1 - rho);
  EXPECT_NEAR(totalReflectedPlusEmitted(solution) + stillToCome, emitted / (1 - rho), 1e-9 * emitted);
  EXPECT_LT(s.strandedPower, 1e-3 * emitted);
}

TEST(Hierarchy, SeparatedClustersAgreeWithFlat) {
  const double rho = 0.5;
  const Scene scene = separatedClusters(2, rho);
  SolverOptions options = hierarchical(2, 400000);
  options.patchArea = 0.1;
  const Solution hier = solve(scene, options);
  ASSERT_TRUE(hier.summary.hierarchy.hierarchical) << hier.summary.hierarchy.reason;
  EXPECT_EQ(hier.summary.hierarchy.boxes, 4);
  options.hierarchy.mode = HierarchyRequest::Mode::Off;
  const Solution flat = solve(scene, options);
  const auto h = perPolygon(hier, scene.polygons.size()), f = perPolygon(flat, scene.polygons.size());
  const BoundingSphere sphere = boundingSphere(flat.patches);
  for (size_t i = 0; i < h.size(); ++i) {
    // Both are Monte Carlo estimates: the noise of a face is about 1/sqrt(lines crossing it),
    // times the gain 1/(1 - rho) of the bounces; the indirect part is what differs.
    const double n = expectedCrossings(double(options.lines), h[i].second, sphere);
    const double indirect = f[i].first - (scene.polygons[i].material == 1 ? 1.0 : 0.0);
    EXPECT_NEAR(h[i].first, f[i].first, 5 * indirect / std::sqrt(n) / (1 - rho) + 0.02 * indirect) << "polygon " << i;
  }
}

// The white world of the flat tests (B = 1 exactly) holds with the hierarchy too.
TEST(Hierarchy, WhiteWorldStillHoldsWithTheHierarchy) {
  const Scene scene = whiteWorld();
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    SolverOptions options = hierarchical(2, 1000000);
    options.patchArea = 0.25;
    options.unshot = mode;
    options.tolerance = 1e-5;
    const Solution solution = solve(scene, options);
    ASSERT_EQ(solution.summary.hierarchy.boxes, 2) << solution.summary.hierarchy.reason;
    expectRadiosityOneEverywhere(solution, options);
  }
}

TEST(Hierarchy, PowerIsConservedAcrossVirtualWalls) {
  const double rho = 0.6;
  const Scene scene = separatedClusters(2, rho);
  const double emitted = 4 * 4;
  for (int levels : {2, 3})
    for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
      SolverOptions options = hierarchical(levels, 200000);
      options.patchArea = 0.2;
      options.unshot = mode;
      options.hierarchy.sharing = HierarchyRequest::Sharing::Density;
      expectPowerConserved(scene, rho, emitted, options);
    }
}

// Lines shared by need: the finely cut boxes get denser lines than the room, every watt is
// still accounted for, and the white world stays white.
TEST(Hierarchy, LinesSharedByNeedConservePowerAndKeepTheWhiteWorld) {
  const double rho = 0.6;
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    SolverOptions options = hierarchical(2, 200000);
    options.patchArea = 0.2;
    options.unshot = mode;
    options.hierarchy.sharing = HierarchyRequest::Sharing::Need;
    const Scene scene = finelyCutBoxes(rho, 0);
    const HierarchySummary h = solve(scene, options).summary.hierarchy;
    ASSERT_EQ(h.boxes, 2) << h.reason;
    for (int box : {1, 2}) EXPECT_GT(relativeDensity(h, box), 4) << "box " << box;
    expectPowerConserved(scene, rho, 4 * 4, options);

    options.lines = 1000000;
    options.tolerance = 1e-5;
    expectRadiosityOneEverywhere(solve(finelyCutBoxes(rho, 1 - rho), options), options);
  }
}

// Casts only the lines of box 1 of a two-level hierarchy and returns its transmittances.
struct BoxTransmittance {
  Hierarchy hierarchy;
  std::vector<double> entering, transmittance;
};

BoxTransmittance transmittanceOfBox(const std::vector<Patch>& patches, const BoxSpec& box, int vpGrid, int arGrid,
                                    std::int64_t lines) {
  BoxTransmittance out;
  Hierarchy& h = out.hierarchy;
  h = hierarchyFromBoxes(patches, {box}, vpGrid, arGrid);
  shareLines(h, lines, HierarchyRequest::Sharing::Density);
  const size_t regions = h.regionCount;
  std::vector<double> crossing(patches.size()), leaving(regions), direct(regions);
  out.entering.assign(regions, 0);
  out.transmittance.assign(regions, 1);
  std::vector<std::int32_t> incoming(regions), outgoing(regions);
  std::vector<LineElement> elements;
  if (h.boxes[1].lineCount > 0) {
    const EmbreeScene bvh(patches);
    elements = castSubsceneLines(bvh, patches, h, 3, h.boxes[1].firstLine, h.boxes[1].lineCount, out.entering, direct);
  }
  countSubsceneCrossings(elements, h, crossing, out.entering, leaving);
  transmittanceOfLevel(1, {compileHops(elements)}, h, {out.entering, leaving},
                       {direct, out.transmittance, incoming, outgoing});
  return out;
}

// Line-weighted transmittance of the regions of `wall` of box 1 in rings [firstRing, lastRing].
double ringTransmittance(const BoxTransmittance& t, int wall, int firstRing, int lastRing, double& lines) {
  const Hierarchy& h = t.hierarchy;
  const int m = h.arGrid, perVp = m * m, g2 = h.vpGrid * h.vpGrid;
  double direct = 0;
  lines = 0;
  for (int vp = 0; vp < g2; ++vp)
    for (int cell = firstRing * m; cell < (lastRing + 1) * m; ++cell) {
      const int r = h.boxes[1].firstRegion + (wall * g2 + vp) * perVp + cell;
      direct += t.transmittance[r] * t.entering[r];
      lines += t.entering[r];
    }
  return direct / lines;
}

std::vector<Patch> patchesOf(const Scene& scene, double area) { return meshScene(scene, area); }

TEST(Transmittance, EmptyBoxIsOneEverywhereWithoutLines) {
  Scene scene;
  const int m = addMaterial(scene, "m", 0.5, 1);
  addRoom(scene, {0, 0, 0}, {4, 4, 4}, m, m);
  const auto t = transmittanceOfBox(patchesOf(scene, 1), {{1, 1, 1}, {2, 2, 2}, 0}, 2, 4, 100000);
  EXPECT_TRUE(t.hierarchy.boxes[1].empty);
  EXPECT_EQ(t.hierarchy.boxes[1].lineCount, 0);
  for (double value : t.transmittance) EXPECT_EQ(value, 1.0);
}

TEST(Transmittance, BoxFilledBySolidIsOpaque) {
  Scene scene;
  const int m = addMaterial(scene, "m", 0.5, 1);
  addSolidBox(scene, {0.002, 0.002, 0.002}, {0.998, 0.998, 0.998}, m);
  const auto t = transmittanceOfBox(patchesOf(scene, 0.1), {{0, 0, 0}, {1, 1, 1}, 0}, 2, 4, 200000);
  double weighted = 0, lines = 0;
  for (size_t r = 0; r < t.transmittance.size(); ++r) {
    EXPECT_LT(t.transmittance[r], 0.05) << "region " << r;
    weighted += t.transmittance[r] * t.entering[r];
    lines += t.entering[r];
  }
  EXPECT_GT(lines, 100000);
  EXPECT_LT(weighted / lines, 0.01);
}

// A plate of side 1/2 across the middle of the unit box, parallel to its floor (10 rings of
// sin^2 theta). Lines entering the floor in ring 0 (tan theta < 1/3) reach the plate's height
// at most 1/6 aside, still over the floor: they pass with probability 1 - 1/4. Lines in ring 9
// (tan theta > 3) would have to run 1.5 sideways to climb that high, more than the box's
// diagonal: all pass. Entering a side wall in ring 9, a line runs within 1/6 of that wall
// while it crosses the plate's height, short of the plate: all pass.
BoxTransmittance plateInUnitBox(bool twoSided) {
  Scene scene;
  const int m = addMaterial(scene, "m", 0.5, 1);
  const std::vector<Vec3> plate = {{0.25, 0.5, 0.25}, {0.75, 0.5, 0.25}, {0.75, 0.5, 0.75}, {0.25, 0.5, 0.75}};
  addFace(scene, plate, {0, 1, 0}, m);
  if (twoSided) addFace(scene, plate, {0, -1, 0}, m);
  return transmittanceOfBox(patchesOf(scene, 1), {{0, 0, 0}, {1, 1, 1}, 0}, 1, 10, 400000);
}

void expectQuarterBlocked(const BoxTransmittance& t, int wall) {
  double lines = 0;
  const double nearNormal = ringTransmittance(t, wall, 0, 0, lines);
  EXPECT_NEAR(nearNormal, 0.75, 4 * std::sqrt(0.75 * 0.25 / lines)) << "wall " << wall << ", " << lines << " lines";
}

void expectAllPass(const BoxTransmittance& t, int wall, int ring) {
  double lines = 0;
  EXPECT_EQ(ringTransmittance(t, wall, ring, ring, lines), 1.0) << "wall " << wall << ", ring " << ring;
  EXPECT_GT(lines, 1000);
}

TEST(Transmittance, ThinPlateGivesTheExpectedFractionByDirection) {
  const BoxTransmittance t = plateInUnitBox(true);
  for (int wall : {2, 3}) {  // floor and ceiling of the box
    expectQuarterBlocked(t, wall);
    expectAllPass(t, wall, 9);
  }
  expectAllPass(t, 0, 9);
}

// A one-sided plate facing up: from above it blocks a quarter; from below the lines that meet
// its back are blocked line by line (the power is lost there, as in the flat solver) and
// leave the region's transmittance, which is that of the lines that miss it: 1.
TEST(Transmittance, OneSidedPlateBlocksFromItsFrontAndLineByLineFromBehind) {
  const BoxTransmittance t = plateInUnitBox(false);
  expectQuarterBlocked(t, 3);
  expectAllPass(t, 2, 0);
}

// The estimator's weights: a line of box S stands for lineMeasure(S) / N_S of area, so the
// crossings of a patch weigh its area on average, whether it is seen by the top box's lines
// (the room's walls) or by an inner box's (a plate inside it), and whatever the sharing.
TEST(HierarchyLines, CrossingsOfAPatchWeighItsArea) {
  Scene scene;
  const int m = addMaterial(scene, "m", 0.5, 1);
  addRoom(scene, {0, 0, 0}, {4, 3, 4}, m, m);
  addFace(scene, {{1.5, 1, 1.5}, {2, 1, 1.5}, {2, 1, 2}, {1.5, 1, 2}}, {0, 1, 0}, m);
  const std::vector<Patch> patches = patchesOf(scene, 4);
  const EmbreeScene bvh(patches);
  for (auto sharing : {HierarchyRequest::Sharing::Density, HierarchyRequest::Sharing::Patches,
                       HierarchyRequest::Sharing::Need}) {
    Hierarchy h = hierarchyFromBoxes(patches, {{{1.4, 0.9, 1.4}, {2.1, 1.1, 2.1}, 0}}, 2, 4);
    shareLines(h, 400000, sharing);
    std::vector<double> entering(h.regionCount), direct(h.regionCount), leaving(h.regionCount);
    std::vector<double> weight(patches.size());
    countSubsceneCrossings(castSubsceneLines(bvh, patches, h, 5, 0, h.lineCount, entering, direct), h, weight,
                           entering, leaving);
    for (size_t p = 0; p < patches.size(); ++p) {
      const bool inBox = patches[p].centroid.y == 1;
      const double lineWeight = h.boxes[inBox ? 1 : 0].lineWeight;
      const double crossings = patches[p].area / lineWeight;  // expected; Poisson spread
      EXPECT_NEAR(weight[p], patches[p].area, 4 * lineWeight * std::sqrt(crossings)) << "patch " << p;
    }
  }
}

bool allFinite(const Solution& solution) {
  for (const auto& b : solution.radiosity)
    for (double v : b)
      if (!std::isfinite(v) || v < 0) return false;
  return true;
}

// A subscene far smaller than the line spacing: most of its regions get no line, their
// transmittance is interpolated, nothing is NaN, and no watt is lost.
TEST(HierarchyHardCases, SubsceneSmallerThanTheLineSpacing) {
  const double rho = 0.5;
  Scene scene;
  scene.source = "speck";
  const int wall = addMaterial(scene, "wall", rho, 0);
  const int floor = addMaterial(scene, "floor", rho, 1);
  addRoom(scene, {0, 0, 0}, {3, 3, 3}, floor, wall);
  addSolidBox(scene, {1.5, 1.5, 1.5}, {1.52, 1.52, 1.52}, wall);
  SolverOptions options = hierarchical(2, 20000);
  options.patchArea = 0.5;
  options.hierarchy.arGrid = 6;
  const Solution solution = solve(scene, options);
  const HierarchySummary& h = solution.summary.hierarchy;
  ASSERT_EQ(h.boxes, 1) << h.reason;
  EXPECT_GT(h.regionsWithoutLines, h.regions / 2);
  EXPECT_TRUE(std::isfinite(h.meanTransmittance));
  EXPECT_TRUE(allFinite(solution));
  expectPowerConserved(scene, rho, 9, options);
}

TEST(HierarchyHardCases, FiveLevels) {
  const double rho = 0.5;
  const Scene scene = separatedClusters(4, rho);  // 16 clusters: 16, 8, 4, 2 boxes under the scene
  SolverOptions options = hierarchical(5, 200000);
  options.patchArea = 0.2;
  for (UnshotMode mode : {UnshotMode::Immediate, UnshotMode::Deferred}) {
    options.unshot = mode;
    const Solution solution = solve(scene, options);
    const HierarchySummary& h = solution.summary.hierarchy;
    EXPECT_EQ(h.levels, 5) << h.reason;
    EXPECT_GT(h.boxes, 16 + 4);  // each level merges about half as many boxes as the one below
    EXPECT_TRUE(allFinite(solution));
    expectPowerConserved(scene, rho, 16, options);
  }
}

// Fine grids and few lines: most regions are crossed by no line at all.
TEST(HierarchyHardCases, RegionsNoLineCrosses) {
  const double rho = 0.5;
  const Scene scene = separatedClusters(2, rho);
  SolverOptions options = hierarchical(3, 30000);
  options.patchArea = 0.2;
  options.hierarchy.vpGrid = 6;
  options.hierarchy.arGrid = 6;
  const Solution solution = solve(scene, options);
  const HierarchySummary& h = solution.summary.hierarchy;
  EXPECT_GT(h.regionsWithoutLines, h.regions / 2) << h.reason;
  EXPECT_GT(h.meanTransmittance, 0);
  EXPECT_LE(h.meanTransmittance, 1);
  EXPECT_TRUE(allFinite(solution));
  expectPowerConserved(scene, rho, 16, options);
}

bool sameBits(const Solution& a, const Solution& b) {
  return a.radiosity.size() == b.radiosity.size() &&
         std::memcmp(a.radiosity.data(), b.radiosity.data(), a.radiosity.size() * sizeof a.radiosity[0]) == 0;
}

// A scene that does not call for a hierarchy runs the flat solver: the same bits as off.
void expectAutoRunsFlat(double patchArea, const std::string& because) {
  SolverOptions options;
  options.lines = 20000;
  options.patchArea = patchArea;
  options.hierarchy.mode = HierarchyRequest::Mode::Auto;
  const Solution solution = solve(unitCube(0.5), options);
  EXPECT_FALSE(solution.summary.hierarchy.hierarchical);
  EXPECT_NE(solution.summary.hierarchy.reason.find(because), std::string::npos) << solution.summary.hierarchy.reason;
  options.hierarchy.mode = HierarchyRequest::Mode::Off;
  EXPECT_TRUE(sameBits(solution, solve(unitCube(0.5), options)));
}

TEST(HierarchyDecisions, AutoRunsSmallScenesFlat) { expectAutoRunsFlat(0.05, "too small"); }

// Enough patches, but nothing to cluster: only the room.
TEST(HierarchyDecisions, AutoRunsUniformScenesFlat) { expectAutoRunsFlat(0.002, "too uniform"); }

TEST(HierarchyDecisions, TwoLevelsClusterTheOfficeFurniture) {
  SolverOptions options = hierarchical(2, 50000);
  const Scene office = loadScene(resolveScenePath("office"));
  const Solution solution = solve(office, options);
  const HierarchySummary& h = solution.summary.hierarchy;
  ASSERT_TRUE(h.hierarchical) << h.reason;
  EXPECT_EQ(h.levels, 2);
  EXPECT_EQ(h.boxes, 10);  // four tables, five chairs, the desk (the lamp is flat: not a box)
  EXPECT_EQ(h.subscenes[0].level, 0);
  std::int64_t lines = 0;
  for (const auto& sub : h.subscenes) lines += sub.lines;
  EXPECT_EQ(lines, options.lines);
  EXPECT_EQ(solution.summary.linesCast, options.lines);
  EXPECT_NE(solution.summary.effects.back().find("hierarchy: 2 levels"), std::string::npos);
}

// A built-in scene solved at 20000 lines, the hierarchy as `mode` says.
Solution solveBuiltIn(const std::string& scene, HierarchyRequest::Mode mode) {
  SolverOptions options;
  options.lines = 20000;
  options.hierarchy.mode = mode;
  return solve(loadScene(resolveScenePath(scene)), options);
}

// The office's furniture has patches 2.3 times smaller than the room's on average: no box
// needs another density, so auto runs flat and says why.
TEST(HierarchyDecisions, AutoRunsTheOfficeFlat) {
  const Solution solution = solveBuiltIn("office", HierarchyRequest::Mode::Auto);
  EXPECT_FALSE(solution.summary.hierarchy.hierarchical);
  EXPECT_NE(solution.summary.hierarchy.reason.find("patch sizes too alike"), std::string::npos)
      << solution.summary.hierarchy.reason;
  EXPECT_TRUE(sameBits(solution, solveBuiltIn("office", HierarchyRequest::Mode::Off)));
}

// The gallery's meshes and plinths have patches 86 times smaller than the room's: auto boxes
// them, and lines shared by need (the default) make the boxes' lines denser than the room's.
TEST(HierarchyDecisions, AutoBoxesTheGalleryMeshes) {
  const Solution solution = solveBuiltIn("gallery", HierarchyRequest::Mode::Auto);
  const HierarchySummary& h = solution.summary.hierarchy;
  ASSERT_TRUE(h.hierarchical) << h.reason;
  EXPECT_EQ(h.boxes, 2);  // each mesh with its plinth
  for (int box : {1, 2}) EXPECT_GT(relativeDensity(h, box), 5) << "box " << box;
}

TEST(HierarchyLineSharing, EveryLineIsGivenAndTheRulesDiffer) {
  const Scene scene = separatedClusters(2, 0.5);
  const auto patches = meshScene(scene, 0.2);
  HierarchyRequest request;
  request.mode = HierarchyRequest::Mode::Levels;
  request.levels = 2;
  request.vpGrid = 2;
  Hierarchy density = planHierarchy(scene, patches, request).hierarchy;
  Hierarchy byPatches = density;
  shareLines(density, 100000, HierarchyRequest::Sharing::Density);
  shareLines(byPatches, 100000, HierarchyRequest::Sharing::Patches);
  ASSERT_EQ(density.boxes.size(), 5u);
  EXPECT_EQ(density.lineCount, 100000);
  EXPECT_EQ(byPatches.lineCount, 100000);
  const SubsceneBox &top = byPatches.boxes[0], &box = byPatches.boxes[1];
  // Density: lines in proportion to half the box's surface, to within the rounding of one line.
  auto measure = [](const SubsceneBox& b) { return lineMeasure(b.lo, b.hi); };
  const double ratio = measure(density.boxes[1]) / measure(density.boxes[0]);
  EXPECT_NEAR(double(density.boxes[1].lineCount) / density.boxes[0].lineCount, ratio, 1e-3);
  // Patches: in proportion to sqrt(M n), the top box holding its patches and 4 boxes' walls.
  const double topHolds = top.patchCount + 4 * 6 * 4;  // 4 boxes of 6 walls of 2 x 2 virtual patches
  const double expected = std::sqrt(measure(box) * box.patchCount / (measure(top) * topHolds));
  EXPECT_NEAR(double(box.lineCount) / top.lineCount, expected, 1e-3);
  EXPECT_GT(box.lineCount, density.boxes[1].lineCount);  // small boxes full of patches get denser lines
  // Need: the box's density is the top's times sqrt(a_0 / a_S), a the mean patch area held.
  Hierarchy byNeed = planHierarchy(scene, patches, request).hierarchy;
  shareLines(byNeed, 100000, HierarchyRequest::Sharing::Need);
  EXPECT_EQ(byNeed.lineCount, 100000);
  auto densityOf = [&](const SubsceneBox& b) { return double(b.lineCount) / measure(b); };
  EXPECT_NEAR(densityOf(byNeed.boxes[1]) / densityOf(byNeed.boxes[0]),
              std::sqrt(byNeed.boxes[0].typicalPatchArea / byNeed.boxes[1].typicalPatchArea), 1e-3);
}

TEST(HierarchyDeterminism, OneLevelIsTheFlatSolverAndBundlesDoNotMatter) {
  const Scene scene = separatedClusters(2, 0.5);
  SolverOptions options;
  options.lines = 50000;
  options.patchArea = 0.2;
  const Solution off = solve(scene, options);
  options.hierarchy.mode = HierarchyRequest::Mode::Levels;
  options.hierarchy.levels = 1;
  EXPECT_TRUE(sameBits(off, solve(scene, options)));

  options.hierarchy.levels = 3;
  const Solution a = solve(scene, options);
  EXPECT_TRUE(sameBits(a, solve(scene, options)));
  EXPECT_FALSE(sameBits(a, off));
  options.linesPerBundle = 1000;  // the immediate form runs the lines in order whatever the bundling
  EXPECT_TRUE(sameBits(a, solve(scene, options)));
}

}  // namespace
}  // namespace radiosity::testing
