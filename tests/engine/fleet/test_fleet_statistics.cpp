// The fleet statistics of section 5.3: quantiles as numpy computes them (fleet.md's
// "linear", Hyndman–Fan type 7), the bootstrap intervals of Figure 5.3 against the true
// quantile of simulated populations, the box of Figure 5.4 and the distributed variables of
// Figure 5.5.

#include "ridescope/engine/fleet/statistics.h"
#include "ridescope/engine/random.h"

#include "fleet_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using namespace ridescope;
using namespace ridescope::fleet;
using ridescope::fleet::test::numberRows;
using ridescope::fleet::test::referencePath;
using ridescope::fleet::test::referencePopulations;

// numpy computes in the same doubles: allow the last bit or two of rounding.
void expectNumpyEqual(double ours, double numpy, const std::string& what) {
  EXPECT_NEAR(ours, numpy, 4e-16 * std::max(1.0, std::abs(numpy))) << what;
}

TEST(UniformBelow, TheRemainderWithoutDivisionIsTheDivisionsForEveryKindOfDivisor) {
  std::mt19937_64 rng(11);
  std::vector<std::uint64_t> divisors = {1, 2, 3, 5, 7, 10, 1000, 10000, 65535, 65536, 4294967295ULL, 4294967296ULL,
                                         4294967297ULL, 1ULL << 63, (1ULL << 63) + 1, ~0ULL - 1, ~0ULL};
  for (int i = 0; i < 50; ++i) divisors.push_back(rng() >> (rng() % 64));
  for (const std::uint64_t n : divisors) {
    if (n == 0) continue;
    const UniformBelow draw(n);
    std::vector<std::uint64_t> numerators = {0, 1, n - 1, n, n + 1, 2 * n, ~0ULL, ~0ULL - 1, ~0ULL - n};
    for (int i = 0; i < 2000; ++i) numerators.push_back(rng());
    for (const std::uint64_t r : numerators) ASSERT_EQ(draw.remainder(r), r % n) << r << " mod " << n;
  }
  // The draws of the class are those of rejection and `%`, draw for draw.
  for (const std::uint64_t n : {1ULL, 3ULL, 400ULL, 10000ULL, (1ULL << 63) + 5}) {
    std::mt19937_64 a(3), b(3);
    const UniformBelow draw(n);
    for (int i = 0; i < 10000; ++i) {
      std::uint64_t r = b();
      while (r < (0 - n) % n) r = b();
      ASSERT_EQ(draw(a), r % n) << n;
    }
  }
}

TEST(FleetQuantile, EqualsNumpysLinearMethodOnTheReferencePopulations) {
  const auto populations = referencePopulations();
  const auto rows = ridescope::test::csvRows(referencePath("numpy_quantiles.csv"));
  ASSERT_EQ(rows.size(), 4U * 14U);
  for (const auto& row : rows) {
    const std::vector<double>& values = populations.at(row.at(0));
    const double p = std::stod(row.at(1));
    expectNumpyEqual(quantile(values, p), std::stod(row.at(2)), row.at(0) + " p=" + row.at(1));
  }
}

TEST(FleetQuantile, InterpolatesBetweenOrderStatisticsInClosedForm) {
  const std::vector<double> x = {4.0, 1.0, 3.0, 2.0, 5.0};  // sorted 1..5, h = 4p
  EXPECT_DOUBLE_EQ(quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(x, 0.9), 4.6);  // h = 3.6: 4 + 0.6
  EXPECT_DOUBLE_EQ(quantile(x, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(quantile(std::vector<double>{}, 0.5)));
  EXPECT_DOUBLE_EQ(quantile(std::vector<double>{7.0}, 0.99), 7.0);
  EXPECT_THROW(quantile(x, 1.5), std::invalid_argument);
}

// The counts-per-order-statistic draw against resamples drawn and sorted one by one from
// the same random numbers.
TEST(FleetBootstrap, EqualsExplicitlySortedResamplesOfTheSameDraws) {
  const std::vector<double> values = referencePopulations().at("mileage");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const BootstrapOptions options{500, 7, 0.9};
  const double ps[] = {0.01, 0.5, 0.95, 0.99};
  const std::vector<Interval> fast = bootstrapQuantileIntervals(values, ps, options);

  std::mt19937_64 rng(options.seed);
  std::vector<std::vector<double>> per_p(std::size(ps));
  for (int b = 0; b < options.resamples; ++b) {
    std::vector<double> resample;
    for (std::size_t i = 0; i < sorted.size(); ++i) resample.push_back(sorted[uniformBelow(rng, sorted.size())]);
    std::sort(resample.begin(), resample.end());
    for (std::size_t q = 0; q < std::size(ps); ++q) per_p[q].push_back(quantileOfSorted(resample, ps[q]));
  }
  for (std::size_t q = 0; q < std::size(ps); ++q) {
    std::sort(per_p[q].begin(), per_p[q].end());
    EXPECT_DOUBLE_EQ(fast[q].lo, quantileOfSorted(per_p[q], 0.05)) << ps[q];
    EXPECT_DOUBLE_EQ(fast[q].hi, quantileOfSorted(per_p[q], 0.95)) << ps[q];
  }
}

// The acceptance: over 200 simulated populations the 95 % intervals of Q50 and Q95
// cover the true quantile 93 to 97 % of the time. Populations of 400 vehicles' annual
// mileage, exponential with a mean of 5000 km, whose quantiles are −5000·ln(1 − p).
TEST(FleetBootstrap, IntervalsOfQ50AndQ95CoverTheTrueQuantileOf95PercentOfPopulations) {
  constexpr int kPopulations = 200;
  constexpr int kVehicles = 400;
  const double mean_km = 5000.0;
  const double true_q50 = -mean_km * std::log(0.5);
  const double true_q95 = -mean_km * std::log(0.05);
  std::mt19937_64 population_rng(20250501);
  int covered_q50 = 0;
  int covered_q95 = 0;
  for (int i = 0; i < kPopulations; ++i) {
    std::vector<double> mileage(kVehicles);
    for (double& m : mileage) m = -mean_km * std::log1p(-static_cast<double>(population_rng() >> 11) * 0x1.0p-53);
    const FeatureSummary s = summariseFeature(mileage, BootstrapOptions{2000, static_cast<std::uint64_t>(i + 1), 0.95});
    covered_q50 += s.ci_q50.contains(true_q50) ? 1 : 0;
    covered_q95 += s.ci_q95.contains(true_q95) ? 1 : 0;
  }
  const double share_q50 = 100.0 * covered_q50 / kPopulations;
  const double share_q95 = 100.0 * covered_q95 / kPopulations;
  EXPECT_GE(share_q50, 93.0);
  EXPECT_LE(share_q50, 97.0);
  EXPECT_GE(share_q95, 93.0);
  EXPECT_LE(share_q95, 97.0);
  RecordProperty("coverage_q50_percent", std::to_string(share_q50));
  RecordProperty("coverage_q95_percent", std::to_string(share_q95));
}

TEST(FleetBootstrap, IntervalsWidenTowardsTheTailAsFigure5_3Shows) {
  const FeatureSummary s = summariseFeature(referencePopulations().at("mileage"), BootstrapOptions{});
  EXPECT_EQ(s.n, 301U);
  EXPECT_TRUE(s.ci_q50.contains(s.q50));
  EXPECT_TRUE(s.ci_q95.contains(s.q95));
  EXPECT_LT(s.ci_q50.hi - s.ci_q50.lo, s.ci_q95.hi - s.ci_q95.lo);
  // Q99's interval is not compared: of 301 vehicles, its resampled values are among the
  // top few order statistics, which bound the percentile bootstrap's spread from above.
  EXPECT_TRUE(s.ci_q99.contains(s.q99));
  // The same seed, the same intervals.
  const FeatureSummary again = summariseFeature(referencePopulations().at("mileage"), BootstrapOptions{});
  EXPECT_EQ(again.ci_q95.lo, s.ci_q95.lo);
  EXPECT_EQ(again.ci_q95.hi, s.ci_q95.hi);
}

TEST(FleetBox, HasItsWhiskersAtTheOneAndNinetyNinePercentQuantiles) {
  const std::vector<double> values = referencePopulations().at("ties");
  const BoxStats box = boxStats(values);
  EXPECT_EQ(box.n, values.size());
  EXPECT_DOUBLE_EQ(box.q01, quantile(values, 0.01));
  EXPECT_DOUBLE_EQ(box.q25, quantile(values, 0.25));
  EXPECT_DOUBLE_EQ(box.q50, quantile(values, 0.50));
  EXPECT_DOUBLE_EQ(box.q75, quantile(values, 0.75));
  EXPECT_DOUBLE_EQ(box.q99, quantile(values, 0.99));
}

std::vector<std::vector<double>> referenceBins() {
  std::vector<std::vector<double>> rows = numberRows("bins.csv");
  for (auto& row : rows) row.erase(row.begin());  // the vehicle column
  return rows;
}

TEST(FleetDistribution, MedianVehicleAndRainflowTargetAreNumpysQuantilesAlongTheVehicles) {
  const auto bins = referenceBins();
  ASSERT_EQ(bins.size(), 40U);
  for (const auto& row : numberRows("numpy_binwise.csv")) {
    const std::vector<double> ours = binwiseQuantile(bins, row.at(0));
    ASSERT_EQ(ours.size() + 1, row.size());
    for (std::size_t b = 0; b < ours.size(); ++b) expectNumpyEqual(ours[b], row[b + 1], "bin " + std::to_string(b));
  }
}

TEST(FleetDistribution, SparseRainflowTargetInClosedForm) {
  // Four vehicles; bin 0 has one value, 8 (sorted: 0 0 0 8), bin 1 none, bin 2 all four.
  const std::vector<BinValue> nonzero = {{0, 8.0}, {2, 4.0}, {2, 1.0}, {2, 3.0}, {2, 2.0}};
  // p = 0.99: h = 2.97, bin 0 = 0 + 0.97 · 8; bin 2 = 3 + 0.97 · 1.
  const std::vector<double> q99 = sparseBinwiseQuantile(nonzero, 3, 4, 0.99);
  ASSERT_EQ(q99.size(), 3U);
  EXPECT_DOUBLE_EQ(q99[0], 0.97 * 8.0);
  EXPECT_EQ(q99[1], 0.0);
  EXPECT_DOUBLE_EQ(q99[2], 3.97);
  // p = 0.5: h = 1.5, between two zeros in bin 0; 2.5 in bin 2. p = 1: the largest.
  EXPECT_EQ(sparseBinwiseQuantile(nonzero, 3, 4, 0.5), (std::vector<double>{0.0, 0.0, 2.5}));
  EXPECT_EQ(sparseBinwiseQuantile(nonzero, 3, 4, 1.0), (std::vector<double>{8.0, 0.0, 4.0}));
  EXPECT_THROW(sparseBinwiseQuantile(std::vector<BinValue>{{3, 1.0}}, 3, 4, 0.5), std::invalid_argument);
  EXPECT_THROW(sparseBinwiseQuantile(std::vector<BinValue>{{0, -1.0}}, 3, 4, 0.5), std::invalid_argument);
  EXPECT_THROW(sparseBinwiseQuantile(std::vector<BinValue>(5, BinValue{1, 1.0}), 3, 4, 0.5), std::invalid_argument);
}

TEST(FleetDistribution, SparseRainflowTargetEqualsTheDenseOneBitForBit) {
  // Matrices of 7 × 7 cells over 1 to 60 vehicles, each cell filled with a probability from
  // nearly never to always, at quantiles on and between the order statistics.
  std::mt19937_64 rng(5);
  for (const std::size_t vehicles : {1U, 2U, 3U, 17U, 60U}) {
    for (const double fill : {0.02, 0.3, 1.0}) {
      std::vector<std::vector<double>> dense(vehicles, std::vector<double>(49, 0.0));
      std::vector<BinValue> nonzero;
      for (std::size_t v = 0; v < vehicles; ++v) {
        for (std::size_t b = 0; b < 49; ++b) {
          if (static_cast<double>(rng() % 1000) >= fill * 1000.0) continue;
          dense[v][b] = static_cast<double>(1 + rng() % 50) * 0.37;
          nonzero.push_back({b, dense[v][b]});
        }
      }
      std::shuffle(nonzero.begin(), nonzero.end(), rng);
      for (const double p : {0.0, 0.01, 0.25, 0.5, 0.9, 0.95, 0.99, 1.0}) {
        SCOPED_TRACE(std::to_string(vehicles) + " vehicles, fill " + std::to_string(fill) + ", p " + std::to_string(p));
        EXPECT_EQ(sparseBinwiseQuantile(nonzero, 49, vehicles, p), binwiseQuantile(dense, p));
      }
    }
  }
}

TEST(FleetDistribution, ExtrapolatesLinearlyToTheMileageTargetAndSums) {
  const std::vector<double> seconds = {100.0, 250.0, 50.0};
  const std::vector<double> at_target = scaledToTarget(seconds, 2500.0, 10000.0);
  EXPECT_EQ(at_target, (std::vector<double>{400.0, 1000.0, 200.0}));
  EXPECT_THROW(scaledToTarget(seconds, 0.0, 10000.0), std::invalid_argument);
  const std::vector<std::vector<double>> rows = {{1.0, 2.0, 3.0}, {10.0, 20.0, 30.0}};
  EXPECT_EQ(binwiseSum(rows), (std::vector<double>{11.0, 22.0, 33.0}));
  // Figure 5.5, upper right: the bins 5–7 (here 2–3 of 0–3) of each vehicle as one value.
  EXPECT_EQ(groupedBins({{1.0, 2.0, 3.0, 4.0}, {0.0, 0.0, 5.0, 5.0}}, 2, 3), (std::vector<double>{7.0, 10.0}));
  EXPECT_THROW(binwiseQuantile({{1.0, 2.0}, {1.0}}, 0.5), std::invalid_argument);
  EXPECT_THROW(groupedBins({{1.0, 2.0}}, 1, 2), std::invalid_argument);
}

}  // namespace
