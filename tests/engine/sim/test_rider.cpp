#include "ridescope/engine/sim/rider.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ridescope::sim {
namespace {

constexpr double kPi = std::numbers::pi;

SegmentSpec segment(double length_m, double v0_kmh, double v1_kmh = -1.0) {
  SegmentSpec s;
  s.length_m = length_m;
  s.speed_start_mps = v0_kmh / 3.6;
  s.speed_end_mps = (v1_kmh < 0.0 ? v0_kmh : v1_kmh) / 3.6;
  return s;
}

CurveSpec curve(double at, double r, double angle_deg, Turn dir, double clothoid) {
  CurveSpec c;
  c.at_m = at;
  c.radius_m = r;
  c.angle_deg = angle_deg;
  c.direction = dir;
  c.clothoid_m = clothoid;
  return c;
}

Scenario twisty() {
  Scenario sc;
  sc.seed = 3;
  SegmentSpec a = segment(1000.0, 90.0);
  a.curves.push_back(curve(300.0, 40.0, 120.0, Turn::Left, 20.0));
  a.curves.push_back(curve(600.0, 25.0, 90.0, Turn::Right, 10.0));
  SegmentSpec b = segment(800.0, 40.0, 80.0);
  b.curves.push_back(curve(500.0, 15.0, 180.0, Turn::Left, 0.0));
  sc.segments = {a, b, segment(500.0, 60.0)};
  StopSpec st;
  st.at_m = 1200.0;
  st.duration_s = 5.0;
  sc.stops.push_back(st);
  ObstacleSpec o;
  o.type = ObstacleType::SpeedTable;
  o.at_m = 2000.0;
  o.height_m = 0.2;
  o.length_m = 4.0;
  o.speed_mps = 15.0 / 3.6;
  sc.obstacles.push_back(o);
  return sc;
}

TEST(SpeedPlan, NeverExceedsTheCurveLimit) {
  const Scenario sc = twisty();
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  const double lat_max = kGravity_mps2 * std::tan((45.0 - 5.0) * kPi / 180.0);  // eq. 3.3
  for (double s = 0.0; s <= route.length_m(); s += 0.01) {
    const double v = plan.speed_mps(s);
    ASSERT_LE(v * v * std::abs(route.curvature_per_m(s)), lat_max * (1.0 + 1e-9)) << s;
    ASSERT_LE(v, plan.curveLimit_mps(s) * (1.0 + 1e-9)) << s;
  }
  // In the arc of the 40 m curve the rider rides at its limit, and brakes before it.
  const CurveTruth& c = route.curves()[0];
  EXPECT_NEAR(plan.speed_mps(0.5 * (c.arc_start_s_m + c.arc_end_s_m)), std::sqrt(lat_max * 40.0),
              1e-9);
  EXPECT_LT(plan.speed_mps(c.start_s_m - 20.0), 90.0 / 3.6 - 1.0);
  EXPECT_NEAR(plan.speed_mps(230.0), 90.0 / 3.6, 1e-9);
}

TEST(SpeedPlan, RespectsAccelerationAndBrakeLimits) {
  const Scenario sc = twisty();
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  const auto v = plan.speeds_mps();
  double max_acc = 0.0, max_brake = 0.0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double ds = plan.nodeS_m(k) - plan.nodeS_m(k - 1);
    const double dv2 = (v[k] * v[k] - v[k - 1] * v[k - 1]) / ds;
    ASSERT_LE(dv2, 2.0 * sc.rider.accel_mps2 * (1.0 + 1e-9)) << k;
    ASSERT_GE(dv2, -2.0 * sc.rider.brake_mps2 * (1.0 + 1e-9)) << k;
    max_acc = std::max(max_acc, dv2 / 2.0);
    max_brake = std::max(max_brake, -dv2 / 2.0);
  }
  EXPECT_NEAR(max_acc, sc.rider.accel_mps2, 1e-9);  // the limits are used
  EXPECT_NEAR(max_brake, sc.rider.brake_mps2, 1e-9);
}

TEST(SpeedPlan, StopsAndEndsReachZeroAndObstaclesHaveTheirSpeed) {
  const Scenario sc = twisty();
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  EXPECT_EQ(plan.speed_mps(0.0), 0.0);
  EXPECT_EQ(plan.speed_mps(1200.0), 0.0);
  EXPECT_EQ(plan.speed_mps(route.length_m()), 0.0);
  EXPECT_GT(plan.speed_mps(1190.0), 0.0);
  // v^2 = 2 b d before the stop, v^2 = 2 a d after it (both cells of 0.5 m).
  EXPECT_NEAR(plan.speed_mps(1180.0), std::sqrt(2.0 * 3.0 * 20.0), 1e-9);
  EXPECT_NEAR(plan.speed_mps(1220.0), std::sqrt(2.0 * 1.5 * 20.0), 1e-9);
  EXPECT_NEAR(plan.speed_mps(2003.0), 15.0 / 3.6, 1e-9);
  EXPECT_NEAR(plan.speed_mps(1998.5), 15.0 / 3.6, 1e-9);
  EXPECT_GT(plan.speed_mps(2020.0), 15.0 / 3.6 + 1.0);
}

std::string faultOf(const Scenario& sc) {
  try {
    (void)SpeedPlan::build(sc, Route::build(sc));
  } catch (const ScenarioError& e) {
    return e.fault().key;
  }
  return "";
}

TEST(SpeedPlan, RefusesUnrideableScenarios) {
  Scenario sc;
  SegmentSpec s = segment(300.0, 50.0);
  s.curves.push_back(curve(10.0, 0.5, 90.0, Turn::Left, 0.0));  // limit 7.3 km/h
  sc.segments = {s};
  EXPECT_EQ(faultOf(sc), "segments[0].curves[0].radius_m");
  sc.segments[0].curves[0].radius_m = 2.0;  // limit 14.6 km/h: rideable
  EXPECT_EQ(faultOf(sc), "");
  sc.segments = {segment(100.0, 20.0, 100.0)};  // 3.7 m/s^2 > 1.5
  EXPECT_EQ(faultOf(sc), "segments[0].speed_kmh");
  sc.segments = {segment(100.0, 100.0, 20.0)};  // 3.7 m/s^2 braking > 3
  EXPECT_EQ(faultOf(sc), "segments[0].speed_kmh");
  sc.segments = {segment(1000.0, 40.0, 80.0)};  // 0.19 m/s^2
  EXPECT_EQ(faultOf(sc), "");
  sc.segments[0].slope = 0.45;
  EXPECT_EQ(faultOf(sc), "segments[0].slope_pct");
  sc.segments[0].slope = 0.0;
  StopSpec st;
  st.at_m = 2000.0;
  sc.stops = {st};
  EXPECT_EQ(faultOf(sc), "stops[0].at_m");
  sc.stops.clear();
  sc.rider.max_roll_deg = 3.0;
  EXPECT_EQ(faultOf(sc), "rider.max_roll_deg");
}

struct Trace {
  std::vector<double> s, v, phi, a;
  bool finished = false;
  double hold_s = 0.0;
};

// A point mass following the rider's demand exactly.
Trace ride(const Scenario& sc, const RiderOptions& opt, double max_time_s) {
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  Rider rider(sc, route, plan, opt);
  Trace tr;
  double s = 0.0, v = 0.0;
  const double dt = 0.01;
  for (double t = 0.0; t < max_time_s; t += dt) {
    const RiderCommand c = rider.step(dt, s, v);
    if (c.stop) tr.hold_s += dt;
    tr.s.push_back(s);
    tr.v.push_back(v);
    tr.phi.push_back(c.roll_rad);
    tr.a.push_back(c.accel_mps2);
    if (c.finished) {
      tr.finished = true;
      break;
    }
    v = std::max(0.0, v + c.accel_mps2 * dt);
    s += v * dt;
  }
  return tr;
}

TEST(Rider, RidesTheWholeRouteStoppingAtTheStop) {
  const Scenario sc = twisty();
  const Trace tr = ride(sc, {}, 1000.0);
  ASSERT_TRUE(tr.finished) << "stuck at s = " << tr.s.back();
  EXPECT_NEAR(tr.s.back(), 2300.0, 2.5);
  EXPECT_GE(tr.hold_s, 5.0);
  EXPECT_LT(tr.hold_s, 7.0);
  // It stood still near s = 1200 m.
  bool stood = false;
  for (std::size_t k = 0; k < tr.s.size(); ++k) {
    if (tr.v[k] == 0.0 && std::abs(tr.s[k] - 1200.0) < 2.5) stood = true;
  }
  EXPECT_TRUE(stood);
  // Tracking stays close to the plan and within the limits.
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.s.size(); ++k) {
    EXPECT_LE(tr.a[k], sc.rider.accel_mps2 + 1e-12);
    EXPECT_GE(tr.a[k], -sc.rider.brake_mps2 - 1e-12);
    worst = std::max(worst, tr.v[k] - plan.speed_mps(tr.s[k]));
    // The rider's lean stays below the rider's maximum.
    EXPECT_LT(std::abs(tr.phi[k]), 45.0 * kPi / 180.0);
  }
  EXPECT_LT(worst, 1.0);  // never more than 1 m/s above the plan
}

Scenario longArc() {
  Scenario sc;
  SegmentSpec s = segment(3000.0, 54.0);
  s.curves.push_back(curve(100.0, 100.0, 1000.0, Turn::Left, 20.0));
  sc.segments = {s};
  return sc;
}

std::vector<double> corner(const Scenario& sc, const RiderOptions& opt, double v) {
  const Route route = Route::build(sc);
  const SpeedPlan plan = SpeedPlan::build(sc, route);
  Rider rider(sc, route, plan, opt);
  std::vector<double> phi;
  double s = 300.0;  // inside the arc
  for (int k = 0; k < 3000; ++k) {
    phi.push_back(rider.step(0.01, s, v).roll_rad);
    s += v * 0.01;
  }
  return phi;
}

TEST(Rider, SteadyCorneringConvergesToEquation33) {
  const double v = 15.0, R = 100.0;
  const double expected = std::atan(v * v / (kGravity_mps2 * R));  // eq. 3.3
  RiderOptions quiet;
  quiet.roll_noise_deg = 0.0;
  const std::vector<double> phi = corner(longArc(), quiet, v);
  for (std::size_t k = 500; k < phi.size(); ++k) {
    ASSERT_NEAR(phi[k], expected, 0.5 * kPi / 180.0) << k;
  }
  EXPECT_NEAR(phi.back(), expected, 1e-9);
  // About 0.3 s time constant: a critically damped lag reaches 1 - 3 e^-2 = 59 % at 2 T.
  EXPECT_NEAR(phi[60] / expected, 1.0 - 3.0 * std::exp(-2.0), 0.03);
  // With the rider-induced motion the mean still converges.
  const std::vector<double> noisy = corner(longArc(), {}, v);
  double mean = 0.0, max_dev = 0.0;
  for (std::size_t k = 500; k < noisy.size(); ++k) {
    mean += noisy[k];
    max_dev = std::max(max_dev, std::abs(noisy[k] - expected));
  }
  mean /= static_cast<double>(noisy.size() - 500);
  EXPECT_NEAR(mean, expected, 0.5 * kPi / 180.0);
  EXPECT_GT(max_dev, 0.01 * kPi / 180.0);  // it does move
  EXPECT_LT(max_dev, 2.0 * kPi / 180.0);
}

TEST(Rider, SameSeedSameRide) {
  Scenario sc = twisty();
  const Trace a = ride(sc, {}, 200.0);
  const Trace b = ride(sc, {}, 200.0);
  ASSERT_EQ(a.phi.size(), b.phi.size());
  for (std::size_t k = 0; k < a.phi.size(); ++k) {
    ASSERT_EQ(a.phi[k], b.phi[k]);
    ASSERT_EQ(a.a[k], b.a[k]);
  }
  sc.seed = 4;
  const Trace c = ride(sc, {}, 200.0);
  EXPECT_NE(a.phi.back(), c.phi.back());
}

}  // namespace
}  // namespace ridescope::sim
