// What each slave is running, in the order it runs it: whether a slave has room for one more
// instance, how long every slave has work, and whether one died or went silent while busy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "master/session.h"

namespace mssp {

class SlaveQueues {
 public:
  // `block_seconds`: per block, its last committed instance's run time, or -1: none yet.
  SlaveQueues(MasterSession& session, const std::vector<double>& block_seconds);

  struct Run {
    std::int64_t run;
    int block;
    std::int64_t lo, hi;
    double started_at = -1;  // session clock; kept for the first of a slave's runs in flight
  };
  void sent(int slave, Run run, double at);
  // The run `slave` answered for, taken off its queue; throws ProtocolError if it had none such.
  Run answered(int slave, std::int64_t run);

  // Whether slave s may take one more instance: fewer than MSSP_SLAVE_QUEUE in flight, or,
  // when the master shares a core with the slaves, those in flight are short (under
  // kQueuedWorkSeconds in all, by their blocks' last run times) and fewer than kLongestQueue
  // times the queue.
  bool has_room(int slave) const;
  int with_room() const;
  std::size_t load(int slave) const { return queues_[slave].size(); }
  // The newest run in flight on `slave`, or 0 (no run has that id): what a relay's forward
  // waits for (ForwardOrder::after_run), since a slave runs what it is sent in order.
  std::int64_t newest_run(int slave) const { return queues_[slave].empty() ? 0 : queues_[slave].back().run; }
  // Every run sent has answered, squashed ones too: a slave still sending a large result when
  // the master stops receiving would wait in that send forever, and MPI_Finalize with it.
  bool all_answered() const;
  // How long every slave has work: until the first one should have run all it has in flight,
  // by its blocks' last run times; 0 when a run's length is unknown. Results that come sooner
  // wait for the master's next turn: waking for each one cost the busy slaves more than the
  // wait (a tenth of the office's iterations).
  double quiet_seconds() const;
  // Throws SlaveLost (master/recovery.h), naming the slave, if one died, or went silent for
  // MSSP_SLAVE_TIMEOUT with work or owing the master a reply (MasterSession::await_reply).
  void check_alive() const;

  // The master never spins (ranks outnumber the node's cores, or MSSP_WAIT says so), so it
  // answers only when it gets a core: short queues deepen, and idleness sleeps. Never so on
  // simulated MPI, where the master is a node of its own.
  bool master_shares_a_core() const { return master_shares_a_core_; }

  static constexpr double kQueuedWorkSeconds = 1e-3;  // what a master short of a core may take to answer
  static constexpr std::size_t kLongestQueue = 4;

 private:
  std::string describe_runs_of(int slave) const;

  MasterSession& session_;
  const std::vector<double>& block_seconds_;
  const bool master_shares_a_core_;
  std::vector<std::vector<Run>> queues_;  // per slave
};

}  // namespace mssp
