// PiecewiseVersions against the obvious one-value-per-element model, over random edits.
#include "versions/piecewise_versions.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace mssp {
namespace {

using Range = PiecewiseVersions::Range;

std::vector<std::int64_t> expand(const PiecewiseVersions& p) {
  std::vector<std::int64_t> out;
  p.for_each({0, p.size()}, [&](std::int64_t a, std::int64_t b, std::int64_t v) { out.insert(out.end(), b - a, v); });
  return out;
}

std::vector<Range> plainDifferences(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b,
                                    Range r) {
  std::vector<Range> runs;
  for (std::int64_t i = r.first; i < r.second; ++i) {
    if (a[i] == b[i]) continue;
    if (!runs.empty() && runs.back().second == i) {
      ++runs.back().second;
    } else {
      runs.emplace_back(i, i + 1);
    }
  }
  return runs;
}

TEST(PiecewiseVersions, AssignSplitsAndMergesRuns) {
  PiecewiseVersions p;
  p.assign_all(10, 1);
  p.assign({3, 6}, 2);
  EXPECT_EQ(expand(p), (std::vector<std::int64_t>{1, 1, 1, 2, 2, 2, 1, 1, 1, 1}));
  p.assign({3, 6}, 1);
  int runs = 0;
  p.for_each({0, 10}, [&](std::int64_t, std::int64_t, std::int64_t) { ++runs; });
  EXPECT_EQ(runs, 1);  // back to one run
}

TEST(PiecewiseVersions, MatchesThePerElementModelOverRandomEdits) {
  std::mt19937_64 random(7);
  PiecewiseVersions a, b;
  std::vector<std::int64_t> plainA(40, 1), plainB(40, 0);
  a.assign_all(40, 1);
  b.assign_all(40, 0);
  auto someRange = [&](std::int64_t size) {
    std::int64_t x = static_cast<std::int64_t>(random() % (size + 1)), y = static_cast<std::int64_t>(random() % (size + 1));
    return Range{std::min(x, y), std::max(x, y)};
  };
  for (int step = 0; step < 3000; ++step) {
    const std::int64_t value = static_cast<std::int64_t>(random() % 4);
    const Range r = someRange(a.size());
    switch (random() % 5) {
      case 0:
        a.assign(r, value);
        std::fill(plainA.begin() + r.first, plainA.begin() + r.second, value);
        break;
      case 1:
        b.replace(r, value, value + 1);
        for (std::int64_t i = r.first; i < r.second; ++i)
          if (plainB[i] == value) plainB[i] = value + 1;
        break;
      case 2:
        b.copy_from(a, r);
        std::copy(plainA.begin() + r.first, plainA.begin() + r.second, plainB.begin() + r.first);
        break;
      case 3: {
        const std::int64_t size = 20 + static_cast<std::int64_t>(random() % 40);
        a.resize(size, value);
        b.resize(size, 0);
        plainA.resize(size, value);
        plainB.resize(size, 0);
        break;
      }
      default:
        b.assign(r, value);
        std::fill(plainB.begin() + r.first, plainB.begin() + r.second, value);
    }
    ASSERT_EQ(expand(a), plainA) << "step " << step;
    ASSERT_EQ(expand(b), plainB) << "step " << step;
    const Range q = someRange(a.size());
    const auto expected = plainDifferences(plainB, plainA, q);
    ASSERT_EQ(b.differences(a, q), expected) << "step " << step;
    std::int64_t count = 0;
    for (const Range& d : expected) count += d.second - d.first;
    ASSERT_EQ(b.count_differences(a, q), count) << "step " << step;
  }
}

}  // namespace
}  // namespace mssp
