// What an access means for dependencies, and how an instance is named in error messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mssp/program.h"
#include "wire/protocol.h"

namespace mssp {

inline bool writes(const Access& a) { return a.mode != Mode::Read; }

inline bool overlaps(ElementRange a, ElementRange b) {
  return a.first < a.second && b.first < b.second && a.first < b.second && b.first < a.second;
}

// `ranges` (in order, disjoint) with `cut` taken out of them.
inline std::vector<ElementRange> without(std::vector<ElementRange> ranges, ElementRange cut) {
  std::vector<ElementRange> left;
  for (const ElementRange& r : ranges) {
    if (!overlaps(r, cut)) {
      left.push_back(r);
      continue;
    }
    if (r.first < cut.first) left.push_back({r.first, cut.first});
    if (cut.second < r.second) left.push_back({cut.second, r.second});
  }
  return left;
}

// "block 'relax' [8, 16) at walk.cpp:40:1"
inline std::string describe_instance(const BlockInfo& block, std::int64_t lo, std::int64_t hi) {
  return "block '" + std::string(block.name) + "' [" + std::to_string(lo) + ", " + std::to_string(hi) + ") at " +
         block.source_location;
}

}  // namespace mssp
