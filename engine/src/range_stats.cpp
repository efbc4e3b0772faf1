#include "ridescope/engine/range_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {

RangeStats rangeStats(std::span<const double> values) {
  RangeStats s;
  double sum = 0.0;
  double sum_sq = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (double y : values) {
    if (!std::isfinite(y)) continue;
    ++s.count;
    sum += y;
    sum_sq += y * y;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  if (s.count == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.min = s.max = s.mean = s.rms = nan;
    return s;
  }
  const auto n = static_cast<double>(s.count);
  s.min = lo;
  s.max = hi;
  s.mean = sum / n;
  s.rms = std::sqrt(sum_sq / n);
  return s;
}

IndexRange indexRange(std::span<const double> time_s, double t0, double t1) {
  if (t1 < t0) std::swap(t0, t1);
  const auto first = std::lower_bound(time_s.begin(), time_s.end(), t0);
  const auto last = std::upper_bound(first, time_s.end(), t1);
  return {static_cast<std::size_t>(first - time_s.begin()),
          static_cast<std::size_t>(last - time_s.begin())};
}

}  // namespace ridescope
