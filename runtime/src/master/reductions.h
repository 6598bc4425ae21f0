// Partial sums of reduce fields of kTreePartialBytes or more, added in the fixed order of a
// ReductionTree over a loop's chunks, so every bit of a sum is the same for any number of
// slaves. The partials stay on the slaves that made them and merge on this object's orders
// (many slaves), or come back and merge here (a few). See reductions.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "master/reorder_buffer.h"
#include "master/session.h"
#include "partials/kept_partials.h"
#include "partials/reduction_tree.h"

namespace mssp {

class Reductions {
 public:
  Reductions(MasterSession& session, void* state);

  void reset();  // a new run of the program function
  // Whether the slaves keep their partials (RunMessage::keep_partials).
  bool on_slaves() const { return on_slaves_; }

  // A committed chunk's partial: kept by the slave that made it, or its bytes given here.
  void add_kept(const Entry& entry, int field);
  void add_here(const Entry& entry, int field, Buffer bytes);
  // After a commit of loop `occurrence`, which `continues` or not: the trees of a loop that
  // ended are finished, their subtrees' sums asked for. Returns the fields whose sums are in
  // the state now (the caller commits them).
  std::vector<int> finish_after(std::int64_t occurrence, bool continues);
  // A Given message: the field whose sum is in the state now, if it was the last part.
  std::optional<int> receive_sum(Buffer& body);
  // A squashed run's partials are dropped where they are kept.
  void drop(const Entry& entry);

  bool awaiting_sum(int field) const { return reductions_[field].parts_missing > 0; }
  bool awaiting_any() const { return sums_awaited_ != 0; }
  bool any_open() const { return !open_.empty(); }

 private:
  struct FieldReduction {
    ReductionTree tree;            // the partials of one loop, as they commit
    std::int64_t occurrence = 0;   // that loop
    // Finished: the subtrees' sums, folded here once all are in.
    std::vector<KeptPartial> parts;
    std::vector<Buffer> part_sums;
    int parts_missing = 0;
  };
  void add(const Entry& entry, int field, KeptPartial holder);
  void order_merges(int field, const std::vector<PartialMerge>& merges);
  void fold(int field);  // adds the subtrees' sums into the state, right to left

  MasterSession& session_;
  const Program& program_;
  void* state_;
  // Where the tree's merges are done: on the slaves (many of them: the master's link and time
  // are the bottleneck) or on the master (a few: merges between busy slaves wait for them).
  const bool on_slaves_;
  std::unique_ptr<void, void (*)(void*)> scratch_state_;  // the master's merges add in it
  KeptPartials here_;
  std::vector<FieldReduction> reductions_;  // [field]
  std::vector<int> open_;                   // fields whose tree has partials
  int sums_awaited_ = 0;
};

}  // namespace mssp
