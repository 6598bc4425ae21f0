// The master's version cache bookkeeping: which version of each field element is committed,
// and which version each slave's copy holds, so a field (or a row) is sent only when stale.
//
// A Whole field is one element. Versions are commit numbers (>= 1). A slave's element holds
// 0 (never received), a version, or -run: the run that is rewriting it on that slave; at
// that run's commit the element becomes the committed version on that slave at no cost.
// Versions are kept as runs of equal values (PiecewiseVersions): a query costs the runs it
// crosses, not the elements, so scoring every free slave for every instance stays cheap.
#pragma once

#include <cstdint>
#include <vector>

#include "versions/piecewise_versions.h"
#include "wire/protocol.h"

namespace mssp {

class FieldVersions {
 public:
  FieldVersions(std::size_t fields, int slaves);

  // Every element of every field at `version`, no slave holding anything: the master's code
  // may have changed any field outside the runtime.
  void reset(const std::vector<std::int64_t>& sizes, std::int64_t version);
  // A vector field changed length; new elements are at `version`.
  void resize(int field, std::int64_t size, std::int64_t version);
  std::int64_t size(int field) const { return committed_[field].size(); }

  // Maximal runs inside [lo, hi) that `slave` does not hold at the committed version.
  std::vector<ElementRange> stale(int slave, int field, ElementRange range) const;
  std::int64_t stale_count(int slave, int field, ElementRange range) const;

  void mark_sent(int slave, int field, ElementRange range);
  void mark_rewriting(int slave, int field, ElementRange range, std::int64_t run);
  // The run's write commits as `version`; on the slave that ran it the elements it still
  // holds from that run become current.
  void commit(int field, ElementRange range, std::int64_t version, int slave, std::int64_t run);
  // The program swapped the two fields (Master::swap), and every slave its copies.
  void swap(int first, int second);

 private:
  std::vector<PiecewiseVersions> committed_;            // [field]
  std::vector<std::vector<PiecewiseVersions>> held_;    // [slave][field]
};

}  // namespace mssp
