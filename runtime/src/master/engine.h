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

#include "predict/branch_target_buffer.h"
#include "versions/field_versions.h"
#include "process/idle_waiter.h"
#include "master/instance_sizing.h"
#include "master/session.h"
#include "versions/piecewise_versions.h"
#include "wire/protocol.h"
#include "mssp/master.h"
#include "partials/kept_partials.h"
#include "partials/reduction_tree.h"
#include "master/reorder_buffer.h"
#include "predict/value_predictor.h"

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
  struct OutstandingRun {
    std::int64_t run;
    int block;
    std::int64_t lo, hi;
    double started_at = -1;  // session clock; kept for the first of a slave's runs in flight
  };
  struct Readiness {
    bool ready = true;
    std::vector<ConsumedPrediction> predictions;
    int keeper = -1;  // the slave that keeps the scratch rows it reads, or -1: any slave
    // Not ready until this older entry commits (no guess can stand in for what it writes), or 0.
    std::int64_t waits_for = 0;
  };
  static Readiness not_ready_until(std::int64_t sequence) {
    Readiness r;
    r.ready = false;
    r.waits_for = sequence;
    return r;
  }

  bool can_step() const;
  // Every run sent has answered, squashed ones too: a slave still sending a large result when
  // the master stops receiving would wait in that send forever, and MPI_Finalize with it.
  bool no_runs_outstanding() const;
  void call_step();
  void begin_event(bool enters_buffer);
  bool fields_committed(const std::vector<int>& fields) const;

  bool receive_messages();
  void handle_message(Message& message);
  bool feed_pending();
  std::shared_ptr<const std::vector<Access>> accesses_with_halos(int block, std::initializer_list<Halo> halos) const;
  bool dispatch();
  Readiness readiness(const Entry& entry);
  // The sequence of the oldest in-flight instance older than `entry` that writes `range` of
  // `field`, or 0 if none does.
  std::int64_t older_writer(const Entry& entry, int field, ElementRange range) const;
  // The oldest instance older than `entry` with an access to `field` for which
  // matches(access, instance) holds, or 0: what every "older ..." query scans.
  template <class Matches>
  std::int64_t oldest_older_access(const Entry& entry, int field, Matches matches) const {
    for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it) {
      if (it->kind != EntryKind::Instance) continue;
      for (const Access& a : *it->accesses)
        if (a.field == field && matches(a, *it)) return it->sequence;
    }
    return 0;
  }
  // The oldest older instance that writes all of vector field `field` (and may change its
  // length), or 0.
  std::int64_t older_whole_writer(const Entry& entry, int field) const;
  int choose_slave(const Entry& entry, const Readiness& readiness);
  // Whether slave s may take one more instance: fewer than MSSP_SLAVE_QUEUE in flight, or,
  // when the master shares a core with the slaves, those in flight are short (under
  // kQueuedWorkSeconds in all, by their blocks' last run times) and fewer than kLongestQueue
  // times the queue.
  bool has_room(int s) const;
  int slaves_with_room() const;
  // How long every slave has work: until the first one should have run all it has in flight,
  // by its blocks' last run times; 0 when a run's length is unknown or something other than a
  // result is awaited. Results that come sooner wait for the master's next turn: waking for
  // each one cost the busy slaves more than the wait (a tenth of the office's iterations).
  double quiet_seconds() const;
  static constexpr double kQueuedWorkSeconds = 1e-3;  // what a master short of a core may take to answer
  static constexpr std::size_t kLongestQueue = 4;
  // Kept rows (master/kept_rows.cpp).
  struct Placement {
    bool ready = true;
    int slave = -1;              // the slave that keeps most of what it reads, or -1: any
    std::int64_t waits_for = 0;  // not ready until this older entry leaves, or 0
    static Placement anywhere() { return {}; }
    static Placement on(int slave) { return {true, slave, 0}; }
    static Placement not_ready(std::int64_t sequence) { return {false, -1, sequence}; }
  };
  // Where the instance may run as far as kept rows go; rows kept away from that slave are
  // asked back. `guesses`: it would consume predictions (and so could be squashed).
  Placement kept_rows_placement(const Entry& entry, bool guesses);
  bool keeps_rows(int field) const;  // partitioned writes of the field stay on their slave
  bool any_kept(int field, ElementRange range) const;
  // The oldest entry older than `entry` that reads or writes `range` of `field` or, with
  // `branches`, that could squash it (a predicted branch); 0 if none.
  std::int64_t older_toucher(const Entry& entry, int field, ElementRange range, bool branches) const;
  // The oldest older instance whose partitioned write of `range` will leave rows kept; 0 if none.
  // Fetches the kept rows of `range` (of every row of `fields`): whether any had to be asked for.
  bool bring_home(int field, ElementRange range);
  bool bring_home(const std::vector<int>& fields);
  void bring_everything_home();  // when the program function returns: all but scratch fields
  void fetch_kept_rows(int field, ElementRange range);
  void receive_fetched(int slave, Buffer& body);
  // Whether the master's own code may read these fields now: committed, and none of their
  // rows kept by a slave (those are fetched; the step runs again when they are in).
  bool readable_here(const std::vector<int>& fields);
  void send_run(Entry& entry, int slave, Readiness readiness);
  // Tiny blocks at the head (master/head_runs.cpp): whether the entry runs on the master when
  // it reaches the head, and running it there, its writes committed as `version`.
  bool runs_here(const Entry& entry) const;
  void run_here(Entry& entry, std::int64_t version);
  static constexpr double kTinyBlockSeconds = 100e-6;  // under a round trip between processes
  // Kept partial sums (master/partials.cpp).
  // A committed chunk's partial, kept by `holder` (slave -1: by the master).
  void add_to_tree(const Entry& entry, int field, KeptPartial holder);
  void keep_partial_here(const Entry& entry, int field, Buffer bytes);
  void fold_and_commit(int field);
  void order_merges(int field, const std::vector<PartialMerge>& merges);
  // After a commit: the trees of a loop whose last chunk it was are finished and their sums
  // asked for.
  void finish_reductions_after(std::int64_t occurrence);
  void receive_sum(Buffer& body);
  bool awaiting_sum(int field) const;
  void drop_kept_partials(const Entry& entry);
  // A whole field as an update carries it, encoded once per change and shared by the messages
  // that carry it: the same geometry or shares go to every slave.
  std::shared_ptr<const Buffer> encoded_field(int field);

  bool commit_head();
  bool predictions_hold(const Entry& entry);
  void train_predictors(const Entry& entry);
  void apply_writes(Entry& entry, std::int64_t version);
  void apply_write(const Entry& entry, std::int64_t version, const FieldRecord<WriteKind>& write, Buffer& data);
  void squash_with_dependents(Entry& entry);
  void recover_from_branch(Entry& branch, bool outcome);
  void abandon(Entry& entry);  // a run thrown away: trace and count it
  void trace_run(const Entry& entry, const char* outcome, double end);

  ValuePredictor& predictor(int block, const Speculation& speculation);
  std::int64_t prediction_distance(const Entry& entry) const;
  void check_slaves();
  std::string describe_runs_of(int slave) const;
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
  struct EncodedField {
    std::uint64_t generation = 0;
    std::shared_ptr<const Buffer> bytes;  // null until first encoded
  };
  std::vector<EncodedField> encoded_;  // [field]
  // Per field that keeps rows (keeps_rows()), per element: the slave that keeps its committed
  // value, or -1 while the master's copy is the committed one.
  std::vector<PiecewiseVersions> row_keepers_;
  std::vector<PiecewiseVersions> rows_fetching_;  // 1 where a Fetch for the row is in flight
  int fetches_in_flight_ = 0;
  struct FieldReduction {
    ReductionTree tree;            // the partials of one loop, as they commit
    std::int64_t occurrence = 0;   // that loop
    // Finished: the subtrees' sums, folded here once all are in.
    std::vector<KeptPartial> parts;
    std::vector<Buffer> part_sums;
    int parts_missing = 0;
  };
  std::vector<FieldReduction> reductions_;  // [field]
  std::vector<int> open_reductions_;        // fields whose tree has partials
  // Where the tree's merges are done: on the slaves (many of them: the master's link and time
  // are the bottleneck) or on the master (a few: merges between busy slaves wait for them).
  bool partials_on_slaves_ = false;
  std::unique_ptr<void, void (*)(void*)> scratch_state_;  // the master's merges add in it
  KeptPartials partials_here_;
  int sums_awaited_ = 0;
  BranchTargetBuffer btb_;
  std::map<std::pair<int, int>, std::unique_ptr<ValuePredictor>> predictors_;  // (block, field)
  std::map<int, std::int64_t> last_trained_occurrence_;                        // block -> occurrence
  std::map<int, bool> forced_outcomes_;                                        // site -> outcome
  std::vector<std::vector<OutstandingRun>> outstanding_;                       // per slave
  // The master never spins (ranks outnumber the node's cores, or MSSP_WAIT says so), so it
  // answers only when it gets a core: short queues deepen, and idleness sleeps. Never so on
  // simulated MPI, where the master is a node of its own.
  const bool master_shares_a_core_;
  IdleWaiter waiter_;
  Stats stats_;

  PendingIssue pending_;
  std::int64_t next_occurrence_ = 1;
  std::int64_t next_run_ = 1;
  std::int64_t commit_version_ = 0;
  std::int64_t readiness_epoch_ = 0;  // bumped by what can make a waiting instance ready
  std::vector<std::vector<bool>> block_writes_field_;  // [block][field]
  std::vector<double> block_seconds_;  // [block]: its last committed instance's run time; -1: none yet
  std::vector<double> iteration_seconds_;  // [block]: the same per iteration, for sizer_
  // [block]: a parallel_for over rows that stay where they are written (not scratch ones):
  // its instances go to the slave owning their share of the loop (owner computes), so a
  // loop finds the rows the previous loop over the same range left on that slave.
  std::vector<bool> block_is_homed_;
  std::vector<bool> runs_chunks_;  // [block]: a parallel_for with chunk() whose instances may be runs of chunks
  std::vector<bool> read_whole_;  // [field]: some block reads it whole (keeps_rows())
  // [block]: its accesses as the program declares them, shared by the instances of blocks
  // whose offsets are all constants.
  std::vector<std::shared_ptr<const std::vector<Access>>> declared_accesses_;
  InstanceSizer sizer_;
  std::size_t next_slave_ = 0;  // round-robin start among equal candidates
  bool ended_ = false;
  bool step_blocked_ = false;  // a wait_for or branch was not ready: step again after a commit
  bool in_step_ = false;
  bool step_not_ready_ = false;
  bool step_entered_buffer_ = false;
  double last_fault_check_ = 0;
};

}  // namespace mssp
