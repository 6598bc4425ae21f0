#include "versions/field_versions.h"

#include <utility>

namespace mssp {

FieldVersions::FieldVersions(std::size_t fields, int slaves)
    : committed_(fields), held_(slaves, std::vector<PiecewiseVersions>(fields)) {}

void FieldVersions::reset(const std::vector<std::int64_t>& sizes, std::int64_t version) {
  for (std::size_t f = 0; f < committed_.size(); ++f) committed_[f].assign_all(sizes[f], version);
  for (auto& slave : held_)
    for (std::size_t f = 0; f < slave.size(); ++f) slave[f].assign_all(sizes[f], 0);
}

void FieldVersions::resize(int field, std::int64_t size, std::int64_t version) {
  committed_[field].resize(size, version);
  for (auto& slave : held_) slave[field].resize(size, 0);
}

std::vector<ElementRange> FieldVersions::stale(int slave, int field, ElementRange range) const {
  return held_[slave][field].differences(committed_[field], range);
}

std::int64_t FieldVersions::stale_count(int slave, int field, ElementRange range) const {
  return held_[slave][field].count_differences(committed_[field], range);
}

void FieldVersions::mark_sent(int slave, int field, ElementRange range) {
  held_[slave][field].copy_from(committed_[field], range);
}

void FieldVersions::mark_rewriting(int slave, int field, ElementRange range, std::int64_t run) {
  held_[slave][field].assign(range, -run);
}

void FieldVersions::commit(int field, ElementRange range, std::int64_t version, int slave, std::int64_t run) {
  committed_[field].assign(range, version);
  if (slave >= 0) held_[slave][field].replace(range, -run, version);
}

void FieldVersions::swap(int first, int second) {
  std::swap(committed_[first], committed_[second]);
  for (auto& held : held_) std::swap(held[first], held[second]);
}

}  // namespace mssp
