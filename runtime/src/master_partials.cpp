// Partial sums added in the fixed order of a ReductionTree (reduce fields of kTreePartialBytes
// or more). With many slaves the partials stay where they were made and the slaves merge them
// on the master's orders, so the master adds one sum per loop; with a few, they come back and
// the master merges them itself, since a merge between two busy slaves waits for both. The
// tree, and so every bit of the sum, is the same either way. Until the sum is in, the field is
// not committed.
#include <algorithm>

#include "field_generation.h"
#include "master_engine.h"
#include "protocol.h"

namespace mssp {

void MasterEngine::keep_partial_here(const Entry& entry, int field, Buffer bytes) {
  partials_here_.keep(field, entry.run, std::move(bytes));
  add_to_tree(entry, field, {-1, entry.run});
}

void MasterEngine::add_to_tree(const Entry& entry, int field, KeptPartial holder) {
  FieldReduction& reduction = reductions_[field];
  if (reduction.tree.empty()) {
    reduction.occurrence = entry.occurrence;
    open_reductions_.push_back(field);
  } else if (reduction.occurrence != entry.occurrence) {
    throw ProtocolError(std::string("partial of field '") + program_.fields[field].name +
                        "' from a new loop before the last one's sum");
  }
  order_merges(field, reduction.tree.add(holder));
}

void MasterEngine::order_merges(int field, const std::vector<PartialMerge>& merges) {
  for (const PartialMerge& m : merges) {
    if ((m.into.slave < 0) != (m.from.slave < 0))
      throw std::logic_error("mssp: a merge between the master's partials and a slave's");
    if (m.into.slave < 0) {
      partials_here_.merge(field, m.into.run, m.step, m.from.run, true);
      continue;
    }
    const bool here = m.into.slave == m.from.slave;
    Buffer merge;
    merge.put<std::int32_t>(field);
    merge.put(m.into.run);
    merge.put<std::int32_t>(m.step);
    merge.put(m.from.run);
    merge.put<std::uint8_t>(here ? 1 : 0);
    session_.channel.send(session_.slaves[m.into.slave].rank, kMerge, std::move(merge));
    if (here) continue;
    Buffer send;
    send.put<std::int32_t>(field);
    send.put(m.from.run);
    send.put<std::int32_t>(session_.slaves[m.into.slave].rank);
    send.put(m.into.run);
    send.put<std::int32_t>(m.step);
    session_.channel.send(session_.slaves[m.from.slave].rank, kSend, std::move(send));
  }
}

void MasterEngine::finish_reductions_after(std::int64_t occurrence) {
  const bool continues = (!rob_.empty() && rob_.head().kind == EntryKind::Instance &&
                          rob_.head().occurrence == occurrence) ||
                         (pending_.active && pending_.occurrence == occurrence);
  if (continues) return;
  for (auto it = open_reductions_.begin(); it != open_reductions_.end();) {
    const int field = *it;
    FieldReduction& reduction = reductions_[field];
    if (reduction.occurrence != occurrence) {
      ++it;
      continue;
    }
    it = open_reductions_.erase(it);
    KeptPartial root;
    order_merges(field, reduction.tree.finish(root));
    if (root.slave < 0) {
      auto sum = partials_here_.give_back(field, root.run);
      if (sum.size() != 1) throw std::logic_error("mssp: the master's partial sum is incomplete");
      add_sum(field, sum.front().bytes);
      continue;
    }
    Buffer give_back;
    give_back.put<std::int32_t>(field);
    give_back.put(root.run);
    session_.channel.send(session_.slaves[root.slave].rank, kGiveBack, std::move(give_back));
    reduction.awaiting_sum = true;
    ++sums_awaited_;
  }
}

void MasterEngine::add_sum(int field, Buffer& sum) {
  const FieldInfo& f = program_.fields[field];
  sum.rewind();
  f.add(state_, sum);
  if (sum.remaining() != 0) throw ProtocolError(std::string("sum of field '") + f.name + "' has trailing bytes");
  versions_.commit(field, {0, f.size(state_)}, ++commit_version_, -1, 0);
  bump_field_generation(field);
}

void MasterEngine::receive_sum(Buffer& body) {
  const int field = body.get<std::int32_t>();
  const FieldInfo& f = field_at(program_, field);
  body.get<std::int64_t>();  // the run that holds it: for the record
  FieldReduction& reduction = reductions_[field];
  if (!reduction.awaiting_sum) throw ProtocolError(std::string("a sum of field '") + f.name + "' nobody asked for");
  Buffer sum = get_bytes(body);
  if (body.remaining() != 0) throw ProtocolError("sum message has trailing bytes");
  add_sum(field, sum);
  reduction.awaiting_sum = false;
  --sums_awaited_;
  ++readiness_epoch_;
  step_blocked_ = false;
}

bool MasterEngine::awaiting_sum(int field) const { return reductions_[field].awaiting_sum; }

void MasterEngine::drop_kept_partials(const Entry& entry) {
  const auto& accesses = program_.blocks[entry.block].accesses;
  if (!partials_on_slaves_ ||
      std::none_of(accesses.begin(), accesses.end(), [](const Access& a) { return a.mode == Mode::Reduce; }))
    return;
  Buffer drop;
  drop.put(entry.run);
  session_.channel.send(session_.slaves[entry.slave].rank, kDrop, std::move(drop));
}

}  // namespace mssp
