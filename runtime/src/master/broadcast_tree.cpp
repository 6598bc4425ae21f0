#include "master/broadcast_tree.h"

namespace mssp {

std::optional<Forward> BroadcastTree::route(int field, ElementRange all, const std::shared_ptr<const Buffer>& encoding,
                                            int to, const std::function<bool(int)>& holds,
                                            const std::function<std::int64_t(int)>& newest_run) {
  Round& round = rounds_[field];
  if (round.encoding != encoding) {
    round = Round();
    round.encoding = encoding;
  }
  std::optional<Forward> relayed;
  if (round.from_master >= kFanOut) {
    for (; round.next < round.relays.size(); ++round.next) {
      Relay& relay = round.relays[round.next];
      if (relay.children >= kFanOut || !holds(relay.slave)) continue;
      ++relay.children;
      relayed = Forward{field, all, relay.slave, newest_run(relay.slave)};
      break;
    }
  }
  // With every relay full or gone (a writer went to it), the master sends it itself.
  if (!relayed) ++round.from_master;
  round.relays.push_back(Relay{to, 0});
  return relayed;
}

}  // namespace mssp
