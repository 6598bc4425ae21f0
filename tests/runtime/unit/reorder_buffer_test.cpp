#include "master/reorder_buffer.h"

#include <gtest/gtest.h>

namespace mssp {
namespace {

Entry instance(int block) {
  Entry e;
  e.block = block;
  return e;
}

TEST(ReorderBuffer, EntriesKeepProgramOrderAndCapacity) {
  ReorderBuffer rob(3);
  const std::int64_t a = rob.push(instance(0)).sequence;
  const std::int64_t b = rob.push(instance(1)).sequence;
  rob.push(instance(2));
  EXPECT_LT(a, b);
  EXPECT_TRUE(rob.full());
  EXPECT_THROW(rob.push(instance(3)), std::logic_error);
  EXPECT_EQ(rob.head().block, 0);
  rob.pop_head();
  EXPECT_FALSE(rob.full());
  EXPECT_EQ(rob.head().block, 1);
}

TEST(ReorderBuffer, DropYoungerKeepsOlderAndReturnsOldestFirst) {
  ReorderBuffer rob(8);
  std::vector<std::int64_t> sequence;
  for (int block = 0; block < 5; ++block) sequence.push_back(rob.push(instance(block)).sequence);
  const std::vector<Entry> dropped = rob.drop_younger_than(sequence[1]);
  ASSERT_EQ(dropped.size(), 3u);
  EXPECT_EQ(dropped[0].block, 2);
  EXPECT_EQ(dropped[2].block, 4);
  EXPECT_EQ(rob.size(), 2u);
  EXPECT_GT(rob.push(instance(9)).sequence, sequence[4]);  // sequence numbers never repeat
}

}  // namespace
}  // namespace mssp
