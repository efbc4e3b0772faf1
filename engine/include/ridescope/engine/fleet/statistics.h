#pragma once
// The statistics of a population of vehicles (thesis section 5.3): quantiles of a
// single-value feature with bootstrap confidence intervals (Figure 5.3), the box plot of a
// group (Figure 5.4), and distributed variables extrapolated to a common mileage
// (Figure 5.5), of which a rainflow matrix at a fleet quantile is the test-rig target of
// section 5.2. Every function takes the per-vehicle values; the fleet store computes those
// with its own GROUP BY and hands them over.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ridescope::fleet {

// The p-quantile (0 ≤ p ≤ 1) of `sorted` (ascending, finite, not empty) by linear
// interpolation between the order statistics: Hyndman and Fan's type 7, numpy's default
// method "linear": h = (n − 1)·p, Q(p) = x₍⌊h⌋₎ + (h − ⌊h⌋)·(x₍⌊h⌋+1₎ − x₍⌊h⌋₎) with x₍₀₎ the
// smallest value.
double quantileOfSorted(std::span<const double> sorted, double p);

// The same of values in any order (sorted in a copy). NaN when `values` is empty.
double quantile(std::span<const double> values, double p);

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double x) const { return lo <= x && x <= hi; }
};

struct BootstrapOptions {
  int resamples = 2000;    // B
  std::uint64_t seed = 1;  // of a std::mt19937_64; the draws are the same on every platform
  double level = 0.95;     // of the confidence intervals
};

// Percentile-bootstrap confidence intervals of the p-quantiles of `values` (section 5.3,
// after Orloff and Bloom): B resamples of n values drawn with replacement; the interval of
// each p is the (1 − level)/2 and (1 + level)/2 quantiles (type 7) of its B resampled
// quantiles. All ps are read from the same resamples. A resample is drawn as a count per
// order statistic of the sorted values, so that it costs O(n) and no sort. Empty `values`:
// NaN intervals.
std::vector<Interval> bootstrapQuantileIntervals(std::span<const double> values, std::span<const double> ps,
                                                 const BootstrapOptions& options);

// What fleet.json gives of a single-value feature: Figure 5.3's Q50, Q95 and Q99 (the
// green, yellow and red lines) with their 95 % intervals (the dashed lines).
struct FeatureSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double q50 = 0.0, q95 = 0.0, q99 = 0.0;
  Interval ci_q50, ci_q95, ci_q99;
};
FeatureSummary summariseFeature(std::span<const double> values, const BootstrapOptions& options);

// Figure 5.4's box plot of a group: the box from Q25 to Q75 about the median, the whiskers
// at Q01 and Q99 ("in the present research, defined as the 1 % and 99 % quantile"); values
// beyond the whiskers are the outliers drawn as points.
struct BoxStats {
  std::size_t n = 0;
  double q01 = 0.0, q25 = 0.0, q50 = 0.0, q75 = 0.0, q99 = 0.0;
};
BoxStats boxStats(std::span<const double> values);

// A vehicle's time (or count) per bin extrapolated linearly to a common mileage target
// (Figure 5.5: "each vehicle distribution has to be extrapolated to a mutual mileage
// target"): every bin times target_km / distance_km. A vehicle without distance has no
// extrapolation: throws std::invalid_argument.
std::vector<double> scaledToTarget(std::span<const double> per_bin, double distance_km, double target_km);

// Per bin, the p-quantile over the vehicles (rows of equal length) of their values: the
// median vehicle (p = 0.5) of Figure 5.5 and the rainflow matrix at a fleet quantile of
// section 5.2. Rows of unequal length throw std::invalid_argument.
std::vector<double> binwiseQuantile(const std::vector<std::vector<double>>& rows, double p);

// The value of one vehicle in one bin, for distributions that are mostly zero (a rainflow
// matrix of 100 × 100 cells, of which a ride fills some hundreds).
struct BinValue {
  std::size_t bin = 0;
  double value = 0.0;
};

// binwiseQuantile of `rows` vehicles over `bins` bins whose values are 0 except those of
// `nonzero` (at most one a vehicle and bin, every value ≥ 0): the same numbers, in time and
// memory of the order of `nonzero`, not of rows × bins. The zeros are the lowest order
// statistics of a bin, so only its values above them are ordered. A bin out of range, a
// negative value or more values in a bin than vehicles throw std::invalid_argument.
std::vector<double> sparseBinwiseQuantile(std::span<const BinValue> nonzero, std::size_t bins, std::size_t rows, double p);

// Per bin, the sum over the vehicles: Figure 5.5's summed distribution.
std::vector<double> binwiseSum(const std::vector<std::vector<double>>& rows);

// The bins `first` to `last` (inclusive) of each vehicle summed into one value: the
// "specific question" of Figure 5.5 (time above a speed), a single-value feature again.
std::vector<double> groupedBins(const std::vector<std::vector<double>>& rows, std::size_t first, std::size_t last);

}  // namespace ridescope::fleet
