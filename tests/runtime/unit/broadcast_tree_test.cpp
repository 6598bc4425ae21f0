// Which slave relays a big field to which: the master sends a version to two slaves, every
// slave that has it relays it to two more, breadth first, and a holder that lost it (a writer
// went to it) is passed over.
#include "master/broadcast_tree.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace mssp {
namespace {

constexpr int kField = 3;
constexpr ElementRange kAll{0, 5000};

bool everyone_holds(int) { return true; }
std::int64_t nothing_in_flight(int) { return 0; }

// The sender of each of `slaves` in the order they ask: -1 for the master.
std::vector<int> senders(BroadcastTree& tree, const std::shared_ptr<const Buffer>& encoding, std::vector<int> slaves,
                         const std::vector<bool>& lost = {}) {
  std::vector<int> from;
  for (const int slave : slaves) {
    const auto relay = tree.route(
        kField, kAll, encoding, slave, [&](int s) { return lost.empty() || !lost[static_cast<std::size_t>(s)]; },
        nothing_in_flight);
    from.push_back(relay ? relay->from : -1);
  }
  return from;
}

TEST(BroadcastTree, EachHolderRelaysToTwoBreadthFirst) {
  BroadcastTree tree(8);
  const auto encoding = std::make_shared<const Buffer>();
  EXPECT_EQ(senders(tree, encoding, {0, 1, 2, 3, 4, 5, 6, 7}), (std::vector<int>{-1, -1, 0, 0, 1, 1, 2, 2}));
}

// The relay's newest run in flight (SlaveQueues::newest_run), asked when the forward is routed.
TEST(BroadcastTree, ARelayServesAfterItsNewestRunInFlight) {
  BroadcastTree tree(8);
  const auto encoding = std::make_shared<const Buffer>();
  tree.route(kField, kAll, encoding, 0, everyone_holds, nothing_in_flight);
  tree.route(kField, kAll, encoding, 1, everyone_holds, nothing_in_flight);
  // Slave 0 still runs 41, the run that carries the field to it; slave 1 has nothing in flight.
  const auto newest_run = [](int slave) -> std::int64_t { return slave == 0 ? 41 : 0; };
  const auto relay = tree.route(kField, kAll, encoding, 2, everyone_holds, newest_run);
  ASSERT_TRUE(relay);
  EXPECT_EQ(relay->from, 0);
  EXPECT_EQ(relay->after_run, 41);
  EXPECT_EQ(relay->field, kField);
  EXPECT_EQ(relay->rows, kAll);
}

TEST(BroadcastTree, ANewVersionStartsANewTree) {
  BroadcastTree tree(8);
  const auto first = std::make_shared<const Buffer>();
  EXPECT_EQ(senders(tree, first, {0, 1, 2}), (std::vector<int>{-1, -1, 0}));
  const auto second = std::make_shared<const Buffer>();
  EXPECT_EQ(senders(tree, second, {3, 4, 5}), (std::vector<int>{-1, -1, 3}));
}

TEST(BroadcastTree, HoldersThatLostItArePassedOverAndTheMasterIsTheLastResort) {
  BroadcastTree tree(8);
  const auto encoding = std::make_shared<const Buffer>();
  EXPECT_EQ(senders(tree, encoding, {0, 1}), (std::vector<int>{-1, -1}));
  // Slave 0 was sent a writer of the field: slave 1 relays, then the slaves it reached.
  const std::vector<bool> lost{true, false, false, false, false, false};
  EXPECT_EQ(senders(tree, encoding, {2, 3, 4}, lost), (std::vector<int>{1, 1, 2}));
  // With every holder lost, the master sends it.
  const std::vector<bool> all_lost(6, true);
  EXPECT_EQ(senders(tree, encoding, {5}, all_lost), (std::vector<int>{-1}));
}

}  // namespace
}  // namespace mssp
