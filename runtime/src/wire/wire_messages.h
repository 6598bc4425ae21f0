// The fixed part of every message between master and slaves, each defined once. A message's
// `fields(io, m)` lists its members in wire order; put_message writes them with that list and
// get_message reads them with the same list, so the encoder and the decoder cannot disagree.
// What follows the fixed part, when anything does, is said beside each struct: counted lists
// of FieldRecords (wire/protocol.h) with their data, or the bytes of a partial sum.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mssp/progress.h"
#include "wire/protocol.h"

namespace mssp {

// slave -> master, first: who it is and which program's tables it has.
struct HelloMessage {
  std::int32_t pid = 0;
  std::uint64_t fingerprint = 0;
  std::string host;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.pid, m.fingerprint, m.host); }
};

// master -> slave, after every hello: who the master is, so that a slave whose master is gone
// ends (the launcher keeps the other ranks running when one is lost: master/recovery.h).
struct WelcomeMessage {
  std::int32_t pid = 0;
  std::string host;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.pid, m.host); }
};

// master -> slave, last: end. With lost_rank 1, a rank of the job was lost, and MPI must not be
// finalized (process/process_world.h, note_lost_rank).
struct ShutdownMessage {
  std::uint8_t lost_rank = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.lost_rank); }
};

// master -> slave, handled at once: the slave of rank lost_rank is gone and the program function
// runs again from its start (master/recovery.h). Drop every queued run and order, the rows and
// partial sums kept for them, and what is still on its way to lost_rank; answered by a
// ResetDone with the same epoch, after which everything this slave sends is for the new run.
struct ResetOrder {
  std::int64_t epoch = 0;
  std::int32_t lost_rank = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.epoch, m.lost_rank); }
};
struct ResetDone {
  std::int64_t epoch = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.epoch); }
};

// master -> slave: run iterations [lo, hi) of a block. Followed by uint32 n and n Updates
// {FieldRecord<UpdateKind>, data}: what the slave's copy of the state lacks.
struct RunMessage {
  std::int64_t run = 0;
  std::int32_t block = 0;
  std::int64_t lo = 0, hi = 0;
  Buffer locals;
  Buffer halos;  // encode_halos: the offsets and row lengths computed at issue
  std::uint8_t keep_partials = 0;  // big partial sums stay here (KeptPartial)
  std::int64_t leaf = 0;   // iterations per reduction leaf of a sized loop (master/instance_sizing.h); 0: one partial
  std::int64_t chunk = 0;  // iterations per chunk of a run of chunks: a Partial per chunk; 0: one partial
  std::uint8_t keep_rows = 0;  // partitioned writes stay here and come back as Kept
  std::uint32_t rows_from_peers = 0;  // Rows messages from other slaves the run waits for
  template <class Io, class Self>
  static void fields(Io& io, Self& m) {
    io(m.run, m.block, m.lo, m.hi, m.locals, m.halos, m.keep_partials, m.leaf, m.chunk, m.keep_rows, m.rows_from_peers);
  }
};

// slave -> master: a run's writes. Followed by uint32 n and n Writes {FieldRecord<WriteKind>,
// data}. The master reads this part when the result arrives, the writes when it commits.
struct ResultMessage {
  std::int64_t run = 0;
  double seconds = 0;  // the block's own run time
  std::string out, err;  // what the block printed (slave/block_output.h): printed at commit
  std::vector<Progress> progress;  // its progress reports (mssp/progress.h): shown at commit
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.run, m.seconds, m.out, m.err, m.progress); }
};

// slave -> master: the block threw; or, instead of the hello, a setting it refused (run -1).
struct FailureMessage {
  std::int64_t run = 0;
  std::string what;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.run, m.what); }
};

// Fetch (master -> slave): uint32 n, n of these, the kept rows wanted back. Fetched (slave ->
// master): uint32 n, n of these each followed by the rows' data.
struct RowRange {
  std::int32_t field = 0;
  std::int64_t lo = 0, hi = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.lo, m.hi); }
};

// Kept rows that go from slave to slave (master/kept_rows.h).
// slave -> slave: rows [lo, hi) of `field` for run `run`; followed by their data. Then
// Forwarded (slave -> master, no body): the rows are on their way.
struct RowsHeader {
  std::int32_t field = 0;
  std::int64_t lo = 0, hi = 0;
  std::int64_t run = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.lo, m.hi, m.run); }
};
// master -> slave: send the Rows message `rows` from your copy (you keep them, or you were sent
// them) to the slave of rank to_rank, once the run `after_run` of yours has taken its updates,
// or with after_run_ends once it has ended (0: now). A field going down a tree
// (master/broadcast_tree.h) reaches a relay in a run that may still wait in its queue; kept
// rows are committed where they are at once, or are what a run in flight here writes
// (master/kept_rows.h).
struct ForwardOrder {
  RowsHeader rows;
  std::int32_t to_rank = 0;
  std::int64_t after_run = 0;
  std::uint8_t after_run_ends = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) {
    io(m.rows.field, m.rows.lo, m.rows.hi, m.rows.run, m.to_rank, m.after_run, m.after_run_ends);
  }
};

// Kept partial sums (partials/kept_partials.h, partials/reduction_tree.h); a run's partial is named by (field, run).
// master -> slave: merge `step` into (field, into) is (field, from), kept here or on its way
// from another slave as a Partial.
struct MergeOrder {
  std::int32_t field = 0;
  std::int64_t into = 0;
  std::int32_t step = 0;
  std::int64_t from = 0;
  std::uint8_t from_here = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.into, m.step, m.from, m.from_here); }
};
// master -> slave: send (field, run) to the slave of rank to_rank, as merge `step` into `into`.
struct SendOrder {
  std::int32_t field = 0;
  std::int64_t run = 0;
  std::int32_t to_rank = 0;
  std::int64_t into = 0;
  std::int32_t step = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.run, m.to_rank, m.into, m.step); }
};
// master -> slave: the whole sum (field, run), once complete. Answered by a Given.
struct GiveBackOrder {
  std::int32_t field = 0;
  std::int64_t run = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.run); }
};
// master -> slave, handled at once: the program swapped two vector fields of the same type
// (Master::swap); the slave swaps its copies. Sent when every run sent before it has answered,
// so no run, order or rows in flight still names the fields by their old names.
struct SwapOrder {
  std::int32_t first = 0, second = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.first, m.second); }
};
// master -> slave: the run was squashed; its kept partials go.
struct DropOrder {
  std::int64_t run = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.run); }
};
// slave -> slave: a partial for merge `step` into (field, into); followed by its bytes.
struct PartialHeader {
  std::int32_t field = 0;
  std::int64_t into = 0;
  std::int32_t step = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.into, m.step); }
};
// slave -> master: the whole sum (field, run) a GiveBack asked for; followed by its bytes.
struct GivenHeader {
  std::int32_t field = 0;
  std::int64_t run = 0;
  template <class Io, class Self>
  static void fields(Io& io, Self& m) { io(m.field, m.run); }
};

namespace wire_detail {
class Writer {
 public:
  explicit Writer(Buffer& buffer) : buffer_(buffer) {}
  template <class... T>
  void operator()(const T&... values) { (put(values), ...); }

 private:
  void put(const Buffer& bytes) { put_bytes(buffer_, bytes); }
  void put(const std::string& text) { put_string(buffer_, text); }
  void put(const std::vector<Progress>& reports) {
    buffer_.put(static_cast<std::uint32_t>(reports.size()));
    for (const Progress& report : reports) (*this)(report.stage, report.done, report.total);
  }
  template <class T>
  void put(const T& value) { buffer_.put(value); }
  Buffer& buffer_;
};

class Reader {
 public:
  explicit Reader(Buffer& buffer) : buffer_(buffer) {}
  template <class... T>
  void operator()(T&... values) { (get(values), ...); }

 private:
  void get(Buffer& bytes) { bytes = get_bytes(buffer_); }
  void get(std::string& text) { text = get_string(buffer_); }
  void get(std::vector<Progress>& reports) {
    const auto count = buffer_.get<std::uint32_t>();
    // Each report takes at least its string's length and two counts: a count the message
    // cannot hold is refused before anything is allocated.
    if (count > buffer_.remaining() / kSmallestReportBytes)
      throw ProtocolError("result claims " + std::to_string(count) + " progress reports, more than it holds");
    reports.resize(count);
    for (Progress& report : reports) (*this)(report.stage, report.done, report.total);
  }
  static constexpr std::size_t kSmallestReportBytes = sizeof(std::uint64_t) + 2 * sizeof(std::int64_t);
  template <class T>
  void get(T& value) { value = buffer_.get<T>(); }
  Buffer& buffer_;
};
}  // namespace wire_detail

template <class Message>
void put_message(Buffer& buffer, const Message& message) {
  wire_detail::Writer writer(buffer);
  Message::fields(writer, message);
}

template <class Message>
Message get_message(Buffer& buffer) {
  Message message;
  wire_detail::Reader reader(buffer);
  Message::fields(reader, message);
  return message;
}

}  // namespace mssp
