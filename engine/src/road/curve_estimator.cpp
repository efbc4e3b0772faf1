#include "ridescope/engine/road/curve_estimator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ridescope::road {
namespace {

constexpr double kG = 9.81;
constexpr double kDeg = std::numbers::pi / 180.0;

// The bin of value x among edges: the last bin is open to the top, values below the first
// edge go into the first.
std::size_t binOf(const std::vector<double>& edges, double x) {
  const auto it = std::upper_bound(edges.begin(), edges.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - edges.begin(), 1)) - 1;
  return std::min(i, edges.size() - 1);
}

}  // namespace

RadiusAngleCounts::RadiusAngleCounts(RadiusAngleEdges e)
    : edges(std::move(e)), counts(edges.radius_m.size(), std::vector<double>(edges.angle_deg.size(), 0.0)) {}

void RadiusAngleCounts::add(double radius_m, double angle_deg) {
  if (counts.empty() || counts.front().empty()) return;
  counts[binOf(edges.radius_m, radius_m)][binOf(edges.angle_deg, angle_deg)] += 1.0;
}

double RadiusAngleCounts::total() const {
  double n = 0.0;
  for (const auto& row : counts)
    for (const double c : row) n += c;
  return n;
}

CurveEstimator::CurveEstimator(const CurveEstimatorTuning& tuning, RadiusAngleEdges edges)
    : tuning_(tuning), counts_(std::move(edges)) {}

std::optional<CurveEvent> CurveEstimator::step(const CurveSample& s) {
  const bool valid = std::isfinite(s.v_mps) && std::isfinite(s.roll_rad) && std::isfinite(s.dt_s);
  const double dt = std::isfinite(s.dt_s) ? std::max(s.dt_s, 0.0) : 0.0;
  const double v = valid ? std::abs(s.v_mps) : 0.0;
  const double roll = valid ? std::abs(s.roll_rad) : 0.0;
  const double dx = v * dt;
  const std::size_t k = k_++;
  t_ += dt;

  std::optional<CurveEvent> ended;
  const bool fast = v >= tuning_.min_speed_mps;
  // A change of side ends the curve as well: an S-bend is two curves, even where the roll
  // passes through the end threshold between two samples.
  const bool other_side = in_curve_ && s.roll_rad * side_ < 0.0;
  if (in_curve_ && (!fast || roll < tuning_.end_roll_deg * kDeg || other_side)) ended = endCurve();
  if (!in_curve_ && fast && roll > tuning_.start_roll_deg * kDeg) {
    in_curve_ = true;
    side_ = s.roll_rad > 0.0 ? 1.0 : -1.0;
    open_ = CurveEvent{};
    open_.first_sample = k;
    open_.t_start_s = t_ - dt;
    open_.x_start_m = x_;
    duration_s_ = sum_v_ = sum_roll_ = c_ = 0.0;
  }

  kappa_ = 0.0;
  double dc = 0.0;
  if (in_curve_) {
    // eq. 3.3, and κ dx = g tan|φ| / v² · v dt (eq. 3.5).
    kappa_ = kG * std::tan(roll) / (v * v);
    dc = kappa_ * dx;
    c_ += dc;
    duration_s_ += dt;
    sum_v_ += v * dt;
    sum_roll_ += s.roll_rad * dt;  // signed: the mean keeps the side of the curve
    open_.last_sample = k;
    open_.t_end_s = t_;
    open_.x_end_m = x_ + dx;
  }
  x_ += dx;
  accumulateSegment(dx, dc);
  return ended;
}

std::optional<CurveEvent> CurveEstimator::endCurve() {
  in_curve_ = false;
  if (duration_s_ <= 0.0) return std::nullopt;
  CurveEvent e = open_;
  e.mean_speed_mps = sum_v_ / duration_s_;
  e.mean_roll_rad = sum_roll_ / duration_s_;
  const double tan_roll = std::tan(std::abs(e.mean_roll_rad));
  if (!(tan_roll > 0.0)) return std::nullopt;
  e.mean_radius_m = e.mean_speed_mps * e.mean_speed_mps / (kG * tan_roll);  // eq. 3.3
  e.mean_angle_rad = e.mean_speed_mps * duration_s_ / e.mean_radius_m;      // eq. 3.4
  e.curviness_rad = c_;                                                       // eq. 3.5
  if (e.mean_angle_rad <= tuning_.min_mean_angle_deg * kDeg) return std::nullopt;
  e.id = static_cast<int>(curves_.size()) + 1;
  curves_.push_back(e);
  counts_.add(e.mean_radius_m, e.mean_angle_rad / kDeg);
  return e;
}

void CurveEstimator::accumulateSegment(double dx, double dc) {
  // A sample that crosses a segment boundary is split in proportion (κ constant over it).
  const double l = tuning_.scoring_length_m;
  double pos = x_ - dx, rest = dx;
  while (l > 0.0 && dx > 0.0 && pos + rest >= seg_start_m_ + l) {
    const double to_end = seg_start_m_ + l - pos;
    segments_.push_back({seg_start_m_, l, seg_c_ + dc * to_end / dx});
    seg_start_m_ += l;
    seg_c_ = 0.0;
    pos += to_end;
    rest -= to_end;
  }
  if (dx > 0.0) seg_c_ += dc * rest / dx;
}

std::optional<CurveEvent> CurveEstimator::finish() {
  if (finished_) return std::nullopt;
  finished_ = true;
  std::optional<CurveEvent> ended;
  if (in_curve_) ended = endCurve();
  if (x_ > seg_start_m_) segments_.push_back({seg_start_m_, x_ - seg_start_m_, seg_c_});
  return ended;
}

CurveAnalysis estimateCurves(const std::vector<double>& t_s, const std::vector<double>& v_mps,
                             const std::vector<double>& roll_rad, const CurveEstimatorTuning& tuning) {
  CurveEstimator estimator(tuning);
  const std::size_t n = std::min({t_s.size(), v_mps.size(), roll_rad.size()});
  for (std::size_t k = 0; k < n; ++k) {
    const double dt = k == 0 ? 0.0 : t_s[k] - t_s[k - 1];
    estimator.step({dt, v_mps[k], roll_rad[k]});
  }
  estimator.finish();
  CurveAnalysis a{estimator.curves(), std::vector<int>(n, 0), estimator.segments(), estimator.counts()};
  for (const CurveEvent& e : a.curves)
    for (std::size_t k = e.first_sample; k <= e.last_sample && k < n; ++k) a.curve_id[k] = e.id;
  return a;
}

}  // namespace ridescope::road
