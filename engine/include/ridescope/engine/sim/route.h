#pragma once
// The route of a virtual test ride (scenario.md) as a curve in space, parameterised by the
// distance s travelled along the road surface, s in [0, length_m()].
//
// Frames. Positions live in a local east-north-up frame at the route's start: x_m east,
// y_m north, altitude_m up (absolute, from GeoStart::alt_m). heading_rad is the direction
// of travel in that frame, counter-clockwise from east (x' = cos, y' = sin); the scenario's
// compass heading (clockwise from north) converts as heading_rad = pi/2 - heading_deg.
//
// Curvature. A curve of the scenario is an entry clothoid (kappa linear from 0 to +-1/R
// over clothoid_m), a circular arc and an exit clothoid (kappa back to 0), after the
// curve definition of section 3.3 of the thesis (Figure 3.1b). Left curves have positive
// curvature. Each clothoid turns the heading by clothoid_m / (2 R), so the arc is
// R * angle - clothoid_m long and the whole curve R * angle + clothoid_m; its curviness
// c = integral of kappa over the curve (eq. 3.5) equals the curve angle. The heading is
// the exact integral of the piecewise linear curvature.
//
// Slope. Each segment has a grade g (rise per run, SegmentSpec::slope). At every segment
// boundary the grade is blended with a raised cosine over a transition of length
// T = min(50 m, a quarter of the shorter of the two segments), centred on the boundary:
//   g(s) = g_a + (g_b - g_a) (1 - cos(pi u)) / 2,  u = (s - (B - T/2)) / T.
// The slope angle is alpha = atan(g) (true_slope). As s is the distance along the road,
//   dz/ds = sin(alpha),  dx/ds = cos(alpha) cos(psi),  dy/ds = cos(alpha) sin(psi),
// which is the elevation gain of eq. 3.9: a segment of 1000 m at 8 % rises by
// 1000 sin(atan(0.08)) = 79.75 m (away from the transitions).
//
// Accuracy. x, y and z are integrated once with 5-point Gauss-Legendre quadrature on a
// grid of 0.5 m whose nodes also include every knot of the curvature and of the slope
// transitions, so the integrand is smooth inside each cell; between nodes they are
// interpolated by cubic Hermite polynomials with the exact tangents. at() costs three
// binary searches (O(log n)).

#include "ridescope/engine/sim/scenario.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope::sim {

// A scenario the simulator refuses, with the key at fault (scenario.md).
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(ScenarioFault fault);
  const ScenarioFault& fault() const { return fault_; }

 private:
  ScenarioFault fault_;
};

struct RoutePoint {
  double x_m = 0.0;              // east of the start
  double y_m = 0.0;              // north of the start
  double heading_rad = 0.0;      // counter-clockwise from east
  double curvature_per_m = 0.0;  // left positive
  double slope_rad = 0.0;        // alpha = atan(grade), uphill positive
  double altitude_m = 0.0;       // absolute
  int curve_id = 0;              // 0 on straights, n >= 1 inside curve n (true_curve_id)
};

// The truth of one curve, for validating the curve estimator of section 3.3.
struct CurveTruth {
  int id = 0;                   // 1, 2, ... in route order
  std::size_t segment = 0;      // index into Scenario::segments
  std::size_t index = 0;        // index into that segment's curves
  double start_s_m = 0.0;       // start of the entry clothoid
  double arc_start_s_m = 0.0;   // start of the circular arc
  double arc_end_s_m = 0.0;     // end of the circular arc
  double end_s_m = 0.0;         // end of the exit clothoid
  double radius_m = 0.0;        // of the arc
  double angle_rad = 0.0;       // heading change, clothoids included (= curviness, eq. 3.5)
  Turn direction = Turn::Left;
  double clothoid_m = 0.0;
};

class Route {
 public:
  // Throws ScenarioError for a route that cannot be built: no segments, a segment length
  // <= 0, a non-positive radius or angle, clothoids that turn more than the curve angle, a
  // curve that leaves its segment or overlaps the previous one.
  static Route build(const Scenario& scenario);

  double length_m() const { return length_m_; }
  // The route at s (clamped to [0, length]).
  RoutePoint at(double s_m) const;

  double curvature_per_m(double s_m) const;
  double heading_rad(double s_m) const;
  double slope_rad(double s_m) const;
  double grade(double s_m) const;  // tan(slope)
  int curveId(double s_m) const;
  // Largest |kappa| on [a, b] (exact: kappa is piecewise linear).
  double maxAbsCurvature_per_m(double a_m, double b_m) const;

  const std::vector<CurveTruth>& curves() const { return curves_; }

  std::size_t segmentCount() const { return segment_start_m_.size(); }
  std::size_t segmentIndex(double s_m) const;
  double segmentStart_m(std::size_t i) const { return segment_start_m_.at(i); }
  double segmentEnd_m(std::size_t i) const;
  // The segment's speed target at s: constant, or for a pair the constant acceleration
  // from the first to the second value, v^2 linear in s over the segment.
  double targetSpeed_mps(double s_m) const;

 private:
  // kappa(s) = k0 + (k1 - k0) (s - s0) / (s1 - s0) on [s0, s1].
  struct Piece {
    double s0, s1, k0, k1, psi0;
    int curve_id;
  };
  struct Segment {
    double start_m, length_m, grade, v0_mps, v1_mps;
    double t_in_m, t_out_m;  // slope transition lengths at the start and at the end
    double grade_before, grade_after;
  };

  const Piece& pieceAt(double s_m) const;
  void integrate(double alt0_m);

  double length_m_ = 0.0;
  std::vector<Piece> pieces_;
  std::vector<Segment> segments_;
  std::vector<double> segment_start_m_;
  std::vector<CurveTruth> curves_;
  // Integration grid: s, position and tangent (dx/ds, dy/ds, dz/ds) at each node.
  std::vector<double> node_s_, node_x_, node_y_, node_z_, node_dx_, node_dy_, node_dz_;
};

}  // namespace ridescope::sim
