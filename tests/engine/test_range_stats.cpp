#include "ridescope/engine/range_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace ridescope;

TEST(RangeStats, SineOverWholePeriods) {
  // y = A sin(2π t) over 3 periods: mean 0, RMS A/√2, peak-to-peak 2A.
  constexpr double A = 3.0;
  std::vector<double> y;
  for (int k = 0; k < 3000; ++k) y.push_back(A * std::sin(2.0 * std::numbers::pi * k / 1000.0));
  const RangeStats s = rangeStats(y);
  EXPECT_EQ(s.count, 3000u);
  EXPECT_NEAR(s.mean, 0.0, 1e-12);
  EXPECT_NEAR(s.rms, A / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(s.peak_to_peak(), 2.0 * A, 1e-9);
}

TEST(RangeStats, GapsAreSkipped) {
  const RangeStats s = rangeStats(std::vector<double>{1.0, std::nan(""), 3.0});
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
}

TEST(RangeStats, NothingValidIsNaN) {
  const RangeStats s = rangeStats(std::vector<double>{std::nan("")});
  EXPECT_EQ(s.count, 0u);
  EXPECT_TRUE(std::isnan(s.mean));
}

TEST(IndexRange, ClosedInterval) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3, 0.4};
  const IndexRange r = indexRange(t, 0.1, 0.3);
  EXPECT_EQ(r.first, 1u);
  EXPECT_EQ(r.last, 4u);
  EXPECT_EQ(indexRange(t, 0.3, 0.1).size(), 3u);
  EXPECT_EQ(indexRange(t, 0.45, 0.5).size(), 0u);
}
