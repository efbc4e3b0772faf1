#include "widgets/road_windows.h"

#include "ridescope/engine/analysis.h"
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

// Why the on/off logic of section 4.4.2 switched a window off (the estimator says).
QString reasonOf(road::RoughnessOff off, const road::RoughnessTuning& tuning) {
  switch (off) {
    case road::RoughnessOff::kNone: return {};
    case road::RoughnessOff::kMissingSignal: return Text::tr("a signal is missing");
    case road::RoughnessOff::kTooSlow: return Text::tr("speed below %1 m/s").arg(tuning.min_speed_mps, 0, 'f', 1);
    case road::RoughnessOff::kYawRate:
      return Text::tr("cornering: yaw rate above %1 rad/s").arg(tuning.max_yaw_rate_radps);
    case road::RoughnessOff::kAcceleration:
      return Text::tr("accelerating or braking harder than %1 m/s²").arg(tuning.max_acceleration_mps2);
    case road::RoughnessOff::kNoBands: return Text::tr("no octave band reached");
  }
  return {};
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
    if (!rw.road_class) w.reason = reasonOf(rw.off, tuning);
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
