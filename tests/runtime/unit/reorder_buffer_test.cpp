#include "master/reorder_buffer.h"

#include <gtest/gtest.h>

#include <iterator>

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

Entry branch() {
  Entry e;
  e.kind = EntryKind::Branch;
  return e;
}

TEST(ReorderBuffer, AnInstanceIsSettledOnceSentWithoutGuessesAndNoOlderBranch) {
  ReorderBuffer rob(8);
  Entry& sent = rob.push(instance(0));
  EXPECT_FALSE(rob.settled(sent));  // waiting: not sent yet
  sent.status = InstanceStatus::Running;
  EXPECT_TRUE(rob.settled(sent));
  sent.predictions.push_back({0, {1}});
  EXPECT_FALSE(rob.settled(sent));  // a wrong guess would squash it
  sent.predictions.clear();
  const std::int64_t guess = rob.push(branch()).sequence;
  Entry& behind = rob.push(instance(1));
  behind.status = InstanceStatus::Done;
  const std::int64_t behind_sequence = behind.sequence;
  EXPECT_TRUE(rob.settled(rob.head()));  // the branch is younger
  EXPECT_FALSE(rob.settled(behind));     // a wrong branch would drop it
  rob.erase_confirmed_branch(guess);     // (references into the buffer go with it)
  EXPECT_FALSE(rob.holds(guess));
  EXPECT_TRUE(rob.holds(behind_sequence));
  ASSERT_EQ(rob.size(), 2u);
  EXPECT_TRUE(rob.settled(*std::next(rob.begin())));
  EXPECT_THROW(rob.erase_confirmed_branch(guess), std::logic_error);
  EXPECT_THROW(rob.erase_confirmed_branch(rob.head().sequence), std::logic_error);  // not a branch
}

}  // namespace
}  // namespace mssp
