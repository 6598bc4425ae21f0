// The engine's main loop, the step function's events, and fault checks.
#include "master/engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "master/recovery.h"
#include "versions/field_generation.h"
#include "wire/instance_access.h"
#include "wire/protocol.h"
#include "wire/simulated_mpi.h"  // kSimulatedMpi
#include "wire/wire_messages.h"

namespace mssp {
namespace {
constexpr double kFaultCheckSeconds = 0.1;
}  // namespace

// ---- Master: the events forward to the engine ---------------------------------------------

void Master::issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals, std::initializer_list<Halo> halos) {
  engine_.issue(block, lo, hi, std::move(locals), halos);
}

Halo Halo::covering(std::initializer_list<std::int64_t> offsets) {
  Halo halo;
  if (offsets.size() == 0) return halo;
  halo.first_offset = std::min(offsets);
  halo.last_offset = std::max(offsets);
  return halo;
}
bool Master::branch(int site, std::initializer_list<int> fields_read, Condition condition) {
  return engine_.branch(site, fields_read, condition);
}
bool Master::wait_for(std::initializer_list<int> fields) { return engine_.wait_for(fields); }
bool Master::swap(int first, int second) { return engine_.swap(first, second); }

// ---- the engine ---------------------------------------------------------------------------

MasterEngine::MasterEngine(MasterSession& session, void* state, const void* initial_frame, std::size_t frame_size,
                           const detail::StepFunction& step)
    : session_(session),
      program_(session.program),
      config_(session.config),
      state_(state),
      frame_(static_cast<const std::uint8_t*>(initial_frame),
             static_cast<const std::uint8_t*>(initial_frame) + frame_size),
      step_(step),
      master_(*this),
      rob_(session.config.rob_entries(session.slaves.size())),
      versions_(session.program.fields.size(), static_cast<int>(session.slaves.size())),
      encoded_(session.program, state),
      kept_rows_(session, state, versions_, rob_),
      broadcasts_(session.program.fields.size()),
      reductions_(session, state),
      btb_(session.program.branch_sites.size()),
      predictors_(session.program, session.config.context_order),
      block_seconds_(session.program.blocks.size(), -1.0),
      queues_(session, block_seconds_),
      waiter_(session.world.idle_policy),
      iteration_seconds_(session.program.blocks.size(), -1.0),
      block_printed_(session.program.blocks.size(), false),
      block_is_homed_(session.program.blocks.size(), false),
      runs_chunks_(session.program.blocks.size(), false),
      sizer_(static_cast<int>(session.slaves.size()), session.config.instance_iterations) {
  for (std::size_t b = 0; b < program_.blocks.size(); ++b) {
    const BlockInfo& block = program_.blocks[b];
    declared_accesses_.push_back(std::make_shared<const std::vector<Access>>(block.accesses));
    // Runs of chunks return a partial per chunk, added here in chunk order: only for sums that
    // are small as the run starts (k-means' per-cluster vectors are). Decided once per run of
    // the program function, so a vector that grows past the size later still comes back chunk
    // by chunk and adds in the same order for any number of slaves.
    runs_chunks_[b] = block.kind == BlockKind::ParallelFor && block.chunk > 0 &&
                      std::all_of(block.accesses.begin(), block.accesses.end(), [this](const Access& a) {
                        const FieldInfo& f = program_.fields[a.field];
                        if (a.mode != Mode::Reduce) return true;
                        Buffer encoded;
                        f.save(state_, encoded);
                        return encoded.size() < kTreePartialBytes;
                      });
    for (const Access& a : block.accesses) {
      if (block.kind == BlockKind::ParallelFor && a.extent == Extent::Partitioned &&
          program_.fields[a.field].residence != Residence::Slaves && kept_rows_.keeps_rows(a.field))
        block_is_homed_[b] = true;
    }
  }
}

Stats MasterEngine::run() {
  const double started = session_.now();
  // The master's own code may have changed any field since the last run: everything is new.
  std::vector<std::int64_t> sizes;
  for (std::size_t f = 0; f < program_.fields.size(); ++f) {
    sizes.push_back(program_.fields[f].size(state_));
    bump_field_generation(static_cast<int>(f));
  }
  versions_.reset(sizes, ++commit_version_);
  kept_rows_.reset(sizes);
  reductions_.reset();

  bool changed = true;  // dispatch decisions change only with messages, commits and issues
  for (;;) {
    const double now = session_.now();  // a busy master checks its slaves too
    if (now - last_fault_check_ > kFaultCheckSeconds) {
      last_fault_check_ = now;
      session_.restart_silence_after_pause(now);  // a stopped master heard nothing: that is no silence
      changed |= receive_messages();              // what is waiting speaks for its slave
      queues_.check_alive();
    }
    changed |= receive_messages();
    changed |= commit_head();
    if (changed) changed |= confirm_branches_early();
    changed |= feed_pending();
    if (changed) dispatch();
    if (can_step()) {
      try {
        call_step();
      } catch (const std::exception& e) {
        session_.fail(std::string("the program's step function failed: ") + e.what());
      }
      changed = true;
      continue;
    }
    if (ended_ && !pending_.active && rob_.empty() && !reductions_.awaiting_any()) {
      kept_rows_.bring_everything_home();  // the caller sees the sequential state
      // Every reply in too (a keeper's Forwarded comes after the run it sent rows for).
      const bool replied = std::all_of(session_.slaves.begin(), session_.slaves.end(),
                                       [](const SlaveProcess& slave) { return slave.replies_awaited == 0; });
      if (kept_rows_.fetches_in_flight() == 0 && queues_.all_answered() && replied) break;
    }
    if (changed) {
      waiter_.progressed();
      changed = false;
      continue;
    }
    session_.channel.progress();
    const double idle_from = session_.now_with_computation();
    if (queues_.master_shares_a_core()) waiter_.expect_quiet(quiet_seconds());
    session_.channel.idle(waiter_);
    stats_.master_idle_seconds += session_.now() - idle_from;
  }
  session_.channel.flush();
  stats_.wall_seconds = session_.now() - started;

  stats_.program_runs = 1;
  Stats& t = session_.totals;
  t.program_runs += 1;
  t.instances_issued += stats_.instances_issued;
  t.instances_committed += stats_.instances_committed;
  t.instances_squashed += stats_.instances_squashed;
  t.value_predictions += stats_.value_predictions;
  t.value_mispredictions += stats_.value_mispredictions;
  t.branch_predictions += stats_.branch_predictions;
  t.branch_mispredictions += stats_.branch_mispredictions;
  t.bytes_sent += stats_.bytes_sent;
  t.bytes_received += stats_.bytes_received;
  t.rows_between_slaves += stats_.rows_between_slaves;
  t.fields_relayed += stats_.fields_relayed;
  t.master_idle_seconds += stats_.master_idle_seconds;
  t.wall_seconds += stats_.wall_seconds;  // MSSP_STATS: written when the master ends (shutdown)
  return stats_;
}

// ---- the step function and its events -----------------------------------------------------

bool MasterEngine::can_step() const { return !ended_ && !pending_.active && !rob_.full() && !step_blocked_; }

double MasterEngine::quiet_seconds() const {
  // Something other than a result is awaited: it may come any time.
  if (kept_rows_.fetches_in_flight() != 0 || reductions_.awaiting_any()) return 0;
  return queues_.quiet_seconds();
}

void MasterEngine::call_step() {
  step_start_frame_ = frame_;
  call_ = {true, false, false};
  const bool more = step_(master_, state_, frame_.data());
  call_.active = false;
  if (call_.not_ready) {
    frame_ = step_start_frame_;  // the state runs again from its start once a commit happened
    step_blocked_ = true;
  } else if (!more) {
    ended_ = true;  // perhaps on a predicted path: a branch recovery resumes stepping
  }
}

void MasterEngine::begin_event(bool enters_buffer) {
  if (!call_.active) throw std::logic_error("mssp: a Master event was raised outside the step function");
  if (call_.entered_buffer && enters_buffer)
    throw std::logic_error("mssp: the step function raised two issue/branch events in one call");
  if (enters_buffer) call_.entered_buffer = true;
}

bool MasterEngine::fields_committed(const std::vector<int>& fields) const {
  for (int f : fields) {
    field_at(program_, f);  // checks the id
    if (reductions_.awaiting_sum(f)) return false;
  }
  for (auto it = rob_.begin(); it != rob_.end(); ++it) {
    if (it->kind != EntryKind::Instance) continue;
    for (const Access& a : program_.blocks[it->block].accesses)
      if (writes(a) && std::find(fields.begin(), fields.end(), a.field) != fields.end()) return false;
  }
  return true;
}

bool MasterEngine::readable_here(const std::vector<int>& fields) {
  return fields_committed(fields) && !kept_rows_.bring_home(fields);
}

void MasterEngine::issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals,
                         std::initializer_list<Halo> halos) {
  if (call_.not_ready) return;  // this step call is being undone
  begin_event(true);
  const BlockInfo& info = block_at(program_, block);
  if (info.kind == BlockKind::ParallelFor && info.chunk < 0)
    throw std::logic_error("mssp: parallel_for '" + std::string(info.name) + "' has chunk " +
                           std::to_string(info.chunk) + "; it must be at least 1, or 0 for sized instances");
  pending_.accesses = accesses_with_halos(block, halos);
  pending_.active = lo < hi;
  pending_.block = block;
  pending_.next = lo;
  pending_.hi = hi;
  pending_.chunk = info.kind == BlockKind::ParallelFor ? info.chunk : hi - lo;
  pending_.loop = pending_.chunk == kAutoChunk ? InstanceSizer::cut(lo, hi)
                  : runs_chunks_[block]     ? LoopCut{lo, hi, 0, pending_.chunk}
                                            : LoopCut{lo, hi, 0, 0};
  pending_.occurrence = next_occurrence_++;
  pending_.locals = std::move(locals);
}

bool MasterEngine::branch(int site, std::initializer_list<int> fields, Condition condition) {
  if (call_.not_ready) return false;
  const std::vector<int> fields_read(fields);
  if (site < 0 || site >= static_cast<int>(program_.branch_sites.size()))
    throw std::logic_error("mssp: branch site " + std::to_string(site) + " is not in the program's tables");
  const auto forced = forced_outcomes_.find(site);
  if (forced != forced_outcomes_.end()) {
    const bool outcome = forced->second;  // resolved by the misprediction we restarted from
    forced_outcomes_.erase(forced);
    return outcome;
  }
  if (readable_here(fields_read)) {
    const bool outcome = condition(state_, frame_.data());
    btb_.update(site, outcome);
    return outcome;
  }
  if (!config_.speculation) {
    call_.not_ready = true;
    return false;
  }
  begin_event(true);
  Entry entry;
  entry.kind = EntryKind::Branch;
  entry.site = site;
  entry.condition = condition;
  entry.fields_read = fields_read;
  entry.predicted_outcome = btb_.predict(site);
  entry.restart_frame = step_start_frame_;
  entry.condition_frame = frame_;
  ++stats_.branch_predictions;
  return rob_.push(std::move(entry)).predicted_outcome;
}

bool MasterEngine::wait_for(std::initializer_list<int> field_list) {
  if (call_.not_ready) return false;
  const std::vector<int> fields(field_list);
  if (!call_.active) throw std::logic_error("mssp: wait_for outside the step function");
  if (readable_here(fields)) return true;
  if (call_.entered_buffer)
    throw std::logic_error("mssp: the step function waited for fields after an issue/branch in the same call");
  call_.not_ready = true;
  return false;
}

bool MasterEngine::swap(int first, int second) {
  if (call_.not_ready) return false;
  if (!call_.active) throw std::logic_error("mssp: swap outside the step function");
  const FieldInfo& a = field_at(program_, first);
  const FieldInfo& b = field_at(program_, second);
  // Listed in Program::swapped_fields, two fields of one residence keep rows alike
  // (fields_read_whole), so renaming them never mixes rows kept on slaves with the master's.
  if (first == second || a.shape == FieldShape::Whole || !a.swap_values || a.swap_values != b.swap_values ||
      a.residence != b.residence || kept_rows_.keeps_rows(first) != kept_rows_.keeps_rows(second))
    throw std::logic_error(std::string("mssp: swap of fields '") + a.name + "' and '" + b.name +
                           "': only two distinct vector fields of one type and residence, listed in the tables' "
                           "swapped_fields, are swapped by renaming");
  // Nothing sent before may still name them by their old names: every older instance has
  // committed (so no guess or branch can undo the swap either), every run, squashed ones too,
  // has answered (the slaves handle the order at once), and no fetch or sum is on its way.
  const bool quiet = rob_.empty() && !pending_.active && queues_.all_answered() && !reductions_.awaiting_any() &&
                     !reductions_.any_open() && kept_rows_.fetches_in_flight() == 0;
  if (!quiet) {
    if (call_.entered_buffer)
      throw std::logic_error("mssp: the step function swapped fields after an issue/branch in the same call");
    call_.not_ready = true;
    return false;
  }
  a.swap_values(a.address(state_), b.address(state_));
  versions_.swap(first, second);
  kept_rows_.swap(first, second);
  bump_field_generation(first);
  bump_field_generation(second);
  for (const SlaveProcess& slave : session_.slaves) {
    Buffer order;
    put_message(order, SwapOrder{first, second});
    stats_.bytes_sent += static_cast<std::int64_t>(order.size());
    // Not worth a wake-up of its own: the slave needs it only before its next order.
    session_.channel.send(slave.rank, kSwap, std::move(order), /*wake=*/false);
  }
  return true;
}

std::shared_ptr<const std::vector<Access>> MasterEngine::accesses_with_halos(int block,
                                                                          std::initializer_list<Halo> halos) const {
  const BlockInfo& info = program_.blocks[block];
  const auto needed = std::count_if(info.accesses.begin(), info.accesses.end(),
                                    [](const Access& a) { return a.offsets_at_issue; });
  if (needed != static_cast<std::ptrdiff_t>(halos.size()))
    throw std::logic_error("mssp: block '" + std::string(info.name) + "' was issued with " +
                           std::to_string(halos.size()) + " halos; its loop-invariant offsets need " +
                           std::to_string(needed));
  if (needed == 0) return declared_accesses_[block];
  auto resolved = std::make_shared<std::vector<Access>>(info.accesses);
  const Halo* halo = halos.begin();
  for (Access& a : *resolved) {
    if (!a.offsets_at_issue) continue;
    set_halo(a, *halo);
    ++halo;
  }
  return resolved;
}

bool MasterEngine::feed_pending() {
  bool fed = false;
  while (pending_.active && !rob_.full()) {
    Entry entry;
    entry.block = pending_.block;
    entry.lo = pending_.next;
    entry.hi = pending_.chunk == kAutoChunk || pending_.loop.chunk > 0
                   ? sizer_.instance_end(pending_.loop, pending_.next, iteration_seconds_[pending_.block])
                   : std::min(pending_.hi, pending_.next + pending_.chunk);
    entry.leaf = pending_.loop.leaf;
    entry.chunk = pending_.loop.chunk;
    if (block_is_homed_[pending_.block]) entry.home = sizer_.home(pending_.loop, entry.lo);
    entry.locals = pending_.locals;
    entry.accesses = pending_.accesses;
    entry.occurrence = pending_.occurrence;
    entry.issued_at = session_.now();
    pending_.next = entry.hi;
    rob_.push(std::move(entry));
    pending_.active = pending_.next < pending_.hi;
    fed = true;
  }
  return fed;
}

namespace detail {
Stats run_program(void* state, const void* initial_frame, std::size_t frame_size, const StepFunction& step) {
  MasterSession* session = MasterSession::current();
  if (!session)
    throw std::logic_error("mssp::run_program before mssp::start_master or mssp::start_combined");
  if (session->is_shut_down())
    throw std::logic_error("mssp::run_program called again on simulated MPI, where the first run ends the slaves");
  Recovery recovery(*session, state);
  Stats stats;
  for (;;) {
    recovery.run_starts();
    MasterEngine engine(*session, state, initial_frame, frame_size, step);
    try {
      stats = engine.run();
      break;
    } catch (const SlaveLost& lost) {
      recovery.recover(lost);  // or the job ends
    }
  }
  recovery.account(stats);
  // SMPI runs the ranks' mains as actors and atexit() only after the simulation: the slaves
  // must be released (and MPI finalized) while the master's actor still runs.
  if constexpr (kSimulatedMpi) session->shutdown();
  return stats;
}
}  // namespace detail

}  // namespace mssp
