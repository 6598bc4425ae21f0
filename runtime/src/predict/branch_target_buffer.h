// The branch target buffer of control speculation: one 2-bit saturating counter per branch
// site (0, 1: predict not taken; 2, 3: predict taken), starting weakly taken since the
// branches of a program function are mostly loop conditions.
#pragma once

#include <cstdint>
#include <vector>

namespace mssp {

class BranchTargetBuffer {
 public:
  explicit BranchTargetBuffer(std::size_t sites = 0) : counters_(sites, 2) {}

  bool predict(int site) const { return counter(site) >= 2; }
  void update(int site, bool taken) {
    std::uint8_t& c = counter(site);
    if (taken && c < 3) ++c;
    if (!taken && c > 0) --c;
  }

 private:
  std::uint8_t& counter(int site) {
    if (static_cast<std::size_t>(site) >= counters_.size()) counters_.resize(site + 1, 2);
    return counters_[site];
  }
  std::uint8_t counter(int site) const {
    return static_cast<std::size_t>(site) < counters_.size() ? counters_[site] : 2;
  }
  std::vector<std::uint8_t> counters_;
};

}  // namespace mssp
