// Counter-based random numbers (Random123 Philox 4x64-10): draw k of stream s under seed q is
// a pure function of (q, s, k), so any split of the work draws the same numbers.
#pragma once

#include <Random123/philox.h>

#include <array>
#include <cstdint>

namespace radiosity {

// What a stream is used for; part of the key so that streams never share numbers.
enum class RandomStream : std::uint64_t { GlobalLines = 1, FirstShot = 2, FirstSubscene = 16 };

// The stream of the lines of subscene s of the hierarchy (one stream per subscene).
inline RandomStream subsceneStream(std::int32_t subscene) {
  return static_cast<RandomStream>(static_cast<std::uint64_t>(RandomStream::FirstSubscene) +
                                   static_cast<std::uint64_t>(subscene));
}

// Four uniform doubles in (0, 1), 53 bits each.
inline std::array<double, 4> uniform4(std::uint64_t seed, RandomStream stream, std::uint64_t counter) {
  using Philox = r123::Philox4x64;
  const Philox::key_type key = {{seed, static_cast<std::uint64_t>(stream)}};
  const Philox::ctr_type ctr = {{counter, 0, 0, 0}};
  const Philox::ctr_type bits = Philox()(ctr, key);
  std::array<double, 4> u;
  for (int i = 0; i < 4; ++i) u[i] = (double(bits[i] >> 11) + 0.5) * 0x1.0p-53;
  return u;
}

}  // namespace radiosity
