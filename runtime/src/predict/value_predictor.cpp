#include "predict/value_predictor.h"

#include <cstring>

namespace mssp {
namespace {

constexpr std::size_t kContextTableSize = 4096;

double as_double(std::uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}
std::uint64_t from_double(double d) {
  std::uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  return bits;
}

// Hash of a value history (order matters), for the context tables.
std::size_t hash_history(const std::vector<std::uint64_t>& values) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::uint64_t v : values) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  return static_cast<std::size_t>(h % kContextTableSize);
}

void push_bounded(std::vector<std::uint64_t>& history, std::size_t order, std::uint64_t value) {
  history.push_back(value);
  if (history.size() > order) history.erase(history.begin());
}

}  // namespace

std::uint64_t ValuePredictor::difference(std::uint64_t b, std::uint64_t c) const {
  if (kind_ == ScalarKind::Floating) return from_double(as_double(b) - as_double(c));
  return b - c;  // wraps: exact for two's complement
}
std::uint64_t ValuePredictor::add(std::uint64_t a, std::uint64_t delta) const {
  if (kind_ == ScalarKind::Floating) return from_double(as_double(a) + as_double(delta));
  return a + delta;
}

std::optional<std::uint64_t> ValuePredictor::predict_ahead(std::int64_t distance) const {
  if (distance <= 1) return predict();
  const auto copy = clone();
  for (std::int64_t step = 1; step < distance; ++step) {
    const auto guess = copy->predict();
    if (!guess) return std::nullopt;
    copy->learn(*guess);
  }
  return copy->predict();
}

std::optional<std::uint64_t> StridePredictor::predict() const {
  if (!last_) return std::nullopt;
  return add(*last_, stride_);
}

void StridePredictor::learn(std::uint64_t actual) {
  if (last_) {
    const std::uint64_t d = difference(actual, *last_);
    if (last_difference_ && *last_difference_ == d) stride_ = d;
    last_difference_ = d;
  }
  last_ = actual;
}

FcmPredictor::FcmPredictor(ScalarKind kind, int order)
    : ValuePredictor(kind), order_(order < 1 ? 1 : order), table_(kContextTableSize) {}

std::size_t FcmPredictor::slot() const { return hash_history(history_); }

std::optional<std::uint64_t> FcmPredictor::predict() const {
  if (history_.size() < order_) return std::nullopt;
  return table_[slot()];
}

void FcmPredictor::learn(std::uint64_t actual) {
  if (history_.size() == order_) table_[slot()] = actual;
  push_bounded(history_, order_, actual);
}

DfcmPredictor::DfcmPredictor(ScalarKind kind, int order)
    : ValuePredictor(kind), order_(order < 1 ? 1 : order), table_(kContextTableSize) {}

std::size_t DfcmPredictor::slot() const { return hash_history(differences_); }

std::optional<std::uint64_t> DfcmPredictor::predict() const {
  if (!last_ || differences_.size() < order_) return std::nullopt;
  const auto next_difference = table_[slot()];
  if (!next_difference) return std::nullopt;
  return add(*last_, *next_difference);
}

void DfcmPredictor::learn(std::uint64_t actual) {
  if (last_) {
    const std::uint64_t d = difference(actual, *last_);
    if (differences_.size() == order_) table_[slot()] = d;
    push_bounded(differences_, order_, d);
  }
  last_ = actual;
}

std::unique_ptr<ValuePredictor> make_predictor(Predictor which, ScalarKind kind, int context_order) {
  switch (which) {
    case Predictor::Last:
      return std::make_unique<LastValuePredictor>(kind);
    case Predictor::Stride:
      return std::make_unique<StridePredictor>(kind);
    case Predictor::Fcm:
      return std::make_unique<FcmPredictor>(kind, context_order);
    case Predictor::Dfcm:
      return std::make_unique<DfcmPredictor>(kind, context_order);
  }
  throw ProtocolError("unknown predictor kind " + std::to_string(static_cast<int>(which)));
}

}  // namespace mssp
