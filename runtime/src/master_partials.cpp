// Kept partial sums: a reduce field too big to send back per chunk stays on the slaves, which
// combine the chunks' partials in the fixed order of a ReductionTree; the master orders the
// merges and adds the one whole sum that comes back. Until it has, the field is not committed.
#include <algorithm>

#include "field_generation.h"
#include "master_engine.h"
#include "protocol.h"

namespace mssp {

void MasterEngine::keep_partial(const Entry& entry, int field) {
  FieldReduction& reduction = reductions_[field];
  if (reduction.tree.empty()) {
    reduction.occurrence = entry.occurrence;
    open_reductions_.push_back(field);
  } else if (reduction.occurrence != entry.occurrence) {
    throw ProtocolError(std::string("kept partial of field '") + program_.fields[field].name +
                        "' from a new loop before the last one's sum");
  }
  order_merges(field, reduction.tree.add({entry.slave, entry.run}));
}

void MasterEngine::order_merges(int field, const std::vector<PartialMerge>& merges) {
  for (const PartialMerge& m : merges) {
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
    FieldReduction& reduction = reductions_[*it];
    if (reduction.occurrence != occurrence) {
      ++it;
      continue;
    }
    KeptPartial root;
    order_merges(*it, reduction.tree.finish(root));
    Buffer give_back;
    give_back.put<std::int32_t>(*it);
    give_back.put(root.run);
    session_.channel.send(session_.slaves[root.slave].rank, kGiveBack, std::move(give_back));
    reduction.awaiting_sum = true;
    ++sums_awaited_;
    it = open_reductions_.erase(it);
  }
}

void MasterEngine::receive_sum(Buffer& body) {
  const int field = body.get<std::int32_t>();
  const FieldInfo& f = field_at(program_, field);
  body.get<std::int64_t>();  // the run that holds it: for the record
  FieldReduction& reduction = reductions_[field];
  if (!reduction.awaiting_sum) throw ProtocolError(std::string("a sum of field '") + f.name + "' nobody asked for");
  get_bytes_in_place(body, f, [&](Buffer& data) { f.add(state_, data); });
  if (body.remaining() != 0) throw ProtocolError("sum message has trailing bytes");
  versions_.commit(field, {0, f.size(state_)}, ++commit_version_, -1, 0);
  bump_field_generation(field);
  reduction.awaiting_sum = false;
  --sums_awaited_;
  ++readiness_epoch_;
  step_blocked_ = false;
}

bool MasterEngine::awaiting_sum(int field) const { return reductions_[field].awaiting_sum; }

void MasterEngine::drop_kept_partials(const Entry& entry) {
  const auto& accesses = program_.blocks[entry.block].accesses;
  if (std::none_of(accesses.begin(), accesses.end(), [](const Access& a) { return a.mode == Mode::Reduce; })) return;
  Buffer drop;
  drop.put(entry.run);
  session_.channel.send(session_.slaves[entry.slave].rank, kDrop, std::move(drop));
}

}  // namespace mssp
