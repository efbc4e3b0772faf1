#include "ridescope/engine/fleet/statistics.h"

#include "ridescope/engine/random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace ridescope::fleet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// h = (n − 1)·p split into the lower order statistic's index and the weight of the next.
struct QuantilePosition {
  std::size_t k = 0;
  double frac = 0.0;
};

QuantilePosition positionOf(std::size_t n, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p must be in [0, 1], not " + std::to_string(p));
  const double h = static_cast<double>(n - 1) * p;
  const double k = std::floor(h);
  return {static_cast<std::size_t>(k), h - k};
}

double interpolate(double lower, double upper, double frac) {
  // numpy's _lerp: exact at both ends and monotone between.
  const double d = upper - lower;
  return frac >= 0.5 ? upper - d * (1.0 - frac) : lower + d * frac;
}

std::vector<double> sortedCopy(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

void requireRectangular(const std::vector<std::vector<double>>& rows, const char* what) {
  for (const auto& row : rows) {
    if (row.size() != rows.front().size()) {
      throw std::invalid_argument(std::string(what) + ": the vehicles' bins differ in number (" +
                                  std::to_string(rows.front().size()) + " and " + std::to_string(row.size()) + ")");
    }
  }
}

}  // namespace

double quantileOfSorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return kNaN;
  const QuantilePosition at = positionOf(sorted.size(), p);
  if (at.k + 1 >= sorted.size()) return sorted.back();
  return interpolate(sorted[at.k], sorted[at.k + 1], at.frac);
}

double quantile(std::span<const double> values, double p) { return quantileOfSorted(sortedCopy(values), p); }

std::vector<Interval> bootstrapQuantileIntervals(std::span<const double> values, std::span<const double> ps,
                                                 const BootstrapOptions& options) {
  if (options.resamples < 1) throw std::invalid_argument("bootstrap: at least one resample is needed");
  if (!(options.level > 0.0 && options.level < 1.0)) throw std::invalid_argument("bootstrap: level must be in (0, 1)");
  std::vector<Interval> out(ps.size(), Interval{kNaN, kNaN});
  if (values.empty()) return out;
  const std::vector<double> sorted = sortedCopy(values);
  const std::size_t n = sorted.size();

  // The order statistics any p needs, ascending and once each, so that one walk over a
  // resample's counts reads them all.
  std::vector<QuantilePosition> at;
  std::vector<std::size_t> needed;
  for (double p : ps) {
    at.push_back(positionOf(n, p));
    needed.push_back(at.back().k);
    needed.push_back(std::min(at.back().k + 1, n - 1));
  }
  std::sort(needed.begin(), needed.end());
  needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
  auto slot = [&needed](std::size_t k) {
    return static_cast<std::size_t>(std::lower_bound(needed.begin(), needed.end(), k) - needed.begin());
  };

  std::mt19937_64 rng(options.seed);
  const UniformBelow draw(n);
  std::vector<std::uint32_t> counts(n);
  std::vector<double> stat(needed.size());
  std::vector<std::vector<double>> resampled(ps.size(), std::vector<double>(static_cast<std::size_t>(options.resamples)));
  for (int b = 0; b < options.resamples; ++b) {
    std::fill(counts.begin(), counts.end(), 0U);
    for (std::size_t i = 0; i < n; ++i) ++counts[draw(rng)];
    // The resample sorted is sorted[j] repeated counts[j] times: its k-th order statistic is
    // sorted[j] at the first j whose cumulative count exceeds k.
    std::size_t j = 0;
    std::size_t through_j = counts[0];
    for (std::size_t s = 0; s < needed.size(); ++s) {
      while (through_j <= needed[s]) through_j += counts[++j];
      stat[s] = sorted[j];
    }
    for (std::size_t q = 0; q < ps.size(); ++q) {
      const std::size_t k = at[q].k;
      resampled[q][static_cast<std::size_t>(b)] =
          interpolate(stat[slot(k)], stat[slot(std::min(k + 1, n - 1))], at[q].frac);
    }
  }
  const double tail = (1.0 - options.level) / 2.0;
  for (std::size_t q = 0; q < ps.size(); ++q) {
    std::sort(resampled[q].begin(), resampled[q].end());
    out[q] = {quantileOfSorted(resampled[q], tail), quantileOfSorted(resampled[q], 1.0 - tail)};
  }
  return out;
}

FeatureSummary summariseFeature(std::span<const double> values, const BootstrapOptions& options) {
  FeatureSummary s;
  s.n = values.size();
  const std::vector<double> sorted = sortedCopy(values);
  s.mean = sorted.empty() ? kNaN : std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.n);
  s.q50 = quantileOfSorted(sorted, 0.50);
  s.q95 = quantileOfSorted(sorted, 0.95);
  s.q99 = quantileOfSorted(sorted, 0.99);
  const double ps[] = {0.50, 0.95, 0.99};
  const std::vector<Interval> ci = bootstrapQuantileIntervals(sorted, ps, options);
  s.ci_q50 = ci[0];
  s.ci_q95 = ci[1];
  s.ci_q99 = ci[2];
  return s;
}

BoxStats boxStats(std::span<const double> values) {
  const std::vector<double> sorted = sortedCopy(values);
  return {sorted.size(),
          quantileOfSorted(sorted, 0.01),
          quantileOfSorted(sorted, 0.25),
          quantileOfSorted(sorted, 0.50),
          quantileOfSorted(sorted, 0.75),
          quantileOfSorted(sorted, 0.99)};
}

std::vector<double> scaledToTarget(std::span<const double> per_bin, double distance_km, double target_km) {
  if (!(distance_km > 0.0)) {
    throw std::invalid_argument("a vehicle without distance cannot be extrapolated to " + std::to_string(target_km) +
                                " km");
  }
  const double factor = target_km / distance_km;
  std::vector<double> out(per_bin.begin(), per_bin.end());
  for (double& v : out) v *= factor;
  return out;
}

std::vector<double> binwiseQuantile(const std::vector<std::vector<double>>& rows, double p) {
  if (rows.empty()) return {};
  requireRectangular(rows, "binwise quantile");
  std::vector<double> out(rows.front().size());
  std::vector<double> column(rows.size());
  for (std::size_t bin = 0; bin < out.size(); ++bin) {
    for (std::size_t v = 0; v < rows.size(); ++v) column[v] = rows[v][bin];
    std::sort(column.begin(), column.end());
    out[bin] = quantileOfSorted(column, p);
  }
  return out;
}

std::vector<double> sparseBinwiseQuantile(std::span<const BinValue> nonzero, std::size_t bins, std::size_t rows, double p) {
  std::vector<double> out(rows == 0 ? 0 : bins, 0.0);
  if (rows == 0) return out;
  const QuantilePosition at = positionOf(rows, p);
  const std::size_t upper = std::min(at.k + 1, rows - 1);
  // The values grouped by bin (a counting sort), each bin's in a range of `values`.
  std::vector<std::size_t> start(bins + 1, 0);
  for (const BinValue& v : nonzero) {
    if (v.bin >= bins) {
      throw std::invalid_argument("sparse binwise quantile: bin " + std::to_string(v.bin) + " of " + std::to_string(bins));
    }
    if (!(v.value >= 0.0)) {
      throw std::invalid_argument("sparse binwise quantile: value " + std::to_string(v.value) + " below 0 in bin " +
                                  std::to_string(v.bin));
    }
    ++start[v.bin + 1];
  }
  for (std::size_t b = 0; b < bins; ++b) {
    if (start[b + 1] > rows) {
      throw std::invalid_argument("sparse binwise quantile: " + std::to_string(start[b + 1]) + " values in bin " +
                                  std::to_string(b) + " of " + std::to_string(rows) + " vehicles");
    }
    start[b + 1] += start[b];
  }
  std::vector<double> values(nonzero.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const BinValue& v : nonzero) values[next[v.bin]++] = v.value;
  }
  for (std::size_t b = 0; b < bins; ++b) {
    const auto first = values.begin() + static_cast<std::ptrdiff_t>(start[b]);
    const auto count = start[b + 1] - start[b];
    const std::size_t zeros = rows - count;
    // The bin's order statistic k: 0 below `zeros`, else its values' (k − zeros)-th.
    auto orderStatistic = [&](std::size_t k) {
      if (k < zeros) return 0.0;
      const auto nth = first + static_cast<std::ptrdiff_t>(k - zeros);
      std::nth_element(first, nth, first + static_cast<std::ptrdiff_t>(count));
      return *nth;
    };
    if (upper < zeros) continue;  // both order statistics 0
    const double lower_value = orderStatistic(at.k);
    // After nth_element at k − zeros, the next order statistic is the least of those above.
    double upper_value = lower_value;
    if (upper != at.k) {
      upper_value = at.k < zeros ? *std::min_element(first, first + static_cast<std::ptrdiff_t>(count))
                                 : *std::min_element(first + static_cast<std::ptrdiff_t>(at.k - zeros + 1),
                                                     first + static_cast<std::ptrdiff_t>(count));
    }
    out[b] = upper == at.k ? lower_value : interpolate(lower_value, upper_value, at.frac);
  }
  return out;
}

std::vector<double> binwiseSum(const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) return {};
  requireRectangular(rows, "binwise sum");
  std::vector<double> out(rows.front().size(), 0.0);
  for (const auto& row : rows) {
    for (std::size_t bin = 0; bin < out.size(); ++bin) out[bin] += row[bin];
  }
  return out;
}

std::vector<double> groupedBins(const std::vector<std::vector<double>>& rows, std::size_t first, std::size_t last) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) {
    if (first > last || last >= row.size()) {
      throw std::invalid_argument("grouped bins " + std::to_string(first) + " to " + std::to_string(last) +
                                  " of a distribution of " + std::to_string(row.size()) + " bins");
    }
    out.push_back(std::accumulate(row.begin() + static_cast<std::ptrdiff_t>(first),
                                  row.begin() + static_cast<std::ptrdiff_t>(last) + 1, 0.0));
  }
  return out;
}

}  // namespace ridescope::fleet
