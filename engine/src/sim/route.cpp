#include "ridescope/engine/sim/route.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace ridescope::sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGridStep_m = 0.5;
constexpr double kSlopeTransitionMax_m = 50.0;

std::string segKey(std::size_t i, const char* field) {
  return "segments[" + std::to_string(i) + "]." + field;
}
std::string curveKey(std::size_t i, std::size_t j, const char* field) {
  return "segments[" + std::to_string(i) + "].curves[" + std::to_string(j) + "]." + field;
}

[[noreturn]] void fail(std::string key, std::string problem) {
  throw ScenarioError(ScenarioFault{std::move(key), std::move(problem)});
}

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGlX = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                        0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGlW = {0.2369268850561891, 0.4786286704993665,
                                        0.5688888888888889, 0.4786286704993665,
                                        0.2369268850561891};

}  // namespace

ScenarioError::ScenarioError(ScenarioFault fault)
    : std::runtime_error(fault.key + ": " + fault.problem), fault_(std::move(fault)) {}

Route Route::build(const Scenario& scenario) {
  Route r;
  if (scenario.segments.empty()) fail("segments", "a route needs at least one segment");

  // Segments and their slope transitions.
  double s = 0.0;
  for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
    const SegmentSpec& seg = scenario.segments[i];
    if (!(seg.length_m > 0.0) || !std::isfinite(seg.length_m)) {
      fail(segKey(i, "length_m"), "must be a positive length");
    }
    if (!std::isfinite(seg.slope)) fail(segKey(i, "slope_pct"), "must be a number");
    r.segments_.push_back(Segment{s, seg.length_m, seg.slope, seg.speed_start_mps,
                                  seg.speed_end_mps, 0.0, 0.0, seg.slope, seg.slope});
    r.segment_start_m_.push_back(s);
    s += seg.length_m;
  }
  r.length_m_ = s;
  for (std::size_t i = 0; i + 1 < r.segments_.size(); ++i) {
    Segment& a = r.segments_[i];
    Segment& b = r.segments_[i + 1];
    const double t = std::min(kSlopeTransitionMax_m, 0.25 * std::min(a.length_m, b.length_m));
    a.t_out_m = t;
    b.t_in_m = t;
    a.grade_after = b.grade;
    b.grade_before = a.grade;
  }

  // Curvature pieces: straights between the curves' clothoid-arc-clothoid triples.
  const double psi_start = kPi / 2.0 - scenario.start.heading_deg * kPi / 180.0;
  double psi = psi_start;
  double cursor = 0.0;
  int next_id = 1;
  auto addPiece = [&](double s0, double s1, double k0, double k1, int id) {
    if (s1 <= s0) return;
    r.pieces_.push_back(Piece{s0, s1, k0, k1, psi, id});
    psi += 0.5 * (k0 + k1) * (s1 - s0);
  };
  for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
    const SegmentSpec& seg = scenario.segments[i];
    const double seg_start = r.segment_start_m_[i];
    double seg_cursor = 0.0;  // end of the previous curve within this segment
    for (std::size_t j = 0; j < seg.curves.size(); ++j) {
      const CurveSpec& c = seg.curves[j];
      if (!(c.radius_m > 0.0) || !std::isfinite(c.radius_m)) {
        fail(curveKey(i, j, "radius_m"), "must be a positive radius");
      }
      if (!(c.angle_deg > 0.0) || !std::isfinite(c.angle_deg)) {
        fail(curveKey(i, j, "angle_deg"), "must be a positive angle");
      }
      if (!(c.clothoid_m >= 0.0) || !std::isfinite(c.clothoid_m)) {
        fail(curveKey(i, j, "clothoid_m"), "must be a length >= 0");
      }
      const double angle = c.angle_deg * kPi / 180.0;
      const double arc_m = c.radius_m * angle - c.clothoid_m;
      if (arc_m < -1e-9) {
        fail(curveKey(i, j, "clothoid_m"),
             "the two clothoids alone turn by clothoid_m / radius_m = " +
                 std::to_string(c.clothoid_m / c.radius_m * 180.0 / kPi) +
                 " deg, more than angle_deg");
      }
      const double total_m = std::max(0.0, arc_m) + 2.0 * c.clothoid_m;
      if (!(c.at_m >= 0.0) || c.at_m < seg_cursor - 1e-9) {
        fail(curveKey(i, j, "at_m"), j == 0 ? "must be >= 0"
                                            : "overlaps the previous curve of the segment");
      }
      if (c.at_m + total_m > seg.length_m + 1e-9) {
        fail(curveKey(i, j, "at_m"), "the curve (" + std::to_string(total_m) +
                                         " m) does not end inside its segment");
      }
      const double k = (c.direction == Turn::Left ? 1.0 : -1.0) / c.radius_m;
      CurveTruth t;
      t.id = next_id++;
      t.segment = i;
      t.index = j;
      t.start_s_m = seg_start + c.at_m;
      t.arc_start_s_m = t.start_s_m + c.clothoid_m;
      t.arc_end_s_m = t.arc_start_s_m + std::max(0.0, arc_m);
      t.end_s_m = t.arc_end_s_m + c.clothoid_m;
      t.radius_m = c.radius_m;
      t.angle_rad = angle;
      t.direction = c.direction;
      t.clothoid_m = c.clothoid_m;
      addPiece(cursor, t.start_s_m, 0.0, 0.0, 0);
      addPiece(t.start_s_m, t.arc_start_s_m, 0.0, k, t.id);
      addPiece(t.arc_start_s_m, t.arc_end_s_m, k, k, t.id);
      addPiece(t.arc_end_s_m, t.end_s_m, k, 0.0, t.id);
      cursor = t.end_s_m;
      seg_cursor = c.at_m + total_m;
      r.curves_.push_back(t);
    }
  }
  addPiece(cursor, r.length_m_, 0.0, 0.0, 0);
  if (r.pieces_.empty()) r.pieces_.push_back(Piece{0.0, r.length_m_, 0.0, 0.0, psi_start, 0});

  r.integrate(scenario.start.alt_m);
  return r;
}

void Route::integrate(double alt0_m) {
  // Nodes: the uniform grid plus every knot of kappa and of the slope transitions.
  std::vector<double> knots;
  const auto n_uniform = static_cast<std::size_t>(std::ceil(length_m_ / kGridStep_m));
  for (std::size_t k = 0; k < n_uniform; ++k) knots.push_back(static_cast<double>(k) * kGridStep_m);
  knots.push_back(length_m_);
  for (const Piece& p : pieces_) knots.push_back(p.s0);
  for (const Segment& g : segments_) {
    knots.push_back(g.start_m);
    knots.push_back(g.start_m + 0.5 * g.t_in_m);
    knots.push_back(g.start_m + g.length_m - 0.5 * g.t_out_m);
  }
  std::sort(knots.begin(), knots.end());
  node_s_.clear();
  for (double k : knots) {
    if (k < 0.0 || k > length_m_) continue;
    if (!node_s_.empty() && k - node_s_.back() < 1e-6) continue;
    node_s_.push_back(k);
  }
  if (node_s_.back() < length_m_) node_s_.back() = length_m_;

  const std::size_t n = node_s_.size();
  node_x_.assign(n, 0.0);
  node_y_.assign(n, 0.0);
  node_z_.assign(n, alt0_m);
  node_dx_.resize(n);
  node_dy_.resize(n);
  node_dz_.resize(n);
  auto tangent = [this](double s, double& dx, double& dy, double& dz) {
    const double a = std::atan(grade(s));
    const double psi = heading_rad(s);
    dx = std::cos(a) * std::cos(psi);
    dy = std::cos(a) * std::sin(psi);
    dz = std::sin(a);
  };
  for (std::size_t k = 0; k < n; ++k) tangent(node_s_[k], node_dx_[k], node_dy_[k], node_dz_[k]);
  for (std::size_t k = 1; k < n; ++k) {
    const double a = node_s_[k - 1];
    const double b = node_s_[k];
    const double half = 0.5 * (b - a);
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (std::size_t q = 0; q < kGlX.size(); ++q) {
      double dx, dy, dz;
      tangent(a + half * (1.0 + kGlX[q]), dx, dy, dz);
      sx += kGlW[q] * dx;
      sy += kGlW[q] * dy;
      sz += kGlW[q] * dz;
    }
    node_x_[k] = node_x_[k - 1] + half * sx;
    node_y_[k] = node_y_[k - 1] + half * sy;
    node_z_[k] = node_z_[k - 1] + half * sz;
  }
}

const Route::Piece& Route::pieceAt(double s_m) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s_m,
                             [](double s, const Piece& p) { return s < p.s0; });
  if (it != pieces_.begin()) --it;
  return *it;
}

double Route::curvature_per_m(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Piece& p = pieceAt(s);
  return p.k0 + (p.k1 - p.k0) * (s - p.s0) / (p.s1 - p.s0);
}

double Route::heading_rad(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Piece& p = pieceAt(s);
  const double d = std::min(s - p.s0, p.s1 - p.s0);
  // psi = psi0 + k0 d + (k1 - k0) d^2 / (2 L): the exact integral of the linear kappa.
  return p.psi0 + p.k0 * d + 0.5 * (p.k1 - p.k0) * d * d / (p.s1 - p.s0);
}

int Route::curveId(double s_m) const {
  return pieceAt(std::clamp(s_m, 0.0, length_m_)).curve_id;
}

double Route::maxAbsCurvature_per_m(double a_m, double b_m) const {
  const double a = std::clamp(std::min(a_m, b_m), 0.0, length_m_);
  const double b = std::clamp(std::max(a_m, b_m), 0.0, length_m_);
  double m = std::max(std::abs(curvature_per_m(a)), std::abs(curvature_per_m(b)));
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), a,
                             [](double s, const Piece& p) { return s < p.s0; });
  for (; it != pieces_.end() && it->s0 < b; ++it) {
    m = std::max({m, std::abs(it->k0), std::abs(it->k1)});
  }
  // A piece ending inside (a, b) ends at its k1, which is the next piece's k0 (continuous
  // kappa) or, without clothoids, a jump whose both sides are covered above.
  if (it != pieces_.begin()) {
    const Piece& last = *std::prev(it);
    if (last.s1 < b) m = std::max(m, std::abs(last.k1));
  }
  return m;
}

std::size_t Route::segmentIndex(double s_m) const {
  auto it = std::upper_bound(segment_start_m_.begin(), segment_start_m_.end(), s_m);
  if (it == segment_start_m_.begin()) return 0;
  return static_cast<std::size_t>(it - segment_start_m_.begin()) - 1;
}

double Route::segmentEnd_m(std::size_t i) const {
  const Segment& g = segments_.at(i);
  return g.start_m + g.length_m;
}

double Route::grade(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Segment& g = segments_[segmentIndex(s)];
  auto blend = [](double ga, double gb, double u) {
    return ga + (gb - ga) * 0.5 * (1.0 - std::cos(kPi * u));
  };
  const double from_start = s - g.start_m;
  if (g.t_in_m > 0.0 && from_start < 0.5 * g.t_in_m) {
    return blend(g.grade_before, g.grade, (from_start + 0.5 * g.t_in_m) / g.t_in_m);
  }
  const double to_end = g.start_m + g.length_m - s;
  if (g.t_out_m > 0.0 && to_end < 0.5 * g.t_out_m) {
    return blend(g.grade, g.grade_after, (0.5 * g.t_out_m - to_end) / g.t_out_m);
  }
  return g.grade;
}

double Route::slope_rad(double s_m) const { return std::atan(grade(s_m)); }

double Route::targetSpeed_mps(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Segment& g = segments_[segmentIndex(s)];
  const double u = std::clamp((s - g.start_m) / g.length_m, 0.0, 1.0);
  const double v2 = g.v0_mps * g.v0_mps + (g.v1_mps * g.v1_mps - g.v0_mps * g.v0_mps) * u;
  return std::sqrt(std::max(0.0, v2));
}

RoutePoint Route::at(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  RoutePoint p;
  auto it = std::upper_bound(node_s_.begin(), node_s_.end(), s);
  std::size_t k = static_cast<std::size_t>(it - node_s_.begin());
  k = std::clamp<std::size_t>(k, 1, node_s_.size() - 1);
  const double a = node_s_[k - 1];
  const double h = node_s_[k] - a;
  const double t = (s - a) / h;
  // Cubic Hermite basis.
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  auto herm = [&](const std::vector<double>& v, const std::vector<double>& d) {
    return h00 * v[k - 1] + h10 * h * d[k - 1] + h01 * v[k] + h11 * h * d[k];
  };
  p.x_m = herm(node_x_, node_dx_);
  p.y_m = herm(node_y_, node_dy_);
  p.altitude_m = herm(node_z_, node_dz_);
  const Piece& pc = pieceAt(s);
  const double d = s - pc.s0;
  const double len = pc.s1 - pc.s0;
  p.curvature_per_m = pc.k0 + (pc.k1 - pc.k0) * d / len;
  p.heading_rad = pc.psi0 + pc.k0 * d + 0.5 * (pc.k1 - pc.k0) * d * d / len;
  p.curve_id = pc.curve_id;
  p.slope_rad = slope_rad(s);
  return p;
}

}  // namespace ridescope::sim
