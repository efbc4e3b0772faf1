// The road curve estimator of section 3.3 against closed-form steady cornering: a
// lumped-mass motorcycle at speed v banked by φ = atan(v² / (g R)) rides a circle of radius
// R (eq. 3.1–3.3), and over the time γ R / v it turns by γ (eq. 3.4, 3.5).

#include "ridescope/engine/road/curve_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ridescope::road {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.01;
constexpr double kPi = std::numbers::pi;

double deg(double d) { return d * kPi / 180.0; }

// A synthetic ride: pieces of constant speed and roll, sampled at 100 Hz.
struct Synthetic {
  std::vector<double> t, v, roll;
  void add(double duration_s, double v_mps, double roll_rad) {
    const auto n = static_cast<std::size_t>(std::lround(duration_s / kDt));
    for (std::size_t i = 0; i < n; ++i) {
      t.push_back(t.empty() ? 0.0 : t.back() + kDt);
      v.push_back(v_mps);
      roll.push_back(roll_rad);
    }
  }
  void straight(double duration_s, double v_mps) { add(duration_s, v_mps, 0.0); }
  // A circular arc of radius R and angle γ at speed v, banked to the side `sign`.
  void arc(double radius_m, double angle_rad, double v_mps, double sign = 1.0) {
    add(angle_rad * radius_m / v_mps, v_mps, sign * std::atan(v_mps * v_mps / (kG * radius_m)));
  }
};

TEST(CurveEstimator, SteadyCorneringGivesTheRadiusAngleAndCurvinessOfTheCircle) {
  Synthetic ride;
  ride.straight(5.0, 15.0);
  ride.arc(50.0, deg(120.0), 15.0);
  ride.straight(5.0, 15.0);
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.curves.size(), 1u);
  const CurveEvent& c = a.curves.front();
  EXPECT_NEAR(c.mean_radius_m, 50.0, 1e-9);
  EXPECT_NEAR(c.mean_speed_mps, 15.0, 1e-12);
  // The arc lasts 6.98 s, so the 10 ms sampling bounds the angle's error by 0.15 %.
  EXPECT_NEAR(c.mean_angle_rad, deg(120.0), deg(120.0) * 0.0015);
  EXPECT_NEAR(c.curviness_rad, deg(120.0), deg(120.0) * 0.0015);  // c = γ on a circle (eq. 3.6)
  // Δt = t1 − t0 from the last straight sample to the last banked one; the synthetic arc
  // itself is rounded to whole samples.
  EXPECT_NEAR(c.t_start_s, 5.0, 0.011);
  EXPECT_NEAR(c.t_end_s, 5.0 + deg(120.0) * 50.0 / 15.0, 0.021);
  EXPECT_NEAR(c.x_end_m - c.x_start_m, deg(120.0) * 50.0, 0.2);
  EXPECT_EQ(c.id, 1);
  EXPECT_GT(c.mean_roll_rad, 0.0);
  // curve_id marks the curve's samples and nothing else.
  for (std::size_t k = 0; k < ride.t.size(); ++k)
    EXPECT_EQ(a.curve_id[k], std::abs(ride.roll[k]) > 0.0 ? 1 : 0) << "sample " << k;
}

TEST(CurveEstimator, CurvesOfSixtyDegreesOrLessAreDropped) {
  Synthetic ride;
  ride.straight(2.0, 20.0);
  ride.arc(200.0, deg(45.0), 20.0);   // an overtaking manoeuvre's bend
  ride.straight(2.0, 20.0);
  ride.arc(200.0, deg(58.0), 20.0, -1.0);
  ride.straight(2.0, 20.0);
  ride.arc(200.0, deg(75.0), 20.0, -1.0);
  ride.straight(2.0, 20.0);
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.curves.size(), 1u);
  EXPECT_NEAR(a.curves[0].mean_angle_rad, deg(75.0), deg(75.0) * 0.005);
  EXPECT_LT(a.curves[0].mean_roll_rad, 0.0);  // banked to the other side
}

TEST(CurveEstimator, BankingBelowTheSpeedThresholdIsNoCurve) {
  Synthetic ride;
  ride.add(20.0, 2.0, deg(20.0));  // leaning the parked or walked motorcycle
  ride.straight(1.0, 10.0);
  EXPECT_TRUE(estimateCurves(ride.t, ride.v, ride.roll).curves.empty());
}

TEST(CurveEstimator, AnSBendIsTwoCurves) {
  Synthetic ride;
  ride.straight(2.0, 12.0);
  ride.arc(40.0, deg(90.0), 12.0, 1.0);
  ride.arc(60.0, deg(100.0), 12.0, -1.0);  // the roll changes side from one sample to the next
  ride.straight(2.0, 12.0);
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.curves.size(), 2u);
  EXPECT_NEAR(a.curves[0].mean_radius_m, 40.0, 1e-9);
  EXPECT_NEAR(a.curves[1].mean_radius_m, 60.0, 1e-9);
  EXPECT_EQ(a.curves[1].id, 2);
}

TEST(CurveEstimator, RoadCurvinessIsTheCurvatureIntegratedOverEachKilometre) {
  // 20 m/s: the first kilometre holds curves of 90° and 180°, the second none, and the third
  // is left unfinished at 500 m with one curve of 120°.
  Synthetic ride;
  const double v = 20.0;
  auto straight_m = [&](double m) { ride.straight(m / v, v); };
  straight_m(100.0);
  ride.arc(100.0, deg(90.0), v);
  straight_m(100.0);
  ride.arc(100.0, deg(180.0), v, -1.0);
  const double used = 200.0 + 100.0 * deg(270.0);
  straight_m(1000.0 - used + 1000.0 + 100.0);
  ride.arc(100.0, deg(120.0), v);
  straight_m(500.0 - 100.0 - 100.0 * deg(120.0));
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(a.segments[0].start_m, 0.0);
  EXPECT_DOUBLE_EQ(a.segments[1].start_m, 1000.0);
  EXPECT_NEAR(a.segments[0].curviness_rad, deg(270.0), deg(270.0) * 0.002);
  EXPECT_NEAR(a.segments[1].curviness_rad, 0.0, 1e-12);
  EXPECT_NEAR(a.segments[2].curviness_rad, deg(120.0), deg(120.0) * 0.002);
  EXPECT_NEAR(a.segments[2].length_m, 500.0, 0.5);
  double total = 0.0;
  for (const CurveEvent& c : a.curves) total += c.curviness_rad;
  EXPECT_NEAR(a.segments[0].curviness_rad + a.segments[2].curviness_rad, total, 1e-9);
}

TEST(CurveEstimator, ACurveAcrossAKilometreBoundaryIsSplitByDistance) {
  Synthetic ride;
  const double v = 25.0;
  ride.straight(900.0 / v, v);
  ride.arc(100.0, deg(114.59155902616465), v);  // 200 m of arc: 100 m in each kilometre
  ride.straight(100.0 / v, v);
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.segments.size(), 2u);
  EXPECT_NEAR(a.segments[0].curviness_rad, 1.0, 0.003);  // κ = 1/100 m over 100 m
  EXPECT_NEAR(a.segments[1].curviness_rad, 1.0, 0.003);
}

TEST(CurveEstimator, RadiusAngleCountsUseTheFixedEdges) {
  Synthetic ride;
  ride.straight(2.0, 15.0);
  ride.arc(30.0, deg(100.0), 15.0);    // radius bin [25, 50), angle bin [90, 120)
  ride.straight(2.0, 15.0);
  ride.arc(40.0, deg(200.0), 15.0);    // [25, 50), [180, 240)
  ride.straight(2.0, 15.0);
  ride.arc(1200.0, deg(70.0), 40.0);   // beyond the last radius edge: the open last bin
  ride.straight(2.0, 15.0);
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.curves.size(), 3u);
  const RadiusAngleCounts& n = a.counts;
  ASSERT_EQ(n.counts.size(), n.edges.radius_m.size());
  EXPECT_DOUBLE_EQ(n.total(), 3.0);
  EXPECT_DOUBLE_EQ(n.counts[1][1], 1.0);
  EXPECT_DOUBLE_EQ(n.counts[1][4], 1.0);
  EXPECT_DOUBLE_EQ(n.counts.back()[0], 1.0);
}

TEST(CurveEstimator, OnlineStepReportsEachCurveWhenItEnds) {
  Synthetic ride;
  ride.straight(1.0, 15.0);
  ride.arc(50.0, deg(90.0), 15.0);
  ride.straight(1.0, 15.0);
  CurveEstimator estimator;
  std::size_t reported_at = 0;
  for (std::size_t k = 0; k < ride.t.size(); ++k) {
    if (estimator.step({k == 0 ? 0.0 : kDt, ride.v[k], ride.roll[k]})) reported_at = k;
  }
  // Reported with the first sample below the end threshold: the first straight sample.
  EXPECT_EQ(reported_at, 100u + static_cast<std::size_t>(std::lround(deg(90.0) * 50.0 / 15.0 / kDt)));
  EXPECT_FALSE(estimator.finish().has_value());
  EXPECT_EQ(estimator.curves().size(), 1u);
}

TEST(CurveEstimator, MissingSamplesEndACurveAndAddNoDistance) {
  Synthetic ride;
  ride.straight(1.0, 15.0);
  ride.arc(50.0, deg(200.0), 15.0);
  const std::size_t gap = ride.t.size() / 2 + 50;
  ride.v[gap] = std::nan("");
  const CurveAnalysis a = estimateCurves(ride.t, ride.v, ride.roll);
  ASSERT_EQ(a.curves.size(), 2u);  // both halves of 100° are kept
  EXPECT_EQ(a.curve_id[gap], 0);
}

}  // namespace
}  // namespace ridescope::road
