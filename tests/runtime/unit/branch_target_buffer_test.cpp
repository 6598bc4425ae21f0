// The BTB's 2-bit counters on the branch patterns of program functions.
#include "predict/branch_target_buffer.h"

#include <gtest/gtest.h>

namespace mssp {
namespace {

double accuracy(BranchTargetBuffer& btb, int site, const std::vector<bool>& outcomes) {
  int hits = 0;
  for (bool taken : outcomes) {
    hits += btb.predict(site) == taken;
    btb.update(site, taken);
  }
  return double(hits) / outcomes.size();
}

TEST(BranchTargetBuffer, LoopExitMissesOncePerLoop) {
  std::vector<bool> outcomes;
  for (int loop = 0; loop < 20; ++loop) {
    for (int i = 0; i < 9; ++i) outcomes.push_back(true);
    outcomes.push_back(false);
  }
  BranchTargetBuffer btb(1);
  EXPECT_DOUBLE_EQ(accuracy(btb, 0, outcomes), 0.9);  // only each exit is missed
}

TEST(BranchTargetBuffer, AlternatingDefeatsTwoBitCounters) {
  std::vector<bool> outcomes;
  for (int i = 0; i < 100; ++i) outcomes.push_back(i % 2 == 0);
  BranchTargetBuffer btb(1);
  EXPECT_DOUBLE_EQ(accuracy(btb, 0, outcomes), 0.5);
}

TEST(BranchTargetBuffer, HysteresisNeedsTwoMissesToFlip) {
  BranchTargetBuffer btb(1);
  btb.update(0, true);  // strongly taken
  btb.update(0, false);
  EXPECT_TRUE(btb.predict(0));
  btb.update(0, false);
  EXPECT_FALSE(btb.predict(0));
}

TEST(BranchTargetBuffer, SitesAreIndependent) {
  BranchTargetBuffer btb(2);
  btb.update(0, false);
  btb.update(0, false);
  EXPECT_FALSE(btb.predict(0));
  EXPECT_TRUE(btb.predict(1));
  EXPECT_TRUE(btb.predict(7));  // a site beyond the table starts weakly taken
}

}  // namespace
}  // namespace mssp
