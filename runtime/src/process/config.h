// The runtime's settings, read once from the environment (see runtime/README.md).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace mssp {

enum class WaitMode { Auto, Spin, Yield, Sleep };

struct Config {
  bool speculation = true;       // MSSP_SPECULATION=off: no value or branch prediction
  bool predict_always = false;   // MSSP_PREDICT=always: predict whatever the confidence
  std::size_t rob_size = 0;      // MSSP_ROB; 0: rob_entries() sizes it to the slaves
  int slave_queue = 2;           // MSSP_SLAVE_QUEUE: instances in flight per slave
  int context_order = 2;         // MSSP_FCM_ORDER: history length of fcm and dfcm
  WaitMode wait = WaitMode::Auto;  // MSSP_WAIT=spin|yield|sleep
  bool doorbells = true;         // MSSP_DOORBELL=off: sleepers look for messages on a timer
  bool pin_slaves = true;        // MSSP_PIN=off: slaves on a node whose cores they outnumber float
  bool version_cache = true;     // MSSP_CACHE=off: send every field an instance reads, every time
  bool head_on_master = true;    // MSSP_HEAD_ON_MASTER=off: tiny blocks at the head go to slaves too
  enum class Merges { Auto, Slaves, Master } merges = Merges::Auto;  // MSSP_MERGES=slaves|master
  enum class Broadcast { Auto, Tree, Master } broadcast = Broadcast::Auto;  // MSSP_BROADCAST=tree|master
  // MSSP_INSTANCE_ITERATIONS: iterations per instance of every parallel_for without chunk()
  // (rounded to an aligned run of leaves where it reduces); 0: sized by measured cost.
  long instance_iterations = 0;
  // MSSP_RESIDENCE=owner|master: partitioned writes of vector fields stay on the slave that
  // made them (owner), or come back to the master (scratch fields stay on the slaves either way).
  bool owner_residence = true;
  double slave_timeout = 5.0;    // MSSP_SLAVE_TIMEOUT: seconds of silence before a slave is dead
  // How often a busy slave says it is alive: a quarter of slave_timeout, at most 1 s, so that
  // a timeout of 1 s or less does not take a slave in a long block for a lost one.
  std::chrono::microseconds heartbeat_period() const;
  std::string stats_path;        // MSSP_STATS
  std::string trace_path;        // MSSP_TRACE

  // Throws std::runtime_error naming the variable and the value it cannot use.
  static Config from_environment();
  // Reorder buffer entries for `slaves`: MSSP_ROB if set, else 64 or room for two full rounds
  // of every slave's queue, whichever is more. A buffer smaller than the work in flight leaves
  // slaves idle (64 entries kept 96 of 128 simulated slaves waiting), and the second round lets
  // the next pass's instances wait ready while this one finishes.
  std::size_t rob_entries(std::size_t slaves) const;
  // Whether big partial sums stay on the slaves and are merged there (ReductionTree): MSSP_MERGES
  // if set, else from kMergeOnSlavesFrom slaves on. With fewer, a merge between two slaves
  // waits for both to finish a block and the master has time to spare: it merges them itself.
  bool partials_on_slaves(std::size_t slaves) const;
  static constexpr std::size_t kMergeOnSlavesFrom = 8;
  // Whether a big field every slave reads goes down a tree of slaves (master/broadcast_tree.h):
  // MSSP_BROADCAST if set, else from kBroadcastTreeFrom slaves on. With fewer, the master's
  // own sends take less than the hop a relay adds.
  bool broadcast_down_tree(std::size_t slaves) const;
  static constexpr std::size_t kBroadcastTreeFrom = 8;
};

}  // namespace mssp
