#include "ridescope/engine/sim/route.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ridescope::sim {
namespace {

constexpr double kPi = std::numbers::pi;

SegmentSpec straight(double length_m, double slope = 0.0, double v_mps = 15.0) {
  SegmentSpec s;
  s.length_m = length_m;
  s.slope = slope;
  s.speed_start_mps = s.speed_end_mps = v_mps;
  return s;
}

Scenario oneSegment(SegmentSpec seg, double heading_deg = 90.0) {
  Scenario sc;
  sc.start.heading_deg = heading_deg;
  sc.start.alt_m = 500.0;
  sc.segments.push_back(std::move(seg));
  return sc;
}

CurveSpec curve(double at, double r, double angle_deg, Turn dir, double clothoid = 0.0) {
  CurveSpec c;
  c.at_m = at;
  c.radius_m = r;
  c.angle_deg = angle_deg;
  c.direction = dir;
  c.clothoid_m = clothoid;
  return c;
}

TEST(Route, StraightEastEndsThousandMetresEast) {
  const Route r = Route::build(oneSegment(straight(1000.0), 90.0));
  EXPECT_DOUBLE_EQ(r.length_m(), 1000.0);
  const RoutePoint end = r.at(1000.0);
  EXPECT_NEAR(end.x_m, 1000.0, 1e-9);
  EXPECT_NEAR(end.y_m, 0.0, 1e-9);
  EXPECT_NEAR(end.heading_rad, 0.0, 1e-12);
  EXPECT_EQ(end.curve_id, 0);
  EXPECT_NEAR(r.at(123.4).x_m, 123.4, 1e-9);
}

TEST(Route, StraightNorthAndSouthWest) {
  const RoutePoint n = Route::build(oneSegment(straight(1000.0), 0.0)).at(1000.0);
  EXPECT_NEAR(n.x_m, 0.0, 1e-9);
  EXPECT_NEAR(n.y_m, 1000.0, 1e-9);
  const RoutePoint sw = Route::build(oneSegment(straight(1000.0), 225.0)).at(1000.0);
  EXPECT_NEAR(sw.x_m, -1000.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(sw.y_m, -1000.0 / std::sqrt(2.0), 1e-9);
}

TEST(Route, CircularQuarterTurnEndsAtRR) {
  const double R = 100.0;
  SegmentSpec seg = straight(400.0);
  seg.curves.push_back(curve(50.0, R, 90.0, Turn::Left));
  const Route r = Route::build(oneSegment(seg, 90.0));  // east: curve frame = world frame
  ASSERT_EQ(r.curves().size(), 1u);
  const CurveTruth& c = r.curves()[0];
  EXPECT_NEAR(c.end_s_m - c.start_s_m, R * kPi / 2.0, 1e-9);
  const RoutePoint a = r.at(c.start_s_m);
  const RoutePoint b = r.at(c.end_s_m);
  EXPECT_NEAR(b.heading_rad - a.heading_rad, kPi / 2.0, 1e-12);
  EXPECT_NEAR(b.x_m - a.x_m, R, 1e-6);
  EXPECT_NEAR(b.y_m - a.y_m, R, 1e-6);
  EXPECT_NEAR(r.at(c.start_s_m + 1.0).curvature_per_m, 1.0 / R, 1e-12);
  // Halfway round the arc: R (sin 45, 1 - cos 45).
  const RoutePoint m = r.at(0.5 * (c.start_s_m + c.end_s_m) + 0.123);
  const double th = 0.123 / R + kPi / 4.0;
  EXPECT_NEAR(m.x_m - a.x_m, R * std::sin(th), 1e-6);
  EXPECT_NEAR(m.y_m - a.y_m, R * (1.0 - std::cos(th)), 1e-6);
}

TEST(Route, RightCurveTurnsClockwise) {
  const double R = 60.0;
  SegmentSpec seg = straight(300.0);
  seg.curves.push_back(curve(10.0, R, 90.0, Turn::Right));
  const Route r = Route::build(oneSegment(seg, 0.0));  // north, turning east
  const CurveTruth& c = r.curves()[0];
  const RoutePoint a = r.at(c.start_s_m), b = r.at(c.end_s_m);
  EXPECT_NEAR(b.heading_rad - a.heading_rad, -kPi / 2.0, 1e-12);
  EXPECT_NEAR(b.x_m - a.x_m, R, 1e-6);
  EXPECT_NEAR(b.y_m - a.y_m, R, 1e-6);
  EXPECT_LT(r.at(c.start_s_m + 1.0).curvature_per_m, 0.0);
}

TEST(Route, ClothoidCurveTurnsByItsAngleWithLinearCurvature) {
  const double R = 40.0, L = 20.0;
  SegmentSpec seg = straight(800.0);
  seg.curves.push_back(curve(100.0, R, 120.0, Turn::Left, L));
  const Route r = Route::build(oneSegment(seg));
  const CurveTruth& c = r.curves()[0];
  EXPECT_NEAR(c.arc_start_s_m - c.start_s_m, L, 1e-12);
  EXPECT_NEAR(c.end_s_m - c.start_s_m, R * 120.0 * kPi / 180.0 + L, 1e-9);
  EXPECT_NEAR(r.heading_rad(c.end_s_m) - r.heading_rad(c.start_s_m), 120.0 * kPi / 180.0,
              1e-12);
  EXPECT_NEAR(r.heading_rad(700.0) - r.heading_rad(10.0), 120.0 * kPi / 180.0, 1e-12);
  // Entry clothoid: kappa linear from 0 to 1/R, mid value 1/(2R); exit the same backwards.
  EXPECT_NEAR(r.curvature_per_m(c.start_s_m + 0.5 * L), 1.0 / (2.0 * R), 1e-12);
  EXPECT_NEAR(r.curvature_per_m(c.start_s_m + 0.25 * L), 1.0 / (4.0 * R), 1e-12);
  EXPECT_NEAR(r.curvature_per_m(c.end_s_m - 0.5 * L), 1.0 / (2.0 * R), 1e-12);
  EXPECT_NEAR(r.curvature_per_m(c.arc_start_s_m + 1.0), 1.0 / R, 1e-12);
  // Heading in the clothoid: psi0 + s^2 / (2 R L).
  EXPECT_NEAR(r.heading_rad(c.start_s_m + 10.0) - r.heading_rad(c.start_s_m),
              100.0 / (2.0 * R * L), 1e-12);
  // Position after the entry clothoid: Fresnel series x = L - L^3/(40 R^2 L^2) ...,
  // y = L^2 / (6 R) - L^4/(336 R^3) ... (clothoid with A^2 = R L).
  const RoutePoint a = r.at(c.start_s_m), b = r.at(c.arc_start_s_m);
  const double A2 = R * L;
  const double xs = L - std::pow(L, 5) / (40.0 * A2 * A2) +
                    std::pow(L, 9) / (3456.0 * std::pow(A2, 4)) -
                    std::pow(L, 13) / (599040.0 * std::pow(A2, 6));
  const double ys = std::pow(L, 3) / (6.0 * A2) - std::pow(L, 7) / (336.0 * std::pow(A2, 3)) +
                    std::pow(L, 11) / (42240.0 * std::pow(A2, 5));
  EXPECT_NEAR(b.x_m - a.x_m, xs, 1e-6);
  EXPECT_NEAR(b.y_m - a.y_m, ys, 1e-6);
}

TEST(Route, CurveIdsAcrossCurves) {
  SegmentSpec s1 = straight(500.0);
  s1.curves.push_back(curve(100.0, 50.0, 90.0, Turn::Left, 10.0));
  SegmentSpec s2 = straight(500.0);
  s2.curves.push_back(curve(100.0, 80.0, 60.0, Turn::Right, 10.0));
  Scenario sc = oneSegment(s1);
  sc.segments.push_back(s2);
  const Route r = Route::build(sc);
  ASSERT_EQ(r.curves().size(), 2u);
  const CurveTruth& c1 = r.curves()[0];
  const CurveTruth& c2 = r.curves()[1];
  EXPECT_EQ(c1.id, 1);
  EXPECT_EQ(c2.id, 2);
  EXPECT_EQ(c2.segment, 1u);
  EXPECT_EQ(r.curveId(c1.start_s_m - 0.01), 0);
  EXPECT_EQ(r.curveId(c1.start_s_m + 0.01), 1);
  EXPECT_EQ(r.at(0.5 * (c1.start_s_m + c1.end_s_m)).curve_id, 1);
  EXPECT_EQ(r.curveId(c1.end_s_m - 0.01), 1);
  EXPECT_EQ(r.curveId(c1.end_s_m + 0.01), 0);
  EXPECT_EQ(r.curveId(c2.start_s_m + 1.0), 2);
  EXPECT_EQ(r.curveId(999.0), 0);
  EXPECT_DOUBLE_EQ(c2.start_s_m, 600.0);
  EXPECT_EQ(r.segmentIndex(499.9), 0u);
  EXPECT_EQ(r.segmentIndex(500.1), 1u);
}

TEST(Route, CurvinessIsTheIntegralOfCurvature) {  // eq. 3.5
  SegmentSpec seg = straight(600.0);
  seg.curves.push_back(curve(50.0, 30.0, 150.0, Turn::Left, 15.0));
  const Route r = Route::build(oneSegment(seg));
  double c = 0.0;
  const double ds = 0.01;
  for (double s = 0.5 * ds; s < r.length_m(); s += ds) c += r.curvature_per_m(s) * ds;
  EXPECT_NEAR(c, r.curves()[0].angle_rad, 1e-6);
}

TEST(Route, SlopeTransitionsAreContinuousAndAltitudeFollowsSine) {
  Scenario sc = oneSegment(straight(1000.0, 0.0));
  sc.segments.push_back(straight(1000.0, 0.08));
  sc.segments.push_back(straight(1000.0, 0.0));
  const Route r = Route::build(sc);
  // Transition length min(50 m, 250 m) = 50 m centred on the boundaries.
  EXPECT_DOUBLE_EQ(r.grade(974.9), 0.0);
  EXPECT_NEAR(r.grade(1000.0), 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(r.grade(1025.1), 0.08);
  EXPECT_NEAR(r.slope_rad(1500.0), std::atan(0.08), 1e-15);
  double max_jump = 0.0;
  for (double s = 900.0; s < 2100.0; s += 0.01) {
    max_jump = std::max(max_jump, std::abs(r.slope_rad(s + 0.01) - r.slope_rad(s)));
  }
  EXPECT_LT(max_jump, 0.08 * kPi / 50.0 * 0.01);  // bounded by the raised cosine's slope
  // The transitions are symmetric, so the rise of the 8 % segment is its full length's
  // (up to the curvature of sin(atan(g)) over the 50 m blends).
  const double rise = r.at(2500.0).altitude_m - r.at(500.0).altitude_m;
  EXPECT_NEAR(rise, 1000.0 * std::sin(std::atan(0.08)), 1e-2);
  // Away from the transitions, the rise is exact.
  EXPECT_NEAR(r.at(1900.0).altitude_m - r.at(1100.0).altitude_m,
              800.0 * std::sin(std::atan(0.08)), 1e-9);
  EXPECT_NEAR(r.at(0.0).altitude_m, 500.0, 1e-12);
  // The horizontal run on the slope is cos(alpha) per metre of road.
  EXPECT_NEAR(r.at(1900.0).x_m - r.at(1100.0).x_m, 800.0 * std::cos(std::atan(0.08)), 1e-9);
}

TEST(Route, TargetSpeedPairIsConstantAcceleration) {
  SegmentSpec seg = straight(800.0);
  seg.speed_start_mps = 40.0 / 3.6;
  seg.speed_end_mps = 80.0 / 3.6;
  const Route r = Route::build(oneSegment(seg));
  const double v0 = 40.0 / 3.6, v1 = 80.0 / 3.6;
  EXPECT_NEAR(r.targetSpeed_mps(0.0), v0, 1e-12);
  EXPECT_NEAR(r.targetSpeed_mps(800.0), v1, 1e-12);
  EXPECT_NEAR(r.targetSpeed_mps(400.0), std::sqrt(0.5 * (v0 * v0 + v1 * v1)), 1e-12);
}

TEST(Route, PositionIsContinuousAndTangentMatchesHeading) {
  SegmentSpec seg = straight(700.0, 0.05);
  seg.curves.push_back(curve(30.0, 25.0, 200.0, Turn::Right, 12.0));
  seg.curves.push_back(curve(400.0, 70.0, 45.0, Turn::Left, 0.0));
  const Route r = Route::build(oneSegment(seg, 33.0));
  for (double s = 0.0; s < 699.0; s += 0.37) {
    const RoutePoint a = r.at(s), b = r.at(s + 0.01);
    const double ca = std::cos(a.slope_rad);
    EXPECT_NEAR((b.x_m - a.x_m) / 0.01, ca * std::cos(a.heading_rad), 2e-3) << s;
    EXPECT_NEAR((b.y_m - a.y_m) / 0.01, ca * std::sin(a.heading_rad), 2e-3) << s;
  }
}

TEST(Route, RefusesImpossibleGeometry) {
  auto faultKey = [](const Scenario& sc) -> std::string {
    try {
      (void)Route::build(sc);
    } catch (const ScenarioError& e) {
      return e.fault().key;
    }
    return "";
  };
  EXPECT_EQ(faultKey(Scenario{}), "segments");
  SegmentSpec bad = straight(0.0);
  EXPECT_EQ(faultKey(oneSegment(bad)), "segments[0].length_m");
  SegmentSpec s = straight(100.0);
  s.curves.push_back(curve(10.0, -5.0, 90.0, Turn::Left));
  EXPECT_EQ(faultKey(oneSegment(s)), "segments[0].curves[0].radius_m");
  s.curves[0] = curve(10.0, 20.0, 10.0, Turn::Left, 10.0);  // clothoids turn 28.6 deg
  EXPECT_EQ(faultKey(oneSegment(s)), "segments[0].curves[0].clothoid_m");
  s.curves[0] = curve(10.0, 100.0, 90.0, Turn::Left);  // 157 m does not fit
  EXPECT_EQ(faultKey(oneSegment(s)), "segments[0].curves[0].at_m");
  s.curves[0] = curve(10.0, 10.0, 90.0, Turn::Left);
  s.curves.push_back(curve(20.0, 10.0, 90.0, Turn::Left));  // overlaps
  EXPECT_EQ(faultKey(oneSegment(s)), "segments[0].curves[1].at_m");
}

}  // namespace
}  // namespace ridescope::sim
