// The order of the adds depends only on the number of chunks: a binary counter over them,
// folded from the right at the end.
#include "reduction_tree.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mssp {
namespace {

// The merges as "into+=from#step" over run ids, for chunks 1..n.
std::string plan(int chunks) {
  ReductionTree tree;
  std::string out;
  auto write = [&out](const std::vector<PartialMerge>& merges) {
    for (const PartialMerge& m : merges)
      out += std::to_string(m.into.run) + "+=" + std::to_string(m.from.run) + "#" + std::to_string(m.step) + " ";
  };
  for (int c = 1; c <= chunks; ++c) write(tree.add({c % 3, c}));
  KeptPartial root;
  write(tree.finish(root));
  return out + "root " + std::to_string(root.run);
}

TEST(ReductionTree, OneChunkIsItsOwnSum) { EXPECT_EQ(plan(1), "root 1"); }

TEST(ReductionTree, PairsMergeAsSoonAsBothExist) {
  EXPECT_EQ(plan(4), "1+=2#0 3+=4#0 1+=3#1 root 1");
}

TEST(ReductionTree, WhatIsLeftFoldsFromTheRight) {
  // 1..4 a subtree of four, 5..6 of two, 7 alone: (1234) + ((56) + 7).
  EXPECT_EQ(plan(7), "1+=2#0 3+=4#0 1+=3#1 5+=6#0 5+=7#1 1+=5#2 root 1");
}

TEST(ReductionTree, HoldersComeFromTheChunks) {
  ReductionTree tree;
  EXPECT_TRUE(tree.add({4, 10}).empty());
  const auto merges = tree.add({7, 11});
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0].into.slave, 4);
  EXPECT_EQ(merges[0].from.slave, 7);
  KeptPartial root;
  EXPECT_TRUE(tree.finish(root).empty());
  EXPECT_EQ(root.slave, 4);
  EXPECT_TRUE(tree.empty());
}

TEST(ReductionTree, FinishingAnEmptyTreeIsAnError) {
  ReductionTree tree;
  KeptPartial root;
  EXPECT_THROW(tree.finish(root), std::logic_error);
}

}  // namespace
}  // namespace mssp
