#include "master/slave_queues.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "master/recovery.h"
#include "wire/instance_access.h"
#include "wire/simulated_mpi.h"

namespace mssp {

SlaveQueues::SlaveQueues(MasterSession& session, const std::vector<double>& block_seconds)
    : session_(session),
      block_seconds_(block_seconds),
      master_shares_a_core_(!kSimulatedMpi && session.world.idle_policy != IdlePolicy::Spin),
      queues_(session.slaves.size()) {}

void SlaveQueues::sent(int slave, Run run, double at) {
  auto& runs = queues_[slave];
  if (runs.empty()) {
    session_.slaves[slave].last_heard = at;  // silence counts from now
    run.started_at = at;
  }
  runs.push_back(run);
}

SlaveQueues::Run SlaveQueues::answered(int slave, std::int64_t run) {
  auto& runs = queues_[slave];
  const auto it = std::find_if(runs.begin(), runs.end(), [run](const Run& r) { return r.run == run; });
  if (it == runs.end()) throw ProtocolError("result for run " + std::to_string(run) + ", which it was not running");
  const Run finished = *it;
  const bool was_first = it == runs.begin();
  runs.erase(it);
  if (was_first && !runs.empty()) runs.front().started_at = session_.now();  // a slave runs them in order
  return finished;
}

bool SlaveQueues::has_room(int slave) const {
  const auto queue = static_cast<std::size_t>(session_.config.slave_queue);
  const std::vector<Run>& runs = queues_[slave];
  if (runs.size() < queue) return true;
  // With 3 ranks on 2 cores the master gets a core to take results and send more only when a
  // slave stops: two 0.3 ms exchange chunks in flight left a slave idle 0.2 ms in every 0.8.
  // A master with a core of its own answers at once (and on the simulated 128-slave cluster
  // deeper queues were slower: 0.32 s against 0.34 to 0.37 s).
  if (!master_shares_a_core_ || runs.size() >= kLongestQueue * queue) return false;
  double seconds = 0;
  for (const Run& r : runs) {
    if (block_seconds_[r.block] < 0) return false;  // not timed yet: maybe long
    seconds += block_seconds_[r.block];
  }
  return seconds < kQueuedWorkSeconds;
}

int SlaveQueues::with_room() const {
  int count = 0;
  for (std::size_t s = 0; s < queues_.size(); ++s) count += has_room(static_cast<int>(s)) ? 1 : 0;
  return count;
}

bool SlaveQueues::all_answered() const {
  return std::all_of(queues_.begin(), queues_.end(), [](const auto& runs) { return runs.empty(); });
}

double SlaveQueues::quiet_seconds() const {
  double first_dry = std::numeric_limits<double>::infinity();
  for (const std::vector<Run>& runs : queues_) {
    if (runs.empty()) continue;
    double dry = runs.front().started_at;
    for (const Run& r : runs) {
      if (block_seconds_[r.block] < 0) return 0;
      dry += block_seconds_[r.block];
    }
    first_dry = std::min(first_dry, dry);
  }
  return std::isinf(first_dry) ? 0 : std::max(0.0, first_dry - session_.now());
}

std::string SlaveQueues::describe_runs_of(int slave) const {
  if (queues_[slave].empty())
    return session_.slaves[slave].replies_awaited > 0 ? "while it owed rows or a partial sum it keeps" : "while idle";
  const Run& r = queues_[slave].front();
  return "while running " + describe_instance(session_.program.blocks[r.block], r.lo, r.hi);
}

void SlaveQueues::check_alive() const {
  const double now = session_.now();
  for (std::size_t s = 0; s < session_.slaves.size(); ++s) {
    const SlaveProcess& slave = session_.slaves[s];
    const int index = static_cast<int>(s);
    const std::string who = "slave rank " + std::to_string(slave.rank) + " (pid " + std::to_string(slave.pid) +
                            " on " + slave.host + ")";
    if (!session_.slave_alive(slave)) throw SlaveLost(index, who + " died " + describe_runs_of(index));
    // Simulated time passes in jumps as long as a block's computation: silence means nothing.
    // A slave is waited for while it runs blocks, and while it owes rows or a sum it keeps (a
    // slave stopped then kept the master waiting for ever, unjudged).
    const bool awaited = !queues_[s].empty() || slave.replies_awaited > 0;
    if (!kSimulatedMpi && awaited && now - slave.last_heard > session_.config.slave_timeout)
      throw SlaveLost(index, who + " stopped answering for " + std::to_string(now - slave.last_heard) + " s " +
                                 describe_runs_of(index));
  }
}

}  // namespace mssp
