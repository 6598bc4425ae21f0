// One run of the program function on the master: a superscalar core whose instructions are
// block instances and whose functional units are the slaves.
//   issue:    the step function's events enter the reorder buffer in program order;
//   dispatch: an instance goes to a slave when each input is committed, or produced by an
//             older in-flight instance and predictable (speculate()); otherwise it waits in
//             its slot while younger ready instances go (reservation-station style);
//   complete: results come back in any order;
//   commit:   in order at the head; consumed predictions are checked there. A wrong value
//             squashes the instance and its dependents, which go again with real values; a
//             wrong branch drops everything younger and restarts the step function from the
//             frame saved at the branch.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "master/broadcast_tree.h"
#include "master/instance_sizing.h"
#include "master/kept_rows.h"
#include "master/reductions.h"
#include "master/reorder_buffer.h"
#include "master/session.h"
#include "master/slave_queues.h"
#include "mssp/master.h"
#include "predict/block_predictors.h"
#include "predict/branch_target_buffer.h"
#include "process/idle_waiter.h"
#include "versions/encoded_fields.h"
#include "versions/field_versions.h"
#include "wire/gathered_body.h"
#include "wire/protocol.h"

namespace mssp {

class MasterEngine {
 public:
  MasterEngine(MasterSession& session, void* state, const void* initial_frame, std::size_t frame_size,
               const detail::StepFunction& step);
  Stats run();

  // The events of Master.
  void issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals, std::initializer_list<Halo> halos);
  bool branch(int site, std::initializer_list<int> fields_read, Condition condition);
  bool wait_for(std::initializer_list<int> fields);
  bool swap(int first, int second);

 private:
  struct PendingIssue {
    bool active = false;
    int block = 0;
    std::int64_t next = 0, hi = 0, occurrence = 0;
    std::int64_t chunk = 1;  // iterations per instance, or kAutoChunk: sizer_ chooses
    LoopCut loop;            // for kAutoChunk
    Buffer locals;
    std::shared_ptr<const std::vector<Access>> accesses;  // with this issue's halos
  };
  struct Readiness {
    bool ready = true;
    std::vector<ConsumedPrediction> predictions;
    int keeper = -1;  // the slave that keeps the scratch rows it reads, or -1: any slave
    std::vector<Forward> forwards;  // rows other keepers send to it
    std::vector<RowsWrittenThere> written_there;  // rows its slave's older runs write: not sent
    // Not ready until this older entry commits (no guess can stand in for what it writes), or 0.
    std::int64_t waits_for = 0;
    // Not ready until this older entry is sent (it writes rows this one reads where it runs), or 0.
    std::int64_t waits_for_sending = 0;
  };
  // Not ready until the older entry `sequence` leaves, or, with 0, until anything changes.
  static Readiness not_ready_until(std::int64_t sequence) {
    Readiness r;
    r.ready = false;
    r.waits_for = sequence;
    return r;
  }

  bool can_step() const;
  void call_step();
  void begin_event(bool enters_buffer);
  bool fields_committed(const std::vector<int>& fields) const;
  // Whether the master's own code may read these fields now: committed, and none of their
  // rows kept by a slave (those are fetched; the step runs again when they are in).
  bool readable_here(const std::vector<int>& fields);

  bool receive_messages();
  void handle_message(Message& message);
  bool feed_pending();
  std::shared_ptr<const std::vector<Access>> accesses_with_halos(int block, std::initializer_list<Halo> halos) const;
  bool dispatch();
  Readiness readiness(const Entry& entry);
  // The sequence of the oldest in-flight instance older than `entry` that writes `range` of
  // `field`, or 0 if none does.
  std::int64_t older_writer(const Entry& entry, int field, ElementRange range) const;
  // The oldest older instance that writes all of vector field `field` (and may change its
  // length), or 0.
  std::int64_t older_whole_writer(const Entry& entry, int field) const;
  int choose_slave(const Entry& entry, const Readiness& readiness);
  // The Run message: the instance, its stale inputs and its guesses; the version cache learns
  // what `slave` will hold.
  GatheredBody encode_run(const Entry& entry, int slave, const Readiness& readiness, std::int64_t run);
  // Big fields the instance reads whole and `slave` lacks entirely: a relay of their broadcast
  // tree sends them (as forwards) rather than the master, where the tree has one.
  void route_broadcasts(const Entry& entry, int slave, Readiness& readiness);
  void send_run(Entry& entry, int slave, Readiness readiness);
  // Tiny blocks at the head (master/head_runs.cpp): whether the entry runs on the master when
  // it reaches the head, and running it there, its writes committed as `version`.
  bool runs_here(const Entry& entry) const;
  void run_here(Entry& entry, std::int64_t version);
  static constexpr double kTinyBlockSeconds = 100e-6;  // under a round trip between processes
  // After a commit: the trees of a loop whose last chunk it was are finished; sums that are in
  // commit.
  void finish_reductions_after(std::int64_t occurrence);
  void commit_sum(int field);
  // Rows fetched or a sum in: instances and the master's own code waiting for them may go.
  void inputs_arrived();

  bool commit_head();
  // Checks a branch before it reaches the head once no older instance writes what its
  // condition reads; a right guess leaves the buffer (see commit.cpp).
  bool confirm_branches_early();
  bool predictions_hold(const Entry& entry);
  void train_predictors(const Entry& entry);
  void apply_writes(Entry& entry, std::int64_t version);
  void apply_write(const Entry& entry, std::int64_t version, const FieldRecord<WriteKind>& write, Buffer& data);
  void squash_with_dependents(Entry& entry);
  void recover_from_branch(Entry& branch, bool outcome);
  void abandon(Entry& entry);  // a run thrown away: trace and count it
  void trace_run(const Entry& entry, const char* outcome, double end);

  std::int64_t prediction_distance(const Entry& entry) const;
  double quiet_seconds() const;
  std::vector<std::uint8_t> field_bytes(int field) const;

  MasterSession& session_;
  const Program& program_;
  const Config& config_;
  void* state_;
  std::vector<std::uint8_t> frame_;
  std::vector<std::uint8_t> step_start_frame_;
  const detail::StepFunction& step_;
  Master master_;

  ReorderBuffer rob_;
  FieldVersions versions_;
  EncodedFields encoded_;
  KeptRows kept_rows_;
  BroadcastTree broadcasts_;
  Reductions reductions_;
  BranchTargetBuffer btb_;
  std::map<int, bool> forced_outcomes_;  // site -> outcome
  BlockPredictors predictors_;
  std::vector<double> block_seconds_;  // [block]: its last committed instance's run time; -1: none yet
  SlaveQueues queues_;
  IdleWaiter waiter_;
  Stats stats_;

  PendingIssue pending_;
  std::int64_t next_occurrence_ = 1;
  std::int64_t commit_version_ = 0;
  std::int64_t readiness_epoch_ = 0;  // bumped by what can make a waiting instance ready
  std::vector<double> iteration_seconds_;  // [block]: the same per iteration, for sizer_
  // [block]: a committed run of it printed. Where a lost slave's run may be started again
  // (master/recovery.h), such a block runs on slaves only: what they print is counted, what the
  // master's own run of it printed would be printed again.
  std::vector<bool> block_printed_;
  // [block]: a parallel_for over rows that stay where they are written (not scratch ones):
  // its instances go to the slave owning their share of the loop (owner computes), so a
  // loop finds the rows the previous loop over the same range left on that slave.
  std::vector<bool> block_is_homed_;
  std::vector<bool> runs_chunks_;  // [block]: a parallel_for with chunk() whose instances may be runs of chunks
  // [block]: its accesses as the program declares them, shared by the instances of blocks
  // whose offsets are all constants.
  std::vector<std::shared_ptr<const std::vector<Access>>> declared_accesses_;
  InstanceSizer sizer_;
  std::size_t next_slave_ = 0;  // round-robin start among equal candidates
  bool ended_ = false;
  bool step_blocked_ = false;  // a wait_for or branch was not ready: step again after a commit
  // The step function's call in progress: what its events have done so far.
  struct StepCall {
    bool active = false;
    bool not_ready = false;       // an event's inputs are not readable here: undo the call
    bool entered_buffer = false;  // an issue or a branch entered the reorder buffer
  } call_;
  double last_fault_check_ = 0;
};

}  // namespace mssp
