// Kept rows: what a partitioned write of a vector field makes stays on the slave that made it
// (scratch fields always; by default, MSSP_RESIDENCE=owner, every vector field that no block
// reads whole), and the master records only who keeps which rows. A field some block reads
// whole comes back with each result, as before: fetching it for every whole read, one round
// trip after the writers committed and behind the keepers' queued blocks, made an n-body's
// force loop 1.85 times slower than having it sent back as it was made. An instance that
// reads kept rows runs where most of them are; the few kept elsewhere (the edge of another
// slave's range: a stencil's halo) go there from their keeper on the master's order, sent at
// the same time as the run, never through the master (fetching them first cost a round trip
// before every halo loop). Their keeper sends its copy as soon as it is between blocks: that
// copy is the committed one, since a writer of kept rows goes only once no older instance
// reads them. The master's own code (wait_for, a branch condition, a block it runs itself)
// and the caller, when the program function returns, get the rows fetched back.
//
// A kept row has one committed copy: the keeper's. An instance that writes kept rows, or rows
// an older instance in flight writes, goes only once every older instance that reads or
// writes them is settled (ReorderBuffer::settled: sent, no guess, no older predicted branch);
// over kept rows, also only when nothing can squash it itself. A settled reader's rows are
// already ordered to it, by messages the master sent before the rewriting run, which every
// slave handles first (forwards at once or right after the run they wait for, runs in order).
// Then it runs wherever it is placed, and its rows are the committed ones once it commits.
//
// Loops issued ahead: an instance reading rows that settled older instances are writing goes
// without waiting for them to commit. The rows count as kept by the writers' slaves: the ones
// on its own slave it reads there (an older run of that slave leaves them), the others that
// slave sends once the writing run has ended (ForwardOrder::after_run_ends). Every wait is for a
// run sent earlier, and each slave runs what it is sent in order, so the waits cannot close
// a cycle. This took the master out of the path from one halo loop to the next (Jacobi's two
// sweeps, CG's direction update and stencil).
#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

#include "versions/field_generation.h"
#include "wire/instance_access.h"
#include "master/kept_rows.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"

namespace mssp {
namespace {
// Placement's row holders: slave + 1 in the low bits, the run writing the rows above them.
constexpr int kRunShift = 24;
}  // namespace

KeptRows::KeptRows(MasterSession& session, void* state, const FieldVersions& versions, const ReorderBuffer& rob)
    : session_(session),
      program_(session.program),
      state_(state),
      versions_(versions),
      rob_(rob),
      read_whole_(fields_read_whole(session.program)) {}

void KeptRows::reset(const std::vector<std::int64_t>& sizes) {
  keepers_.assign(program_.fields.size(), PiecewiseVersions());
  fetching_.assign(program_.fields.size(), PiecewiseVersions());
  for (std::size_t f = 0; f < program_.fields.size(); ++f) {
    if (!keeps_rows(static_cast<int>(f))) continue;
    keepers_[f].assign_all(sizes[f], -1);
    fetching_[f].assign_all(sizes[f], 0);
  }
}

void KeptRows::whole_written(int field, std::int64_t size) {
  if (!keeps_rows(field)) return;
  keepers_[field].assign_all(size, -1);
  fetching_[field].assign_all(size, 0);
}

void KeptRows::kept(int field, ElementRange range, int slave) {
  const FieldInfo& f = program_.fields[field];
  if (!keeps_rows(field)) throw ProtocolError(std::string("kept rows of field '") + f.name + "', which no slave keeps");
  if (range.first < 0 || range.first > range.second || range.second > versions_.size(field))
    throw ProtocolError(std::string("kept rows outside field '") + f.name + "'");
  keepers_[field].assign(range, slave);
}

void KeptRows::swap(int first, int second) {
  std::swap(keepers_[first], keepers_[second]);
  std::swap(fetching_[first], fetching_[second]);
}

bool KeptRows::keeps_rows(int field) const {
  const FieldInfo& f = program_.fields[field];
  return f.residence == Residence::Slaves || (session_.config.owner_residence && f.shape != FieldShape::Whole &&
                                              !read_whole_[field]);
}

bool KeptRows::any_kept(int field, ElementRange range) const {
  if (!keeps_rows(field)) return false;
  bool kept = false;
  keepers_[field].for_each(range, [&](std::int64_t, std::int64_t, std::int64_t slave) { kept = kept || slave >= 0; });
  return kept;
}

std::int64_t KeptRows::older_toucher(const Entry& entry, int field, ElementRange range, bool branches) const {
  const std::int64_t size = versions_.size(field);
  const std::int64_t toucher = rob_.oldest_older_access(entry, field, [&](const Access& a, const Entry& older) {
    const bool whole = a.extent == Extent::Whole || a.mode == Mode::Reduce;
    return (whole || overlaps(access_range(a, older.lo, older.hi, size), range)) && !rob_.settled(older);
  });
  if (!branches) return toucher;
  // A predicted branch older than `entry`: a wrong guess there would squash the rewrite.
  for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it)
    if (it->kind == EntryKind::Branch) return toucher == 0 ? it->sequence : std::min(toucher, it->sequence);
  return toucher;
}

std::optional<KeptRows::WriterWait> KeptRows::wait_for_writers(const Entry& entry, int field, ElementRange range) const {
  const std::int64_t size = versions_.size(field);
  for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it) {
    if (it->kind != EntryKind::Instance) continue;
    for (const Access& a : *it->accesses) {
      if (a.field != field || !writes(a)) continue;
      const bool whole = a.extent == Extent::Whole || a.mode == Mode::Reduce;
      if (!whole && !overlaps(access_range(a, it->lo, it->hi, size), range)) continue;
      if (whole || !keeps_rows(field)) return WriterWait{it->sequence, false};  // its rows come to the master
      if (it->status == InstanceStatus::Waiting) return WriterWait{it->sequence, true};
      if (!rob_.settled(*it)) return WriterWait{it->sequence, false};
    }
  }
  return std::nullopt;
}

Placement KeptRows::placement(const Entry& entry, bool guesses) {
  struct Kept {
    int field;
    ElementRange range;
    int slave;
    std::int64_t writing_run;  // the older run in flight that writes them there, or 0: committed
  };
  std::vector<Kept> reads;
  std::map<int, std::int64_t> kept_by;  // slave -> rows of the instance's reads it keeps
  for (const Access& a : *entry.accesses) {
    if (!keeps_rows(a.field)) continue;
    const ElementRange range = access_range(a, entry.lo, entry.hi, versions_.size(a.field));
    if (writes(a)) {
      // The rows this writes stay on its slave, in the one copy older instances sent there
      // later would read (and an older one fetched back, its stale rows overwrite): older
      // readers and writers of them first. (Only rows that were not kept yet had skipped
      // this: a loop reading t, then one writing t, sent to one slave in the other order,
      // made the reader see the new t.) Over rows kept already, also nothing that can squash.
      const bool kept = any_kept(a.field, range);
      if (kept && guesses) return Placement::not_ready(0);
      if (const std::int64_t older = older_toucher(entry, a.field, range, kept)) return Placement::not_ready(older);
      continue;
    }
    // Who holds each row: its keeper, unless an older run in flight rewrites it (the youngest
    // such run, as its rows are the ones this instance reads).
    PiecewiseVersions holder;  // per row: 0 for the master, else slave + 1, plus run << kRunShift
    holder.assign_all(versions_.size(a.field), 0);
    keepers_[a.field].for_each(range, [&](std::int64_t first, std::int64_t last, std::int64_t slave) {
      if (slave >= 0) holder.assign({first, last}, slave + 1);
    });
    for (auto it = rob_.begin(); it != rob_.end() && it->sequence < entry.sequence; ++it) {
      if (it->kind != EntryKind::Instance || it->status == InstanceStatus::Waiting) continue;
      for (const Access& w : *it->accesses) {
        if (w.field != a.field || w.mode != Mode::Write || w.extent != Extent::Partitioned) continue;
        const ElementRange written = access_range(w, it->lo, it->hi, versions_.size(a.field));
        if (overlaps(written, range))
          holder.assign({std::max(written.first, range.first), std::min(written.second, range.second)},
                        (it->run << kRunShift) + it->slave + 1);
      }
    }
    holder.for_each(range, [&](std::int64_t first, std::int64_t last, std::int64_t held) {
      if (held == 0) return;
      const int slave = static_cast<int>((held & ((std::int64_t{1} << kRunShift) - 1)) - 1);
      reads.push_back({a.field, {first, last}, slave, held >> kRunShift});
      kept_by[slave] += last - first;
    });
  }
  if (kept_by.empty()) return Placement::anywhere();
  // Overlapping and adjacent reads of one keeper's rows (a stencil's offsets, each an access of
  // its own on a torus) go as one forward: every message to a busy slave waits its turn.
  std::sort(reads.begin(), reads.end(), [](const Kept& x, const Kept& y) {
    return std::tie(x.field, x.slave, x.writing_run, x.range.first) < std::tie(y.field, y.slave, y.writing_run, y.range.first);
  });
  std::vector<Kept> merged;
  for (const Kept& k : reads) {
    if (!merged.empty()) {
      Kept& last = merged.back();
      if (last.field == k.field && last.slave == k.slave && last.writing_run == k.writing_run &&
          k.range.first <= last.range.second) {
        last.range.second = std::max(last.range.second, k.range.second);
        continue;
      }
    }
    merged.push_back(k);
  }
  reads = std::move(merged);
  const int keeper = std::max_element(kept_by.begin(), kept_by.end(),
                                      [](const auto& x, const auto& y) { return x.second < y.second; })->first;
  Placement placement;
  placement.slave = keeper;
  for (const Kept& k : reads) {
    if (k.slave != keeper) {
      placement.forwards.push_back({k.field, k.range, k.slave, k.writing_run, k.writing_run != 0});
    } else if (k.writing_run != 0) {
      placement.written_there.push_back({k.field, k.range});
    }
  }
  return placement;
}

void KeptRows::forward(const Forward& forward, int to, std::int64_t run) {
  Buffer order;
  const RowsHeader rows{forward.field, forward.rows.first, forward.rows.second, run};
  put_message(order, ForwardOrder{rows, session_.slaves[to].rank, forward.after_run,
                                  static_cast<std::uint8_t>(forward.after_run_ends ? 1 : 0)});
  session_.channel.send(session_.slaves[forward.from].rank, kForward, std::move(order));
  // The keeper says Forwarded once the rows are out: until then it is judged by its silence,
  // as the slave waiting for them, busy, cannot be.
  session_.await_reply(forward.from);
}

bool KeptRows::bring_home(int field, ElementRange range) {
  if (!any_kept(field, range)) return false;
  fetch(field, range);
  return true;
}

bool KeptRows::bring_home(const std::vector<int>& fields) {
  bool fetching = false;
  for (int field : fields) fetching |= bring_home(field, {0, versions_.size(field)});
  return fetching;
}

void KeptRows::bring_everything_home() {
  // Scratch fields are the user's word that nothing outside the program function reads them.
  for (std::size_t f = 0; f < program_.fields.size(); ++f)
    if (program_.fields[f].residence != Residence::Slaves) bring_home(static_cast<int>(f), {0, versions_.size(f)});
}

void KeptRows::fetch(int field, ElementRange range) {
  // One Fetch per keeper for the rows not already asked for.
  std::vector<std::pair<std::int64_t, ElementRange>> wanted;  // keeper, rows
  keepers_[field].for_each(range, [&](std::int64_t first, std::int64_t last, std::int64_t slave) {
    if (slave < 0) return;
    fetching_[field].for_each({first, last}, [&](std::int64_t a, std::int64_t b, std::int64_t asked) {
      if (!asked) wanted.push_back({slave, {a, b}});
    });
  });
  for (const auto& [slave, rows] : wanted) {
    Buffer request;
    request.put<std::uint32_t>(1);
    put_message(request, RowRange{field, rows.first, rows.second});
    session_.channel.send(session_.slaves[slave].rank, kFetch, std::move(request));
    session_.await_reply(static_cast<int>(slave));
    fetching_[field].assign(rows, 1);
    ++fetches_in_flight_;
  }
}

void KeptRows::receive_fetched(int slave, Buffer& body) {
  const auto count = body.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto [field, lo, hi] = get_message<RowRange>(body);
    const FieldInfo& f = field_at(program_, field);
    if (!keeps_rows(field))
      throw ProtocolError(std::string("fetched rows of field '") + f.name + "', which no slave keeps");
    bool asked = true;
    keepers_[field].for_each({lo, hi}, [&](std::int64_t, std::int64_t, std::int64_t keeper) {
      asked = asked && keeper == slave;
    });
    if (!asked)
      throw ProtocolError(std::string("fetched rows of field '") + f.name + "' that this slave does not keep");
    get_bytes_in_place(body, f, [&](Buffer& data) { load_checked_range(f, state_, lo, hi, data); });
    bump_field_generation(field);
    keepers_[field].assign({lo, hi}, -1);  // the master's copy is the committed one again
    fetching_[field].assign({lo, hi}, 0);
    --fetches_in_flight_;
  }
  if (body.remaining() != 0) throw ProtocolError("fetched rows have trailing bytes");
}

}  // namespace mssp
