// The words msspc and libmssp share: block kinds, value predictors, field shapes and reduction
// operations, each with its spelling (in the pragma language and in msspc --dump-blocks) and
// the name of its enumerator (which generated code writes, mssp::Predictor::Stride). One
// definition for the translator, the runtime and the code between them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace mssp {

// What a block directive made: `#pragma mssp block`, `parallel_for`, `sequential_for`.
enum class BlockKind : std::uint8_t { Block, ParallelFor, SequentialFor };

// How the master predicts a speculate() input (speculate(FIELD: last)).
enum class Predictor : std::uint8_t { Last, Stride, Fcm, Dfcm };

// How a field is laid out: one value, or a std::vector whose elements (or rows, when the
// elements are vectors themselves) can travel alone for partitioned accesses.
enum class FieldShape : std::uint8_t { Whole, Elements, Rows };

// How the partials of a reduce() field combine: reduce(+: f), reduce(max: f), reduce(min: f).
enum class ReduceOp : std::uint8_t { Sum, Max, Min };

template <class Enum>
struct Word {
  Enum value;
  const char* spelling;    // as users write and read it
  const char* enumerator;  // as C++ names it, after `mssp::Enum::`
};

// The words of each vocabulary, in the order of their enumerators.
inline constexpr Word<BlockKind> kBlockKindWords[] = {{BlockKind::Block, "block", "Block"},
                                                      {BlockKind::ParallelFor, "parallel_for", "ParallelFor"},
                                                      {BlockKind::SequentialFor, "sequential_for", "SequentialFor"}};
inline constexpr Word<Predictor> kPredictorWords[] = {{Predictor::Last, "last", "Last"},
                                                      {Predictor::Stride, "stride", "Stride"},
                                                      {Predictor::Fcm, "fcm", "Fcm"},
                                                      {Predictor::Dfcm, "dfcm", "Dfcm"}};
inline constexpr Word<FieldShape> kFieldShapeWords[] = {{FieldShape::Whole, "whole", "Whole"},
                                                        {FieldShape::Elements, "elements", "Elements"},
                                                        {FieldShape::Rows, "rows", "Rows"}};
inline constexpr Word<ReduceOp> kReduceOpWords[] = {
    {ReduceOp::Sum, "+", "Sum"}, {ReduceOp::Max, "max", "Max"}, {ReduceOp::Min, "min", "Min"}};

template <class Enum>
constexpr const auto& words();
template <>
constexpr const auto& words<BlockKind>() { return kBlockKindWords; }
template <>
constexpr const auto& words<Predictor>() { return kPredictorWords; }
template <>
constexpr const auto& words<FieldShape>() { return kFieldShapeWords; }
template <>
constexpr const auto& words<ReduceOp>() { return kReduceOpWords; }

template <class Enum>
constexpr bool inEnumeratorOrder() {
  std::size_t index = 0;
  for (const Word<Enum>& word : words<Enum>())
    if (static_cast<std::size_t>(word.value) != index++) return false;
  return true;
}
static_assert(inEnumeratorOrder<BlockKind>() && inEnumeratorOrder<Predictor>() && inEnumeratorOrder<FieldShape>() &&
              inEnumeratorOrder<ReduceOp>());

template <class Enum>
constexpr const char* spelling(Enum value) {
  return words<Enum>()[static_cast<std::size_t>(value)].spelling;
}

template <class Enum>
constexpr const char* enumeratorName(Enum value) {
  return words<Enum>()[static_cast<std::size_t>(value)].enumerator;
}

// The word spelt `text`, if the vocabulary has one.
template <class Enum>
constexpr std::optional<Enum> fromSpelling(std::string_view text) {
  for (const Word<Enum>& word : words<Enum>())
    if (text == word.spelling) return word.value;
  return std::nullopt;
}

}  // namespace mssp
