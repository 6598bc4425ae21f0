#include "versions/encoded_fields.h"

#include "mssp/cached.h"

namespace mssp {

std::shared_ptr<const Buffer> EncodedFields::get(int field) {
  Encoded& cached = cache_[field];
  const std::uint64_t generation = detail::field_generation(field);
  if (!cached.bytes || cached.generation != generation) {
    const FieldInfo& f = program_.fields[field];
    auto bytes = std::make_shared<Buffer>();
    if (f.shape == FieldShape::Whole) {
      f.save(state_, *bytes);
    } else {
      f.save_range(state_, 0, f.size(state_), *bytes);
    }
    cached.bytes = std::move(bytes);
    cached.generation = generation;
  }
  return cached.bytes;
}

}  // namespace mssp
