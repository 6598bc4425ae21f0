// Kept rows: where the committed copy of each row of a vector field lives. What a partitioned
// write makes stays on the slave that made it (scratch fields always; with
// MSSP_RESIDENCE=owner, the default, every vector field no block reads whole), and the master
// records only who keeps which rows; it fetches them back when its own code, a whole read or
// the caller needs them. See kept_rows.cpp for the rules that keep one committed copy.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "master/reorder_buffer.h"
#include "master/session.h"
#include "versions/field_versions.h"
#include "versions/piecewise_versions.h"

namespace mssp {

// Rows an instance reads that another slave holds: that slave sends them to the instance's.
struct Forward {
  int field;
  ElementRange rows;
  int from;  // the keeper, or the relay of a broadcast tree (master/broadcast_tree.h)
  // `from` sends them once this run of its own has its updates (a relay), or with
  // `after_run_ends` once it has ended (the rows are what it writes); 0: now.
  std::int64_t after_run = 0;
  bool after_run_ends = false;
};

// Rows of `field` that an older run queued on the instance's own slave is writing: it reads
// them there, so they are neither sent nor forwarded.
struct RowsWrittenThere {
  int field;
  ElementRange rows;
};

// Where an instance may run as far as kept rows go.
struct Placement {
  bool ready = true;
  int slave = -1;              // the slave that keeps most of what it reads, or -1: any
  std::int64_t waits_for = 0;  // not ready until this older entry leaves, or 0
  std::vector<Forward> forwards;  // what the other keepers send to `slave`
  std::vector<RowsWrittenThere> written_there;
  static Placement anywhere() { return {}; }
  static Placement not_ready(std::int64_t sequence) { return {false, -1, sequence, {}, {}}; }
};

class KeptRows {
 public:
  KeptRows(MasterSession& session, void* state, const FieldVersions& versions, const ReorderBuffer& rob);

  // A new run of the program function: the master's copy of everything is the committed one.
  void reset(const std::vector<std::int64_t>& sizes);

  bool keeps_rows(int field) const;  // partitioned writes of the field stay on their slave
  bool any_kept(int field, ElementRange range) const;
  // Where `entry` may run: on the slave keeping most of the rows it reads; the rows kept by
  // others go to it slave to slave (forward()). Rows an older instance in flight is writing
  // count as kept by its slave, and go once its run has ended (the caller lets an instance go
  // before its writers commit only when they are settled: ReorderBuffer::settled). `guesses`:
  // it would consume predictions (and so could be squashed).
  Placement placement(const Entry& entry, bool guesses);
  // Whether the older writers in flight of `range` of `field`, which `entry` reads, let it go
  // before they commit: each writes the rows partitioned (they stay on its slave) and is
  // settled. Else the writer to wait for: until it is sent, or until it leaves the buffer.
  struct WriterWait {
    std::int64_t sequence;
    bool until_sent;
  };
  std::optional<WriterWait> wait_for_writers(const Entry& entry, int field, ElementRange range) const;

  // Fetches the kept rows of `range` (of every row of `fields`): whether any had to be asked for.
  bool bring_home(int field, ElementRange range);
  bool bring_home(const std::vector<int>& fields);
  void bring_everything_home();  // when the program function returns: all but scratch fields
  // Orders the keeper (or relay) to send the rows to `to` for its run `run`.
  void forward(const Forward& forward, int to, std::int64_t run);
  int fetches_in_flight() const { return fetches_in_flight_; }
  // A Fetched message from `slave`: its rows are the master's committed copy again.
  void receive_fetched(int slave, Buffer& body);

  // Commits: a whole write brings every row home (the master's copy is the committed one);
  // kept rows of a partitioned write stay on `slave`.
  void whole_written(int field, std::int64_t size);
  void kept(int field, ElementRange range, int slave);
  // The program swapped the two fields (Master::swap): their keepers swap with them. Both keep
  // rows or neither does, and no fetch of them is in flight.
  void swap(int first, int second);

 private:
  // The oldest entry older than `entry` that reads or writes `range` of `field` and is not
  // settled (a settled one has its rows, or will leave them, before a younger run on any slave
  // rewrites them) or, with `branches`, that could squash it (a predicted branch); 0 if none.
  std::int64_t older_toucher(const Entry& entry, int field, ElementRange range, bool branches) const;
  void fetch(int field, ElementRange range);

  MasterSession& session_;
  const Program& program_;
  void* state_;
  const FieldVersions& versions_;
  const ReorderBuffer& rob_;
  const std::vector<bool> read_whole_;  // [field]: some block reads it whole
  // Per field that keeps rows, per element: the slave that keeps its committed value, or -1
  // while the master's copy is the committed one.
  std::vector<PiecewiseVersions> keepers_;
  std::vector<PiecewiseVersions> fetching_;  // 1 where a Fetch for the row is in flight
  int fetches_in_flight_ = 0;
};

}  // namespace mssp
