// Tiny blocks at the head of the reorder buffer run on the master. Such a block (the radiosity
// solver's absorb and shares take tens of microseconds) would cost a slave's round trip, often
// with whole fields both ways, and nothing overlaps it: the younger instances wait for what it
// writes. At the head its inputs are committed, so the master runs it on its own state, at
// commit, as a slave would have. Blocks with reduce accesses or scratch rows keep to the
// slaves (their partials and rows have their own paths), and a block's first instance goes to
// a slave to be timed.
#include "versions/field_generation.h"
#include "wire/instance_access.h"
#include "master/engine.h"
#include "master/recovery.h"

namespace mssp {

bool MasterEngine::runs_here(const Entry& entry) const {
  if (!config_.head_on_master || entry.kind != EntryKind::Instance || entry.status != InstanceStatus::Waiting)
    return false;
  const BlockInfo& block = program_.blocks[entry.block];
  const double last = block_seconds_[entry.block];
  if (block.kind != BlockKind::Block || last < 0 || last >= kTinyBlockSeconds) return false;
  if (block_printed_[entry.block] && launcher_keeps_survivors()) return false;
  for (const Access& a : *entry.accesses)
    if (a.mode == Mode::Reduce || program_.fields[a.field].residence == Residence::Slaves ||
        reductions_.awaiting_sum(a.field) || kept_rows_.any_kept(a.field, access_range(a, entry.lo, entry.hi, versions_.size(a.field))))
      return false;
  return true;
}

void MasterEngine::run_here(Entry& entry, std::int64_t version) {
  const BlockInfo& block = program_.blocks[entry.block];
  entry.run = session_.next_run++;
  entry.slave = -1;
  entry.sent_at = session_.now_with_computation();  // the block's own time is measured
  ++stats_.instances_issued;
  Buffer locals(entry.locals.bytes());
  try {
    block.run(state_, locals, entry.lo, entry.hi);
  } catch (const std::exception& e) {
    session_.fail("the master failed in " + describe_instance(block, entry.lo, entry.hi) + ": " + e.what());
  }
  entry.done_at = session_.now_with_computation();
  entry.slave_seconds = entry.done_at - entry.sent_at;
  entry.status = InstanceStatus::Done;
  // What a slave's result would have said: the written fields are committed, held by no slave.
  for (const Access& a : *entry.accesses) {
    if (!writes(a)) continue;
    const FieldInfo& f = program_.fields[a.field];
    const std::int64_t size = f.size(state_);
    if (a.extent == Extent::Whole || f.shape == FieldShape::Whole) {
      versions_.resize(a.field, size, version);
      versions_.commit(a.field, {0, size}, version, -1, entry.run);
    } else {
      versions_.commit(a.field, access_range(a, entry.lo, entry.hi, size), version, -1, entry.run);
    }
    bump_field_generation(a.field);
  }
}

}  // namespace mssp
