// Whole fields as an update carries them, encoded once per change and shared by the messages
// that carry them: the same geometry or shares go to every slave.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "mssp/buffer.h"
#include "mssp/program.h"

namespace mssp {

class EncodedFields {
 public:
  EncodedFields(const Program& program, const void* state)
      : program_(program), state_(state), cache_(program.fields.size()) {}

  // The field's current bytes; a message in flight keeps the encoding it was given.
  std::shared_ptr<const Buffer> get(int field);

 private:
  struct Encoded {
    std::uint64_t generation = 0;
    std::shared_ptr<const Buffer> bytes;  // null until first encoded
  };
  const Program& program_;
  const void* state_;
  std::vector<Encoded> cache_;  // [field]
};

}  // namespace mssp
