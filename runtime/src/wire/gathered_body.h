// A message body in pieces: bytes of its own, and byte strings shared with other messages,
// sent from where they lie instead of copied in. A field encoded once (the geometry, the
// shares) goes to every slave this way: copying 0.8 MB of geometry into each slave's first
// message cost the master about 2.4 ms a slave, one after another (mostly first-touch page
// faults on the copy).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "mssp/buffer.h"

namespace mssp {

class GatheredBody {
 public:
  GatheredBody() = default;
  GatheredBody(Buffer own) : own_(std::move(own)) {}  // NOLINT: a plain body is a gathered one

  // Where the body's own bytes are written.
  Buffer& own() { return own_; }
  // The same bytes as put_bytes(own(), *shared), but `shared` is kept, not copied, until the
  // message is sent.
  void put_shared_bytes(std::shared_ptr<const Buffer> shared);

  std::size_t size() const;
  // The body as it travels (the receiver gets them back to back): its pieces in order, empty
  // ones left out.
  std::vector<std::pair<const std::uint8_t*, std::size_t>> pieces() const;

 private:
  struct Splice {
    std::size_t at;  // offset in own_ where the shared bytes go
    std::shared_ptr<const Buffer> bytes;
  };
  Buffer own_;
  std::vector<Splice> splices_;
};

}  // namespace mssp
