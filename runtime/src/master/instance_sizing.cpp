#include "master/instance_sizing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mssp {
namespace {
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return (a + b - 1) / b; }
}  // namespace

LoopCut InstanceSizer::cut(std::int64_t lo, std::int64_t hi) {
  return {lo, hi, std::max<std::int64_t>(1, ceil_div(hi - lo, kLeavesPerLoop))};
}

int InstanceSizer::home(const LoopCut& loop, std::int64_t first) const {
  const std::int64_t leaf = std::max<std::int64_t>(1, loop.leaf);  // a loop with chunk(): its iterations
  const std::int64_t leaf_count = ceil_div(loop.hi - loop.lo, leaf);
  return static_cast<int>((first - loop.lo) / leaf * slaves_ / leaf_count);
}

std::int64_t InstanceSizer::wanted_iterations(std::int64_t trip_count, double seconds_per_iteration) const {
  if (forced_ > 0) return forced_;
  const std::int64_t balanced = ceil_div(trip_count, kInstancesPerSlave * slaves_);
  if (seconds_per_iteration < 0) return balanced;  // not measured yet: a few per slave
  // A loop too short for a few instances of kMinInstanceSeconds each gets fewer, longer ones,
  // but still one per slave.
  const double for_min_seconds =
      seconds_per_iteration > 0 ? std::ceil(kMinInstanceSeconds / seconds_per_iteration)
                                : std::numeric_limits<double>::infinity();
  const std::int64_t one_per_slave = ceil_div(trip_count, slaves_);
  const std::int64_t long_enough =
      for_min_seconds >= static_cast<double>(one_per_slave) ? one_per_slave : static_cast<std::int64_t>(for_min_seconds);
  return std::max(balanced, long_enough);
}

std::int64_t InstanceSizer::instance_end(const LoopCut& loop, std::int64_t next, double seconds_per_iteration) const {
  const std::int64_t wanted = std::max<std::int64_t>(1, wanted_iterations(loop.hi - loop.lo, seconds_per_iteration));
  if (loop.leaf == 0 && loop.chunk > 0) return chunk_run_end(loop, next, wanted);
  if (loop.leaf == 0) return std::min(loop.hi, next + wanted);
  // An aligned run of 2^k leaves is one subtree of the loop's reduction tree. At the end of
  // the loop the run is cut short: its leaves are a forest, which the slave folds from the
  // right as the tree folds what is left when the last chunk is in (partials/reduction_tree.h), so the
  // loop's tail is one instance rather than ten ever smaller ones. The run is the power of two
  // nearest to what is wanted (rounding down would halve a slave's share); a forced length is
  // an upper bound.
  const std::int64_t index = (next - loop.lo) / loop.leaf;
  const std::int64_t most = forced_ > 0 ? wanted : wanted + wanted / 2;
  std::int64_t leaves = 1;
  while (leaves * 2 * loop.leaf <= most) leaves *= 2;
  while (index % leaves != 0) leaves /= 2;
  return std::min(loop.hi, loop.lo + (index + leaves) * loop.leaf);
}

std::int64_t InstanceSizer::chunk_run_end(const LoopCut& loop, std::int64_t next, std::int64_t wanted) const {
  // Runs stay inside the share of one slave (home()), where the loops over the same range
  // leave their rows, and split that share into about as many runs as the wanted length asks.
  const std::int64_t trip_count = loop.hi - loop.lo;
  const std::int64_t share = std::min<std::int64_t>(slaves_ - 1, home(loop, next)) + 1;
  const std::int64_t share_end = loop.lo + ceil_div(share * trip_count, slaves_);
  const std::int64_t chunks_in_share =
      std::max<std::int64_t>(1, ceil_div(std::min(loop.hi, share_end) - next, loop.chunk));
  const double wanted_chunks = std::max(1.0, static_cast<double>(wanted) / static_cast<double>(loop.chunk));
  const std::int64_t runs = std::max<std::int64_t>(1, std::llround(static_cast<double>(chunks_in_share) / wanted_chunks));
  return std::min(loop.hi, next + ceil_div(chunks_in_share, runs) * loop.chunk);
}

std::int64_t InstanceSizer::leaves_of(std::int64_t leaf, std::int64_t lo, std::int64_t hi) {
  if (leaf == 0) return 1;
  std::int64_t leaves = 1;  // the tail's forest stands for the subtree it would have completed
  while (leaves < ceil_div(hi - lo, leaf)) leaves *= 2;
  return leaves;
}

}  // namespace mssp
