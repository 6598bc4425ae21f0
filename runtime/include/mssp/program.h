// The tables msspc generates, one set per program: fields of the state, blocks, branch sites.
// They are plain data with function pointers, so the runtime handles any state type.
//
//   static const mssp::Program program = {
//       "heat",
//       mssp::state_type<Heat>(),
//       {mssp::field<&Heat::n>("n"), mssp::field<&Heat::cells>("cells"), ...},
//       {{"relax", mssp::BlockKind::ParallelFor, 64,
//         {{kCells, mssp::Mode::Read, mssp::Extent::Partitioned, -1, 1},
//          {kNext, mssp::Mode::Write, mssp::Extent::Partitioned},
//          {kTotal, mssp::Mode::Reduce}},
//         {{kBias, mssp::Predictor::Stride}},
//         "heat.cpp:31:5", &relax_slave}},
//       {"heat.cpp:28:3 (while)"}};
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/codec.h"
#include "mssp/huge_pages.h"
#include "mssp/vocabulary.h"

namespace mssp {

// Where the committed value of a field lives. Master: every write comes back to the master.
// Slaves (`#pragma mssp program scratch(f)`): the rows a block writes stay on the slave that
// wrote them, and the blocks that read them run there; they come back to the master only when
// a block needs them elsewhere (the paper kept intersection lists on a disk).
enum class Residence : std::uint8_t { Master, Slaves };

// What a speculate() input is, for the value predictors (only arithmetic scalars qualify).
enum class ScalarKind : std::uint8_t { None, Signed, Unsigned, Floating };

struct FieldInfo {
  const char* name;
  FieldShape shape;
  ScalarKind scalar;
  std::uint8_t scalar_bytes;  // sizeof the scalar, 0 when scalar == None
  void (*save)(const void* state, Buffer&);
  void (*load)(void* state, Buffer&);
  // Elements or rows of a vector field (1 for a Whole field, whose single "element" is itself).
  std::int64_t (*size)(const void* state);
  void (*resize)(void* state, std::int64_t size);
  void (*save_range)(const void* state, std::int64_t lo, std::int64_t hi, Buffer&);
  void (*load_range)(void* state, std::int64_t lo, std::int64_t hi, Buffer&);
  // reduce() support, for the field's ReduceOp: zero sets the identity, add combines a
  // partial; nullptr when the field's type is not reducible.
  void (*zero)(void* state);
  void (*add)(void* state, Buffer& partial);
  Residence residence;
  // sizeof an element of a vector field (the field's own for a Whole one): what a length
  // costs before any element holds data of its own.
  std::size_t element_bytes;
  // The field in a state, and swapping two objects of its type: two fields whose swap_values
  // are the same function have the same type, and a swap of them (Master::swap) renames them.
  void* (*address)(void* state);
  void (*swap_values)(void* first, void* second);
};

enum class Mode : std::uint8_t { Read, Write, Reduce };
// Whole: the entire field. Partitioned (vector fields only): iteration i touches the row of
// row_length elements [i * row_length, (i + 1) * row_length) widened by the offsets, so the
// instance with iteration range [lo, hi) touches the elements
// [lo * row_length + first_offset, hi * row_length + last_offset), clamped to the vector's
// bounds: a halo around its rows. With row_length 1 that is f[i + c] for
// first_offset <= c <= last_offset; with row_length n, a flat 2-D array f[i * n + j] with
// 0 <= j < n (first_offset = last_offset = c for f[i * n + c + j]).
enum class Extent : std::uint8_t { Whole, Partitioned };

// One inferred access; a read-modify-write of f[i] is two accesses (Read and Write).
// A Reduce access is always whole: the slave runs the block on a zeroed copy of the field and
// sends that partial sum back; the master adds partials in chunk order.
struct Access {
  int field;
  Mode mode;
  Extent extent = Extent::Whole;
  std::int64_t first_offset = 0;
  std::int64_t last_offset = 0;
  // The offsets (and the row length) are loop-invariant values rather than constants (f[i - n],
  // f[i * n + j]): the step function computes them at each issue and passes them to
  // Master::issue, one Halo for each such access in the order of BlockInfo::accesses.
  bool offsets_at_issue = false;
  std::int64_t row_length = 1;  // elements per iteration
};

struct Speculation {
  int field;  // an arithmetic scalar field (ScalarKind != None)
  Predictor predictor;
};

// BlockInfo::chunk of a parallel_for written without chunk(): the runtime sizes its instances
// by measured cost (runtime/README.md, "Sized instances").
constexpr std::int64_t kAutoChunk = 0;

struct BlockInfo {
  const char* name;
  BlockKind kind;
  std::int64_t chunk;  // iterations per instance for a parallel_for (or kAutoChunk), else 1
  std::vector<Access> accesses;
  std::vector<Speculation> speculate;
  const char* source_location;  // "file.cpp:line:col" of the pragma
  // Slave side: run iterations [lo, hi) (a Block gets [0, 1), a sequential_for iteration
  // [k, k + 1)) on the slave's copy of the state; locals as packed by the master.
  void (*run)(void* state, Buffer& locals, std::int64_t lo, std::int64_t hi);
};

struct StateType {
  void* (*create)();
  void (*destroy)(void*);
};

struct Program {
  const char* name;
  StateType state;
  std::vector<FieldInfo> fields;
  std::vector<BlockInfo> blocks;
  std::vector<const char*> branch_sites;  // "file.cpp:line:col" of each branch site id
  // Pairs of vector fields the program swaps (Master::swap): a swap renames them, so they
  // must move alike (fields_read_whole gives both the same answer).
  std::vector<std::pair<int, int>> swapped_fields = {};
};

// ---- helpers that build the tables from a pointer to member -------------------------------

namespace detail {
template <class M>
struct MemberTraits;
template <class S, class T>
struct MemberTraits<T S::*> {
  using State = S;
  using Type = T;
};
template <class T>
void swap_values(void* first, void* second) {
  using std::swap;
  swap(*static_cast<T*>(first), *static_cast<T*>(second));
}
template <class T>
struct VectorTraits : std::false_type {};
template <class U>
struct VectorTraits<std::vector<U>> : std::true_type {
  using Element = U;
};
}  // namespace detail

template <class State>
StateType state_type() {
  return {[]() -> void* { return new State(); }, [](void* s) { delete static_cast<State*>(s); }};
}

// FieldInfo for `&State::member`, e.g. mssp::field<&Scene::patches>("patches"), or
// mssp::field<&Scene::rows>("rows", mssp::Residence::Slaves) for a scratch field. `Op` is how
// the blocks that reduce the field combine partials (one operation per field).
template <auto Member, ReduceOp Op = ReduceOp::Sum>
FieldInfo field(const char* name, Residence residence = Residence::Master) {
  using State = typename detail::MemberTraits<decltype(Member)>::State;
  using T = typename detail::MemberTraits<decltype(Member)>::Type;
  constexpr bool is_vector = detail::VectorTraits<T>::value;
  FieldInfo info{};
  info.name = name;
  info.residence = residence;
  info.save = [](const void* s, Buffer& b) { Codec<T>::save(b, static_cast<const State*>(s)->*Member); };
  info.load = [](void* s, Buffer& b) { Codec<T>::load(b, static_cast<State*>(s)->*Member); };
  info.address = [](void* s) -> void* { return &(static_cast<State*>(s)->*Member); };
  info.swap_values = &detail::swap_values<T>;
  if constexpr (std::is_arithmetic_v<T>) {
    info.scalar = std::is_floating_point_v<T> ? ScalarKind::Floating
                  : std::is_signed_v<T>        ? ScalarKind::Signed
                                               : ScalarKind::Unsigned;
    info.scalar_bytes = sizeof(T);
  } else {
    info.scalar = ScalarKind::None;
    info.scalar_bytes = 0;
  }
  if constexpr (is_vector) {
    using E = typename detail::VectorTraits<T>::Element;
    info.shape = detail::VectorTraits<E>::value ? FieldShape::Rows : FieldShape::Elements;
    info.element_bytes = sizeof(E);
    info.size = [](const void* s) {
      return static_cast<std::int64_t>((static_cast<const State*>(s)->*Member).size());
    };
    info.resize = [](void* s, std::int64_t n) { resize_on_huge_pages(static_cast<State*>(s)->*Member, n); };
    info.save_range = [](const void* s, std::int64_t lo, std::int64_t hi, Buffer& b) {
      Codec<T>::save_elements(b, static_cast<const State*>(s)->*Member, lo, hi);
    };
    info.load_range = [](void* s, std::int64_t lo, std::int64_t hi, Buffer& b) {
      Codec<T>::load_elements(b, static_cast<State*>(s)->*Member, lo, hi);
    };
  } else {
    info.shape = FieldShape::Whole;
    info.element_bytes = sizeof(T);
    info.size = [](const void*) -> std::int64_t { return 1; };
    info.resize = [](void*, std::int64_t) {};
    info.save_range = [](const void* s, std::int64_t, std::int64_t, Buffer& b) {
      Codec<T>::save(b, static_cast<const State*>(s)->*Member);
    };
    info.load_range = [](void* s, std::int64_t, std::int64_t, Buffer& b) {
      Codec<T>::load(b, static_cast<State*>(s)->*Member);
    };
  }
  if constexpr (is_reducible<T>::value) {
    info.zero = [](void* s) { Reduce<T>::template zero<Op>(static_cast<State*>(s)->*Member); };
    info.add = [](void* s, Buffer& b) { add_encoded<Op>(static_cast<State*>(s)->*Member, b); };
  } else {
    info.zero = nullptr;
    info.add = nullptr;
  }
  return info;
}

}  // namespace mssp
