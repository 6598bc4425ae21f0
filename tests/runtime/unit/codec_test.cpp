// Buffers, codecs, reductions and the tables built by mssp::field<>.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mssp/mssp.h"
#include "wire/protocol.h"
#include "wire/scalar_value.h"

namespace mssp {
namespace {

struct Point {
  double x, y;
};
struct Sample {
  std::int32_t count = 0;
  float weight = 0;
  std::array<double, 3> power{};
  std::vector<Point> points;
  std::vector<std::vector<int>> rows;
};

// Growth onto huge pages (mssp/huge_pages.h) moves what was there and nothing else.
TEST(HugePages, ResizeKeepsTheElementsAndValueInitializesTheRest) {
  std::vector<std::int64_t> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int64_t>(i * i);
  resize_on_huge_pages(v, 3'000'000);  // 24 MB: new storage, advised
  ASSERT_EQ(v.size(), 3'000'000u);
  EXPECT_EQ(v[999], 999 * 999);
  EXPECT_EQ(v[1000], 0);
  EXPECT_EQ(v.back(), 0);
  resize_on_huge_pages(v, 10);  // shrinking is a plain resize
  EXPECT_EQ(v.size(), 10u);
  EXPECT_EQ(v[9], 81);
  std::vector<bool> bits(3, true);
  resize_on_huge_pages(bits, 40'000'000);
  EXPECT_TRUE(bits[2]);
  EXPECT_FALSE(bits.back());
}

TEST(HugePages, ABufferGrownPastTheThresholdKeepsEveryByte) {
  Buffer b;
  std::vector<std::uint8_t> block(1 << 20);
  for (int k = 0; k < 9; ++k) {  // 9 MB in 1 MB writes: crosses kHugePagesFrom while growing
    for (std::size_t i = 0; i < block.size(); ++i) block[i] = static_cast<std::uint8_t>(i * 7 + k);
    b.write(block.data(), block.size());
  }
  ASSERT_EQ(b.size(), 9u << 20);
  for (int k = 0; k < 9; ++k)
    for (std::size_t i = 0; i < block.size(); i += 4099)
      ASSERT_EQ(b.data()[(static_cast<std::size_t>(k) << 20) + i], static_cast<std::uint8_t>(i * 7 + k));
}

TEST(Buffer, ReadingPastTheEndIsAProtocolError) {
  Buffer b;
  b.put<std::int32_t>(5);
  EXPECT_EQ(b.get<std::int32_t>(), 5);
  EXPECT_THROW(b.get<std::int32_t>(), ProtocolError);
}

TEST(Codec, VectorsOfRowsRoundTrip) {
  const std::vector<std::vector<int>> rows = {{1, 2}, {}, {3}};
  Buffer b;
  Codec<std::vector<std::vector<int>>>::save(b, rows);
  std::vector<std::vector<int>> back;
  Codec<std::vector<std::vector<int>>>::load(b, back);
  EXPECT_EQ(back, rows);
  EXPECT_EQ(b.remaining(), 0u);
}

TEST(Codec, ACorruptLengthIsAnErrorNotAnAllocation) {
  Buffer b;
  b.put<std::uint64_t>(1ull << 40);
  std::vector<double> v;
  EXPECT_THROW(Codec<std::vector<double>>::load(b, v), ProtocolError);
  // Rows too (found by tests/fuzz/messages_fuzzer: resize(2^40) of rows, a bad_alloc): a row
  // takes at least its 8-byte length.
  Buffer rows;
  rows.put<std::uint64_t>(1ull << 40);
  rows.put<std::uint64_t>(0);
  std::vector<std::vector<int>> r;
  EXPECT_THROW(Codec<std::vector<std::vector<int>>>::load(rows, r), ProtocolError);
}

TEST(Codec, ElementRangesTouchOnlyTheirElements) {
  std::vector<int> from = {1, 2, 3, 4, 5}, into = {0, 0, 0, 0, 0};
  Buffer b;
  Codec<std::vector<int>>::save_elements(b, from, 1, 3);
  Codec<std::vector<int>>::load_elements(b, into, 1, 3);
  EXPECT_EQ(into, (std::vector<int>{0, 2, 3, 0, 0}));
  Buffer again;
  Codec<std::vector<int>>::save_elements(again, from, 3, 5);
  std::vector<int> small(2);
  EXPECT_THROW(Codec<std::vector<int>>::load_elements(again, small, 3, 5), ProtocolError);
}

TEST(Reduce, VectorsAddElementWiseAndMustAgreeInLength) {
  using Sum = Reduce<std::vector<double>>;
  std::vector<double> total = {1, 2}, partial = {0.5, 0.25};
  Sum::add<ReduceOp::Sum>(total, partial);
  EXPECT_EQ(total, (std::vector<double>{1.5, 2.25}));
  std::vector<double> short_partial = {1};
  EXPECT_THROW(Sum::add<ReduceOp::Sum>(total, short_partial), ProtocolError);
  Sum::zero<ReduceOp::Sum>(total);
  EXPECT_EQ(total, (std::vector<double>{0, 0}));
}

TEST(Reduce, MaxAndMinStartFromTheirIdentityAndCombineElementWise) {
  std::vector<double> highest(2), lowest(2);
  Reduce<std::vector<double>>::zero<ReduceOp::Max>(highest);
  Reduce<std::vector<double>>::zero<ReduceOp::Min>(lowest);
  EXPECT_EQ(highest, (std::vector<double>{-HUGE_VAL, -HUGE_VAL}));
  EXPECT_EQ(lowest, (std::vector<double>{HUGE_VAL, HUGE_VAL}));
  for (const std::vector<double>& partial : {std::vector<double>{3, -7}, std::vector<double>{-1, 2.5}}) {
    Reduce<std::vector<double>>::add<ReduceOp::Max>(highest, partial);
    Reduce<std::vector<double>>::add<ReduceOp::Min>(lowest, partial);
  }
  EXPECT_EQ(highest, (std::vector<double>{3, 2.5}));
  EXPECT_EQ(lowest, (std::vector<double>{-1, -7}));
  int count = 0;
  Reduce<int>::zero<ReduceOp::Max>(count);
  EXPECT_EQ(count, std::numeric_limits<int>::lowest());
  // Through the field table, from an encoded partial, as the master combines them.
  const FieldInfo longest = field<&Sample::count, ReduceOp::Max>("count");
  Sample sample;
  longest.zero(&sample);
  for (int partial : {4, 9, 2}) {
    Buffer b;
    Codec<int>::save(b, partial);
    longest.add(&sample, b);
  }
  EXPECT_EQ(sample.count, 9);
}

TEST(FieldTables, ShapesScalarsAndReducibilityAreDeduced) {
  const FieldInfo count = field<&Sample::count>("count");
  const FieldInfo points = field<&Sample::points>("points");
  const FieldInfo rows = field<&Sample::rows>("rows");
  const FieldInfo power = field<&Sample::power>("power");
  EXPECT_EQ(count.shape, FieldShape::Whole);
  EXPECT_EQ(count.scalar, ScalarKind::Signed);
  EXPECT_EQ(points.shape, FieldShape::Elements);
  EXPECT_EQ(points.scalar, ScalarKind::None);
  EXPECT_EQ(rows.shape, FieldShape::Rows);
  EXPECT_NE(power.add, nullptr);
  EXPECT_EQ(points.add, nullptr);  // a struct without a Reduce specialisation

  Sample a, b;
  a.rows = {{1}, {2, 3}, {4}};
  b.rows.resize(3);
  Buffer row;
  rows.save_range(&a, 1, 2, row);
  rows.load_range(&b, 1, 2, row);
  EXPECT_EQ(b.rows, (std::vector<std::vector<int>>{{}, {2, 3}, {}}));
}

TEST(ScalarValue, NarrowTypesRoundTripThroughSixtyFourBits) {
  const FieldInfo count = field<&Sample::count>("count");
  const FieldInfo weight = field<&Sample::weight>("weight");
  Sample s;
  s.count = -3;
  s.weight = 0.75f;
  Buffer c, w;
  count.save(&s, c);
  weight.save(&s, w);
  const std::uint64_t cv = scalar_from_bytes(count, c.bytes());
  EXPECT_EQ(static_cast<std::int64_t>(cv), -3);
  EXPECT_EQ(scalar_to_bytes(count, cv), c.bytes());
  EXPECT_EQ(scalar_to_bytes(weight, scalar_from_bytes(weight, w.bytes())), w.bytes());
}

TEST(Protocol, BadIdsAndRangesAreNamed) {
  Program program{"p", state_type<Sample>(), {field<&Sample::points>("points")}, {}, {}};
  EXPECT_THROW(field_at(program, 1), ProtocolError);
  EXPECT_THROW(block_at(program, 0), ProtocolError);
  const Access shifted{0, Mode::Read, Extent::Partitioned, -1, 1};
  EXPECT_EQ(access_range(shifted, 0, 4, 10), (ElementRange{0, 5}));
  EXPECT_EQ(access_range(shifted, 8, 10, 10), (ElementRange{7, 10}));
}

// A Run's Resize is the master's word for a field's length; a corrupt one asking for more than
// the node holds must be refused before the vector allocates (it reached std::bad_alloc, or
// the OOM killer when overcommit let the allocation through).
TEST(Protocol, AResizeBeyondTheNodesMemoryIsRefusedBeforeAllocating) {
  Program program{"p", state_type<Sample>(), {field<&Sample::points>("points"), field<&Sample::rows>("rows")}, {}, {}};
  Sample sample;
  resize_checked(program.fields[0], &sample, 64, 64 * sizeof(Point));
  EXPECT_EQ(sample.points.size(), 64u);
  EXPECT_THROW(resize_checked(program.fields[0], &sample, 65, 64 * sizeof(Point)), ProtocolError);
  EXPECT_THROW(resize_checked(program.fields[1], &sample, std::int64_t{1} << 60, std::uint64_t{1} << 40), ProtocolError);
  EXPECT_THROW(resize_checked(program.fields[1], &sample, -1, std::uint64_t{1} << 40), ProtocolError);
  EXPECT_EQ(sample.points.size(), 64u);
  EXPECT_TRUE(sample.rows.empty());
}

}  // namespace
}  // namespace mssp
