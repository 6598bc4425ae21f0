// The value predictors of a program's speculate() clauses, one per (block, field), trained
// with the committed value each time an occurrence of the block commits.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include "mssp/program.h"
#include "predict/value_predictor.h"

namespace mssp {

class BlockPredictors {
 public:
  BlockPredictors(const Program& program, int context_order) : program_(program), context_order_(context_order) {}

  ValuePredictor& of(int block, const Speculation& speculation);
  // Before `block`'s occurrence writes over its inputs: each predicted field's committed value
  // in `state`. Chunks of one parallel_for read the same inputs: an occurrence trains once.
  void train(int block, std::int64_t occurrence, const void* state);

 private:
  const Program& program_;
  const int context_order_;
  std::map<std::pair<int, int>, std::unique_ptr<ValuePredictor>> predictors_;  // (block, field)
  std::map<int, std::int64_t> last_trained_occurrence_;                        // block -> occurrence
};

}  // namespace mssp
