#include "ridescope/engine/minmax_pyramid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace ridescope;

namespace {
// The brute-force reference: every bucket's min and max by a plain scan.
struct Extremes {
  double min, max;
  bool gap;
};
Extremes scan(const std::vector<double>& y, std::size_t a, std::size_t b) {
  Extremes e{INFINITY, -INFINITY, false};
  for (std::size_t i = a; i < b; ++i) {
    if (std::isnan(y[i])) {
      e.gap = true;
      continue;
    }
    e.min = std::min(e.min, y[i]);
    e.max = std::max(e.max, y[i]);
  }
  return e;
}
}  // namespace

TEST(MinMaxPyramid, BucketsAgreeWithABruteForceScan) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise;
  std::vector<double> y(200'003);
  for (double& v : y) v = noise(rng);
  const MinMaxPyramid pyramid(y);
  for (auto [first, last, buckets] : {std::tuple{0ul, y.size(), 800ul}, std::tuple{12'345ul, 171'717ul, 333ul},
                                      std::tuple{5ul, 70'000ul, 7ul}}) {
    const auto points = pyramid.reduce(first, last, buckets);
    // Re-bucket the reduced points the way reduce() splits the range, and compare.
    const std::size_t n = last - first;
    for (std::size_t j = 0; j < buckets; ++j) {
      const std::size_t a = first + j * n / buckets;
      const std::size_t b = first + (j + 1) * n / buckets;
      const Extremes want = scan(y, a, b);
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& p : points) {
        if (p.index >= a && p.index < b && !std::isnan(p.value)) lo = std::min(lo, p.value), hi = std::max(hi, p.value);
      }
      ASSERT_EQ(lo, want.min) << j;
      ASSERT_EQ(hi, want.max) << j;
    }
    // The points carry their true sample values, in index order.
    for (std::size_t i = 1; i < points.size(); ++i) ASSERT_LE(points[i - 1].index, points[i].index);
    for (const auto& p : points) ASSERT_EQ(p.value, y[p.index]);
  }
}

TEST(MinMaxPyramid, ASingleSpikeSurvivesTheFullView) {
  std::vector<double> y(3'600'000, 0.0);
  y[1'234'567] = 100.0;
  y[2'000'001] = -50.0;
  const auto points = MinMaxPyramid(y).reduce(0, y.size(), 1600);
  EXPECT_LE(points.size(), 2u * 1600u + 2u);
  const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                            [](const auto& a, const auto& b) { return a.value < b.value; });
  EXPECT_EQ(hi->value, 100.0);
  EXPECT_EQ(hi->index, 1'234'567u);
  EXPECT_EQ(lo->value, -50.0);
}

TEST(MinMaxPyramid, AGapIsCarriedIntoTheReducedTrace) {
  std::vector<double> y(1'000'000, 1.0);
  for (std::size_t i = 500'000; i < 500'010; ++i) y[i] = std::nan("");
  const auto points = MinMaxPyramid(y).reduce(0, y.size(), 1000);
  const auto gaps = std::count_if(points.begin(), points.end(), [](const auto& p) { return std::isnan(p.value); });
  EXPECT_GE(gaps, 1);
}

TEST(MinMaxPyramid, ShortRangesComeBackWhole) {
  std::vector<double> y{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5};
  const auto points = MinMaxPyramid(y).reduce(2, 9, 100);
  ASSERT_EQ(points.size(), 7u);
  EXPECT_EQ(points.front().value, 4.0);
  EXPECT_EQ(points.back().value, 5.0);
}
