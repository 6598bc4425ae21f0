// Arithmetic scalar fields as the 64-bit values the predictors work on, and back.
#pragma once

#include <cstdint>
#include <vector>

#include "mssp/program.h"

namespace mssp {

// `bytes` is the field's saved form (Codec of an arithmetic type: its raw bytes).
std::uint64_t scalar_from_bytes(const FieldInfo& field, const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> scalar_to_bytes(const FieldInfo& field, std::uint64_t value);

}  // namespace mssp
