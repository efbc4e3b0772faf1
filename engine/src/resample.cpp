#include "ridescope/engine/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {

std::vector<double> analysisTimes(double t0_s, double t_end_s, double rate_hz) {
  std::vector<double> t;
  if (!(rate_hz > 0.0) || !(t_end_s >= t0_s)) return t;
  // A tolerance of a millionth of a sample keeps the last sample of an exactly aligned log.
  const auto n = static_cast<std::size_t>(std::floor((t_end_s - t0_s) * rate_hz + 1e-6)) + 1;
  t.resize(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = t0_s + static_cast<double>(k) / rate_hz;
  return t;
}

double typicalInterval_s(std::span<const double> time_s) {
  if (time_s.size() < 2) return 0.0;
  std::vector<double> dt(time_s.size() - 1);
  for (std::size_t i = 0; i + 1 < time_s.size(); ++i) dt[i] = time_s[i + 1] - time_s[i];
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return *mid;
}

std::vector<double> resampleChannel(const Channel& channel, std::span<const double> at_s,
                                    double max_gap_factor) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(at_s.size(), kNaN);
  const std::span<const double> t = channel.time_s();
  const std::span<const double> y = channel.values();
  if (t.empty()) return out;
  const double max_gap = max_gap_factor * typicalInterval_s(t);
  // An exact hit counts as a sample even for a channel of one sample.
  const double eps = 1e-9 * std::max(1.0, std::abs(t.back()));
  const bool step = channel.interpolation() == Interpolation::Step;

  std::size_t i = 0;  // t[i] <= tau < t[i+1] while walking forward
  for (std::size_t k = 0; k < at_s.size(); ++k) {
    const double tau = at_s[k];
    if (tau < t.front() - eps || tau > t.back() + eps) continue;
    while (i + 1 < t.size() && t[i + 1] <= tau + eps) ++i;
    if (std::abs(tau - t[i]) <= eps) {
      out[k] = y[i];
      continue;
    }
    if (i + 1 >= t.size()) continue;
    const double dt = t[i + 1] - t[i];
    if (dt > max_gap * (1.0 + 1e-9) || !std::isfinite(y[i]) || !std::isfinite(y[i + 1])) continue;
    out[k] = step ? y[i] : y[i] + (y[i + 1] - y[i]) * (tau - t[i]) / dt;
  }
  return out;
}

const std::vector<double>* SampledRide::column(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) return &columns[c];
  }
  return nullptr;
}

SampledRide resampleRide(const Ride& ride, const ResampleOptions& options) {
  SampledRide out;
  out.rate_hz = options.rate_hz;
  const Channel* v = ride.find("v");
  const double t0 = v && v->size() ? v->time_s().front() : ride.startTime_s();
  const double t1 = v && v->size() ? v->time_s().back() : ride.endTime_s();
  out.t_s = analysisTimes(t0, t1, options.rate_hz);
  for (const Channel& c : ride.channels()) {
    out.names.push_back(c.name());
    out.columns.push_back(resampleChannel(c, out.t_s, options.max_gap_factor));
  }
  return out;
}

std::vector<double> distanceTravelled_m(std::span<const double> t_s, std::span<const double> v_mps) {
  std::vector<double> d(t_s.size(), 0.0);
  for (std::size_t k = 1; k < t_s.size() && k < v_mps.size(); ++k) {
    const double step = 0.5 * (v_mps[k - 1] + v_mps[k]) * (t_s[k] - t_s[k - 1]);
    d[k] = d[k - 1] + (std::isfinite(step) ? step : 0.0);
  }
  return d;
}

}  // namespace ridescope
