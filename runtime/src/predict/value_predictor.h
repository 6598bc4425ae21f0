// Value predictors for speculate() inputs: last value, stride (2-delta), FCM and DFCM.
// Values are arithmetic scalars carried as 64 bits: integers sign- or zero-extended to 64 bits,
// floating values as the bits of a double (see wire/scalar_value.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mssp/program.h"

namespace mssp {

// A 2-bit saturating counter: confident from 2 up.
class ConfidenceCounter {
 public:
  void record(bool correct) {
    if (correct && value_ < 3) ++value_;
    if (!correct && value_ > 0) --value_;
  }
  bool confident() const { return value_ >= 2; }

 private:
  int value_ = 0;
};

class ValuePredictor {
 public:
  explicit ValuePredictor(ScalarKind kind) : kind_(kind) {}
  virtual ~ValuePredictor() = default;

  // The next value, if the history allows a guess.
  virtual std::optional<std::uint64_t> predict() const = 0;
  // The value `distance` steps ahead (1: the next), assuming the guesses before it come true:
  // what an instance needs when older instances of its block have not committed yet.
  std::optional<std::uint64_t> predict_ahead(std::int64_t distance) const;
  virtual std::unique_ptr<ValuePredictor> clone() const = 0;
  bool confident() const { return confidence_.confident(); }

  // Learns the value that really came, scoring the guess it would have made.
  void train(std::uint64_t actual) {
    const auto guess = predict();
    confidence_.record(guess && *guess == actual);
    learn(actual);
  }

 protected:
  virtual void learn(std::uint64_t actual) = 0;
  // b - c and a + delta in the value's own arithmetic (wrapping integers, doubles).
  std::uint64_t difference(std::uint64_t b, std::uint64_t c) const;
  std::uint64_t add(std::uint64_t a, std::uint64_t delta) const;

 private:
  ScalarKind kind_;
  ConfidenceCounter confidence_;
};

class LastValuePredictor final : public ValuePredictor {
 public:
  std::unique_ptr<ValuePredictor> clone() const override { return std::make_unique<LastValuePredictor>(*this); }
  using ValuePredictor::ValuePredictor;
  std::optional<std::uint64_t> predict() const override { return last_; }

 private:
  void learn(std::uint64_t actual) override { last_ = actual; }
  std::optional<std::uint64_t> last_;
};

// last + stride, where the stride changes only when the same new difference is seen twice in
// a row (2-delta), so one irregular step does not spoil a steady stride.
class StridePredictor final : public ValuePredictor {
 public:
  std::unique_ptr<ValuePredictor> clone() const override { return std::make_unique<StridePredictor>(*this); }
  using ValuePredictor::ValuePredictor;
  std::optional<std::uint64_t> predict() const override;

 private:
  void learn(std::uint64_t actual) override;
  std::optional<std::uint64_t> last_;
  std::uint64_t stride_ = 0;
  std::optional<std::uint64_t> last_difference_;
};

// Order-k finite context method: the k last values select the value that followed them last.
class FcmPredictor final : public ValuePredictor {
 public:
  std::unique_ptr<ValuePredictor> clone() const override { return std::make_unique<FcmPredictor>(*this); }
  FcmPredictor(ScalarKind kind, int order);
  std::optional<std::uint64_t> predict() const override;

 private:
  void learn(std::uint64_t actual) override;
  std::size_t slot() const;
  std::size_t order_;
  std::vector<std::uint64_t> history_;  // the last order_ values, oldest first
  std::vector<std::optional<std::uint64_t>> table_;
};

// Differential FCM: the k last differences select the next difference.
class DfcmPredictor final : public ValuePredictor {
 public:
  std::unique_ptr<ValuePredictor> clone() const override { return std::make_unique<DfcmPredictor>(*this); }
  DfcmPredictor(ScalarKind kind, int order);
  std::optional<std::uint64_t> predict() const override;

 private:
  void learn(std::uint64_t actual) override;
  std::size_t slot() const;
  std::size_t order_;
  std::optional<std::uint64_t> last_;
  std::vector<std::uint64_t> differences_;  // the last order_ differences, oldest first
  std::vector<std::optional<std::uint64_t>> table_;
};

std::unique_ptr<ValuePredictor> make_predictor(Predictor which, ScalarKind kind, int context_order);

}  // namespace mssp
