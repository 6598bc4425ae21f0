// The messages between master and slaves: their tags, the kinds of the field records they
// carry and the checked reads every body goes through. The fixed part of each message is
// defined once, in wire/wire_messages.h, by the struct named here:
//
//   Hello     slave -> master  HelloMessage
//   Run       master -> slave  RunMessage, uint32 n, n x Update {FieldRecord<UpdateKind>, data}
//   Result    slave -> master  ResultMessage, uint32 n, n x Write {FieldRecord<WriteKind>, data}
//   Failure   slave -> master  FailureMessage (the block threw)
//   Heartbeat slave -> master  (empty) while a long block runs
//   Shutdown  master -> slave  ShutdownMessage
//   Fetch     master -> slave  uint32 n, n x RowRange: kept rows wanted back
//   Fetched   slave -> master  uint32 n, n x {RowRange, data}
// Kept partial sums (KeptPartials, ReductionTree), a run's partial named by (field, run):
//   Merge     master -> slave  MergeOrder
//   Send      master -> slave  SendOrder
//   GiveBack  master -> slave  GiveBackOrder
//   Drop      master -> slave  DropOrder
//   Partial   slave -> slave   PartialHeader, bytes data
//   Given     slave -> master  GivenHeader, bytes data
// After a lost slave (master/recovery.h):
//   Welcome   master -> slave  WelcomeMessage, after the hello: the master's pid and host
//   Reset     master -> slave  ResetOrder: drop the runs of the program function's lost run
//   ResetDone slave -> master  ResetDone: what follows is for the run started again
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/master.h"
#include "mssp/program.h"

namespace mssp {

enum Tag : int {
  kHello = 101, kRun, kResult, kFailure, kHeartbeat, kShutdown, kFetch, kFetched,
  kMerge, kSend, kGiveBack, kDrop, kPartial, kGiven, kForward, kRows, kForwarded, kWelcome, kReset, kResetDone, kSwap
};

// Resize: the vector gets a elements. Whole: data is the field. Range: data holds elements [a, b).
enum class UpdateKind : std::uint8_t { Resize, Whole, Range };
// Whole: the field as written. Range: elements [lo, hi). Partial: a reduce(+) partial sum.
// Kept: elements [lo, hi) of a partitioned write, no data: they stay on the slave (a scratch
// field's always, every vector field's under MSSP_RESIDENCE=owner, the default).
// A reduce(+) partial sum of kTreePartialBytes or more, and every partial of a sized loop (a
// Run's leaf > 0), is added in the order of a ReductionTree, a smaller one in chunk order; the size of a field's encoding does not depend on the slave
// count, so neither does the order of the adds. TreePartial: such a partial, sent back (the
// master combines, for a few slaves); KeptPartial: no data, it stays on the slave until the
// master orders it combined there (for many slaves: keep_partials in the Run).
enum class WriteKind : std::uint8_t { Whole, Range, Partial, Kept, TreePartial, KeptPartial };
// Below this a tree of merges costs more messages than it saves.
constexpr std::size_t kTreePartialBytes = 4096;

// The head of one field record of a Run (an Update) or a Result (a Write).
template <class Kind>
struct FieldRecord {
  std::int32_t field;
  Kind kind;
  std::int64_t a, b;  // a range [a, b), or a length in a
};
template <class Kind>
void put_record(Buffer& buffer, const FieldRecord<Kind>& record) {
  buffer.put(record.field);
  buffer.put(record.kind);
  buffer.put(record.a);
  buffer.put(record.b);
}
template <class Kind>
FieldRecord<Kind> get_record(Buffer& buffer) {
  FieldRecord<Kind> record;
  record.field = buffer.get<std::int32_t>();
  record.kind = buffer.get<Kind>();
  record.a = buffer.get<std::int64_t>();
  record.b = buffer.get<std::int64_t>();
  return record;
}

// Loads elements [lo, hi) of a field from `data`; a range outside the field is a ProtocolError.
void load_checked_range(const FieldInfo& field, void* state, std::int64_t lo, std::int64_t hi, Buffer& data);

// Gives a vector field `length` elements, as a Run's Resize says. A length whose elements alone
// would take more than `memory_bytes` (the node's memory: only a corrupt or hostile message
// asks that) is a ProtocolError before anything is allocated.
void resize_checked(const FieldInfo& field, void* state, std::int64_t length, std::uint64_t memory_bytes);

void put_bytes(Buffer& b, const Buffer& bytes);
Buffer get_bytes(Buffer& b);

// A byte string written in place: `write(b)` appends it, and its length, written before it,
// is filled in afterwards. A field is serialized once, straight into the message.
template <class Write>
void put_bytes_in_place(Buffer& b, Write write) {
  const std::size_t at = b.size();
  b.put<std::uint64_t>(0);
  write(b);
  const std::uint64_t size = b.size() - at - sizeof(std::uint64_t);
  std::memcpy(b.bytes().data() + at, &size, sizeof size);
}

// A byte string read in place: `read(b)` must consume exactly its declared length.
template <class Read>
void get_bytes_in_place(Buffer& b, const FieldInfo& field, Read read) {
  const auto size = b.get<std::uint64_t>();
  if (size > b.remaining())
    throw ProtocolError(std::string("data of field '") + field.name + "': " + std::to_string(size) +
                        " bytes, more than the message holds");
  const std::size_t end = b.cursor() + size;
  read(b);
  if (b.cursor() != end)
    throw ProtocolError(std::string("data of field '") + field.name + "' takes " +
                        std::to_string(b.cursor() - (end - size)) + " bytes, its length says " + std::to_string(size));
}
void put_string(Buffer& b, const std::string& s);
std::string get_string(Buffer& b);

// Per field: whether some block reads it whole, or a field it is swapped with
// (Program::swapped_fields). Under MSSP_RESIDENCE=owner the rows of such a field come back with
// each result instead of staying on their slave (master/kept_rows.cpp); master and slave decide
// it from the same tables.
std::vector<bool> fields_read_whole(const Program& program);

// Same tables on both sides: names, shapes and accesses hashed.
std::uint64_t fingerprint(const Program& program);

// Checked lookups: a bad id in a message is a ProtocolError naming it.
const FieldInfo& field_at(const Program& program, std::int64_t id);
const BlockInfo& block_at(const Program& program, std::int64_t id);

// Elements [first, second) of a field (a Whole field is the single element [0, 1)).
using ElementRange = std::pair<std::int64_t, std::int64_t>;

// The elements a partitioned access touches for iterations [lo, hi), clamped to [0, size);
// [0, size) for a whole access.
// An access whose offsets are computed at issue (Access::offsets_at_issue), with one issue's values.
inline void set_halo(Access& access, const Halo& halo) {
  access.first_offset = halo.first_offset;
  access.last_offset = halo.last_offset;
  access.row_length = halo.row_length;
}
// The at-issue values of an issue's accesses, in order, for its Runs: a slave needs them to know
// the rows its partitioned writes cover. decode_halos applies them to the block's declared
// accesses; a count that does not match them is a ProtocolError.
Buffer encode_halos(const std::vector<Access>& issued);
std::vector<Access> decode_halos(const std::vector<Access>& declared, Buffer& halos);

ElementRange access_range(const Access& access, std::int64_t lo, std::int64_t hi,
                                                   std::int64_t size);

}  // namespace mssp
