#include "wire/scalar_value.h"

#include <cstring>
#include <string>

namespace mssp {
namespace {
void check_size(const FieldInfo& field, std::size_t size) {
  if (field.scalar == ScalarKind::None || size != field.scalar_bytes || size == 0 || size > 8)
    throw ProtocolError(std::string("field '") + field.name + "' is not an arithmetic scalar of " +
                        std::to_string(size) + " bytes");
}
}  // namespace

std::uint64_t scalar_from_bytes(const FieldInfo& field, const std::vector<std::uint8_t>& bytes) {
  check_size(field, bytes.size());
  if (field.scalar == ScalarKind::Floating) {
    double value;
    if (bytes.size() == sizeof(float)) {
      float f;
      std::memcpy(&f, bytes.data(), sizeof f);
      value = f;
    } else {
      std::memcpy(&value, bytes.data(), sizeof value);
    }
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  }
  std::uint64_t raw = 0;
  std::memcpy(&raw, bytes.data(), bytes.size());  // little-endian: the low bytes
  const unsigned width = 8 * static_cast<unsigned>(bytes.size());
  if (field.scalar == ScalarKind::Signed && width < 64 && (raw >> (width - 1)) & 1) raw |= ~0ull << width;
  return raw;
}

std::vector<std::uint8_t> scalar_to_bytes(const FieldInfo& field, std::uint64_t value) {
  check_size(field, field.scalar_bytes);
  std::vector<std::uint8_t> bytes(field.scalar_bytes);
  if (field.scalar == ScalarKind::Floating) {
    double d;
    std::memcpy(&d, &value, sizeof d);
    if (bytes.size() == sizeof(float)) {
      const float f = static_cast<float>(d);
      std::memcpy(bytes.data(), &f, sizeof f);
    } else {
      std::memcpy(bytes.data(), &d, sizeof d);
    }
    return bytes;
  }
  std::memcpy(bytes.data(), &value, bytes.size());
  return bytes;
}

}  // namespace mssp
