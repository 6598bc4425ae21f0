#include "partials/reduction_tree.h"

#include <stdexcept>
#include <string>

namespace mssp {

PartialMerge ReductionTree::merge_top_two() {
  const Subtree right = subtrees_.back();
  subtrees_.pop_back();
  Subtree& left = subtrees_.back();
  const PartialMerge merge{left.holder, right.holder, left.merges++};
  left.chunks += right.chunks;
  return merge;
}

std::vector<PartialMerge> ReductionTree::add(KeptPartial chunk, std::int64_t leaves) {
  if (leaves < 1 || (leaves & (leaves - 1)) != 0 || (!subtrees_.empty() && subtrees_.back().chunks < leaves))
    throw std::logic_error("reduction tree: a chunk of " + std::to_string(leaves) +
                           " leaves that is not an aligned power of two");
  subtrees_.push_back({chunk, leaves, 0});
  std::vector<PartialMerge> merges;
  while (subtrees_.size() >= 2 && subtrees_[subtrees_.size() - 2].chunks == subtrees_.back().chunks)
    merges.push_back(merge_top_two());
  return merges;
}

std::vector<KeptPartial> ReductionTree::take_subtrees() {
  if (subtrees_.empty()) throw std::logic_error("reduction tree: finished without a chunk");
  std::vector<KeptPartial> holders;
  for (const Subtree& s : subtrees_) holders.push_back(s.holder);
  subtrees_.clear();
  return holders;
}

}  // namespace mssp
