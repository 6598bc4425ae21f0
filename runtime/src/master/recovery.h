// A lost slave costs time, not the run. Rows and partial sums stay on the slaves that made
// them, so a slave that dies takes committed data with it. Blocks are deterministic and the
// results do not depend on the slave count, so the master runs the program function again
// from its start on the slaves that are left, and the caller gets the same bits:
//   - when run_program starts, the committed state (every field) is saved;
//   - a slave found dead, or silent while it is waited for (SlaveQueues::check_alive), is
//     taken out of the job for good (killed first when it is silent on this node), and what is
//     still on its way to it is no longer waited for;
//   - every other slave gets a Reset order, handled at once: it drops its queued runs and
//     orders, the rows and partial sums kept for them, and its sends to the lost rank, and
//     answers ResetDone. What a slave sent before its ResetDone belongs to the lost run and is
//     dropped; run ids are never used twice in the job, so a slave that gets rows or a partial
//     of the lost run from another one after its reset never takes them for a new run's;
//   - the state is restored, and the program function runs again from its first state, with an
//     empty version cache, as on a second call. What committed blocks printed before the loss
//     is not printed again, nor what they reported (slave/block_output.h, skip_emitted).
// The launcher must keep the other ranks running when one ends: Open MPI's mpirun does so with
// `--mca orte_enable_recovery 1 --mca orte_abort_on_non_zero_status 0` (the same as the
// environment variables OMPI_MCA_orte_enable_recovery=1 and OMPI_MCA_orte_abort_on_non_zero_status=0,
// which mpirun hands on to every rank: that is how the runtime knows; process/process_world.h).
// Without them, or with no slave left, or when the lost slave is silent on another node (it
// cannot be stopped from here), the job ends naming the slave, as before.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "master/session.h"
#include "mssp/buffer.h"
#include "mssp/master.h"
#include "slave/block_output.h"

namespace mssp {

// A slave died, or went silent while it was waited for. Raised where the master finds it out;
// run_program recovers, or ends the job with what() as its line.
class SlaveLost : public std::runtime_error {
 public:
  SlaveLost(int slave, const std::string& what) : std::runtime_error(what), slave(slave) {}
  int slave;  // its index in MasterSession::slaves
};

// One call of the program function, across the runs a lost slave makes it start again.
class Recovery {
 public:
  // Saves the committed state, when a run may be started again.
  Recovery(MasterSession& session, void* state);
  // The program function starts running (again).
  void run_starts();
  // The run was lost with `lost`: takes it (and any other slave lost meanwhile) out of the job,
  // resets the others and restores the state for the next run. Ends the job when it cannot.
  void recover(const SlaveLost& lost);
  // The finished run's figures, made the call's: the recoveries, the time they cost (from the
  // call's start to the last run's start) and the call's whole wall time. The session's totals
  // are given the difference.
  void account(Stats& stats) const;

 private:
  // Takes slave index `slave` out of the job, lost for `why`, and orders the others' reset.
  void take_out(int slave, const std::string& why);
  // Waits for every remaining slave's ResetDone of the last reset; the slaves lost meanwhile
  // (index, why) are returned, and the wait ends.
  std::vector<std::pair<int, std::string>> await_resets();

  MasterSession& session_;
  void* state_;
  const bool possible_;
  std::vector<Buffer> saved_;  // [field] at the call's start, when possible_
  double call_started_ = 0, run_started_ = 0;
  EmittedBytes printed_at_run_start_;
  std::int64_t recoveries_ = 0;
  std::int64_t epoch_ = 0;  // of the last Reset sent
};

}  // namespace mssp
