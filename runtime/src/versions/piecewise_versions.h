// The versions of one field's elements, stored as runs of equal values: blocks write whole
// fields or contiguous chunks, so a field of thousands of elements is a handful of runs and
// every query costs the number of runs it crosses, not the number of elements.
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

namespace mssp {

class PiecewiseVersions {
 public:
  using Range = std::pair<std::int64_t, std::int64_t>;  // [first, second)

  // `size` elements, every one at `value`.
  void assign_all(std::int64_t size, std::int64_t value);
  // Grows (new elements at `value`) or shrinks to `size`.
  void resize(std::int64_t size, std::int64_t value);
  std::int64_t size() const { return size_; }

  void assign(Range range, std::int64_t value);
  // Elements in `range` holding `from` get `to`.
  void replace(Range range, std::int64_t from, std::int64_t to);
  // Copies `source`'s values over `range` (both have the same size).
  void copy_from(const PiecewiseVersions& source, Range range);

  // Calls visit(first, second, value) for each run inside `range`, clipped to it, in order.
  template <class Visit>
  void for_each(Range range, Visit visit) const {
    range.first = std::max<std::int64_t>(range.first, 0);
    range.second = std::min(range.second, size_);
    if (range.first >= range.second) return;
    auto it = runs_.upper_bound(range.first);
    --it;  // the run holding range.first (a key at 0 always exists when size_ > 0)
    for (; it != runs_.end() && it->first < range.second; ++it) {
      const auto next = std::next(it);
      const std::int64_t end = next == runs_.end() ? size_ : next->first;
      visit(std::max(it->first, range.first), std::min(end, range.second), it->second);
    }
  }

  // Maximal runs inside `range` where this and `other` differ.
  std::vector<Range> differences(const PiecewiseVersions& other, Range range) const;
  std::int64_t count_differences(const PiecewiseVersions& other, Range range) const;

 private:
  // Calls visit(first, second) for each run inside `range` where this and `other` differ.
  template <class Visit>
  void for_each_difference(const PiecewiseVersions& other, Range range, Visit visit) const {
    for_each(range, [&](std::int64_t a, std::int64_t b, std::int64_t mine) {
      other.for_each({a, b}, [&](std::int64_t c, std::int64_t d, std::int64_t theirs) {
        if (mine != theirs) visit(c, d);
      });
    });
  }
  // A run boundary at `position` (0 < position < size_), so edits can start or stop there.
  void split_at(std::int64_t position);
  // Joins the runs around `position` when they hold the same value.
  void merge_at(std::int64_t position);

  std::map<std::int64_t, std::int64_t> runs_;  // first element of a run -> its value
  std::int64_t size_ = 0;
};

}  // namespace mssp
