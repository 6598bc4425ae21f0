#include "versions/piecewise_versions.h"

#include <algorithm>

namespace mssp {

void PiecewiseVersions::assign_all(std::int64_t size, std::int64_t value) {
  runs_.clear();
  size_ = size;
  if (size_ > 0) runs_[0] = value;
}

void PiecewiseVersions::resize(std::int64_t size, std::int64_t value) {
  if (size <= 0) return assign_all(0, value);
  if (size_ == 0) return assign_all(size, value);
  if (size < size_) {
    runs_.erase(runs_.lower_bound(size), runs_.end());
    size_ = size;
    return;
  }
  const std::int64_t old_size = size_;
  size_ = size;
  if (size > old_size) {
    runs_[old_size] = value;
    merge_at(old_size);
  }
}

void PiecewiseVersions::split_at(std::int64_t position) {
  if (position <= 0 || position >= size_) return;
  auto it = runs_.upper_bound(position);
  --it;
  if (it->first != position) runs_.emplace_hint(std::next(it), position, it->second);
}

void PiecewiseVersions::merge_at(std::int64_t position) {
  const auto it = runs_.find(position);
  if (it == runs_.end() || it == runs_.begin()) return;
  if (std::prev(it)->second == it->second) runs_.erase(it);
}

void PiecewiseVersions::assign(Range range, std::int64_t value) {
  range.first = std::max<std::int64_t>(range.first, 0);
  range.second = std::min(range.second, size_);
  if (range.first >= range.second) return;
  split_at(range.first);
  split_at(range.second);
  runs_.erase(runs_.lower_bound(range.first), runs_.lower_bound(range.second));
  runs_[range.first] = value;
  merge_at(range.second);
  merge_at(range.first);
}

void PiecewiseVersions::replace(Range range, std::int64_t from, std::int64_t to) {
  std::vector<Range> matching;
  for_each(range, [&](std::int64_t a, std::int64_t b, std::int64_t value) {
    if (value == from) matching.emplace_back(a, b);
  });
  for (const Range& r : matching) assign(r, to);
}

void PiecewiseVersions::copy_from(const PiecewiseVersions& source, Range range) {
  std::vector<std::pair<Range, std::int64_t>> pieces;
  source.for_each(range, [&](std::int64_t a, std::int64_t b, std::int64_t value) { pieces.push_back({{a, b}, value}); });
  for (const auto& [r, value] : pieces) assign(r, value);
}

std::vector<PiecewiseVersions::Range> PiecewiseVersions::differences(const PiecewiseVersions& other,
                                                                     Range range) const {
  std::vector<Range> runs;
  for_each_difference(other, range, [&](std::int64_t first, std::int64_t second) {
    if (!runs.empty() && runs.back().second == first) {
      runs.back().second = second;
    } else {
      runs.emplace_back(first, second);
    }
  });
  return runs;
}

std::int64_t PiecewiseVersions::count_differences(const PiecewiseVersions& other, Range range) const {
  std::int64_t count = 0;
  for_each_difference(other, range, [&](std::int64_t first, std::int64_t second) { count += second - first; });
  return count;
}

}  // namespace mssp
