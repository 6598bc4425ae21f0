#include "wire/gathered_body.h"

namespace mssp {

void GatheredBody::put_shared_bytes(std::shared_ptr<const Buffer> shared) {
  own_.put<std::uint64_t>(shared->size());
  splices_.push_back({own_.size(), std::move(shared)});
}

std::size_t GatheredBody::size() const {
  std::size_t size = own_.size();
  for (const Splice& s : splices_) size += s.bytes->size();
  return size;
}

std::vector<std::pair<const std::uint8_t*, std::size_t>> GatheredBody::pieces() const {
  std::vector<std::pair<const std::uint8_t*, std::size_t>> pieces;
  auto add = [&pieces](const std::uint8_t* data, std::size_t size) {
    if (size != 0) pieces.emplace_back(data, size);
  };
  std::size_t from = 0;
  for (const Splice& s : splices_) {
    add(own_.data() + from, s.at - from);
    add(s.bytes->data(), s.bytes->size());
    from = s.at;
  }
  add(own_.data() + from, own_.size() - from);
  return pieces;
}

}  // namespace mssp
