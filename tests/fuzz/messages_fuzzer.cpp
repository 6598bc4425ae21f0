// libFuzzer target: the runtime's message decoding from arbitrary bytes. Every malformed body
// must end in ProtocolError: never a crash, an out-of-bounds read, or another exception
// (std::length_error and std::bad_alloc included).
//
// The fixed part of each message is decoded by get_message (wire_messages.h), the one decoder
// master and slaves use. What follows a Run or a Result is read inside slave_loop.cpp and
// master_commit.cpp, where it cannot be called alone; this drives what that reading is made
// of, in its order: a counted list of field records (get_record of UpdateKind for a Run,
// WriteKind for a Result), each with its data read in place into a state through the field
// tables (load, load_checked_range, add), and a Run's locals unpacked.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/codec.h"
#include "mssp/program.h"
#include "wire/protocol.h"
#include "wire/wire_messages.h"

namespace {

struct FuzzState {
  std::int32_t count = 0;
  double scale = 0;
  std::array<float, 3> colour{};
  std::vector<double> cells = std::vector<double>(16);
  std::vector<std::vector<std::int32_t>> rows = std::vector<std::vector<std::int32_t>>(4);
  std::vector<std::array<double, 2>> pairs = std::vector<std::array<double, 2>>(8);
};

const mssp::Program& program() {
  static const mssp::Program tables = {
      "fuzz",
      mssp::state_type<FuzzState>(),
      {mssp::field<&FuzzState::count>("count"), mssp::field<&FuzzState::scale>("scale"),
       mssp::field<&FuzzState::colour>("colour"), mssp::field<&FuzzState::cells>("cells"),
       mssp::field<&FuzzState::rows>("rows"), mssp::field<&FuzzState::pairs>("pairs")},
      {},
      {}};
  return tables;
}

// A slave's memory here: a Resize beyond it must be refused before anything is allocated
// (libFuzzer's -malloc_limit_mb, 2 GB, would catch an allocation that was not).
constexpr std::uint64_t kNodeMemoryBytes = 1 << 20;

// A Run's updates, as the slave applies them.
void decode_updates(mssp::Buffer& message, FuzzState& state) {
  const auto count = message.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto update = mssp::get_record<mssp::UpdateKind>(message);
    const mssp::FieldInfo& f = mssp::field_at(program(), update.field);
    if (update.kind == mssp::UpdateKind::Resize) {
      mssp::resize_checked(f, &state, update.a, kNodeMemoryBytes);
      continue;
    }
    mssp::get_bytes_in_place(message, f, [&](mssp::Buffer& data) {
      if (update.kind == mssp::UpdateKind::Whole) {
        f.load(&state, data);
      } else if (update.kind == mssp::UpdateKind::Range) {
        mssp::load_checked_range(f, &state, update.a, update.b, data);
      } else {
        throw mssp::ProtocolError("unknown update kind");
      }
    });
  }
}

// A Result's writes, as the master commits them.
void decode_writes(mssp::Buffer& message, FuzzState& state) {
  const auto count = message.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto write = mssp::get_record<mssp::WriteKind>(message);
    const mssp::FieldInfo& f = mssp::field_at(program(), write.field);
    if (write.kind == mssp::WriteKind::Kept || write.kind == mssp::WriteKind::KeptPartial) continue;
    mssp::get_bytes_in_place(message, f, [&](mssp::Buffer& data) {
      switch (write.kind) {
        case mssp::WriteKind::Whole: f.load(&state, data); break;
        case mssp::WriteKind::Range: mssp::load_checked_range(f, &state, write.a, write.b, data); break;
        case mssp::WriteKind::Partial:
        case mssp::WriteKind::TreePartial:
          if (!f.add) throw mssp::ProtocolError("a partial sum of a field that is not reduced");
          f.add(&state, data);
          break;
        default: throw mssp::ProtocolError("unknown write kind");
      }
    });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t which = data[0] % 9;
  mssp::Buffer message(std::vector<std::uint8_t>(data + 1, data + size));
  FuzzState state;
  try {
    switch (which) {
      case 0: {  // a Run: its fixed part, its locals, its updates
        auto run = mssp::get_message<mssp::RunMessage>(message);
        std::int64_t lo = 0;
        std::vector<double> weights;
        std::vector<std::vector<std::int32_t>> lists;
        mssp::unpack(run.locals, lo, weights, lists);
        decode_updates(message, state);
        break;
      }
      case 1:  // a Result: its fixed part, its writes
        mssp::get_message<mssp::ResultMessage>(message);
        decode_writes(message, state);
        break;
      case 2:
        mssp::get_message<mssp::HelloMessage>(message);
        break;
      case 3:
        mssp::get_message<mssp::FailureMessage>(message);
        break;
      case 4: {  // a Fetched: kept rows coming back, each with its data
        const auto count = message.get<std::uint32_t>();
        for (std::uint32_t i = 0; i < count; ++i) {
          const auto rows = mssp::get_message<mssp::RowRange>(message);
          mssp::load_checked_range(mssp::field_at(program(), rows.field), &state, rows.lo, rows.hi, message);
        }
        break;
      }
      case 5: {  // a partial sum between slaves, or given back to the master
        const auto header = mssp::get_message<mssp::PartialHeader>(message);
        const mssp::FieldInfo& f = mssp::field_at(program(), header.field);
        mssp::Buffer bytes = mssp::get_bytes(message);
        if (f.add) f.add(&state, bytes);
        break;
      }
      case 6:
        mssp::get_message<mssp::MergeOrder>(message);
        mssp::get_message<mssp::SendOrder>(message);
        mssp::get_message<mssp::ForwardOrder>(message);
        break;
      case 7: {  // kept rows from another slave, with their data
        const auto rows = mssp::get_message<mssp::RowsHeader>(message);
        mssp::Buffer bytes = mssp::get_bytes(message);
        mssp::load_checked_range(mssp::field_at(program(), rows.field), &state, rows.lo, rows.hi, bytes);
        break;
      }
      default:
        mssp::get_message<mssp::GiveBackOrder>(message);
        mssp::get_message<mssp::DropOrder>(message);
        mssp::get_message<mssp::GivenHeader>(message);
        mssp::get_message<mssp::WelcomeMessage>(message);
        mssp::get_message<mssp::ShutdownMessage>(message);
        mssp::get_message<mssp::ResetOrder>(message);
        mssp::get_message<mssp::ResetDone>(message);
        break;
    }
  } catch (const mssp::ProtocolError&) {
  }
  return 0;
}
