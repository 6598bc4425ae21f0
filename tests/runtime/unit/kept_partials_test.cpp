// A slave's kept partials: merges applied in the master's order whatever order contributions
// arrive in, and a partial leaves only once every merge announced into it is applied. Partials
// here are one int64 each, and "adding" appends digits, so any change of order shows.
#include "partials/kept_partials.h"

#include <gtest/gtest.h>

namespace mssp {
namespace {

constexpr int kField = 3;

Buffer value(std::int64_t v) {
  Buffer b;
  b.put(v);
  return b;
}
std::int64_t value_of(Buffer b) {
  b.rewind();
  return b.get<std::int64_t>();
}

KeptPartials digits() {
  return KeptPartials([](int, Buffer& into, Buffer& from) {
    return value(into.get<std::int64_t>() * 10 + from.get<std::int64_t>());
  });
}

TEST(KeptPartials, ContributionsApplyInTheMastersOrder) {
  KeptPartials p = digits();
  p.keep(kField, 1, value(1));
  EXPECT_TRUE(p.merge(kField, 1, 0, 2, false).empty());
  EXPECT_TRUE(p.merge(kField, 1, 1, 3, false).empty());
  EXPECT_TRUE(p.give_back(kField, 1).empty());          // waits for both merges
  EXPECT_TRUE(p.contribution(kField, 1, 1, value(3)).empty());  // step 1 before step 0
  const auto out = p.contribution(kField, 1, 0, value(2));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(out[0].to_rank, 0);  // to the master
  EXPECT_EQ(value_of(out[0].bytes), 123);
  EXPECT_EQ(p.size(), 0u);
}

TEST(KeptPartials, EarlyContributionWaitsForNothingButItsTurn) {
  KeptPartials p = digits();
  p.keep(kField, 1, value(1));
  EXPECT_TRUE(p.contribution(kField, 1, 0, value(2)).empty());  // before the master's order
  EXPECT_TRUE(p.merge(kField, 1, 0, 9, false).empty());
  const auto out = p.send(kField, 1, 5, 7, 2);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].to_rank, 5);
  EXPECT_EQ(out[0].into, 7);
  EXPECT_EQ(out[0].step, 2);
  EXPECT_EQ(value_of(out[0].bytes), 12);
}

TEST(KeptPartials, LocalMergesCascade) {
  KeptPartials p = digits();
  p.keep(kField, 1, value(1));
  p.keep(kField, 2, value(2));
  p.keep(kField, 3, value(3));
  // 2 waits for a contribution from elsewhere before it may merge into 1.
  EXPECT_TRUE(p.merge(kField, 2, 0, 4, false).empty());
  EXPECT_TRUE(p.merge(kField, 1, 0, 2, true).empty());
  EXPECT_TRUE(p.merge(kField, 1, 1, 3, true).empty());
  EXPECT_TRUE(p.give_back(kField, 1).empty());
  const auto out = p.contribution(kField, 2, 0, value(4));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(value_of(out[0].bytes), (1 * 10 + 24) * 10 + 3);
  EXPECT_EQ(p.size(), 0u);
}

TEST(KeptPartials, DroppedRunsAreForgotten) {
  KeptPartials p = digits();
  p.keep(kField, 1, value(1));
  p.keep(kField + 1, 1, value(1));
  p.keep(kField, 2, value(2));
  p.drop(1);
  EXPECT_EQ(p.size(), 1u);
  EXPECT_THROW(p.give_back(kField, 1), ProtocolError);
}

TEST(KeptPartials, OrdersOutOfTurnAreProtocolErrors) {
  KeptPartials p = digits();
  p.keep(kField, 1, value(1));
  EXPECT_THROW(p.merge(kField, 1, 1, 2, false), ProtocolError);  // step 1 before step 0
  EXPECT_TRUE(p.contribution(kField, 1, 0, value(2)).empty());
  EXPECT_THROW(p.contribution(kField, 1, 0, value(2)), ProtocolError);  // step 0 twice
}

}  // namespace
}  // namespace mssp
