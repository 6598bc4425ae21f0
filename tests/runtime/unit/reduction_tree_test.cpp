// The order of the adds depends only on the number of chunks: a binary counter over them;
// at the end the subtrees left (one per set bit of the count) are folded by the master.
#include "partials/reduction_tree.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mssp {
namespace {

// The merges as "into+=from#step" over run ids, for chunks 1..n, then the subtrees left.
std::string plan(int chunks) {
  ReductionTree tree;
  std::string out;
  auto write = [&out](const std::vector<PartialMerge>& merges) {
    for (const PartialMerge& m : merges)
      out += std::to_string(m.into.run) + "+=" + std::to_string(m.from.run) + "#" + std::to_string(m.step) + " ";
  };
  for (int c = 1; c <= chunks; ++c) write(tree.add({c % 3, c}));
  out += "|";
  for (const KeptPartial& s : tree.take_subtrees()) out += " " + std::to_string(s.run);
  return out;
}

TEST(ReductionTree, OneChunkIsItsOwnSum) { EXPECT_EQ(plan(1), "| 1"); }

TEST(ReductionTree, PairsMergeAsSoonAsBothExist) {
  EXPECT_EQ(plan(4), "1+=2#0 3+=4#0 1+=3#1 | 1");
}

TEST(ReductionTree, SubtreesLeftAreOnePerSetBit) {
  // 7 = 4 + 2 + 1: (1234), (56) and 7, for the master to fold as (1234) + ((56) + 7).
  EXPECT_EQ(plan(7), "1+=2#0 3+=4#0 1+=3#1 5+=6#0 | 1 5 7");
  EXPECT_EQ(plan(6), "1+=2#0 3+=4#0 1+=3#1 5+=6#0 | 1 5");
}

TEST(ReductionTree, HoldersComeFromTheChunks) {
  ReductionTree tree;
  EXPECT_TRUE(tree.add({4, 10}).empty());
  const auto merges = tree.add({7, 11});
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0].into.slave, 4);
  EXPECT_EQ(merges[0].from.slave, 7);
  const auto left = tree.take_subtrees();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].slave, 4);
  EXPECT_TRUE(tree.empty());
}

// A sized loop's instance covers an aligned run of 2^k leaves, merged on its slave in this
// tree's order: the tree takes it as that subtree, and what is left over is the same as for
// one-leaf chunks (9 leaves: 8 + 1).
TEST(ReductionTree, ChunksOfSeveralLeavesAreTheirSubtrees) {
  ReductionTree tree;
  std::string out;
  int run = 0;
  for (std::int64_t leaves : {2, 1, 1, 4, 1})
    for (const PartialMerge& m : tree.add({0, ++run}, leaves))
      out += std::to_string(m.into.run) + "+=" + std::to_string(m.from.run) + "#" + std::to_string(m.step) + " ";
  out += "|";
  for (const KeptPartial& s : tree.take_subtrees()) out += " " + std::to_string(s.run);
  EXPECT_EQ(out, "2+=3#0 1+=2#0 1+=4#1 | 1 5");
  EXPECT_EQ(plan(9), "1+=2#0 3+=4#0 1+=3#1 5+=6#0 7+=8#0 5+=7#1 1+=5#2 | 1 9");
}

TEST(ReductionTree, ChunksOfLeavesMustBeAlignedPowersOfTwo) {
  ReductionTree tree;
  EXPECT_THROW(tree.add({0, 1}, 3), std::logic_error);
  tree.add({0, 2}, 1);
  EXPECT_THROW(tree.add({0, 3}, 2), std::logic_error);  // would start at leaf 1
}

TEST(ReductionTree, FinishingAnEmptyTreeIsAnError) {
  ReductionTree tree;
  EXPECT_THROW(tree.take_subtrees(), std::logic_error);
}

}  // namespace
}  // namespace mssp
