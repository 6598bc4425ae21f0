// Partial sums added in the fixed order of a ReductionTree (reduce fields of kTreePartialBytes
// or more). With many slaves the partials stay where they were made and the slaves merge them
// on the master's orders, so the master adds one sum per loop; with a few, they come back and
// the master merges them itself, since a merge between two busy slaves waits for both. The
// tree, and so every bit of the sum, is the same either way. When the loop's last chunk has
// committed, the subtrees left come to the master and it folds them: in parallel, not a chain
// of merges between slaves. Until the sum is in, the field is not committed.
#include <algorithm>

#include "master/reductions.h"
#include "master/instance_sizing.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"

namespace mssp {

Reductions::Reductions(MasterSession& session, void* state)
    : session_(session),
      program_(session.program),
      state_(state),
      on_slaves_(session.config.partials_on_slaves(session.slaves.size())),
      scratch_state_(session.program.state.create(), session.program.state.destroy),
      here_([this](int field, Buffer& into, Buffer& from) {
        return add_partials(program_.fields[field], scratch_state_.get(), into, from);
      }) {}

void Reductions::reset() {
  reductions_.assign(program_.fields.size(), FieldReduction());
  open_.clear();
  sums_awaited_ = 0;
}

void Reductions::add_here(const Entry& entry, int field, Buffer bytes) {
  here_.keep(field, entry.run, std::move(bytes));
  add(entry, field, {-1, entry.run});
}

void Reductions::add_kept(const Entry& entry, int field) { add(entry, field, {entry.slave, entry.run}); }
void Reductions::add(const Entry& entry, int field, KeptPartial holder) {
  FieldReduction& reduction = reductions_[field];
  if (reduction.tree.empty()) {
    reduction.occurrence = entry.occurrence;
    open_.push_back(field);
  } else if (reduction.occurrence != entry.occurrence) {
    throw ProtocolError(std::string("partial of field '") + program_.fields[field].name +
                        "' from a new loop before the last one's sum");
  }
  order_merges(field, reduction.tree.add(holder, InstanceSizer::leaves_of(entry.leaf, entry.lo, entry.hi)));
}

void Reductions::order_merges(int field, const std::vector<PartialMerge>& merges) {
  for (const PartialMerge& m : merges) {
    if ((m.into.slave < 0) != (m.from.slave < 0))
      throw std::logic_error("mssp: a merge between the master's partials and a slave's");
    if (m.into.slave < 0) {
      here_.merge(field, m.into.run, m.step, m.from.run, true);
      continue;
    }
    const bool here = m.into.slave == m.from.slave;
    Buffer merge;
    put_message(merge, MergeOrder{field, m.into.run, m.step, m.from.run, static_cast<std::uint8_t>(here ? 1 : 0)});
    session_.channel.send(session_.slaves[m.into.slave].rank, kMerge, std::move(merge));
    if (here) continue;
    Buffer send;
    put_message(send, SendOrder{field, m.from.run, session_.slaves[m.into.slave].rank, m.into.run, m.step});
    session_.channel.send(session_.slaves[m.from.slave].rank, kSend, std::move(send));
  }
}

std::vector<int> Reductions::finish_after(std::int64_t occurrence, bool continues) {
  std::vector<int> folded;
  if (continues) return folded;
  for (auto it = open_.begin(); it != open_.end();) {
    const int field = *it;
    FieldReduction& reduction = reductions_[field];
    if (reduction.occurrence != occurrence) {
      ++it;
      continue;
    }
    it = open_.erase(it);
    reduction.parts = reduction.tree.take_subtrees();
    reduction.part_sums.assign(reduction.parts.size(), Buffer());
    reduction.parts_missing = 0;
    for (std::size_t i = 0; i < reduction.parts.size(); ++i) {
      const KeptPartial& part = reduction.parts[i];
      if (part.slave < 0) {
        auto sum = here_.give_back(field, part.run);
        if (sum.size() != 1) throw std::logic_error("mssp: a partial sum of the master's is incomplete");
        reduction.part_sums[i] = std::move(sum.front().bytes);
        continue;
      }
      Buffer give_back;
      put_message(give_back, GiveBackOrder{field, part.run});
      session_.channel.send(session_.slaves[part.slave].rank, kGiveBack, std::move(give_back));
      session_.await_reply(part.slave);
      ++reduction.parts_missing;
    }
    if (reduction.parts_missing == 0) {
      fold(field);
      folded.push_back(field);
    } else {
      ++sums_awaited_;
    }
  }
  return folded;
}

void Reductions::fold(int field) {
  FieldReduction& reduction = reductions_[field];
  const FieldInfo& f = program_.fields[field];
  Buffer sum = std::move(reduction.part_sums.back());
  for (std::size_t i = reduction.part_sums.size() - 1; i-- > 0;) {
    reduction.part_sums[i].rewind();
    sum.rewind();
    sum = add_partials(f, scratch_state_.get(), reduction.part_sums[i], sum);
  }
  sum.rewind();
  f.add(state_, sum);
  if (sum.remaining() != 0) throw ProtocolError(std::string("sum of field '") + f.name + "' has trailing bytes");
  reduction.parts.clear();
  reduction.part_sums.clear();
}

std::optional<int> Reductions::receive_sum(Buffer& body) {
  const auto [field, run] = get_message<GivenHeader>(body);
  const FieldInfo& f = field_at(program_, field);
  FieldReduction& reduction = reductions_[field];
  const auto part = std::find_if(reduction.parts.begin(), reduction.parts.end(),
                                 [run](const KeptPartial& p) { return p.slave >= 0 && p.run == run; });
  const auto i = static_cast<std::size_t>(part - reduction.parts.begin());
  if (part == reduction.parts.end() || reduction.part_sums[i].size() != 0)
    throw ProtocolError(std::string("a sum of field '") + f.name + "' for run " + std::to_string(run) +
                        ", which nobody asked for");
  reduction.part_sums[i] = get_bytes(body);
  if (body.remaining() != 0) throw ProtocolError("sum message has trailing bytes");
  if (--reduction.parts_missing > 0) return std::nullopt;
  fold(field);
  --sums_awaited_;
  return field;
}

void Reductions::drop(const Entry& entry) {
  const auto& accesses = program_.blocks[entry.block].accesses;
  if (!on_slaves_ ||
      std::none_of(accesses.begin(), accesses.end(), [](const Access& a) { return a.mode == Mode::Reduce; }))
    return;
  Buffer drop;
  put_message(drop, DropOrder{entry.run});
  session_.channel.send(session_.slaves[entry.slave].rank, kDrop, std::move(drop));
}

}  // namespace mssp
