#pragma once
// Summary statistics of a trace over a selected range: what the review window shows for
// every trace when the user marks a time range.

#include <cstddef>
#include <span>

namespace ridescope {

struct RangeStats {
  std::size_t count = 0;  // valid (finite) samples; the others are NaN when count == 0
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double rms = 0.0;
  double peak_to_peak() const { return max - min; }
};

// Statistics of the finite values; NaN samples (gaps) are skipped.
RangeStats rangeStats(std::span<const double> values);

// The index range [first, last) of the samples of `time_s` (increasing) inside [t0, t1].
struct IndexRange {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t size() const { return last - first; }
};
IndexRange indexRange(std::span<const double> time_s, double t0, double t1);

}  // namespace ridescope
