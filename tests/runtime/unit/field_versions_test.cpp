// The version cache: what a slave holds, and what must be sent to it.
#include "versions/field_versions.h"

#include <gtest/gtest.h>

namespace mssp {
namespace {

TEST(FieldVersions, EverythingIsStaleAfterReset) {
  FieldVersions v(2, 2);
  v.reset({1, 10}, 1);
  EXPECT_EQ(v.stale(0, 1, {0, 10}), (std::vector<ElementRange>{{0, 10}}));
  EXPECT_EQ(v.stale_count(1, 0, {0, 1}), 1);
}

TEST(FieldVersions, SentElementsStayCurrentUntilSomeoneElseWrites) {
  FieldVersions v(1, 2);
  v.reset({10}, 1);
  v.mark_sent(0, 0, {0, 10});
  EXPECT_EQ(v.stale_count(0, 0, {0, 10}), 0);
  v.commit(0, {3, 5}, 2, 1, 7);  // slave 1's run 7 wrote [3, 5)
  EXPECT_EQ(v.stale(0, 0, {0, 10}), (std::vector<ElementRange>{{3, 5}}));
}

TEST(FieldVersions, TheWriterKeepsWhatItWrote) {
  FieldVersions v(1, 2);
  v.reset({10}, 1);
  v.mark_rewriting(1, 0, {4, 8}, 9);
  EXPECT_EQ(v.stale_count(1, 0, {4, 8}), 4);  // a guess until it commits
  v.commit(0, {4, 8}, 2, 1, 9);
  EXPECT_EQ(v.stale_count(1, 0, {4, 8}), 0);  // affinity: a later chunk reads it for free
  EXPECT_EQ(v.stale_count(0, 0, {4, 8}), 4);
}

TEST(FieldVersions, ASquashedOrOverwrittenRunDoesNotClaimItsElements) {
  FieldVersions v(1, 1);
  v.reset({4}, 1);
  v.mark_rewriting(0, 0, {0, 4}, 3);
  v.mark_sent(0, 0, {0, 2});  // an older re-issued run needed the committed [0, 2) back
  v.commit(0, {0, 4}, 2, 0, 3);
  EXPECT_EQ(v.stale(0, 0, {0, 4}), (std::vector<ElementRange>{{0, 2}}));
}

TEST(FieldVersions, GrowingAFieldMakesNewElementsStale) {
  FieldVersions v(1, 1);
  v.reset({2}, 1);
  v.mark_sent(0, 0, {0, 2});
  v.resize(0, 5, 2);
  EXPECT_EQ(v.stale(0, 0, {0, 5}), (std::vector<ElementRange>{{2, 5}}));
}

}  // namespace
}  // namespace mssp
