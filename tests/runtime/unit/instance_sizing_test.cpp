// How loops without chunk() are cut: a few instances per slave while the cost is unknown,
// a millisecond of work or more once measured, and, where the loop reduces, aligned runs of
// 2^k leaves whose length depends on the trip count alone; loops with chunk() in runs of
// whole chunks.
#include "master/instance_sizing.h"

#include <gtest/gtest.h>

#include <vector>

namespace mssp {
namespace {

std::vector<std::int64_t> cuts(const InstanceSizer& sizer, const LoopCut& loop, double seconds_per_iteration) {
  std::vector<std::int64_t> ends;
  for (std::int64_t next = loop.lo; next < loop.hi; next = ends.back())
    ends.push_back(sizer.instance_end(loop, next, seconds_per_iteration));
  return ends;
}

TEST(InstanceSizer, UnmeasuredLoopsGetAFewInstancesPerSlave) {
  const InstanceSizer sizer(2, 0);
  // 4 per slave would be 100 iterations: the nearest power of two of leaves is 128.
  EXPECT_EQ(cuts(sizer, InstanceSizer::cut(0, 800), -1), (std::vector<std::int64_t>{128, 256, 384, 512, 640, 768, 800}));
  // 4096 leaves of one iteration... no: 1024 leaves of 4; 4 per slave is 256 leaves.
  EXPECT_EQ(cuts(sizer, InstanceSizer::cut(0, 4096), -1), (std::vector<std::int64_t>{512, 1024, 1536, 2048, 2560, 3072, 3584, 4096}));
}

TEST(InstanceSizer, InstancesGoToTheSlaveOwningTheirFirstLeaf) {
  const InstanceSizer sizer(2, 0);
  const LoopCut loop = InstanceSizer::cut(0, 4096);
  EXPECT_EQ(sizer.home(loop, 0), 0);
  EXPECT_EQ(sizer.home(loop, 2044), 0);
  EXPECT_EQ(sizer.home(loop, 2048), 1);
  EXPECT_EQ(sizer.home(loop, 4092), 1);
}

TEST(InstanceSizer, CheapIterationsMakeLongerInstancesButOnePerSlaveAtLeast) {
  const InstanceSizer sizer(4, 0);
  const LoopCut loop = InstanceSizer::cut(0, 1024 * 1024);  // leaves of 1024
  // 1 ns an iteration: 1 ms is 1e6 iterations, more than a slave's share (256 leaves).
  EXPECT_EQ(cuts(sizer, loop, 1e-9).size(), 4u);
  // 100 ns: 10 000 iterations would be 1 ms, but balance keeps 16 instances of 64 leaves.
  EXPECT_EQ(cuts(sizer, loop, 1e-7).size(), 16u);
}

TEST(InstanceSizer, ForcedLengthIsRoundedDownToAlignedLeaves) {
  const InstanceSizer sizer(3, 7);
  // The last instance runs the tail's three leaves, not an aligned two and then one.
  EXPECT_EQ(cuts(sizer, InstanceSizer::cut(5, 20), 1.0), (std::vector<std::int64_t>{9, 13, 17, 20}));
}

TEST(InstanceSizer, TheTailOfALoopIsOneInstance) {
  const InstanceSizer sizer(2, 0);
  // 202 500 iterations: 1023 leaves of 198. Once measured as cheap, one instance per slave:
  // before, the second half was cut into 512 + 256 + ... + 1 leaves, ten instances.
  const LoopCut loop = InstanceSizer::cut(0, 202500);
  EXPECT_EQ(cuts(sizer, loop, 1e-9), (std::vector<std::int64_t>{101376, 202500}));
  EXPECT_EQ(InstanceSizer::leaves_of(loop.leaf, 101376, 202500), 512);
}

TEST(InstanceSizer, LoopsWithChunkRunWholeChunks) {
  const InstanceSizer sizer(2, 0);
  const LoopCut loop{0, 1000, 0, 16};  // chunk(16)
  // Unmeasured: 1000 / 8 = 125 iterations wanted, rounded down to 7 chunks.
  // Unmeasured: about 125 iterations wanted; each slave's half of the loop is cut into four
  // runs of eight chunks (the run that crosses 500 ends with the chunk that starts before it).
  EXPECT_EQ(cuts(sizer, loop, -1), (std::vector<std::int64_t>{128, 256, 384, 512, 640, 768, 896, 1000}));
  // CG's chunk(4096) over 450 x 450 points, cheap: one run per slave's share.
  EXPECT_EQ(cuts(sizer, LoopCut{0, 202500, 0, 4096}, 1e-9), (std::vector<std::int64_t>{102400, 202500}));
  // A chunk longer than what the sizing wants stays one chunk.
  EXPECT_EQ(cuts(InstanceSizer(2, 5), loop, -1).front(), 16);
}

TEST(InstanceSizer, LeavesDependOnTheTripCountOnly) {
  EXPECT_EQ(InstanceSizer::cut(0, 1024 * 10).leaf, 10);
  EXPECT_EQ(InstanceSizer::cut(0, 1024 * 10 + 1).leaf, 11);
  EXPECT_EQ(InstanceSizer::cut(0, 100).leaf, 1);
}

TEST(InstanceSizer, ReducingInstancesAreAlignedPowersOfTwoOfLeaves) {
  const LoopCut loop{0, 10, 1};  // 10 leaves of one iteration
  for (std::int64_t forced : {1, 2, 3, 5, 6, 8, 100}) {
    const InstanceSizer sizer(2, forced);
    std::int64_t start = 0;
    for (std::int64_t end : cuts(sizer, loop, -1)) {
      const std::int64_t leaves = InstanceSizer::leaves_of(loop.leaf, start, end);
      EXPECT_EQ(leaves & (leaves - 1), 0) << "forced " << forced << ": [" << start << ", " << end << ")";
      EXPECT_EQ(start % leaves, 0) << "forced " << forced << ": [" << start << ", " << end << ")";
      start = end;
    }
  }
  EXPECT_EQ(cuts(InstanceSizer(2, 6), loop, -1), (std::vector<std::int64_t>{4, 8, 10}));
}

}  // namespace
}  // namespace mssp
