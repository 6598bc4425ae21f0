#include "versions/field_generation.h"

#include <cstdint>
#include <vector>

#include "mssp/cached.h"

namespace mssp {
namespace {
std::vector<std::uint64_t>& generations() {
  static std::vector<std::uint64_t> counters;
  return counters;
}
}  // namespace

void bump_field_generation(int field) {
  auto& g = generations();
  if (static_cast<std::size_t>(field) >= g.size()) g.resize(field + 1, 0);
  ++g[field];
}

namespace detail {
std::uint64_t field_generation(int field) {
  const auto& g = generations();
  return static_cast<std::size_t>(field) < g.size() ? g[field] : 0;
}
}  // namespace detail
}  // namespace mssp
