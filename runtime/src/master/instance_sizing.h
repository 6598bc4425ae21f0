// How a parallel_for without chunk() is cut into instances (BlockInfo::chunk == kAutoChunk),
// and how many chunks of a parallel_for with chunk(N) one instance runs.
//
// An instance's length is chosen as the loop is fed into the reorder buffer: big enough that
// the round trip to a slave is small against its work (kMinInstanceSeconds, by the block's
// measured cost per iteration), small enough that every slave gets a few (kInstancesPerSlave)
// for balance. 64 iterations a chunk, the old default, had made a 250 000-iteration stencil
// 15 million instances and 150 times slower than the sequential program.
//
// A loop is divided into leaves: fixed runs of `leaf` iterations that depend only on the trip
// count, and an instance covers an aligned run of 2^k leaves. So the instances of two loops of
// the same length nest whatever their lengths, and each goes to the slave that owns its first
// leaf (home()): the rows one loop writes are on the slave where the next loop reads them.
//
// Sizing must not change a reduction's bits: the slave runs each leaf into a zeroed partial and
// merges them as a binary counter does (partials/reduction_tree.h), so what it sends is exactly the
// subtree the master's tree would have built from 2^k one-leaf instances. The sum has the same
// bits for any number of slaves and any instance lengths.
//
// chunk(N) fixes the unit of the loop: N iterations, whose partial sums the master adds in
// chunk order. A user's chunk(16) on a 500-row grid made instances of 16 us each, far below a
// round trip; so an instance runs as many whole chunks as the sizing above wants, and its slave
// sends back each chunk's partial sums on their own (only for loops whose reduced fields have a
// fixed size below kTreePartialBytes, which the master adds in chunk order): the same adds in
// the same order as one chunk per instance.
#pragma once

#include <cstdint>

#include "mssp/program.h"  // kAutoChunk

namespace mssp {

struct LoopCut {
  std::int64_t lo = 0, hi = 0;  // the loop's iterations
  std::int64_t leaf = 0;        // iterations per leaf; 0: instances of chunk() iterations, no leaves
  // With chunk(N) and leaf == 0: N when an instance may be a run of several whole chunks (sized
  // as above; each chunk's partial sums still come back on their own), 0 when it is one chunk.
  std::int64_t chunk = 0;
};

class InstanceSizer {
 public:
  static constexpr double kMinInstanceSeconds = 1e-3;
  static constexpr std::int64_t kInstancesPerSlave = 4;
  // Leaves per loop: enough that 128 slaves get a few instances each, few enough that zeroing
  // and merging a partial per leaf stays small against the loop.
  static constexpr std::int64_t kLeavesPerLoop = 1024;

  // `forced_iterations` > 0 fixes every instance's length (MSSP_INSTANCE_ITERATIONS, for tests).
  InstanceSizer(int slaves, std::int64_t forced_iterations) : slaves_(slaves), forced_(forced_iterations) {}

  static LoopCut cut(std::int64_t lo, std::int64_t hi);
  // The end of the instance that starts at `next` (lo <= next < hi); `seconds_per_iteration`
  // is the block's measured cost, or < 0 while unknown.
  std::int64_t instance_end(const LoopCut& loop, std::int64_t next, double seconds_per_iteration) const;
  // The leaves of the subtree an instance [lo, hi) of the loop stands for: a power of two (the
  // loop's last instance may run fewer), or 1 without leaves.
  static std::int64_t leaves_of(std::int64_t leaf, std::int64_t lo, std::int64_t hi);
  // The slave that owns the instance starting at `first`: the loop's leaves (its iterations,
  // for a loop with chunk()) in `slaves` equal shares, in order.
  int home(const LoopCut& loop, std::int64_t first) const;

 private:
  std::int64_t wanted_iterations(std::int64_t trip_count, double seconds_per_iteration) const;
  std::int64_t chunk_run_end(const LoopCut& loop, std::int64_t next, std::int64_t wanted) const;
  int slaves_;
  std::int64_t forced_;
};

}  // namespace mssp
