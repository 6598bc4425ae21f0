// Dispatch: when an instance may go (inputs committed or predictable), to which slave
// (affinity), and what it carries (the stale fields or ranges, the guesses).
#include <algorithm>
#include <cstring>
#include <memory>

#include "wire/instance_access.h"
#include "master/engine.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"
#include "wire/scalar_value.h"

namespace mssp {

std::int64_t MasterEngine::older_writer(const Entry& entry, int field, ElementRange range) const {
  const std::int64_t size = versions_.size(field);
  return rob_.oldest_older_access(entry, field, [&](const Access& a, const Entry& older) {
    if (!writes(a)) return false;
    // A whole write may give a vector field another length (an empty field filled by a
    // block reads as the empty range [0, 0) until it commits): it conflicts with any read.
    const bool whole = a.extent == Extent::Whole || a.mode == Mode::Reduce;
    return whole || overlaps(access_range(a, older.lo, older.hi, size), range);
  });
}

std::int64_t MasterEngine::older_whole_writer(const Entry& entry, int field) const {
  if (program_.fields[field].shape == FieldShape::Whole) return 0;  // its length never changes
  return rob_.oldest_older_access(entry, field, [](const Access& a, const Entry&) {
    return a.mode == Mode::Write && a.extent == Extent::Whole;
  });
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

MasterEngine::Readiness MasterEngine::readiness(const Entry& entry) {
  const BlockInfo& block = program_.blocks[entry.block];
  // A field whose sum is on its way is not committed: nothing may read or write it yet.
  for (const Access& a : block.accesses)
    if (reductions_.awaiting_sum(a.field)) return not_ready_until(0);
  if (block.kind == BlockKind::SequentialFor) {
    for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it)
      if (it->kind == EntryKind::Instance && it->block == entry.block) return not_ready_until(it->sequence);
  }
  // A whole write in flight may give a vector field another length: a partitioned write or a
  // partial sum sized by the committed length would miss it (a block that allocates, then a
  // parallel_for that fills).
  for (const Access& a : block.accesses) {
    if (a.mode == Mode::Read || (a.mode == Mode::Write && a.extent == Extent::Whole)) continue;
    if (const std::int64_t resizer = older_whole_writer(entry, a.field)) return not_ready_until(resizer);
  }
  // First every input produced in flight must be predictable; only then are guesses made.
  std::vector<const Speculation*> to_predict;
  for (const Access& a : *entry.accesses) {
    if (a.mode != Mode::Read) continue;
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    if (kept_rows_.keeps_rows(a.field)) {
      // Rows that stay where they are written: read there, or forwarded, once the writers'
      // runs end (placement), when nothing can squash those writers.
      if (const auto wait = kept_rows_.wait_for_writers(entry, a.field, range)) {
        if (!wait->until_sent) return not_ready_until(wait->sequence);
        Readiness r = not_ready_until(0);
        r.waits_for_sending = wait->sequence;
        return r;
      }
      continue;
    }
    const std::int64_t writer = older_writer(entry, a.field, range);
    if (writer == 0) continue;
    const auto speculation = std::find_if(block.speculate.begin(), block.speculate.end(),
                                          [&a](const Speculation& s) { return s.field == a.field; });
    if (!config_.speculation || speculation == block.speculate.end() ||
        program_.fields[a.field].scalar == ScalarKind::None)
      return not_ready_until(writer);
    if (!config_.predict_always && !predictors_.of(entry.block, *speculation).confident()) return not_ready_until(0);
    to_predict.push_back(&*speculation);
  }
  Placement placement = kept_rows_.placement(entry, !to_predict.empty());
  if (!placement.ready) return not_ready_until(placement.waits_for);
  Readiness r;
  r.keeper = placement.slave;
  r.forwards = std::move(placement.forwards);
  r.written_there = std::move(placement.written_there);
  const std::int64_t distance = to_predict.empty() ? 0 : prediction_distance(entry);
  for (const Speculation* speculation : to_predict) {
    const auto guess = predictors_.of(entry.block, *speculation).predict_ahead(distance);
    if (!guess) return not_ready_until(0);
    r.predictions.push_back({speculation->field, scalar_to_bytes(program_.fields[speculation->field], *guess)});
  }
  return r;
}

int MasterEngine::choose_slave(const Entry& entry, const Readiness& readiness) {
  const std::size_t n = session_.slaves.size();
  // Rows of a scratch field exist only where they were made: the instance goes there or waits.
  const int keeper = readiness.keeper;
  if (keeper >= 0) return queues_.has_room(keeper) ? keeper : -1;
  if (entry.home >= 0) return queues_.has_room(entry.home) ? entry.home : -1;
  const int free_slaves = queues_.with_room();
  int best = -1;
  std::int64_t best_cost = 0;
  std::size_t best_load = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int s = static_cast<int>((next_slave_ + k) % n);
    const std::size_t load = queues_.load(s);
    if (!queues_.has_room(s)) continue;
    if (best < 0 && free_slaves == 1) {  // no choice to make: spare the affinity scan
      best = s;
      break;
    }
    // The least loaded slave first (with more slaves than chunks a pass, each chunk its own
    // slave); among those, affinity: the one already holding most of what the instance reads.
    std::int64_t cost = 0;
    for (const Access& a : *entry.accesses) {
      if (a.mode != Mode::Read) continue;
      const bool predicted = std::any_of(readiness.predictions.begin(), readiness.predictions.end(),
                                         [&a](const ConsumedPrediction& p) { return p.field == a.field; });
      if (!predicted)
        cost += versions_.stale_count(s, a.field, access_range(a, entry.lo, entry.hi, versions_.size(a.field)));
    }
    if (best < 0 || load < best_load || (load == best_load && cost < best_cost)) {
      best = s;
      best_cost = cost;
      best_load = load;
    }
  }
  if (best >= 0) next_slave_ = (best + 1) % n;
  return best;
}

bool MasterEngine::dispatch() {
  int free_slaves = queues_.with_room();
  bool sent = false;
  for (Entry& entry : rob_) {
    if (free_slaves == 0) break;
    if (entry.kind != EntryKind::Instance || entry.status != InstanceStatus::Waiting) continue;
    if (&entry == &rob_.head() && runs_here(entry)) continue;  // commit_head runs it
    if (entry.waits_for != 0 && rob_.holds(entry.waits_for)) continue;
    if (entry.waits_for_sending != 0) {
      if (rob_.waiting(entry.waits_for_sending)) continue;
      entry.waits_for_sending = 0;
      entry.unready_at_epoch = -1;  // that writer went: look again
    }
    if (entry.unready_at_epoch == readiness_epoch_) continue;
    Readiness r = readiness(entry);
    if (!r.ready) {
      entry.unready_at_epoch = readiness_epoch_;
      entry.waits_for = r.waits_for;
      entry.waits_for_sending = r.waits_for_sending;
      continue;
    }
    const int slave = choose_slave(entry, r);
    if (slave < 0) continue;  // the slave it needs is full
    send_run(entry, slave, std::move(r));
    if (!queues_.has_room(slave)) --free_slaves;
    sent = true;
  }
  return sent;
}

GatheredBody MasterEngine::encode_run(const Entry& entry, int slave, const Readiness& readiness, std::int64_t run) {
  const BlockInfo& block = program_.blocks[entry.block];
  GatheredBody body;
  Buffer& message = body.own();
  RunMessage header;
  header.run = run;
  header.block = entry.block;
  header.lo = entry.lo;
  header.hi = entry.hi;
  header.locals = entry.locals;
  header.halos = encode_halos(*entry.accesses);
  header.keep_partials = reductions_.on_slaves() ? 1 : 0;
  header.leaf = entry.leaf;
  header.chunk = entry.chunk;
  header.keep_rows = config_.owner_residence ? 1 : 0;
  header.rows_from_peers = static_cast<std::uint32_t>(readiness.forwards.size());
  put_message(message, header);
  for (const Forward& f : readiness.forwards) versions_.mark_sent(slave, f.field, f.rows);  // not from here
  const std::size_t count_at = message.size();
  std::uint32_t count = 0;
  message.put(count);  // filled in below
  auto add_update = [&](int field, UpdateKind kind, std::int64_t a, std::int64_t b) {
    put_record(message, FieldRecord<UpdateKind>{field, kind, a, b});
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
  for (const Access& a : *entry.accesses) {
    if (a.mode != Mode::Read) continue;
    const FieldInfo& f = program_.fields[a.field];
    const auto predicted = std::find_if(readiness.predictions.begin(), readiness.predictions.end(),
                                        [&a](const ConsumedPrediction& p) { return p.field == a.field; });
    if (predicted != readiness.predictions.end()) {
      add_update(a.field, UpdateKind::Whole, 0, 1);
      put_bytes(message, Buffer(predicted->bytes));
      versions_.mark_rewriting(slave, a.field, {0, 1}, run);  // the slave's copy is a guess now
      continue;
    }
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    // Kept rows of a scratch field are on this slave and nowhere else: never resend them, even
    // with the version cache off.
    const bool only_stale = config_.version_cache || kept_rows_.keeps_rows(a.field);
    std::vector<ElementRange> to_send =
        only_stale ? versions_.stale(slave, a.field, range) : std::vector<ElementRange>{range};
    for (const RowsWrittenThere& w : readiness.written_there)
      if (w.field == a.field) to_send = without(std::move(to_send), w.rows);
    for (const ElementRange& stale : to_send) {
      if (stale.first >= stale.second) continue;
      const bool whole = f.shape == FieldShape::Whole;
      if (whole) {
        add_update(a.field, UpdateKind::Whole, 0, 1);
      } else {
        add_update(a.field, UpdateKind::Range, stale.first, stale.second);
      }
      if (stale == ElementRange{0, versions_.size(a.field)}) {
        body.put_shared_bytes(encoded_.get(a.field));
      } else {
        put_bytes_in_place(message, [&](Buffer& data) { f.save_range(state_, stale.first, stale.second, data); });
      }
      versions_.mark_sent(slave, a.field, stale);
    }
  }
  for (const Access& a : *entry.accesses)
    if (writes(a))
      versions_.mark_rewriting(slave, a.field, access_range(a, entry.lo, entry.hi, versions_.size(a.field)), run);

  std::memcpy(message.bytes().data() + count_at, &count, sizeof count);
  return body;
}

void MasterEngine::route_broadcasts(const Entry& entry, int slave, Readiness& readiness) {
  if (!config_.version_cache || !config_.broadcast_down_tree(session_.slaves.size())) return;
  for (const Access& a : *entry.accesses) {
    const FieldInfo& f = program_.fields[a.field];
    if (a.mode != Mode::Read || f.shape == FieldShape::Whole || kept_rows_.keeps_rows(a.field)) continue;
    const ElementRange all{0, versions_.size(a.field)};
    if (all.second == 0 || access_range(a, entry.lo, entry.hi, all.second) != all) continue;
    if (versions_.stale_count(slave, a.field, all) != all.second) continue;  // it has some: send the rest
    const bool routed = std::any_of(readiness.forwards.begin(), readiness.forwards.end(),
                                    [&a](const Forward& forward) { return forward.field == a.field; });
    if (routed) continue;  // a second access to the same field
    const std::shared_ptr<const Buffer> encoding = encoded_.get(a.field);
    if (encoding->size() < BroadcastTree::kMinBytes) continue;
    const auto relayed = broadcasts_.route(
        a.field, all, encoding, slave, [&](int relay) { return versions_.stale_count(relay, a.field, all) == 0; },
        [this](int relay) { return queues_.newest_run(relay); });
    if (relayed) readiness.forwards.push_back(*relayed);
  }
}

void MasterEngine::send_run(Entry& entry, int slave, Readiness readiness) {
  const std::int64_t run = session_.next_run++;
  route_broadcasts(entry, slave, readiness);
  GatheredBody body = encode_run(entry, slave, readiness, run);
  for (const Forward& f : readiness.forwards) {
    kept_rows_.forward(f, slave, run);
    if (kept_rows_.keeps_rows(f.field)) {
      stats_.rows_between_slaves += f.rows.second - f.rows.first;
    } else {
      ++stats_.fields_relayed;
    }
  }
  entry.status = InstanceStatus::Running;
  entry.slave = slave;
  entry.run = run;
  entry.predictions = std::move(readiness.predictions);
  entry.sent_at = session_.now();
  entry.bytes_sent = static_cast<std::int64_t>(body.size());
  ++stats_.instances_issued;
  stats_.bytes_sent += entry.bytes_sent;
  stats_.value_predictions += static_cast<std::int64_t>(entry.predictions.size());
  queues_.sent(slave, {run, entry.block, entry.lo, entry.hi}, entry.sent_at);
  session_.channel.send(session_.slaves[slave].rank, kRun, std::move(body));
}

}  // namespace mssp
