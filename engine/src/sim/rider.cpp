#include "ridescope/engine/sim/rider.h"

#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/sim/road_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

namespace ridescope::sim {

namespace {

constexpr double kPi = std::numbers::pi;

[[noreturn]] void fail(std::string key, std::string problem) {
  throw ScenarioError(ScenarioFault{std::move(key), std::move(problem)});
}
std::string idx(const char* list, std::size_t i, const char* field) {
  return std::string(list) + "[" + std::to_string(i) + "]." + field;
}

// Where an obstacle's shape ends, from its start (the shapes of road_surface.h).
double obstacleExtent_m(const ObstacleSpec& o) {
  switch (o.type) {
    case ObstacleType::Pothole: return o.length_m;
    case ObstacleType::Kerb: return o.length_m + 0.03;
    case ObstacleType::SpeedTable: return 10.0 * o.height_m + o.length_m;
    case ObstacleType::RailCrossing: return 1.575;
  }
  return o.length_m;
}

}  // namespace

SpeedPlan SpeedPlan::build(const Scenario& sc, const Route& route, const SpeedPlanOptions& opt) {
  const RiderSpec& rs = sc.rider;
  if (!(rs.accel_mps2 > 0.0) || !std::isfinite(rs.accel_mps2)) {
    fail("rider.accel_mps2", "must be > 0");
  }
  if (!(rs.brake_mps2 > 0.0) || !std::isfinite(rs.brake_mps2)) {
    fail("rider.brake_mps2", "must be > 0");
  }
  if (!(rs.max_roll_deg > opt.roll_margin_deg + 1.0) || !(rs.max_roll_deg < 80.0)) {
    fail("rider.max_roll_deg", "must lie between " + std::to_string(opt.roll_margin_deg + 1.0) +
                                   " and 80 deg");
  }
  SpeedPlan p;
  p.route_ = &route;
  p.length_m_ = route.length_m();
  p.grid_m_ = opt.grid_m;
  p.roll_limit_rad_ = (rs.max_roll_deg - opt.roll_margin_deg) * kPi / 180.0;
  const double lat_max = kGravity_mps2 * std::tan(p.roll_limit_rad_);  // eq. 3.3: v^2 kappa

  for (std::size_t i = 0; i < sc.segments.size(); ++i) {
    const SegmentSpec& g = sc.segments[i];
    const std::string key = idx("segments", i, "speed_kmh");
    if (!(g.speed_start_mps > 0.0) || !(g.speed_end_mps > 0.0) ||
        !std::isfinite(g.speed_start_mps) || !std::isfinite(g.speed_end_mps)) {
      fail(key, "speeds must be > 0");
    }
    const double a = (g.speed_end_mps * g.speed_end_mps - g.speed_start_mps * g.speed_start_mps) /
                     (2.0 * g.length_m);
    if (a > rs.accel_mps2 * (1.0 + 1e-9)) {
      fail(key, "the pair demands " + std::to_string(a) + " m/s^2, more than rider.accel_mps2");
    }
    if (-a > rs.brake_mps2 * (1.0 + 1e-9)) {
      fail(key, "the pair demands " + std::to_string(-a) + " m/s^2 of braking, more than "
                "rider.brake_mps2");
    }
    if (std::abs(g.slope) > opt.max_grade) {
      fail(idx("segments", i, "slope_pct"), "steeper than " +
                                                std::to_string(100.0 * opt.max_grade) + " %");
    }
    for (std::size_t j = 0; j < g.curves.size(); ++j) {
      const double v_lim = std::sqrt(lat_max * g.curves[j].radius_m);
      if (v_lim < opt.min_curve_speed_mps) {
        fail("segments[" + std::to_string(i) + "].curves[" + std::to_string(j) + "].radius_m",
             "too tight: its limit " + std::to_string(v_lim * 3.6) + " km/h at " +
                 std::to_string(rs.max_roll_deg - opt.roll_margin_deg) +
                 " deg roll is below the minimum rideable " +
                 std::to_string(opt.min_curve_speed_mps * 3.6) + " km/h");
      }
    }
  }
  for (std::size_t k = 0; k < sc.stops.size(); ++k) {
    const StopSpec& st = sc.stops[k];
    if (!(st.at_m >= 0.0) || st.at_m > p.length_m_) fail(idx("stops", k, "at_m"), "not on the route");
    if (!(st.duration_s >= 0.0)) fail(idx("stops", k, "duration_s"), "must be >= 0");
    p.stops_.push_back(Stop{k, st.at_m, st.duration_s, st.at_m});
  }
  std::stable_sort(p.stops_.begin(), p.stops_.end(),
                   [](const Stop& a, const Stop& b) { return a.s_m < b.s_m; });

  const auto n = static_cast<std::size_t>(std::ceil(p.length_m_ / p.grid_m_ - 1e-9)) + 1;
  std::vector<double>& v = p.v_;
  v.resize(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = route.targetSpeed_mps(p.nodeS_m(k));  // 1.
  for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {                           // 2.
    const ObstacleSpec& o = sc.obstacles[k];
    if (!o.speed_mps) continue;
    if (!(*o.speed_mps > 0.0)) fail(idx("obstacles", k, "speed_kmh"), "must be > 0");
    const double a = o.at_m - opt.obstacle_lead_m;
    const double b = o.at_m + obstacleExtent_m(o) + opt.obstacle_trail_m;
    for (std::size_t q = 0; q < n; ++q) {
      const double s = p.nodeS_m(q);
      if (s >= a && s <= b) v[q] = *o.speed_mps;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {  // 3.
    const double lo = p.nodeS_m(k == 0 ? 0 : k - 1);
    const double hi = p.nodeS_m(std::min(k + 1, n - 1));
    const double kappa = route.maxAbsCurvature_per_m(lo, hi);
    if (kappa > 0.0) v[k] = std::min(v[k], std::sqrt(lat_max / kappa));
  }
  for (const Stop& st : p.stops_) {  // 4.
    const std::size_t c = p.cell(st.s_m);
    v[c] = 0.0;
    if (st.s_m > p.nodeS_m(c)) v[c + 1] = 0.0;
  }
  v.front() = 0.0;
  v.back() = 0.0;
  for (std::size_t k = 1; k < n; ++k) {  // 5. forward: accel
    const double ds = p.nodeS_m(k) - p.nodeS_m(k - 1);
    v[k] = std::min(v[k], std::sqrt(v[k - 1] * v[k - 1] + 2.0 * rs.accel_mps2 * ds));
  }
  for (std::size_t k = n - 1; k-- > 0;) {  // backward: brake
    const double ds = p.nodeS_m(k + 1) - p.nodeS_m(k);
    v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2.0 * rs.brake_mps2 * ds));
  }
  // Where the braking ramp of each stop (and of the end) begins: walk back while the
  // backward pass was active.
  auto rampStart = [&p, &v, &rs](std::size_t k) {
    while (k > 0) {
      const double ds = p.nodeS_m(k) - p.nodeS_m(k - 1);
      const double want = v[k] * v[k] + 2.0 * rs.brake_mps2 * ds;
      if (!(std::abs(v[k - 1] * v[k - 1] - want) <= 1e-9 * want) || v[k - 1] <= v[k]) break;
      --k;
    }
    return p.nodeS_m(k);
  };
  for (Stop& st : p.stops_) st.brake_from_s_m = rampStart(p.cell(st.s_m));
  p.end_brake_from_m_ = rampStart(n - 1);
  return p;
}

double SpeedPlan::nodeS_m(std::size_t k) const {
  return std::min(static_cast<double>(k) * grid_m_, length_m_);
}

std::size_t SpeedPlan::cell(double s_m) const {
  const double x = std::clamp(s_m, 0.0, length_m_) / grid_m_;
  return std::min(static_cast<std::size_t>(x), v_.size() - 2);
}

double SpeedPlan::speed_mps(double s_m) const {
  const std::size_t k = cell(s_m);
  const double a = nodeS_m(k), b = nodeS_m(k + 1);
  const double t = std::clamp((s_m - a) / (b - a), 0.0, 1.0);
  const double v2 = v_[k] * v_[k] + t * (v_[k + 1] * v_[k + 1] - v_[k] * v_[k]);
  return std::sqrt(std::max(0.0, v2));
}

double SpeedPlan::accel_mps2(double s_m) const {
  const std::size_t k = cell(s_m);
  const double ds = nodeS_m(k + 1) - nodeS_m(k);
  return (v_[k + 1] * v_[k + 1] - v_[k] * v_[k]) / (2.0 * ds);
}

double SpeedPlan::curveLimit_mps(double s_m) const {
  const double kappa = std::abs(route_->curvature_per_m(s_m));
  if (kappa <= 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(kGravity_mps2 * std::tan(roll_limit_rad_) / kappa);
}

Rider::Rider(const Scenario& scenario, const Route& route, const SpeedPlan& plan,
             const RiderOptions& options)
    : route_(&route),
      plan_(&plan),
      opt_(options),
      accel_max_(scenario.rider.accel_mps2),
      brake_max_(scenario.rider.brake_mps2),
      rng_(splitmix64(scenario.seed ^ 0x52494445ull)) {}

double Rider::gaussian() {
  // Box-Muller on the top 53 bits of two draws (bit-reproducible, unlike
  // std::normal_distribution whose algorithm the library chooses).
  const double u1 = 1.0 - road::uniform01(rng_());  // (0, 1]
  const double u2 = road::uniform01(rng_());
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

double Rider::accelDemand(double s_m, double v_mps) const {
  double limit = plan_->length_m();
  double ramp = plan_->endBrakeFrom_m();
  const auto& stops = plan_->stops();
  if (next_stop_ < stops.size() && stops[next_stop_].s_m <= limit) {
    limit = stops[next_stop_].s_m;
    ramp = stops[next_stop_].brake_from_s_m;
  }
  const double ahead = s_m + v_mps * opt_.preview_s + opt_.preview_min_m;
  if (ahead >= ramp) {
    // The stop is within the preview: the constant deceleration that ends at it.
    const double d = std::max(limit - s_m, 1e-3);
    return std::clamp(-v_mps * v_mps / (2.0 * d), -brake_max_, accel_max_);
  }
  const double a = plan_->accel_mps2(ahead) + (plan_->speed_mps(ahead) - v_mps) / opt_.tracking_tau_s;
  return std::clamp(a, -brake_max_, accel_max_);
}

RiderCommand Rider::step(double dt_s, double s_m, double v_mps) {
  RiderCommand cmd;
  const auto& stops = plan_->stops();
  auto brakeToStill = [&] { return v_mps > 0.0 ? -std::min(brake_max_, v_mps / dt_s) : 0.0; };

  if (!finished_ && !holding_) {
    while (next_stop_ < stops.size() && s_m > stops[next_stop_].s_m + opt_.stop_capture_m) {
      ++next_stop_;  // passed without stopping (should not happen on a feasible plan)
    }
    if (next_stop_ < stops.size() && s_m >= stops[next_stop_].s_m - opt_.stop_capture_m &&
        v_mps <= opt_.stop_capture_speed_mps) {
      holding_ = true;
      hold_left_s_ = stops[next_stop_].duration_s;
    } else if (s_m >= plan_->length_m() - opt_.stop_capture_m &&
               v_mps <= opt_.stop_capture_speed_mps) {
      finished_ = true;
    }
  }
  if (finished_) {
    cmd.accel_mps2 = brakeToStill();
    cmd.holding = true;
    cmd.finished = true;
  } else if (holding_) {
    cmd.accel_mps2 = brakeToStill();
    cmd.holding = true;
    cmd.stop = stops[next_stop_].index;
    if (v_mps <= 0.0) hold_left_s_ -= dt_s;
    if (hold_left_s_ <= 0.0 && v_mps <= 0.0) {
      holding_ = false;
      ++next_stop_;
    }
  } else {
    cmd.accel_mps2 = accelDemand(s_m, v_mps);
  }

  // Roll: eq. 3.3 with the previewed curvature, rider-induced motion, critically damped lag.
  const double T = opt_.lean_time_constant_s;
  const double kappa = route_->curvature_per_m(s_m + 2.0 * T * v_mps);
  const double a_noise = std::exp(-dt_s / opt_.roll_noise_tau_s);
  const double sigma = opt_.roll_noise_deg * kPi / 180.0;
  noise_rad_ = a_noise * noise_rad_ + sigma * std::sqrt(1.0 - a_noise * a_noise) * gaussian();
  const double target = std::atan(v_mps * v_mps * kappa / kGravity_mps2) +
                        noise_rad_ * std::min(1.0, v_mps / 5.0);
  const int sub = std::max(1, static_cast<int>(std::ceil(dt_s / 1e-3)));
  const double h = dt_s / sub;
  for (int i = 0; i < sub; ++i) {
    phi_rate_ += h * ((target - phi_) / (T * T) - 2.0 * phi_rate_ / T);
    phi_ += h * phi_rate_;
  }
  cmd.roll_rad = phi_;
  cmd.roll_rate_radps = phi_rate_;
  return cmd;
}

}  // namespace ridescope::sim
