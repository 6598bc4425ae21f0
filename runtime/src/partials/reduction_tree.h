// The fixed order in which the partial sums of one parallel_for are added when they stay on
// the slaves that made them (a reduce field too big to send back per chunk). Chunks arrive in
// program order and are combined as a binary counter combines its bits: two subtrees of the
// same size merge as soon as both exist, and when the last chunk is in, the subtrees left
// (one per set bit of the count) are folded from the right: s0 + (s1 + (... + s_last)). The
// shape depends only on the number of chunks, so the bits of the sum are the same for any
// number of slaves and wherever the adds are done.
#pragma once

#include <cstdint>
#include <vector>

namespace mssp {

// A partial sum: the run that made it, on the slave that keeps it.
struct KeptPartial {
  int slave = -1;
  std::int64_t run = 0;
};

// into += from; `step` counts the merges into `into` before this one: the slave applies them in
// that order (floating-point addition is commutative, not associative).
struct PartialMerge {
  KeptPartial into, from;
  int step = 0;
};

class ReductionTree {
 public:
  bool empty() const { return subtrees_.empty(); }
  // The next chunk's partial; the merges it completes. A chunk of 2^k leaves (a sized loop,
  // master/instance_sizing.h) starts at a multiple of 2^k and comes merged in this tree's order.
  std::vector<PartialMerge> add(KeptPartial chunk, std::int64_t leaves = 1);
  // No more chunks: the subtrees left, oldest first, for the fold. The tree is empty after.
  std::vector<KeptPartial> take_subtrees();

 private:
  struct Subtree {
    KeptPartial holder;
    std::int64_t chunks = 1;
    int merges = 0;  // merged into the holder so far
  };
  PartialMerge merge_top_two();
  std::vector<Subtree> subtrees_;  // sizes strictly decreasing from the bottom
};

}  // namespace mssp
