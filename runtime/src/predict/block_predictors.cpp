#include "predict/block_predictors.h"

#include "wire/protocol.h"
#include "wire/scalar_value.h"

namespace mssp {

ValuePredictor& BlockPredictors::of(int block, const Speculation& speculation) {
  auto& slot = predictors_[{block, speculation.field}];
  if (!slot) slot = make_predictor(speculation.predictor, field_at(program_, speculation.field).scalar, context_order_);
  return *slot;
}

void BlockPredictors::train(int block, std::int64_t occurrence, const void* state) {
  auto& last = last_trained_occurrence_[block];
  if (last == occurrence) return;
  last = occurrence;
  for (const Speculation& s : program_.blocks[block].speculate) {
    const FieldInfo& f = field_at(program_, s.field);
    if (f.scalar == ScalarKind::None) continue;
    Buffer bytes;
    f.save(state, bytes);
    of(block, s).train(scalar_from_bytes(f, bytes.bytes()));
  }
}

}  // namespace mssp
