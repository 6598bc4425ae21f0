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
#include <string>
#include <type_traits>
#include <vector>

#include "mssp/buffer.h"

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
    // Every element takes at least one byte unless it is empty-sized; refuse absurd counts
    // before allocating, so a corrupt length is an error and not an allocation failure.
    if (count > b.remaining() && sizeof(U) > 0 && std::is_trivially_copyable_v<U>)
      throw ProtocolError("vector length " + std::to_string(count) + " exceeds the message");
    v.resize(count);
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

// Reductions: arithmetic values, std::array and std::vector of reducible values.
template <class T, class Enable = void>
struct Reduce;  // not reducible

template <class T, class = void>
struct is_reducible : std::false_type {};
template <class T>
struct is_reducible<T, std::void_t<decltype(Reduce<T>::zero(std::declval<T&>()))>> : std::true_type {};

template <class T>
struct Reduce<T, std::enable_if_t<std::is_arithmetic_v<T>>> {
  static void zero(T& value) { value = T(0); }
  static void add(T& into, const T& partial) { into += partial; }
};

template <class U, std::size_t N>
struct Reduce<std::array<U, N>, std::enable_if_t<is_reducible<U>::value>> {
  static void zero(std::array<U, N>& a) {
    for (auto& x : a) Reduce<U>::zero(x);
  }
  static void add(std::array<U, N>& into, const std::array<U, N>& partial) {
    for (std::size_t i = 0; i < N; ++i) Reduce<U>::add(into[i], partial[i]);
  }
};

template <class U>
struct Reduce<std::vector<U>, std::enable_if_t<is_reducible<U>::value>> {
  // Zeroing keeps the shape: a partial sum has as many elements as the field.
  static void zero(std::vector<U>& v) {
    for (auto& x : v) Reduce<U>::zero(x);
  }
  static void add(std::vector<U>& into, const std::vector<U>& partial) {
    if (into.size() != partial.size())
      throw ProtocolError("reduce partial has " + std::to_string(partial.size()) +
                          " elements, the field has " + std::to_string(into.size()));
    for (std::size_t i = 0; i < into.size(); ++i) Reduce<U>::add(into[i], partial[i]);
  }
};

// Adds a partial sum that is still in a message to `into`, without decoding it first: the
// master adds one partial per chunk, and a per-patch vector is large.
template <class T>
void add_encoded(T& into, Buffer& b) {
  T partial;
  Codec<T>::load(b, partial);
  Reduce<T>::add(into, partial);
}
template <class U>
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
      into[i] += x;
    }
  } else {
    std::vector<U> partial;
    Codec<std::vector<U>>::load(b, partial);
    Reduce<std::vector<U>>::add(into, partial);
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
