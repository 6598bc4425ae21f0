// Big fields every slave reads, sent down a tree of slaves instead of once per slave from the
// master. The first kFanOut slaves that need a new version of such a field (the shares of
// each radiosity pass) get it from the master; every slave that has it then relays it to the
// next kFanOut, in the order they ask, so a version crosses the master's link kFanOut times
// and reaches N slaves in about log2(N) hops. On the paper's 1 Gb/s cluster the master's
// outgoing link, carrying the shares to each of 128 slaves every pass, was what bent the
// curve (docs/SCALING.md).
//
// A relay serves the field from its own copy once the run that brought it there has taken
// its updates (ForwardOrder::after_run): that copy is the version routed, since a slave that
// is sent a writer of the field no longer holds it (FieldVersions) and is not chosen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "master/kept_rows.h"
#include "mssp/buffer.h"

namespace mssp {

class BroadcastTree {
 public:
  static constexpr int kFanOut = 2;
  // Smaller fields go from the master: sending them costs it less than the hop adds.
  static constexpr std::size_t kMinBytes = 16 * 1024;

  explicit BroadcastTree(std::size_t fields) : rounds_(fields) {}

  // Who sends slave `to` the whole of `field` (elements `all`), whose committed version is
  // encoded as `encoding`: a relay holding it (`holds(slave)`: still at that version), once the
  // newest run in flight there has started (`newest_run(slave)`, SlaveQueues::newest_run: what
  // it was sent arrives by that run at the latest), or nothing: the master sends it.
  std::optional<Forward> route(int field, ElementRange all, const std::shared_ptr<const Buffer>& encoding, int to,
                               const std::function<bool(int)>& holds,
                               const std::function<std::int64_t(int)>& newest_run);

 private:
  struct Relay {
    int slave;
    int children = 0;
  };
  // The tree of one version of a field; a new version (a new encoding) starts a new tree.
  struct Round {
    std::shared_ptr<const Buffer> encoding;
    int from_master = 0;
    std::vector<Relay> relays;  // in the order they were sent it: breadth first
    std::size_t next = 0;       // relays before it have their children
  };
  std::vector<Round> rounds_;  // [field]
};

}  // namespace mssp
