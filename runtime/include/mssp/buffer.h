// mssp::Buffer: the bounds-checked byte buffer every message, local and field travels in.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "mssp/huge_pages.h"

namespace mssp {

// A message that does not have the shape the protocol says it has: reading past the end,
// an unknown tag, a field or block id out of range. Always a clear error, never UB.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bytes written at the end, read from a cursor. Reading past the end throws ProtocolError.
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}

  void write(const void* data, std::size_t size) {
    if (size == 0) return;
    const auto* first = static_cast<const std::uint8_t*>(data);
    // Grown as insert would (doubling), but a big buffer on huge pages (mssp/huge_pages.h).
    if (bytes_.size() + size > bytes_.capacity())
      reserve_on_huge_pages(bytes_, std::max(bytes_.size() + size, 2 * bytes_.capacity()));
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push  // g++ 12 wrongly sees an overflow in vector::insert of bytes
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
    bytes_.insert(bytes_.end(), first, first + size);
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  }
  void read(void* data, std::size_t size) {
    const std::uint8_t* from = take(size);
    if (size != 0) std::memcpy(data, from, size);
  }

  // The next `size` bytes, read in place (valid until the buffer changes).
  const std::uint8_t* take(std::size_t size) {
    if (size > remaining())
      throw ProtocolError("message truncated: wanted " + std::to_string(size) + " bytes at offset " +
                          std::to_string(cursor_) + ", only " + std::to_string(remaining()) + " left");
    const std::uint8_t* at = bytes_.data() + cursor_;
    cursor_ += size;
    return at;
  }

  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "put() takes trivially copyable values");
    write(&value, sizeof value);
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>, "get() returns trivially copyable values");
    T value;
    read(&value, sizeof value);
    return value;
  }

  std::size_t size() const { return bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - cursor_; }
  std::size_t cursor() const { return cursor_; }
  void rewind() { cursor_ = 0; }
  void clear() {  // empty, its storage kept for what is written next
    bytes_.clear();
    cursor_ = 0;
  }
  const std::uint8_t* data() const { return bytes_.data(); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t cursor_ = 0;
};

}  // namespace mssp
