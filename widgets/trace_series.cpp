#include "widgets/trace_series.h"

#include "widgets/ride_collection.h"
#include "widgets/value_format.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TraceSeries::TraceSeries(TraceRef ref, std::shared_ptr<const Ride> ride, const Channel& channel)
    : ref_(std::move(ref)), ride_(std::move(ride)), channel_(&channel), pyramid_(channel.values()) {
  // The extremes of the whole trace, from the pyramid's coarsest reduction.
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const MinMaxPyramid::Point& p : pyramid_.reduce(0, pyramid_.size(), 1)) {
    if (!std::isfinite(p.value)) continue;
    lo = std::min(lo, p.value);
    hi = std::max(hi, p.value);
  }
  if (lo <= hi) value_extent_ = QCPRange(lo, hi);
}

bool TraceSeries::drawnAsSteps() const {
  return channel_->isCategorical() || channel_->interpolation() == Interpolation::Step;
}

std::span<const double> TraceSeries::x(XAxisMode mode) const {
  if (mode == XAxisMode::Time) return channel_->time_s();
  return distance_x_;
}

void TraceSeries::computeDistance(const OpenRide& ride) {
  if (distance_computed_) return;
  distance_computed_ = true;
  if (ride.distance_t_s.empty()) return;
  const std::span<const double> t = channel_->time_s();
  distance_x_.resize(t.size());
  std::transform(t.begin(), t.end(), distance_x_.begin(), [&](double t_s) { return ride.distanceAt(t_s); });
}

IndexRange TraceSeries::indexRange(XAxisMode mode, double x0, double x1) const {
  return ridescope::indexRange(x(mode), x0, x1);
}

QVector<QCPGraphData> TraceSeries::reduced(XAxisMode mode, double lo, double hi, int pixel_columns) const {
  QVector<QCPGraphData> out;
  const std::span<const double> xs = x(mode);
  if (xs.empty() || !(lo <= hi)) return out;
  auto first = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), lo) - xs.begin());
  auto last = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), hi) - xs.begin());
  if (first > 0) --first;
  if (last < xs.size()) ++last;
  const auto buckets = static_cast<std::size_t>(std::max(pixel_columns, 1));
  const std::vector<MinMaxPyramid::Point> points = pyramid_.reduce(first, last, buckets);
  out.resize(static_cast<qsizetype>(points.size()));
  QCPGraphData* dst = out.data();
  for (const MinMaxPyramid::Point& p : points) *dst++ = QCPGraphData(xs[p.index], p.value);
  return out;
}

double TraceSeries::valueAt(XAxisMode mode, double x_at) const {
  const std::span<const double> xs = x(mode);
  const std::span<const double> ys = values();
  if (xs.empty() || !(x_at >= xs.front() && x_at <= xs.back())) return kNaN;
  const auto b = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x_at) - xs.begin());
  if (b == xs.size()) return ys.back();  // x_at is the last sample's
  const std::size_t a = b - 1;           // xs[a] <= x_at < xs[b]
  if (drawnAsSteps() || xs[a] == x_at) return ys[a];
  if (!std::isfinite(ys[a]) || !std::isfinite(ys[b])) return kNaN;
  if (xs[b] == xs[a]) return ys[b];
  return ys[a] + (ys[b] - ys[a]) * (x_at - xs[a]) / (xs[b] - xs[a]);
}

std::optional<QCPRange> TraceSeries::xExtent(XAxisMode mode) const {
  const std::span<const double> xs = x(mode);
  if (xs.empty() || !std::isfinite(xs.front()) || !std::isfinite(xs.back())) return std::nullopt;
  return QCPRange(xs.front(), xs.back());
}

QString TraceSeries::displayUnit() const {
  const QString u = unit();
  return u == QLatin1String("-") ? QString() : u;
}

QString TraceSeries::valueText(double value, const QLocale& locale) const {
  if (channel_->isCategorical() && std::isfinite(value)) {
    const auto k = static_cast<long long>(std::llround(value));
    const auto& labels = channel_->categories();
    if (k >= 0 && static_cast<std::size_t>(k) < labels.size())
      return QString::fromStdString(labels[static_cast<std::size_t>(k)]);
  }
  // Gears, curve numbers and the like read as whole numbers.
  const bool whole = drawnAsSteps() && std::isfinite(value) && value == std::round(value) && std::abs(value) < 1e9;
  const QString number = whole ? locale.toString(static_cast<qlonglong>(value)) : formatSignificant(value, locale);
  const QString u = displayUnit();
  return u.isEmpty() ? number : number % u' ' % u;
}

}  // namespace ridescope
