// Scratch fields (Residence::Slaves): their rows stay on the slave that wrote them. An instance
// that reads kept rows runs there; when that cannot be (rows kept by two slaves, or an
// instance about to rewrite kept rows, whose only copy a squash would lose) the rows are
// fetched back to the master first, and the instance waits for them.
#include "field_generation.h"
#include "instance_access.h"
#include "master_engine.h"
#include "protocol.h"

namespace mssp {

std::optional<int> MasterEngine::scratch_placement(const Entry& entry) {
  struct Kept {
    int field;
    ElementRange range;
  };
  std::vector<Kept> reads, rewrites;
  int keeper = -1;
  bool several_keepers = false;
  for (const Access& a : program_.blocks[entry.block].accesses) {
    if (program_.fields[a.field].residence != Residence::Slaves) continue;
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    // A rewrite waits for older writers of its rows: only once they committed is it known
    // which rows are kept where (and must come back before they are overwritten).
    if (writes(a) && older_writer(entry, a.field, range) != 0) return std::nullopt;
    scratch_keepers_[a.field].for_each(range, [&](std::int64_t first, std::int64_t last, std::int64_t slave) {
      if (slave < 0) return;
      if (writes(a)) {
        rewrites.push_back({a.field, {first, last}});
        return;
      }
      reads.push_back({a.field, {first, last}});
      several_keepers = several_keepers || (keeper >= 0 && keeper != slave);
      keeper = static_cast<int>(slave);
    });
  }
  if (rewrites.empty() && !several_keepers) return keeper;
  for (const Kept& k : rewrites) fetch_kept_rows(k.field, k.range);
  if (several_keepers)
    for (const Kept& k : reads) fetch_kept_rows(k.field, k.range);
  return std::nullopt;
}

void MasterEngine::fetch_kept_rows(int field, ElementRange range) {
  // One Fetch per keeper for the rows not already asked for.
  std::vector<std::pair<std::int64_t, ElementRange>> wanted;  // keeper, rows
  scratch_keepers_[field].for_each(range, [&](std::int64_t first, std::int64_t last, std::int64_t slave) {
    if (slave < 0) return;
    scratch_fetching_[field].for_each({first, last}, [&](std::int64_t a, std::int64_t b, std::int64_t asked) {
      if (!asked) wanted.push_back({slave, {a, b}});
    });
  });
  for (const auto& [slave, rows] : wanted) {
    Buffer request;
    request.put<std::uint32_t>(1);
    request.put<std::int32_t>(field);
    request.put(rows.first);
    request.put(rows.second);
    session_.channel.send(session_.slaves[slave].rank, kFetch, std::move(request));
    scratch_fetching_[field].assign(rows, 1);
    ++fetches_in_flight_;
  }
}

void MasterEngine::receive_fetched(int slave, Buffer& body) {
  const auto count = body.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto field = body.get<std::int32_t>();
    const auto lo = body.get<std::int64_t>();
    const auto hi = body.get<std::int64_t>();
    const FieldInfo& f = field_at(program_, field);
    if (f.residence != Residence::Slaves) throw ProtocolError(std::string("fetched rows of field '") + f.name + "', which is not scratch");
    bool asked = true;
    scratch_keepers_[field].for_each({lo, hi}, [&](std::int64_t, std::int64_t, std::int64_t keeper) {
      asked = asked && keeper == slave;
    });
    if (!asked) throw ProtocolError(std::string("fetched rows of field '") + f.name + "' that this slave does not keep");
    get_bytes_in_place(body, f, [&](Buffer& data) { load_checked_range(f, state_, lo, hi, data); });
    bump_field_generation(field);
    scratch_keepers_[field].assign({lo, hi}, -1);  // the master's copy is the committed one again
    scratch_fetching_[field].assign({lo, hi}, 0);
    --fetches_in_flight_;
  }
  if (body.remaining() != 0) throw ProtocolError("fetched rows have trailing bytes");
  ++readiness_epoch_;  // instances waiting for these rows may go
}

}  // namespace mssp
