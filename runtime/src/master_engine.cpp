#include "master_engine.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "field_generation.h"
#include "protocol.h"
#include "scalar_value.h"
#include "stats_file.h"

namespace mssp {
namespace {
constexpr double kFaultCheckSeconds = 0.1;

bool overlaps(ElementRange a, ElementRange b) {
  return a.first < a.second && b.first < b.second && a.first < b.second && b.first < a.second;
}
bool writes(const Access& a) { return a.mode != Mode::Read; }

std::string range_text(const BlockInfo& block, std::int64_t lo, std::int64_t hi) {
  return "block '" + std::string(block.name) + "' [" + std::to_string(lo) + ", " + std::to_string(hi) + ") at " +
         block.source_location;
}
}  // namespace

// ---- Master: the events forward to the engine ---------------------------------------------

void Master::issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals) {
  engine_.issue(block, lo, hi, std::move(locals));
}
bool Master::branch(int site, std::initializer_list<int> fields_read, Condition condition) {
  return engine_.branch(site, fields_read, condition);
}
bool Master::wait_for(std::initializer_list<int> fields) { return engine_.wait_for(fields); }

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
      rob_(session.config.rob_size),
      versions_(session.program.fields.size(), static_cast<int>(session.slaves.size())),
      btb_(session.program.branch_sites.size()),
      outstanding_(session.slaves.size()),
      waiter_(session.world.idle_policy) {}

Stats MasterEngine::run() {
  const double started = session_.now();
  // The master's own code may have changed any field since the last run: everything is new.
  std::vector<std::int64_t> sizes;
  for (std::size_t f = 0; f < program_.fields.size(); ++f) {
    sizes.push_back(program_.fields[f].size(state_));
    bump_field_generation(static_cast<int>(f));
  }
  versions_.reset(sizes, ++commit_version_);

  bool changed = true;  // dispatch decisions change only with messages, commits and issues
  for (;;) {
    const double now = session_.now();  // a busy master checks its slaves too
    if (now - last_fault_check_ > kFaultCheckSeconds) {
      last_fault_check_ = now;
      check_slaves();
    }
    changed |= receive_messages();
    changed |= commit_head();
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
    if (ended_ && !pending_.active && rob_.empty()) break;
    if (changed) {
      waiter_.progressed();
      changed = false;
      continue;
    }
    session_.channel.progress();
    const double idle_from = session_.now();
    waiter_.pause();
    stats_.master_idle_seconds += session_.now() - idle_from;
  }
  session_.channel.flush();
  stats_.wall_seconds = session_.now() - started;

  Stats& t = session_.totals;
  t.instances_issued += stats_.instances_issued;
  t.instances_committed += stats_.instances_committed;
  t.instances_squashed += stats_.instances_squashed;
  t.value_predictions += stats_.value_predictions;
  t.value_mispredictions += stats_.value_mispredictions;
  t.branch_predictions += stats_.branch_predictions;
  t.branch_mispredictions += stats_.branch_mispredictions;
  t.bytes_sent += stats_.bytes_sent;
  t.bytes_received += stats_.bytes_received;
  t.master_idle_seconds += stats_.master_idle_seconds;
  t.wall_seconds += stats_.wall_seconds;
  if (!config_.stats_path.empty()) {
    try {
      write_stats(config_.stats_path, t, static_cast<int>(session_.slaves.size()), config_.speculation);
    } catch (const std::exception& e) {
      session_.fail(e.what());
    }
  }
  return stats_;
}

// ---- the step function and its events -----------------------------------------------------

bool MasterEngine::can_step() const { return !ended_ && !pending_.active && !rob_.full() && !step_blocked_; }

void MasterEngine::call_step() {
  step_start_frame_ = frame_;
  in_step_ = true;
  step_not_ready_ = false;
  step_entered_buffer_ = false;
  const bool more = step_(master_, state_, frame_.data());
  in_step_ = false;
  if (step_not_ready_) {
    frame_ = step_start_frame_;  // the state runs again from its start once a commit happened
    step_blocked_ = true;
  } else if (!more) {
    ended_ = true;  // perhaps on a predicted path: a branch recovery resumes stepping
  }
}

void MasterEngine::begin_event(bool enters_buffer) {
  if (!in_step_) throw std::logic_error("mssp: a Master event was raised outside the step function");
  if (step_entered_buffer_ && enters_buffer)
    throw std::logic_error("mssp: the step function raised two issue/branch events in one call");
  if (enters_buffer) step_entered_buffer_ = true;
}

bool MasterEngine::fields_committed(std::initializer_list<int> fields) const {
  for (int f : fields) field_at(program_, f);  // checks the id
  for (auto it = rob_.begin(); it != rob_.end(); ++it) {
    if (it->kind != EntryKind::Instance) continue;
    for (const Access& a : program_.blocks[it->block].accesses)
      if (writes(a) && std::find(fields.begin(), fields.end(), a.field) != fields.end()) return false;
  }
  return true;
}

void MasterEngine::issue(int block, std::int64_t lo, std::int64_t hi, Buffer locals) {
  if (step_not_ready_) return;  // this step call is being undone
  begin_event(true);
  const BlockInfo& info = block_at(program_, block);
  if (info.kind == BlockKind::ParallelFor && info.chunk < 1)
    throw std::logic_error("mssp: parallel_for '" + std::string(info.name) + "' has chunk " +
                           std::to_string(info.chunk) + "; it must be at least 1");
  pending_.active = lo < hi;
  pending_.block = block;
  pending_.next = lo;
  pending_.hi = hi;
  pending_.chunk = info.kind == BlockKind::ParallelFor ? info.chunk : hi - lo;
  pending_.occurrence = next_occurrence_++;
  pending_.locals = std::move(locals);
}

bool MasterEngine::branch(int site, std::initializer_list<int> fields_read, Condition condition) {
  if (step_not_ready_) return false;
  if (site < 0 || site >= static_cast<int>(program_.branch_sites.size()))
    throw std::logic_error("mssp: branch site " + std::to_string(site) + " is not in the program's tables");
  const auto forced = forced_outcomes_.find(site);
  if (forced != forced_outcomes_.end()) {
    const bool outcome = forced->second;  // resolved by the misprediction we restarted from
    forced_outcomes_.erase(forced);
    return outcome;
  }
  if (fields_committed(fields_read)) {
    const bool outcome = condition(state_, frame_.data());
    btb_.update(site, outcome);
    return outcome;
  }
  if (!config_.speculation) {
    step_not_ready_ = true;
    return false;
  }
  begin_event(true);
  Entry entry;
  entry.kind = EntryKind::Branch;
  entry.site = site;
  entry.condition = condition;
  entry.predicted_outcome = btb_.predict(site);
  entry.restart_frame = step_start_frame_;
  entry.condition_frame = frame_;
  ++stats_.branch_predictions;
  return rob_.push(std::move(entry)).predicted_outcome;
}

bool MasterEngine::wait_for(std::initializer_list<int> fields) {
  if (step_not_ready_) return false;
  if (!in_step_) throw std::logic_error("mssp: wait_for outside the step function");
  if (fields_committed(fields)) return true;
  if (step_entered_buffer_)
    throw std::logic_error("mssp: the step function waited for fields after an issue/branch in the same call");
  step_not_ready_ = true;
  return false;
}

bool MasterEngine::feed_pending() {
  bool fed = false;
  while (pending_.active && !rob_.full()) {
    Entry entry;
    entry.block = pending_.block;
    entry.lo = pending_.next;
    entry.hi = std::min(pending_.hi, pending_.next + pending_.chunk);
    entry.locals = pending_.locals;
    entry.occurrence = pending_.occurrence;
    entry.issued_at = session_.now();
    rob_.push(std::move(entry));
    pending_.next = std::min(pending_.hi, pending_.next + pending_.chunk);
    pending_.active = pending_.next < pending_.hi;
    fed = true;
  }
  return fed;
}

// ---- dispatch -----------------------------------------------------------------------------

bool MasterEngine::older_writer_overlaps(const Entry& entry, int field, ElementRange range) const {
  const std::int64_t size = versions_.size(field);
  for (auto it = rob_.begin(); it != rob_.end(); ++it) {
    if (it->sequence >= entry.sequence) break;
    if (it->kind != EntryKind::Instance) continue;
    for (const Access& a : program_.blocks[it->block].accesses) {
      if (!writes(a) || a.field != field) continue;
      // A whole write may give a vector field another length (an empty field filled by a
      // block reads as the empty range [0, 0) until it commits): it conflicts with any read.
      const bool whole = a.extent == Extent::Whole || a.mode == Mode::Reduce;
      if (whole || overlaps(access_range(a, it->lo, it->hi, size), range)) return true;
    }
  }
  return false;
}

std::int64_t MasterEngine::prediction_distance(const Entry& entry) const {
  // Older occurrences of the same block still uncommitted: their inputs come first.
  std::int64_t distance = 1, last_occurrence = -1;
  for (auto it = rob_.begin(); it != rob_.end(); ++it) {
    if (it->sequence >= entry.sequence) break;
    if (it->kind == EntryKind::Instance && it->block == entry.block && it->occurrence != entry.occurrence &&
        it->occurrence != last_occurrence) {
      ++distance;
      last_occurrence = it->occurrence;
    }
  }
  return distance;
}

ValuePredictor& MasterEngine::predictor(int block, const Speculation& speculation) {
  auto& slot = predictors_[{block, speculation.field}];
  if (!slot)
    slot = make_predictor(speculation.predictor, field_at(program_, speculation.field).scalar, config_.context_order);
  return *slot;
}

MasterEngine::Readiness MasterEngine::readiness(const Entry& entry) {
  const BlockInfo& block = program_.blocks[entry.block];
  if (block.kind == BlockKind::SequentialFor) {
    for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it)
      if (it->kind == EntryKind::Instance && it->block == entry.block) return {false, {}};
  }
  // First every input produced in flight must be predictable; only then are guesses made.
  std::vector<const Speculation*> to_predict;
  for (const Access& a : block.accesses) {
    if (a.mode != Mode::Read) continue;
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    if (!older_writer_overlaps(entry, a.field, range)) continue;
    const auto speculation = std::find_if(block.speculate.begin(), block.speculate.end(),
                                          [&a](const Speculation& s) { return s.field == a.field; });
    if (!config_.speculation || speculation == block.speculate.end() ||
        program_.fields[a.field].scalar == ScalarKind::None)
      return {false, {}};
    if (!config_.predict_always && !predictor(entry.block, *speculation).confident()) return {false, {}};
    to_predict.push_back(&*speculation);
  }
  Readiness r;
  const std::int64_t distance = to_predict.empty() ? 0 : prediction_distance(entry);
  for (const Speculation* speculation : to_predict) {
    const auto guess = predictor(entry.block, *speculation).predict_ahead(distance);
    if (!guess) return {false, {}};
    r.predictions.push_back({speculation->field, scalar_to_bytes(program_.fields[speculation->field], *guess)});
  }
  return r;
}

int MasterEngine::choose_slave(const Entry& entry, const Readiness& readiness) {
  const BlockInfo& block = program_.blocks[entry.block];
  const std::size_t n = session_.slaves.size();
  const auto free_slaves = std::count_if(outstanding_.begin(), outstanding_.end(), [this](const auto& runs) {
    return runs.size() < static_cast<std::size_t>(config_.slave_queue);
  });
  int best = -1;
  std::int64_t best_cost = 0;
  std::size_t best_load = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int s = static_cast<int>((next_slave_ + k) % n);
    const std::size_t load = outstanding_[s].size();
    if (load >= static_cast<std::size_t>(config_.slave_queue)) continue;
    if (best < 0 && free_slaves == 1) {  // no choice to make: spare the affinity scan
      best = s;
      break;
    }
    // Affinity: the slave already holding the most of what the instance reads costs least.
    std::int64_t cost = 0;
    for (const Access& a : block.accesses) {
      if (a.mode != Mode::Read) continue;
      const bool predicted = std::any_of(readiness.predictions.begin(), readiness.predictions.end(),
                                         [&a](const ConsumedPrediction& p) { return p.field == a.field; });
      if (!predicted)
        cost += versions_.stale_count(s, a.field, access_range(a, entry.lo, entry.hi, versions_.size(a.field)));
    }
    if (best < 0 || cost < best_cost || (cost == best_cost && load < best_load)) {
      best = s;
      best_cost = cost;
      best_load = load;
    }
  }
  if (best >= 0) next_slave_ = (best + 1) % n;
  return best;
}

bool MasterEngine::slave_free() const {
  return std::any_of(outstanding_.begin(), outstanding_.end(), [this](const std::vector<OutstandingRun>& runs) {
    return runs.size() < static_cast<std::size_t>(config_.slave_queue);
  });
}

bool MasterEngine::dispatch() {
  bool sent = false;
  for (Entry& entry : rob_) {
    if (!slave_free()) break;
    if (entry.kind != EntryKind::Instance || entry.status != InstanceStatus::Waiting) continue;
    Readiness r = readiness(entry);
    if (!r.ready) continue;
    const int slave = choose_slave(entry, r);
    if (slave < 0) break;  // every slave is full
    send_run(entry, slave, std::move(r));
    sent = true;
  }
  return sent;
}

void MasterEngine::send_run(Entry& entry, int slave, Readiness readiness) {
  const BlockInfo& block = program_.blocks[entry.block];
  const std::int64_t run = next_run_++;
  Buffer updates;
  std::uint32_t count = 0;
  auto add_update = [&](int field, UpdateKind kind, std::int64_t a, std::int64_t b) {
    updates.put<std::int32_t>(field);
    updates.put(kind);
    updates.put(a);
    updates.put(b);
    ++count;
  };
  // Vector fields first get their length, so ranges and partitioned writes land in place.
  std::vector<int> sized;
  for (const Access& a : block.accesses) {
    const FieldInfo& f = program_.fields[a.field];
    if (f.shape == FieldShape::Whole || std::find(sized.begin(), sized.end(), a.field) != sized.end()) continue;
    sized.push_back(a.field);
    add_update(a.field, UpdateKind::Resize, versions_.size(a.field), 0);
  }
  for (const Access& a : block.accesses) {
    if (a.mode != Mode::Read) continue;
    const FieldInfo& f = program_.fields[a.field];
    const auto predicted = std::find_if(readiness.predictions.begin(), readiness.predictions.end(),
                                        [&a](const ConsumedPrediction& p) { return p.field == a.field; });
    if (predicted != readiness.predictions.end()) {
      add_update(a.field, UpdateKind::Whole, 0, 1);
      put_bytes(updates, Buffer(predicted->bytes));
      versions_.mark_rewriting(slave, a.field, {0, 1}, run);  // the slave's copy is a guess now
      continue;
    }
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    const std::vector<ElementRange> to_send =
        config_.version_cache ? versions_.stale(slave, a.field, range) : std::vector<ElementRange>{range};
    for (const ElementRange& stale : to_send) {
      if (stale.first >= stale.second) continue;
      Buffer data;
      if (f.shape == FieldShape::Whole) {
        add_update(a.field, UpdateKind::Whole, 0, 1);
        f.save(state_, data);
      } else {
        add_update(a.field, UpdateKind::Range, stale.first, stale.second);
        f.save_range(state_, stale.first, stale.second, data);
      }
      put_bytes(updates, data);
      versions_.mark_sent(slave, a.field, stale);
    }
  }
  for (const Access& a : block.accesses)
    if (writes(a))
      versions_.mark_rewriting(slave, a.field, access_range(a, entry.lo, entry.hi, versions_.size(a.field)), run);

  Buffer message;
  message.put(run);
  message.put<std::int32_t>(entry.block);
  message.put(entry.lo);
  message.put(entry.hi);
  put_bytes(message, entry.locals);
  message.put(count);
  message.write(updates.data(), updates.size());

  entry.status = InstanceStatus::Running;
  entry.slave = slave;
  entry.run = run;
  entry.predictions = std::move(readiness.predictions);
  entry.sent_at = session_.now();
  entry.bytes_sent = static_cast<std::int64_t>(message.size());
  ++stats_.instances_issued;
  stats_.bytes_sent += entry.bytes_sent;
  stats_.value_predictions += static_cast<std::int64_t>(entry.predictions.size());
  if (outstanding_[slave].empty()) session_.slaves[slave].last_heard = entry.sent_at;  // silence counts from now
  outstanding_[slave].push_back({run, entry.block, entry.lo, entry.hi});
  session_.channel.send(session_.slaves[slave].rank, kRun, std::move(message));
}

// ---- results ------------------------------------------------------------------------------

bool MasterEngine::receive_messages() {
  bool received = false;
  while (auto message = session_.channel.try_receive()) {
    received = true;
    try {
      handle_message(*message);
    } catch (const ProtocolError& e) {
      session_.fail("bad message from rank " + std::to_string(message->source) + ": " + e.what());
    }
  }
  return received;
}

void MasterEngine::handle_message(Message& message) {
  const int slave = session_.slave_index(message.source);
  session_.slaves[slave].last_heard = session_.now();
  if (message.tag == kHeartbeat) return;
  if (message.tag != kResult && message.tag != kFailure)
    throw ProtocolError("unexpected message tag " + std::to_string(message.tag));
  const auto run = message.body.get<std::int64_t>();
  auto& runs = outstanding_[slave];
  const auto it = std::find_if(runs.begin(), runs.end(), [run](const OutstandingRun& r) { return r.run == run; });
  if (it == runs.end()) throw ProtocolError("result for run " + std::to_string(run) + ", which it was not running");
  const OutstandingRun finished = *it;
  runs.erase(it);
  if (message.tag == kFailure)
    session_.fail("slave rank " + std::to_string(message.source) + " failed in " +
                  range_text(program_.blocks[finished.block], finished.lo, finished.hi) + ": " +
                  get_string(message.body));
  for (Entry& entry : rob_) {
    if (entry.kind != EntryKind::Instance || entry.run != run || entry.status != InstanceStatus::Running) continue;
    entry.slave_seconds = message.body.get<double>();
    entry.result = std::move(message.body);  // read on from its cursor at commit
    entry.status = InstanceStatus::Done;
    entry.done_at = session_.now();
    stats_.bytes_received += static_cast<std::int64_t>(entry.result.size());
    return;
  }
  stats_.bytes_received += static_cast<std::int64_t>(message.body.size());  // a squashed run's result
}

// ---- commit -------------------------------------------------------------------------------

std::vector<std::uint8_t> MasterEngine::field_bytes(int field) const {
  Buffer b;
  program_.fields[field].save(state_, b);
  return b.bytes();
}

bool MasterEngine::predictions_hold(const Entry& entry) {
  bool hold = true;
  for (const ConsumedPrediction& p : entry.predictions) {
    if (field_bytes(p.field) == p.bytes) continue;
    ++stats_.value_mispredictions;
    if (!config_.trace_path.empty())
      session_.trace.mark(std::string("value misprediction: ") + program_.fields[p.field].name + " for " +
                              range_text(program_.blocks[entry.block], entry.lo, entry.hi),
                          session_.now());
    hold = false;
  }
  return hold;
}

void MasterEngine::train_predictors(const Entry& entry) {
  // Chunks of one parallel_for read the same inputs: the predictor sees each occurrence once.
  auto& last = last_trained_occurrence_[entry.block];
  if (last == entry.occurrence) return;
  last = entry.occurrence;
  for (const Speculation& s : program_.blocks[entry.block].speculate) {
    const FieldInfo& f = field_at(program_, s.field);
    if (f.scalar == ScalarKind::None) continue;
    predictor(entry.block, s).train(scalar_from_bytes(f, field_bytes(s.field)));
  }
}

void MasterEngine::apply_writes(Entry& entry, std::int64_t version) {
  const BlockInfo& block = program_.blocks[entry.block];
  Buffer& result = entry.result;
  const auto count = result.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto id = result.get<std::int32_t>();
    const FieldInfo& f = field_at(program_, id);
    const auto kind = result.get<WriteKind>();
    const auto lo = result.get<std::int64_t>();
    const auto hi = result.get<std::int64_t>();
    Buffer data = get_bytes(result);
    const bool declared = std::any_of(block.accesses.begin(), block.accesses.end(),
                                      [id](const Access& a) { return a.field == id && writes(a); });
    if (!declared) throw ProtocolError(std::string("write to field '") + f.name + "', which the block does not write");
    switch (kind) {
      case WriteKind::Whole:
        f.load(state_, data);
        versions_.resize(id, f.size(state_), version);
        versions_.commit(id, {0, f.size(state_)}, version, entry.slave, entry.run);
        break;
      case WriteKind::Range:
        if (lo < 0 || lo > hi || hi > f.size(state_))
          throw ProtocolError(std::string("write to elements [") + std::to_string(lo) + ", " + std::to_string(hi) +
                              ") of field '" + f.name + "', which has " + std::to_string(f.size(state_)));
        f.load_range(state_, lo, hi, data);
        versions_.commit(id, {lo, hi}, version, entry.slave, entry.run);
        break;
      case WriteKind::Partial:
        if (!f.add) throw ProtocolError(std::string("reduce partial for field '") + f.name + "', which is not reducible");
        f.add(state_, data);
        versions_.commit(id, {0, f.size(state_)}, version, -1, entry.run);  // the slave holds a partial
        break;
      default:
        throw ProtocolError("unknown write kind " + std::to_string(static_cast<int>(kind)));
    }
    if (data.remaining() != 0)
      throw ProtocolError(std::string("write to field '") + f.name + "' has " + std::to_string(data.remaining()) +
                          " bytes too many");
    bump_field_generation(id);
  }
  if (result.remaining() != 0) throw ProtocolError("result has trailing bytes");
}

bool MasterEngine::commit_head() {
  bool progressed = false;
  while (!rob_.empty()) {
    Entry& head = rob_.head();
    if (head.kind == EntryKind::Branch) {
      const bool outcome = head.condition(state_, head.condition_frame.data());
      btb_.update(head.site, outcome);
      if (outcome != head.predicted_outcome) {
        recover_from_branch(head, outcome);
        return true;
      }
      rob_.pop_head();
      progressed = true;
      continue;
    }
    if (head.status != InstanceStatus::Done) break;
    if (!predictions_hold(head)) {
      squash_with_dependents(head);  // it is the oldest: it goes again with committed inputs
      return true;
    }
    train_predictors(head);
    try {
      apply_writes(head, ++commit_version_);
    } catch (const ProtocolError& e) {
      session_.fail("bad result from slave rank " + std::to_string(session_.slaves[head.slave].rank) + " for " +
                    range_text(program_.blocks[head.block], head.lo, head.hi) + ": " + e.what());
    }
    trace_run(head, "committed", head.done_at);
    ++stats_.instances_committed;
    rob_.pop_head();
    step_blocked_ = false;
    progressed = true;
  }
  return progressed;
}

void MasterEngine::trace_run(const Entry& entry, const char* outcome, double end) {
  if (config_.trace_path.empty()) return;
  const BlockInfo& block = program_.blocks[entry.block];
  session_.trace.add({std::string(block.name) + " [" + std::to_string(entry.lo) + "," + std::to_string(entry.hi) + ")",
                      session_.slaves[entry.slave].rank, entry.sent_at, end, entry.issued_at, session_.now(), outcome,
                      !entry.predictions.empty(), entry.sequence, entry.bytes_sent,
                      static_cast<std::int64_t>(entry.result.size()), entry.slave_seconds});
}

void MasterEngine::abandon(Entry& entry) {
  if (entry.kind != EntryKind::Instance || entry.status == InstanceStatus::Waiting) return;
  trace_run(entry, "squashed", entry.status == InstanceStatus::Done ? entry.done_at : session_.now());
  ++stats_.instances_squashed;
  entry.status = InstanceStatus::Waiting;
  entry.predictions.clear();
  entry.result = Buffer();
}

void MasterEngine::squash_with_dependents(Entry& entry) {
  // Fields the squashed runs write; a younger run that guessed one of them guessed from them.
  std::vector<int> tainted;
  auto taint = [&](const Entry& e) {
    for (const Access& a : program_.blocks[e.block].accesses)
      if (writes(a)) tainted.push_back(a.field);
  };
  taint(entry);
  abandon(entry);
  for (Entry& younger : rob_) {
    if (younger.sequence <= entry.sequence || younger.kind != EntryKind::Instance ||
        younger.status == InstanceStatus::Waiting)
      continue;
    const bool guessed_from_squashed =
        std::any_of(younger.predictions.begin(), younger.predictions.end(), [&](const ConsumedPrediction& p) {
          return std::find(tainted.begin(), tainted.end(), p.field) != tainted.end();
        });
    if (!guessed_from_squashed) continue;
    taint(younger);
    abandon(younger);
  }
}

void MasterEngine::recover_from_branch(Entry& branch, bool outcome) {
  ++stats_.branch_mispredictions;
  if (!config_.trace_path.empty())
    session_.trace.mark(std::string("branch misprediction at ") + program_.branch_sites[branch.site] +
                            (outcome ? ": taken" : ": not taken"),
                        session_.now());
  std::vector<Entry> dropped = rob_.drop_younger_than(branch.sequence);
  for (Entry& e : dropped) abandon(e);
  frame_ = branch.restart_frame;
  forced_outcomes_[branch.site] = outcome;
  rob_.pop_head();
  pending_.active = false;
  ended_ = false;
  step_blocked_ = false;
}

// ---- faults -------------------------------------------------------------------------------

std::string MasterEngine::describe_runs_of(int slave) const {
  if (outstanding_[slave].empty()) return "while idle";
  const OutstandingRun& r = outstanding_[slave].front();
  return "while running " + range_text(program_.blocks[r.block], r.lo, r.hi);
}

void MasterEngine::check_slaves() {
  const double now = session_.now();
  for (std::size_t s = 0; s < session_.slaves.size(); ++s) {
    const SlaveProcess& slave = session_.slaves[s];
    if (!session_.slave_alive(slave))
      session_.fail("slave rank " + std::to_string(slave.rank) + " (pid " + std::to_string(slave.pid) + " on " +
                    slave.host + ") died " + describe_runs_of(static_cast<int>(s)));
    if (!outstanding_[s].empty() && now - slave.last_heard > config_.slave_timeout)
      session_.fail("slave rank " + std::to_string(slave.rank) + " (pid " + std::to_string(slave.pid) + " on " +
                    slave.host + ") stopped answering for " + std::to_string(now - slave.last_heard) + " s " +
                    describe_runs_of(static_cast<int>(s)));
  }
}

namespace detail {
Stats run_program(void* state, const void* initial_frame, std::size_t frame_size, const StepFunction& step) {
  MasterSession* session = MasterSession::current();
  if (!session)
    throw std::logic_error("mssp::run_program before mssp::start_master or mssp::start_combined");
  MasterEngine engine(*session, state, initial_frame, frame_size, step);
  return engine.run();
}
}  // namespace detail

}  // namespace mssp
