// `#pragma mssp cached(FIELD, ...)`: a structure derived from state fields (an Embree BVH),
// built once per node and per version of those fields.
//
// msspc renames the user's function to a builder and emits, for
//   #pragma mssp cached(triangles)  const Bvh& bvh(const Scene& s);
// the wrapper
//   const Bvh& bvh(const Scene& s) { return mssp::cached<&bvh_build>(s, {kTriangles}); }
// where the builder returns the structure by value (or a reference it owns).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace mssp {
namespace detail {
// Changes whenever this process's copy of `field` changes (a load from the master, a local
// block run, a commit on the master).
std::uint64_t field_generation(int field);
}  // namespace detail

template <auto Build, class State>
const auto& cached(const State& state, std::initializer_list<int> fields) {
  using Built = decltype(Build(state));
  using Value = std::remove_cv_t<std::remove_reference_t<Built>>;
  static std::vector<std::uint64_t> built_generations;
  // A builder returning a reference owns its object: keep a pointer; else keep the value.
  static std::conditional_t<std::is_reference_v<Built>, const Value*, std::unique_ptr<Value>> value;
  std::vector<std::uint64_t> generations;
  for (int f : fields) generations.push_back(detail::field_generation(f));
  if (!value || generations != built_generations) {
    if constexpr (std::is_reference_v<Built>) {
      value = &Build(state);
    } else {
      value = std::make_unique<Value>(Build(state));
    }
    built_generations = generations;
  }
  return *value;
}

}  // namespace mssp
