#include "field_versions.h"

#include <algorithm>

namespace mssp {

FieldVersions::FieldVersions(std::size_t fields, int slaves)
    : committed_(fields), held_(slaves, std::vector<std::vector<std::int64_t>>(fields)) {}

void FieldVersions::reset(const std::vector<std::int64_t>& sizes, std::int64_t version) {
  for (std::size_t f = 0; f < committed_.size(); ++f) committed_[f].assign(sizes[f], version);
  for (auto& slave : held_)
    for (std::size_t f = 0; f < slave.size(); ++f) slave[f].assign(sizes[f], 0);
}

void FieldVersions::resize(int field, std::int64_t size, std::int64_t version) {
  committed_[field].resize(size, version);
  for (auto& slave : held_) slave[field].resize(size, 0);
}

std::vector<ElementRange> FieldVersions::stale(int slave, int field, ElementRange range) const {
  std::vector<ElementRange> runs;
  const auto& held = held_[slave][field];
  const auto& committed = committed_[field];
  for (std::int64_t i = range.first; i < range.second; ++i) {
    if (held[i] == committed[i]) continue;
    if (!runs.empty() && runs.back().second == i) {
      ++runs.back().second;
    } else {
      runs.emplace_back(i, i + 1);
    }
  }
  return runs;
}

std::int64_t FieldVersions::stale_count(int slave, int field, ElementRange range) const {
  const auto& held = held_[slave][field];
  const auto& committed = committed_[field];
  std::int64_t count = 0;
  for (std::int64_t i = range.first; i < range.second; ++i) count += held[i] != committed[i];
  return count;
}

void FieldVersions::mark_sent(int slave, int field, ElementRange range) {
  std::copy(committed_[field].begin() + range.first, committed_[field].begin() + range.second,
            held_[slave][field].begin() + range.first);
}

void FieldVersions::mark_rewriting(int slave, int field, ElementRange range, std::int64_t run) {
  std::fill(held_[slave][field].begin() + range.first, held_[slave][field].begin() + range.second, -run);
}

void FieldVersions::commit(int field, ElementRange range, std::int64_t version, int slave, std::int64_t run) {
  std::fill(committed_[field].begin() + range.first, committed_[field].begin() + range.second, version);
  if (slave < 0) return;
  auto& held = held_[slave][field];
  for (std::int64_t i = range.first; i < range.second; ++i)
    if (held[i] == -run) held[i] = version;
}

}  // namespace mssp
