// mssp::cached(): a derived structure is built once per version of the fields it names.
#include "mssp/cached.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "versions/field_generation.h"

namespace mssp {
namespace {

struct Shapes {
  std::vector<double> sizes;
  int unrelated = 0;
};
enum : int { kSizes, kUnrelated };

int builds = 0;
std::vector<double> prefix_sums(const Shapes& s) {
  ++builds;
  std::vector<double> sums(s.sizes.size());
  std::partial_sum(s.sizes.begin(), s.sizes.end(), sums.begin());
  return sums;
}

TEST(Cached, BuiltOncePerVersionOfItsFields) {
  Shapes s;
  s.sizes = {1, 2, 3};
  const auto& first = cached<&prefix_sums>(s, {kSizes});
  const auto& again = cached<&prefix_sums>(s, {kSizes});
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(&first, &again);
  EXPECT_EQ(first, (std::vector<double>{1, 3, 6}));

  bump_field_generation(kUnrelated);
  cached<&prefix_sums>(s, {kSizes});
  EXPECT_EQ(builds, 1);  // a field it does not name changed

  s.sizes.push_back(4);
  bump_field_generation(kSizes);
  EXPECT_EQ(cached<&prefix_sums>(s, {kSizes}), (std::vector<double>{1, 3, 6, 10}));
  EXPECT_EQ(builds, 2);
}

}  // namespace
}  // namespace mssp
