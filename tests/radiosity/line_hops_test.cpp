// Stored lines compiled into hops: each direction of a line becomes its sources and the sinks
// their power reaches, and elements that move nothing leave no hop.
#include <gtest/gtest.h>

#include "hierarchy/line_hops.h"

namespace radiosity::testing {
namespace {

LineElement lineStart(std::int32_t subscene) { return {ElementKind::LineStart, 0, subscene, 0}; }
LineElement patch(std::int32_t p, bool frontAlong) { return {ElementKind::Patch, 0, p, frontAlong ? 1 : 0}; }
LineElement wall(ElementKind kind, std::int32_t region, std::uint8_t inside = 0) { return {kind, inside, region, 0}; }
LineElement innerBox(std::int32_t enter, std::int32_t leave, std::uint8_t inside = 0) {
  return {ElementKind::InnerBox, inside, enter, leave};
}

// The hop as text, for readable comparisons: "source from -> sink to".
std::string text(const Hop& h) {
  static const char* sources[] = {"patch", "entry", "outgoing", "through"};
  static const char* sinks[] = {"patch", "nowhere", "wall", "box", "patch-then-wall"};
  return std::string(sources[int(h.source)]) + " " + std::to_string(h.from) + " -> " + sinks[int(h.sink)] +
         (h.sink == HopSink::Nowhere ? "" : " " + std::to_string(h.to)) + (h.leavesSolid ? " solid" : "");
}

std::vector<std::string> texts(const std::vector<Hop>& hops) {
  std::vector<std::string> out;
  for (const Hop& h : hops) out.push_back(text(h));
  return out;
}

// A box line through a closed mesh: in at patch 3's front, out through patch 4's front. Each
// way, power enters to one patch and the other shoots out: at each end the entry's patch is
// the one that shoots back out through the same region, one hop per end.
TEST(LineHops, BoxLineThroughAMeshGivesOneHopAtEachEnd) {
  const std::vector<Hop> hops = compileHops({lineStart(1), wall(ElementKind::OwnWallNear, 5), patch(3, false),
                                             patch(4, true), wall(ElementKind::OwnWallFar, 9)});
  EXPECT_EQ(texts(hops), (std::vector<std::string>{"entry 5 -> patch-then-wall 3", "entry 9 -> patch-then-wall 4"}));
  for (const Hop& h : hops) EXPECT_EQ(h.subscene, 1);
}

// Between the ends, hops stay as they are: here patch 6 takes what patch 4 shoots and the other
// way round, and each end still merges.
TEST(LineHops, HopsBetweenTheEndsAreKept) {
  const std::vector<Hop> hops =
      compileHops({lineStart(1), wall(ElementKind::OwnWallNear, 5), patch(3, false), patch(4, true), patch(6, false),
                   patch(7, true), wall(ElementKind::OwnWallFar, 9)});
  EXPECT_EQ(texts(hops), (std::vector<std::string>{"entry 5 -> patch-then-wall 3", "patch 4 -> patch 6",
                                                   "entry 9 -> patch-then-wall 7", "patch 6 -> patch 4"}));
}

// A top line from the back of patch 1 (it shoots forward) through an inner box to patch 2's
// front; backward, patch 2 shoots through the box to patch 1.
TEST(LineHops, PowerThroughAnInnerBoxGoesOnThroughIt) {
  const std::vector<Hop> hops = compileHops({lineStart(0), patch(1, true), innerBox(10, 11), patch(2, false)});
  EXPECT_EQ(texts(hops), (std::vector<std::string>{"patch 1 -> box 10", "through 11 -> patch 2", "patch 2 -> box 11",
                                                   "through 10 -> patch 1"}));
}

// Nothing carried into a box: the box only shoots its outgoing power. Leaving inside a solid:
// the box takes everything and nothing comes out; the other way, what patch 2 shoots meets the
// solid's back and is lost, and the box shoots from where it is left. Entering at a wall point
// inside a solid: nothing enters, and a patch reached with nothing carried leaves no hop.
TEST(LineHops, BoxesAndWallsInsideSolidsStopThePower) {
  EXPECT_EQ(texts(compileHops({lineStart(0), innerBox(10, 11), patch(2, false)})),
            (std::vector<std::string>{"outgoing 11 -> patch 2", "patch 2 -> box 11", "through 10 -> nowhere"}));
  EXPECT_EQ(texts(compileHops({lineStart(0), patch(1, true), innerBox(10, 11, kFarInside), patch(2, false)})),
            (std::vector<std::string>{"patch 1 -> box 10 solid", "patch 2 -> nowhere", "outgoing 10 -> patch 1"}));
  EXPECT_EQ(texts(compileHops({lineStart(2), wall(ElementKind::OwnWallNear, 5, kNearInside), patch(3, false),
                               patch(4, true), wall(ElementKind::OwnWallFar, 9)})),
            (std::vector<std::string>{"entry 9 -> patch-then-wall 4", "patch 3 -> wall 5"}));
}

// The direct weight of an entry: the product of the transmittances of the boxes it passes on
// its way to the far wall, 0 when it meets a patch or leaves a box inside a solid.
TEST(LineHops, DirectWeightIsTheProductOfTheBoxesPassed) {
  std::vector<double> transmittance(20, 1.0);
  transmittance[10] = 0.5;
  transmittance[12] = 0.25;
  const std::vector<LineElement> through = {lineStart(1), wall(ElementKind::OwnWallNear, 5), innerBox(10, 11),
                                            innerBox(12, 13), wall(ElementKind::OwnWallFar, 9)};
  const std::vector<Hop> hops = compileHops(through);
  ASSERT_EQ(hops[0].source, HopSource::Entry);
  EXPECT_EQ(directWeightFrom(hops, 0, transmittance), 0.125);
  const std::vector<Hop> blocked = compileHops({lineStart(1), wall(ElementKind::OwnWallNear, 5),
                                                innerBox(10, 11, kFarInside), wall(ElementKind::OwnWallFar, 9)});
  EXPECT_EQ(directWeightFrom(blocked, 0, transmittance), 0.0);
  const std::vector<Hop> meets = compileHops({lineStart(1), wall(ElementKind::OwnWallNear, 5), patch(3, false),
                                              patch(4, true), wall(ElementKind::OwnWallFar, 9)});
  EXPECT_EQ(directWeightFrom(meets, 0, transmittance), 0.0);
}

}  // namespace
}  // namespace radiosity::testing
