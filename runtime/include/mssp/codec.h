// mssp::Codec<T>: how a state field, a block local or an element travels in a Buffer.
// mssp::Reduce<T>: zero and element-wise + for reduce(+) fields.
//
// Provided: every trivially copyable type (arithmetic, std::array of them, plain structs)
// and std::vector<U> of any encodable U (so vectors of rows too). A nested struct that
// holds vectors gets a specialisation from msspc:
//   template <> struct mssp::Codec<Patch> {
//     static void save(Buffer& b, const Patch& p) { Codec<double>::save(b, p.area); ... }
//     static void load(Buffer& b, Patch& p) { Codec<double>::load(b, p.area); ... }
//   };
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/huge_pages.h"
#include "mssp/vocabulary.h"

namespace mssp {

template <class T, class Enable = void>
struct Codec;  // no codec: a compile error naming T

template <class T>
struct Codec<T, std::enable_if_t<std::is_trivially_copyable_v<T>>> {
  static void save(Buffer& b, const T& value) { b.write(&value, sizeof value); }
  static void load(Buffer& b, T& value) { b.read(&value, sizeof value); }
};

template <class U>
struct Codec<std::vector<U>> {
  static void save(Buffer& b, const std::vector<U>& v) {
    b.put<std::uint64_t>(v.size());
    save_elements(b, v, 0, v.size());
  }
  static void load(Buffer& b, std::vector<U>& v) {
    const auto count = b.get<std::uint64_t>();
    // Refuse a count the message cannot hold before allocating, so that a corrupt length is an
    // error and not an allocation failure: an element takes sizeof(U) bytes when it is
    // trivially copyable, and at least one byte in every encoding (a vector its 8-byte length).
    const std::size_t least_bytes = std::is_trivially_copyable_v<U> ? sizeof(U) : 1;
    if (count > b.remaining() / least_bytes)
      throw ProtocolError("vector length " + std::to_string(count) + " exceeds the message");
    resize_on_huge_pages(v, count);
    load_elements(b, v, 0, count);
  }
  // Elements [lo, hi) only: what a partitioned access sends.
  static void save_elements(Buffer& b, const std::vector<U>& v, std::size_t lo, std::size_t hi) {
    if constexpr (std::is_trivially_copyable_v<U>) {
      if (hi > lo) b.write(v.data() + lo, (hi - lo) * sizeof(U));
    } else {
      for (std::size_t i = lo; i < hi; ++i) Codec<U>::save(b, v[i]);
    }
  }
  static void load_elements(Buffer& b, std::vector<U>& v, std::size_t lo, std::size_t hi) {
    if (hi > v.size())
      throw ProtocolError("element range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          ") outside a vector of " + std::to_string(v.size()));
    if constexpr (std::is_trivially_copyable_v<U>) {
      if (hi > lo) b.read(v.data() + lo, (hi - lo) * sizeof(U));
    } else {
      for (std::size_t i = lo; i < hi; ++i) Codec<U>::load(b, v[i]);
    }
  }
};

// Reductions: arithmetic values, std::array and std::vector of reducible values, element by
// element, with + (reduce(+: f)), max or min (reduce(max: f), reduce(min: f)): ReduceOp, in
// vocabulary.h. `zero` sets the operation's identity (0, the lowest value, the highest), `add`
// combines a partial into it.

template <class T, class Enable = void>
struct Reduce;  // not reducible

template <class T, class = void>
struct is_reducible : std::false_type {};
template <class T>
struct is_reducible<T, std::void_t<decltype(Reduce<T>::template zero<ReduceOp::Sum>(std::declval<T&>()))>>
    : std::true_type {};

template <class T>
struct Reduce<T, std::enable_if_t<std::is_arithmetic_v<T>>> {
  template <ReduceOp Op>
  static void zero(T& value) {
    // -inf and +inf for floating point, so that a partial of no iteration changes nothing.
    constexpr bool infinite = std::numeric_limits<T>::has_infinity;
    if constexpr (Op == ReduceOp::Sum) value = T(0);
    if constexpr (Op == ReduceOp::Max) value = infinite ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::lowest();
    if constexpr (Op == ReduceOp::Min) value = infinite ? std::numeric_limits<T>::infinity() : std::numeric_limits<T>::max();
  }
  template <ReduceOp Op>
  static void add(T& into, const T& partial) {
    if constexpr (Op == ReduceOp::Sum) into += partial;
    if constexpr (Op == ReduceOp::Max) into = into < partial ? partial : into;  // as std::max(into, partial)
    if constexpr (Op == ReduceOp::Min) into = partial < into ? partial : into;  // as std::min(into, partial)
  }
};

template <class U, std::size_t N>
struct Reduce<std::array<U, N>, std::enable_if_t<is_reducible<U>::value>> {
  template <ReduceOp Op>
  static void zero(std::array<U, N>& a) {
    for (auto& x : a) Reduce<U>::template zero<Op>(x);
  }
  template <ReduceOp Op>
  static void add(std::array<U, N>& into, const std::array<U, N>& partial) {
    for (std::size_t i = 0; i < N; ++i) Reduce<U>::template add<Op>(into[i], partial[i]);
  }
};

template <class U>
struct Reduce<std::vector<U>, std::enable_if_t<is_reducible<U>::value>> {
  // Zeroing keeps the shape: a partial sum has as many elements as the field.
  template <ReduceOp Op>
  static void zero(std::vector<U>& v) {
    for (auto& x : v) Reduce<U>::template zero<Op>(x);
  }
  template <ReduceOp Op>
  static void add(std::vector<U>& into, const std::vector<U>& partial) {
    if (into.size() != partial.size())
      throw ProtocolError("reduce partial has " + std::to_string(partial.size()) +
                          " elements, the field has " + std::to_string(into.size()));
    for (std::size_t i = 0; i < into.size(); ++i) Reduce<U>::template add<Op>(into[i], partial[i]);
  }
};

// Combines a partial that is still in a message into `into`, without decoding it first: the
// master adds one partial per chunk, and a per-patch vector is large.
template <ReduceOp Op, class T>
void add_encoded(T& into, Buffer& b) {
  T partial;
  Codec<T>::load(b, partial);
  Reduce<T>::template add<Op>(into, partial);
}
template <ReduceOp Op, class U>
void add_encoded(std::vector<U>& into, Buffer& b) {
  if constexpr (std::is_arithmetic_v<U>) {
    const auto count = b.get<std::uint64_t>();
    if (count != into.size())
      throw ProtocolError("reduce partial has " + std::to_string(count) + " elements, the field has " +
                          std::to_string(into.size()));
    const std::uint8_t* bytes = b.take(count * sizeof(U));
    for (std::size_t i = 0; i < into.size(); ++i) {
      U x;
      std::memcpy(&x, bytes + i * sizeof(U), sizeof(U));
      Reduce<U>::template add<Op>(into[i], x);
    }
  } else {
    std::vector<U> partial;
    Codec<std::vector<U>>::load(b, partial);
    Reduce<std::vector<U>>::template add<Op>(into, partial);
  }
}

// Locals travel packed in declaration order: pack(f.i, f.x) on the master,
// unpack(locals, i, x) in the slave's block entry.
template <class... T>
Buffer pack(const T&... values) {
  Buffer b;
  (Codec<T>::save(b, values), ...);
  return b;
}
template <class... T>
void unpack(Buffer& b, T&... values) {
  (Codec<T>::load(b, values), ...);
}

}  // namespace mssp
