#include "widgets/road_windows.h"

#include "ridescope/engine/analysis.h"
#include "widgets/load_view_support.h"
#include "widgets/ride_collection.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ridescope::roadview {
namespace {

// The context of the messages below for lupdate and the translator.
struct Text {
  Q_DECLARE_TR_FUNCTIONS(RoadWindows)
};

// Why the on/off logic of section 4.4.2 switched a window off, from the samples it saw.
QString reasonOf(std::span<const double> v, std::span<const double> yaw, std::span<const double> s_ft,
                 std::span<const double> s_rr, double dt, const road::RoughnessTuning& tuning) {
  const std::size_t m = v.size();
  if (m == 0) return {};
  for (std::size_t k = 0; k < m; ++k) {
    if (!std::isfinite(v[k]) || !std::isfinite(yaw[k]) || !std::isfinite(s_ft[k]) || !std::isfinite(s_rr[k])) {
      return Text::tr("a signal is missing");
    }
  }
  if (*std::min_element(v.begin(), v.end()) < tuning.min_speed_mps) {
    return Text::tr("speed below %1 m/s").arg(tuning.min_speed_mps, 0, 'f', 1);
  }
  double max_yaw = 0.0;
  for (const double y : yaw) max_yaw = std::max(max_yaw, std::abs(y));
  if (max_yaw > tuning.max_yaw_rate_radps) return Text::tr("cornering: yaw rate above %1 rad/s").arg(tuning.max_yaw_rate_radps);
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(m);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double dk = static_cast<double>(k) - (static_cast<double>(m) - 1.0) / 2.0;
    sxy += dk * (v[k] - mean);
    sxx += dk * dk;
  }
  if (sxx > 0.0 && dt > 0.0 && std::abs(sxy / sxx / dt) > tuning.max_acceleration_mps2) {
    return Text::tr("accelerating or braking harder than %1 m/s²").arg(tuning.max_acceleration_mps2);
  }
  return Text::tr("no octave band of the ISO range reached");
}

}  // namespace

Windows::Windows(const OpenRide& open) {
  if (!open.analysis || !open.analysis->result.roughness) return;
  summary_ = &*open.analysis->result.roughness;
  const Ride& ride = *open.ride;
  // The analysis time base: the road_class channel lies on it; it starts at v's first sample.
  const Channel* base = ride.find("road_class");
  if (!base) base = ride.find("v");
  if (!base || base->size() == 0) return;
  const auto t = base->time_s();
  const double t_first = t.front();
  const double dt = open.analysis->result.summary.sample_rate_hz > 0.0 ? 1.0 / open.analysis->result.summary.sample_rate_hz
                    : t.size() > 1                                      ? (t.back() - t.front()) / static_cast<double>(t.size() - 1)
                                                                        : 0.01;
  const bool any_unknown = std::any_of(summary_->windows.begin(), summary_->windows.end(),
                                       [](const road::RoughnessWindow& w) { return !w.road_class; });
  std::vector<double> v, yaw, s_ft, s_rr;
  const Channel *cv = ride.find("v"), *cy = ride.find("yaw_rate"), *cf = ride.find("s_ft"), *cr = ride.find("s_rr");
  const bool reasons = any_unknown && cv && cy && cf && cr;
  if (reasons) {
    v = loadview::resampled(*cv, t);
    yaw = loadview::resampled(*cy, t);
    s_ft = loadview::resampled(*cf, t);
    s_rr = loadview::resampled(*cr, t);
  }
  const road::RoughnessTuning& tuning = open.analysis->config.roughness;
  windows_.reserve(summary_->windows.size());
  for (std::size_t i = 0; i < summary_->windows.size(); ++i) {
    const road::RoughnessWindow& rw = summary_->windows[i];
    Window w;
    w.t0_s = t_first + rw.t_start_s;
    w.t1_s = t_first + rw.t_end_s;
    w.x0_m = rw.x_start_m;
    w.x1_m = rw.x_end_m;
    w.road_class = rw.road_class ? static_cast<int>(road::index(*rw.road_class)) : -1;
    w.confidence = rw.confidence;
    w.mean_speed_mps = rw.mean_speed_mps;
    w.index = i;
    if (!rw.road_class && reasons && rw.last_sample < t.size() && rw.first_sample <= rw.last_sample) {
      const std::size_t a = rw.first_sample, n = rw.last_sample - rw.first_sample + 1;
      w.reason = reasonOf(std::span(v).subspan(a, n), std::span(yaw).subspan(a, n), std::span(s_ft).subspan(a, n),
                          std::span(s_rr).subspan(a, n), dt, tuning);
    }
    windows_.push_back(std::move(w));
  }
}

std::optional<std::size_t> Windows::at(double t_s) const {
  if (windows_.empty() || !std::isfinite(t_s)) return std::nullopt;
  // The first window starting after t; the one before it holds t if t is before its end.
  const auto it = std::upper_bound(windows_.begin(), windows_.end(), t_s,
                                   [](double t, const Window& w) { return t < w.t0_s; });
  if (it == windows_.begin()) return std::nullopt;
  const auto i = static_cast<std::size_t>(it - windows_.begin()) - 1;
  if (t_s >= windows_[i].t1_s) return std::nullopt;
  return i;
}

std::array<double, road::kRoadClassCount + 1> Windows::distanceIn(double ta_s, double tb_s) const {
  std::array<double, road::kRoadClassCount + 1> d{};
  if (tb_s < ta_s) std::swap(ta_s, tb_s);
  for (const Window& w : windows_) {
    const double overlap = std::min(tb_s, w.t1_s) - std::max(ta_s, w.t0_s);
    if (!(overlap > 0.0) || !(w.t1_s > w.t0_s)) continue;
    const double share = std::min(1.0, overlap / (w.t1_s - w.t0_s));
    const std::size_t c = w.road_class >= 0 ? static_cast<std::size_t>(w.road_class) : road::kRoadClassCount;
    d[c] += share * (w.x1_m - w.x0_m);
  }
  return d;
}

QString classLetter(int road_class) {
  return road_class >= 0 && road_class < static_cast<int>(road::kRoadClassCount)
             ? QString(QLatin1Char(static_cast<char>('A' + road_class)))
             : QStringLiteral("?");
}

QString describe(const Window& w) {
  if (w.road_class < 0) {
    return w.reason.isEmpty() ? Text::tr("unknown: estimator off") : Text::tr("unknown: %1").arg(w.reason);
  }
  return Text::tr("class %1 (confidence %2), %3 km/h")
      .arg(classLetter(w.road_class))
      .arg(w.confidence, 0, 'f', 2)
      .arg(3.6 * w.mean_speed_mps, 0, 'f', 1);
}

}  // namespace ridescope::roadview
