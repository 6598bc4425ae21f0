// Results and commit: in order at the head, predictions checked, writes applied; squash of
// wrong guesses and their dependents, recovery from a wrong branch.
#include <algorithm>

#include "versions/field_generation.h"
#include "wire/instance_access.h"
#include "master/engine.h"
#include "slave/block_output.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"
#include "wire/scalar_value.h"

namespace mssp {

// ---- results ------------------------------------------------------------------------------

bool MasterEngine::receive_messages() {
  bool received = false;
  while (auto message = session_.channel.try_receive()) {
    if (session_.lost(message->source)) continue;  // sent before it was lost (master/recovery.h)
    received = true;
    try {
      handle_message(*message);
    } catch (const ProtocolError& e) {
      session_.fail("bad message from rank " + std::to_string(message->source) + ": " + e.what());
    }
    // Commit as results come: a stream of them must not hold back the merges and the sums
    // that commits set going.
    commit_head();
  }
  return received;
}

void MasterEngine::handle_message(Message& message) {
  const int slave = session_.slave_index(message.source);
  session_.slaves[slave].last_heard = session_.now();
  if (message.tag == kHeartbeat) return;
  if (message.tag == kFetched || message.tag == kGiven || message.tag == kForwarded)
    --session_.slaves[slave].replies_awaited;
  if (message.tag == kForwarded) {
    if (message.body.size() != 0) throw ProtocolError("forwarded message has a body");
    return;
  }
  if (message.tag == kFetched) {
    stats_.bytes_received += static_cast<std::int64_t>(message.body.size());
    kept_rows_.receive_fetched(slave, message.body);
    return inputs_arrived();
  }
  if (message.tag == kGiven) {
    stats_.bytes_received += static_cast<std::int64_t>(message.body.size());
    const std::optional<int> summed = reductions_.receive_sum(message.body);
    if (!summed) return;
    commit_sum(*summed);
    return inputs_arrived();
  }
  if (message.tag != kResult && message.tag != kFailure)
    throw ProtocolError("unexpected message tag " + std::to_string(message.tag));
  const bool failed = message.tag == kFailure;
  const FailureMessage failure = failed ? get_message<FailureMessage>(message.body) : FailureMessage{};
  const ResultMessage result = failed ? ResultMessage{failure.run, 0, {}, {}, {}} : get_message<ResultMessage>(message.body);
  const std::int64_t run = result.run;
  const SlaveQueues::Run finished = queues_.answered(slave, run);
  if (failed)
    session_.fail("slave rank " + std::to_string(message.source) + " failed in " +
                  describe_instance(program_.blocks[finished.block], finished.lo, finished.hi) + ": " +
                  failure.what);
  for (Entry& entry : rob_) {
    if (entry.kind != EntryKind::Instance || entry.run != run || entry.status != InstanceStatus::Running) continue;
    entry.slave_seconds = result.seconds;
    entry.printed = {result.out, result.err, result.progress};
    entry.result = std::move(message.body);  // its writes, read on from its cursor at commit
    entry.status = InstanceStatus::Done;
    entry.done_at = session_.now();
    stats_.bytes_received += static_cast<std::int64_t>(entry.result.size());
    return;
  }
  stats_.bytes_received += static_cast<std::int64_t>(message.body.size());  // a squashed run's result
  if (queues_.all_answered()) step_blocked_ = false;  // a swap waits for every run's answer
}

void MasterEngine::inputs_arrived() {
  ++readiness_epoch_;    // instances waiting for them may go
  step_blocked_ = false;  // and so may the master's own code
}

// ---- commit -------------------------------------------------------------------------------

void MasterEngine::finish_reductions_after(std::int64_t occurrence) {
  const bool continues = (!rob_.empty() && rob_.head().kind == EntryKind::Instance &&
                          rob_.head().occurrence == occurrence) ||
                         (pending_.active && pending_.occurrence == occurrence);
  for (int field : reductions_.finish_after(occurrence, continues)) commit_sum(field);
}

void MasterEngine::commit_sum(int field) {
  versions_.commit(field, {0, program_.fields[field].size(state_)}, ++commit_version_, -1, 0);
  bump_field_generation(field);
}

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
                              describe_instance(program_.blocks[entry.block], entry.lo, entry.hi),
                          session_.now());
    hold = false;
  }
  return hold;
}

void MasterEngine::apply_writes(Entry& entry, std::int64_t version) {
  const BlockInfo& block = program_.blocks[entry.block];
  Buffer& result = entry.result;
  const auto count = result.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto write = get_record<WriteKind>(result);
    const FieldInfo& f = field_at(program_, write.field);
    const bool declared = std::any_of(block.accesses.begin(), block.accesses.end(),
                                      [&write](const Access& a) { return a.field == write.field && writes(a); });
    if (!declared) throw ProtocolError(std::string("write to field '") + f.name + "', which the block does not write");
    if (write.kind == WriteKind::TreePartial) {
      reductions_.add_here(entry, write.field, get_bytes(result));
      versions_.commit(write.field, {0, f.size(state_)}, version, -1, entry.run);  // no slave holds the value
      bump_field_generation(write.field);
      continue;
    }
    get_bytes_in_place(result, f, [&](Buffer& data) { apply_write(entry, version, write, data); });
    bump_field_generation(write.field);
  }
  if (result.remaining() != 0) throw ProtocolError("result has trailing bytes");
}

void MasterEngine::apply_write(const Entry& entry, std::int64_t version, const FieldRecord<WriteKind>& write,
                               Buffer& data) {
  const int id = write.field;
  const FieldInfo& f = program_.fields[id];
  const ElementRange range{write.a, write.b};
  switch (write.kind) {
    case WriteKind::Whole:
      f.load(state_, data);
      versions_.resize(id, f.size(state_), version);
      versions_.commit(id, {0, f.size(state_)}, version, entry.slave, entry.run);
      kept_rows_.whole_written(id, f.size(state_));
      break;
    case WriteKind::Range:
      load_checked_range(f, state_, range.first, range.second, data);
      versions_.commit(id, range, version, entry.slave, entry.run);
      break;
    case WriteKind::Partial:
      if (!f.add) throw ProtocolError(std::string("reduce partial for field '") + f.name + "', which is not reducible");
      f.add(state_, data);
      versions_.commit(id, {0, f.size(state_)}, version, -1, entry.run);  // the slave holds a partial
      break;
    case WriteKind::KeptPartial:
      if (!f.add) throw ProtocolError(std::string("kept partial of field '") + f.name + "', which is not reducible");
      reductions_.add_kept(entry, id);
      versions_.commit(id, {0, f.size(state_)}, version, -1, entry.run);  // no slave holds the value
      break;
    case WriteKind::Kept:
      kept_rows_.kept(id, range, entry.slave);
      versions_.commit(id, range, version, entry.slave, entry.run);
      break;
    default:
      throw ProtocolError("unknown write kind " + std::to_string(static_cast<int>(write.kind)));
  }
}

bool MasterEngine::commit_head() {
  bool progressed = false;
  while (!rob_.empty()) {
    Entry& head = rob_.head();
    if (head.kind == EntryKind::Branch) {
      // A sum its condition reads may still be on its way from the slaves that kept it, and
      // rows it reads may be kept by a slave (they are fetched).
      if (std::any_of(head.fields_read.begin(), head.fields_read.end(),
                      [this](int field) { return reductions_.awaiting_sum(field); }) ||
          kept_rows_.bring_home(head.fields_read))
        break;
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
    if (runs_here(head)) {
      predictors_.train(head.block, head.occurrence, state_);  // with the inputs, before the block writes over them
      run_here(head, ++commit_version_);
    } else {
      if (head.status != InstanceStatus::Done) break;
      // A guess is checked against the committed value, which a sum on its way is not yet.
      if (std::any_of(head.predictions.begin(), head.predictions.end(),
                      [this](const ConsumedPrediction& p) { return reductions_.awaiting_sum(p.field); }))
        break;
      if (!predictions_hold(head)) {
        squash_with_dependents(head);  // it is the oldest: it goes again with committed inputs
        return true;
      }
      predictors_.train(head.block, head.occurrence, state_);
      try {
        apply_writes(head, ++commit_version_);
        emit(head.printed);  // in program order; a squashed run's output is never printed
        if (!head.printed.out.empty() || !head.printed.err.empty()) block_printed_[head.block] = true;
      } catch (const ProtocolError& e) {
        session_.fail("bad result from slave rank " + std::to_string(session_.slaves[head.slave].rank) + " for " +
                      describe_instance(program_.blocks[head.block], head.lo, head.hi) + ": " + e.what());
      }
    }
    block_seconds_[head.block] = head.slave_seconds;
    iteration_seconds_[head.block] = head.slave_seconds / static_cast<double>(head.hi - head.lo);
    trace_run(head, "committed", head.done_at);
    ++stats_.instances_committed;
    const std::int64_t occurrence = head.occurrence;
    rob_.pop_head();
    if (reductions_.any_open()) finish_reductions_after(occurrence);
    ++readiness_epoch_;
    step_blocked_ = false;
    progressed = true;
  }
  return progressed;
}

void MasterEngine::trace_run(const Entry& entry, const char* outcome, double end) {
  if (config_.trace_path.empty()) return;
  const BlockInfo& block = program_.blocks[entry.block];
  const int rank = entry.slave < 0 ? 0 : session_.slaves[entry.slave].rank;  // 0: run by the master
  session_.trace.add({std::string(block.name) + " [" + std::to_string(entry.lo) + "," + std::to_string(entry.hi) + ")",
                      rank, entry.sent_at, end, entry.issued_at, session_.now(), outcome,
                      !entry.predictions.empty(), entry.sequence, entry.bytes_sent,
                      static_cast<std::int64_t>(entry.result.size()), entry.slave_seconds});
}

// A predicted branch holds back every younger instance that would rewrite kept rows (their one
// committed copy: master/kept_rows.h) until it resolves, and at the head it resolves only after
// every older instance commits: CG's loop test waited for the last loop of the iteration
// before it, though what it reads (the residual, the count) was committed a loop earlier. Its
// condition may be checked as soon as no older instance writes those fields: the committed
// state is then what it would read at the head. A right guess leaves the buffer; a wrong one
// stays for the head, where the recovery restarts the step function. Fields whose sum is still
// on its way, or whose rows a slave keeps (they would be fetched), wait for the head too.
bool MasterEngine::confirm_branches_early() {
  std::vector<std::int64_t> confirmed;
  std::vector<bool> written_before(program_.fields.size(), false);  // by an older instance in the buffer
  for (auto it = rob_.begin(); it != rob_.end(); ++it) {
    if (it->kind == EntryKind::Instance) {
      for (const Access& a : program_.blocks[it->block].accesses)
        if (writes(a)) written_before[a.field] = true;
      continue;
    }
    if (it == rob_.begin()) continue;  // commit_head's
    const Entry& branch = *it;
    const bool inputs_final = std::all_of(branch.fields_read.begin(), branch.fields_read.end(), [&](int field) {
      return !written_before[field] && !reductions_.awaiting_sum(field) &&
             !kept_rows_.any_kept(field, {0, versions_.size(field)});
    });
    if (!inputs_final) continue;
    const bool outcome = branch.condition(state_, branch.condition_frame.data());
    if (outcome != branch.predicted_outcome) continue;
    btb_.update(branch.site, outcome);
    confirmed.push_back(branch.sequence);
  }
  for (std::int64_t sequence : confirmed) rob_.erase_confirmed_branch(sequence);
  if (!confirmed.empty()) ++readiness_epoch_;
  return !confirmed.empty();
}

void MasterEngine::abandon(Entry& entry) {
  ++readiness_epoch_;
  if (entry.kind != EntryKind::Instance || entry.status == InstanceStatus::Waiting) return;
  trace_run(entry, "squashed", entry.status == InstanceStatus::Done ? entry.done_at : session_.now());
  reductions_.drop(entry);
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

}  // namespace mssp
