// Value predictors on hand-made sequences: each must reach the accuracy its design promises,
// and none may claim accuracy (or confidence) on random values.
#include "predict/value_predictor.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace mssp {
namespace {

std::uint64_t bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

struct Score {
  double accuracy;
  double confident_fraction;
};

Score score(ValuePredictor& p, const std::vector<std::uint64_t>& sequence) {
  int hits = 0, confident = 0;
  for (std::uint64_t v : sequence) {
    const auto guess = p.predict();
    hits += guess && *guess == v;
    confident += p.confident();
    p.train(v);
  }
  return {double(hits) / sequence.size(), double(confident) / sequence.size()};
}

std::vector<std::uint64_t> constant(int n) { return std::vector<std::uint64_t>(n, bits(7.5)); }
std::vector<std::uint64_t> strided(int n) {
  std::vector<std::uint64_t> s;
  for (int i = 0; i < n; ++i) s.push_back(static_cast<std::uint64_t>(3 + 5 * i));
  return s;
}
std::vector<std::uint64_t> periodic(int n) {
  const std::uint64_t period[] = {3, 9, 1, 4};
  std::vector<std::uint64_t> s;
  for (int i = 0; i < n; ++i) s.push_back(period[i % 4]);
  return s;
}
std::vector<std::uint64_t> random_values(int n) {
  std::mt19937_64 generator(12345);
  std::vector<std::uint64_t> s;
  for (int i = 0; i < n; ++i) s.push_back(generator() % 1000000);
  return s;
}

std::unique_ptr<ValuePredictor> make(Predictor which, ScalarKind kind = ScalarKind::Signed) {
  return make_predictor(which, kind, 2);
}

TEST(ValuePredictor, ConstantIsLearnedByEveryPredictor) {
  for (Predictor which : {Predictor::Last, Predictor::Stride, Predictor::Fcm, Predictor::Dfcm}) {
    auto p = make(which, ScalarKind::Floating);
    const Score s = score(*p, constant(200));
    EXPECT_GE(s.accuracy, 0.97) << static_cast<int>(which);
    EXPECT_TRUE(p->confident());
  }
}

TEST(ValuePredictor, StridedNeedsStrideOrDfcm) {
  EXPECT_EQ(score(*make(Predictor::Last), strided(200)).accuracy, 0.0);
  EXPECT_GE(score(*make(Predictor::Stride), strided(200)).accuracy, 0.98);
  EXPECT_GE(score(*make(Predictor::Dfcm), strided(200)).accuracy, 0.97);
  EXPECT_LE(score(*make(Predictor::Fcm), strided(200)).accuracy, 0.01);  // no context repeats
}

TEST(ValuePredictor, PeriodicNeedsContext) {
  EXPECT_GE(score(*make(Predictor::Fcm), periodic(200)).accuracy, 0.95);
  EXPECT_GE(score(*make(Predictor::Dfcm), periodic(200)).accuracy, 0.95);
  EXPECT_EQ(score(*make(Predictor::Last), periodic(200)).accuracy, 0.0);
  EXPECT_EQ(score(*make(Predictor::Stride), periodic(200)).accuracy, 0.0);
}

TEST(ValuePredictor, RandomIsNeitherPredictedNorTrusted) {
  for (Predictor which : {Predictor::Last, Predictor::Stride, Predictor::Fcm, Predictor::Dfcm}) {
    const Score s = score(*make(which), random_values(500));
    EXPECT_LE(s.accuracy, 0.01) << static_cast<int>(which);
    EXPECT_LE(s.confident_fraction, 0.01) << static_cast<int>(which);
  }
}

TEST(ValuePredictor, TwoDeltaStrideSurvivesOneIrregularStep) {
  StridePredictor p(ScalarKind::Signed);
  for (std::uint64_t v : {0, 1, 2, 3, 10}) p.train(v);
  EXPECT_EQ(p.predict(), 11u);  // the jump to 10 did not become the stride
}

TEST(ValuePredictor, FloatingStrideIsExact) {
  StridePredictor p(ScalarKind::Floating);
  for (double v : {0.5, 0.75, 1.0}) p.train(bits(v));
  EXPECT_EQ(p.predict(), bits(1.25));
}

TEST(ValuePredictor, NegativeIntegerStride) {
  StridePredictor p(ScalarKind::Signed);
  for (std::int64_t v : {10, 7, 4}) p.train(static_cast<std::uint64_t>(v));
  EXPECT_EQ(static_cast<std::int64_t>(*p.predict()), 1);
}

TEST(ValuePredictor, PredictAheadAssumesEarlierGuessesComeTrue) {
  StridePredictor stride(ScalarKind::Signed);
  for (std::uint64_t v : {0, 1, 2, 3}) stride.train(v);
  EXPECT_EQ(stride.predict_ahead(1), 4u);
  EXPECT_EQ(stride.predict_ahead(3), 6u);
  FcmPredictor fcm(ScalarKind::Signed, 2);
  for (std::uint64_t v : periodic(12)) fcm.train(v);  // ends ..., 1, 4
  EXPECT_EQ(fcm.predict_ahead(1), 3u);
  EXPECT_EQ(fcm.predict_ahead(2), 9u);
  EXPECT_EQ(fcm.predict_ahead(4), 4u);
}

TEST(ValuePredictor, NoHistoryNoGuess) {
  for (Predictor which : {Predictor::Last, Predictor::Stride, Predictor::Fcm, Predictor::Dfcm})
    EXPECT_FALSE(make(which)->predict().has_value());
}

}  // namespace
}  // namespace mssp
