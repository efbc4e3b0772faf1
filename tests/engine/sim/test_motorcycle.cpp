// The simulator's motorcycle: statics, coast-down, small-signal agreement with the linear
// model of eq. 3.15–3.29, obstacles (kerb, pothole, narrow gap), traction and torque
// limits, energy conservation without damping, the controller and the cost of a step.

#include "ridescope/engine/sim/motorcycle.h"

#include "ridescope/engine/model/linear_inplane.h"

#include "../model/test_vehicle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

namespace ridescope::sim {
namespace {

constexpr double g = Motorcycle::kGravity;
constexpr double kRider = 85.0;
constexpr double kDt = 1e-3;
constexpr double kPi = std::numbers::pi;

VehicleParameters vehicle() { return testing::table32Vehicle(); }

// Rides the motorcycle over a road z(x) (front at s, rear at s − p) at a speed held by the
// controller with a_dem = 0, calling `observe` after every step.
void ride(Motorcycle& bike, const std::function<double(double)>& road, double v0, double duration_s,
          const std::function<void(double t, const Motorcycle::Outputs&)>& observe) {
  const double p = bike.vehicle().wheelbase_m, ahead = bike.roadLookahead_m();
  LongitudinalController ctrl(bike.vehicle(), bike.totalMass_kg());
  ctrl.reset(v0);
  bike.setSpeed(v0);
  Motorcycle::Inputs in;
  in.road_ft_m = road(bike.state().s_m + ahead);
  in.road_rr_m = road(bike.state().s_m - p + ahead);
  bike.settle(in);
  for (double t = 0.0; t < duration_s; t += kDt) {
    const auto cmd = ctrl.update(kDt, 0.0, bike.state().v_mps, 0.0);
    in.engine_torque_Nm = cmd.engine_torque_Nm;
    in.gear = cmd.gear;
    in.brake_pressure_ft_Pa = cmd.brake_pressure_ft_Pa;
    in.brake_pressure_rr_Pa = cmd.brake_pressure_rr_Pa;
    in.road_ft_m = road(bike.state().s_m + ahead);
    in.road_rr_m = road(bike.state().s_m - p + ahead);
    bike.step(kDt, in);
    observe(t + kDt, bike.outputs());
  }
}

TEST(Motorcycle, AtRestEveryForceBalancesTheWeight) {
  const auto v = vehicle();
  Motorcycle bike(v, kRider);
  const auto before = bike.state();
  Motorcycle::Inputs in;
  in.gear = 0;
  for (int i = 0; i < 2000; ++i) bike.step(kDt, in);
  const auto o = bike.outputs();
  const double m = v.vehicleMass_kg() + kRider, ms = v.sprung_mass_kg + kRider;
  EXPECT_NEAR(o.Fz_ft_N + o.Fz_rr_N, m * g, 1e-3 * m * g);
  // Lever rule: the sprung mass at the COG, the unsprung masses at their axles.
  const double F_sf = ms * g * 0.7 / 1.5, F_sr = ms * g * 0.8 / 1.5;
  EXPECT_NEAR(o.Fz_ft_N, F_sf + 26 * g, 1e-3 * m * g);
  EXPECT_NEAR(o.Fz_rr_N, F_sr + 32 * g, 1e-3 * m * g);
  // It stays where settle() put it.
  EXPECT_NEAR(bike.state().zs_m, before.zs_m, 1e-7);
  EXPECT_NEAR(bike.state().theta_rad, before.theta_rad, 1e-7);
  EXPECT_NEAR(o.az_mps2, g, 1e-4);
  EXPECT_NEAR(o.ax_mps2, 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(o.v_mps, 0.0);
  // Static sag: the spring law carries the static load at the equilibrium travel; below the
  // knee that is (load − preload) / k.
  EXPECT_NEAR(springForce(bike.springFront(), o.travel_ft_m), F_sf, 1e-3);
  EXPECT_NEAR(springForce(bike.springRear(), o.travel_rr_m), F_sr, 1e-3);
  EXPECT_NEAR(o.travel_ft_m, (F_sf - SimExtras{}.preload_ft_N) / 17000.0, 1e-6);
  EXPECT_NEAR(o.travel_rr_m, (F_sr - SimExtras{}.preload_rr_N) / 16000.0, 1e-6);
  std::printf("static sag front %.4f m, rear %.4f m (sensor %.4f / %.4f m)\n", o.travel_ft_m, o.travel_rr_m,
              o.s_ft_m, o.s_rr_m);
  // Realistic: 20–40 % of the travel.
  EXPECT_GT(o.travel_ft_m, 0.2 * 0.19);
  EXPECT_LT(o.travel_ft_m, 0.4 * 0.19);
  EXPECT_GT(o.travel_rr_m, 0.2 * 0.20);
  EXPECT_LT(o.travel_rr_m, 0.4 * 0.20);
  EXPECT_DOUBLE_EQ(o.s_ft_m, 0.9 * o.travel_ft_m);
}

TEST(Motorcycle, LoadChangesTheSagAndTheProgressiveSpringStiffens) {
  Motorcycle bike(vehicle(), kRider);
  const double sag_rider = bike.outputs().travel_rr_m;
  bike.setLoad(kRider + 94.0 + 60.0);
  bike.settle();
  const double sag_two = bike.outputs().travel_rr_m;
  const double F = (283 + kRider + 154.0) * g * 0.8 / 1.5;
  EXPECT_NEAR(springForce(bike.springRear(), sag_two), F, 1e-3);
  EXPECT_GT(sag_two, SimExtras{}.knee_rr_m);             // into the rising rate
  const double d = sag_two - SimExtras{}.knee_rr_m;      // closed form of the cubic term
  EXPECT_NEAR(sag_two, (F - 900.0 - 16000.0 * d * d * d / (3 * 0.06 * 0.06)) / 16000.0, 1e-9);
  EXPECT_LT(sag_two, (F - 900.0) / 16000.0 - 1e-4);      // stiffer than the linear spring
  EXPECT_GT(sag_two, sag_rider);
}

TEST(Motorcycle, SpringLawIsContinuousAndItsEnergyIsItsIntegral) {
  Motorcycle bike(vehicle(), kRider);
  const auto& law = bike.springFront();
  for (double t = -0.01; t < 0.2; t += 0.001) {
    const double h = 1e-6;
    // (exact up to the kinks at t = 0 and at the bump stop, where it is (Δk) h / 4)
    EXPECT_NEAR((springEnergy(law, t + h) - springEnergy(law, t - h)) / (2 * h), springForce(law, t), 0.1);
    EXPECT_NEAR(springForce(law, t + 1e-9), springForce(law, t), 1e-2);
    EXPECT_NEAR(springTravel(law, springForce(law, t)), t, 1e-9);
  }
  const auto& damper = bike.damperFront();
  EXPECT_NEAR(-damperForce(damper, -0.1) / damperForce(damper, 0.1), 1.6, 1e-12);
  EXPECT_NEAR(0.5 * (damperForce(damper, 0.1) - damperForce(damper, -0.1)) / 0.1, 500.0, 1e-9);
  // Above the blow-off knee the slope drops.
  EXPECT_LT(damperForce(damper, 1.0) - damperForce(damper, 0.5), 0.5 * (damperForce(damper, 0.3) - damperForce(damper, -0.2)));
}

TEST(Motorcycle, CoastDownInNeutralFollowsDragAndRollingResistance) {
  const auto v = vehicle();
  Motorcycle bike(v, kRider);
  const double imu_level_pitch = bike.state().theta_rad;
  bike.setSpeed(30.0);
  Motorcycle::Inputs in;
  in.gear = 0;
  bike.settle(in);
  const double m = bike.totalMass_kg(), m_eq = bike.equivalentMass_kg(0);
  int checked = 0;
  for (int i = 1; i <= 30000; ++i) {
    bike.step(kDt, in);
    if (i % 1000 == 0) {
      const auto o = bike.outputs();
      const double expected = -(0.35 * o.v_mps * o.v_mps + 0.015 * m * g) / m_eq;
      EXPECT_NEAR(o.accel_mps2, expected, 0.02 * std::abs(expected)) << "at t = " << i * kDt << " s";
      // Flat road: the IMU reads v̇, turned by the dive of the body.
      const double dive = o.pitch_rad - imu_level_pitch;
      EXPECT_NEAR(o.ax_mps2, o.accel_mps2 * std::cos(dive) + g * std::sin(dive), 1e-3);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30);
  EXPECT_LT(bike.state().v_mps, 25.0);
}

// The non-linear model at small amplitudes against |H(f)| of eq. 3.29 at 15 m/s.
TEST(Motorcycle, SmallAmplitudeTransferAgreesWithLinearModel) {
  const auto v = vehicle();
  const double speed = 15.0, A = 1e-3;
  const model::LinearInPlaneModel lin(v, v.sprung_mass_kg + kRider);
  for (double f : {0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 11.0, 14.0, 20.0}) {
    Motorcycle bike(v, kRider);
    // Road as a function of distance: a sinusoid of f at the nominal speed.
    const double n = f / speed;
    const auto road = [&](double x) { return A * std::sin(2 * kPi * n * x); };
    const double settle_s = 4.0, fit_s = std::max(2.0, std::ceil(4.0 * f) / f);
    double sc_ft = 0, cc_ft = 0, sc_rr = 0, cc_rr = 0, cnt = 0;
    ride(bike, road, speed, settle_s + fit_s, [&](double t, const Motorcycle::Outputs& o) {
      if (t <= settle_s) return;
      // Phase by distance, so that small speed variations do not smear the fit.
      const double ph = 2 * kPi * n * o.s_m;
      sc_ft += o.travel_ft_m * std::sin(ph);
      cc_ft += o.travel_ft_m * std::cos(ph);
      sc_rr += o.travel_rr_m * std::sin(ph);
      cc_rr += o.travel_rr_m * std::cos(ph);
      cnt += 1;
    });
    const double amp_ft = 2.0 / cnt * std::hypot(sc_ft, cc_ft) / A;
    const double amp_rr = 2.0 / cnt * std::hypot(sc_rr, cc_rr) / A;
    const double h_ft = std::abs(lin.response(model::Output::TravelFt, f, speed));
    const double h_rr = std::abs(lin.response(model::Output::TravelRr, f, speed));
    std::printf("f %5.1f Hz  |H_ft| lin %.3f sim %.3f   |H_rr| lin %.3f sim %.3f\n", f, h_ft, amp_ft, h_rr, amp_rr);
    EXPECT_NEAR(amp_ft, h_ft, 0.10 * h_ft) << "front at " << f << " Hz";
    EXPECT_NEAR(amp_rr, h_rr, 0.10 * h_rr) << "rear at " << f << " Hz";
  }
}

TEST(Motorcycle, KerbMakesTheFrontTyreForcePeakSeveralTimesTheStaticLoad) {
  Motorcycle bike(vehicle(), kRider);
  const double static_ft = bike.outputs().Fz_ft_N;
  double peak = 0.0, max_travel = 0.0;
  const auto kerb = [](double x) { return x >= 2.0 ? 0.14 : 0.0; };
  ride(bike, kerb, 3.0, 1.5, [&](double, const Motorcycle::Outputs& o) {
    peak = std::max(peak, o.Fz_ft_N);
    max_travel = std::max(max_travel, o.travel_ft_m);
  });
  std::printf("kerb 0.14 m at 3 m/s: Fz_ft peak %.0f N = %.1f x static, travel max %.3f m\n", peak,
              peak / static_ft, max_travel);
  EXPECT_GT(peak, 3.0 * static_ft);
  EXPECT_LT(max_travel, 0.19 + 0.01);  // the bump stop holds
  EXPECT_GT(bike.state().s_m, 2.0 + 1.5);  // it got over
}

TEST(Motorcycle, TyreLiftsOffOverAPotholeAtSpeed) {
  Motorcycle bike(vehicle(), kRider);
  const auto pothole = [](double x) { return x >= 5.0 && x < 5.3 ? -0.05 : 0.0; };
  double min_ft = 1e9;
  int airborne = 0;
  ride(bike, pothole, 20.0, 0.6, [&](double, const Motorcycle::Outputs& o) {
    min_ft = std::min(min_ft, o.Fz_ft_N);
    if (o.Fz_ft_N == 0.0) ++airborne;
  });
  std::printf("pothole 0.3 m x 0.05 m at 20 m/s: front airborne for %d ms\n", airborne);
  EXPECT_EQ(min_ft, 0.0);
  EXPECT_GT(airborne, 2);
}

TEST(Motorcycle, TyreBridgesANarrowGap) {
  const auto gap = [](double x) { return x >= 2.0 && x < 2.05 ? -0.05 : 0.0; };
  const auto min_force = [&](const SimExtras& extras) {
    Motorcycle bike(vehicle(), kRider, extras);
    double lowest = 1e9;
    ride(bike, gap, 5.0, 1.0, [&](double, const Motorcycle::Outputs& o) { lowest = std::min(lowest, o.Fz_ft_N); });
    return lowest;
  };
  Motorcycle ref(vehicle(), kRider);
  const double static_ft = ref.outputs().Fz_ft_N;
  SimExtras point;
  point.tyre_enveloping = false;
  const double enveloped = min_force(SimExtras{}), pointwise = min_force(point);
  std::printf("gap 0.05 m at 5 m/s: min Fz_ft enveloped %.0f N, point contact %.0f N (static %.0f N)\n", enveloped,
              pointwise, static_ft);
  EXPECT_GT(enveloped, 0.7 * static_ft);
  EXPECT_LT(pointwise, 0.3 * static_ft);
}

// Full throttle: torque limited in second gear on a dry road (eq. 2.14); in first the rear
// tyre saturates, on a dry and on a slippery road (µ F_z,rr with the load transfer of
// eq. 2.51).
struct ThrottleRun {
  double accel = 0.0, torque_limit = 0.0, traction_limit = 0.0, slip_rr = 0.0;
};
ThrottleRun fullThrottle(int gear, double mu) {
  const auto v = vehicle();
  SimExtras extras;
  extras.friction_mu = mu;
  Motorcycle bike(v, kRider, extras);
  bike.setSpeed(8.0);
  Motorcycle::Inputs in;
  in.gear = gear;
  bike.settle(in);
  in.engine_torque_Nm = 125.0;
  const double m = bike.totalMass_kg();
  const double wheel_force = 125.0 * *v.gearRatio(gear) * 2.91 * 0.92 / 0.33;  // eq. 2.13–2.14
  ThrottleRun r;
  int count = 0;
  for (int i = 1; i <= 800; ++i) {
    bike.step(kDt, in);
    if (i < 300) continue;
    const auto o = bike.outputs();
    const double drag = 0.35 * o.v_mps * o.v_mps;
    r.accel += o.accel_mps2;
    r.torque_limit += (wheel_force - drag - 0.015 * m * g) / bike.equivalentMass_kg(gear);
    r.traction_limit += (mu * o.Fz_rr_N - 0.015 * o.Fz_ft_N - drag) / (m + v.wheel_inertia_front_kgm2 / (0.31 * 0.31));
    ++count;
  }
  r.accel /= count;
  r.torque_limit /= count;
  r.traction_limit /= count;
  const auto o = bike.outputs();
  r.slip_rr = o.omega_rr_radps * 0.33 / o.v_mps - 1.0;
  std::printf("gear %d, mu %.1f: a %.2f m/s^2, torque limit %.2f, traction limit %.2f, rear slip %.3f\n", gear, mu,
              r.accel, r.torque_limit, r.traction_limit, r.slip_rr);
  return r;
}

TEST(Motorcycle, FullThrottleAcceleratesAtTheTorqueOrTractionLimit) {
  EXPECT_LT(fullThrottle(1, 0.4).traction_limit, 0.5 * fullThrottle(1, 0.4).torque_limit);
  const auto second = fullThrottle(2, 1.0);
  EXPECT_LT(second.torque_limit, second.traction_limit);
  EXPECT_NEAR(second.accel, second.torque_limit, 0.03 * second.torque_limit);
  for (double mu : {1.0, 0.4}) {
    const auto first = fullThrottle(1, mu);
    // The rear tyre saturates towards µ F_z: between 92 % and 100 % of the lower limit
    // (in first on a dry road the two limits nearly coincide).
    const double limit = std::min(first.traction_limit, first.torque_limit);
    EXPECT_LT(first.accel, 1.005 * limit) << "mu " << mu;
    EXPECT_GT(first.accel, 0.92 * limit) << "mu " << mu;
    EXPECT_GT(first.slip_rr, 0.1) << "mu " << mu;
  }
}

double oscillationEnergyDrift(const VehicleParameters& v, const SimExtras& extras) {
  Motorcycle bike(v, kRider, extras);
  Motorcycle::Inputs flat;
  flat.gear = 0;
  bike.settle(flat);
  const double e_eq = bike.verticalEnergy_J();
  Motorcycle::Inputs raised = flat;
  raised.road_ft_m = 0.005;
  bike.settle(raised);  // the front wheel stands 5 mm higher …
  bike.step(kDt, flat);  // … and the road drops away under it
  bike.step(kDt, flat);
  const double e0 = bike.verticalEnergy_J() - e_eq;
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    bike.step(kDt, flat);
    worst = std::max(worst, std::abs(bike.verticalEnergy_J() - e_eq - e0));
  }
  return worst / e0;
}

TEST(Motorcycle, UndampedVehicleConservesEnergy) {
  auto v = vehicle();
  // checkVehicle() wants positive dampers; 1e-9 N s/m dissipates nothing measurable.
  v.damping_front_Ns_per_m = v.damping_rear_Ns_per_m = v.tyre_damping_Ns_per_m = 1e-9;
  const double lin = oscillationEnergyDrift(v, SimExtras::linear());
  SimExtras nonlinear;
  nonlinear.tyre_enveloping = false;  // at rest the envelope would keep the raised road
  const double nonlin = oscillationEnergyDrift(v, nonlinear);
  std::printf("energy drift over 10 s: linear %.2e, non-linear %.2e\n", lin, nonlin);
  EXPECT_LT(lin, 1e-3);
  EXPECT_LT(nonlin, 1e-3);
}

TEST(Motorcycle, HeldOnASlopeByTheBrakes) {
  Motorcycle bike(vehicle(), kRider);
  Motorcycle::Inputs in;
  in.slope_rad = std::atan(0.2);
  in.brake_pressure_ft_Pa = 1.0e6;
  in.brake_pressure_rr_Pa = 1.0e6;
  bike.settle(in);
  for (int i = 0; i < 1000; ++i) bike.step(kDt, in);
  const auto o = bike.outputs();
  const double m = bike.totalMass_kg();
  EXPECT_TRUE(bike.state().at_rest);
  EXPECT_DOUBLE_EQ(o.v_mps, 0.0);
  EXPECT_NEAR(o.Fx_ft_N + o.Fx_rr_N, m * g * std::sin(in.slope_rad), 1e-6);
  EXPECT_NEAR(o.Fz_ft_N + o.Fz_rr_N, m * g * std::cos(in.slope_rad), 1e-3 * m * g);
  // The IMU sees the slope and the squat the holding forces cause (eq. 2.51).
  const double squat = o.pitch_rad - Motorcycle(vehicle(), kRider).state().theta_rad;
  EXPECT_GT(squat, 0.0);
  EXPECT_NEAR(o.ax_mps2, g * std::sin(in.slope_rad + squat), 1e-3);
  // Released, it rolls back.
  in.brake_pressure_ft_Pa = in.brake_pressure_rr_Pa = 0.0;
  for (int i = 0; i < 1000; ++i) bike.step(kDt, in);
  EXPECT_LT(bike.state().v_mps, -0.5);
}

TEST(Motorcycle, CorneringLateralForcesFollowTheRollAngle) {
  Motorcycle bike(vehicle(), kRider);
  bike.setSpeed(15.0);
  Motorcycle::Inputs in;
  in.gear = 3;
  in.roll_rad = 30.0 * kPi / 180.0;
  in.engine_torque_Nm = 11.0;
  bike.settle(in);
  for (int i = 0; i < 2000; ++i) bike.step(kDt, in);
  const auto o = bike.outputs();
  const double m = bike.totalMass_kg();
  EXPECT_NEAR(o.Fz_ft_N + o.Fz_rr_N, m * g, 2e-3 * m * g);
  EXPECT_NEAR(o.Fy_ft_N, o.Fz_ft_N * std::tan(in.roll_rad), 1e-6);
  EXPECT_NEAR(o.Fy_rr_N, o.Fz_rr_N * std::tan(in.roll_rad), 1e-6);
  EXPECT_NEAR(o.az_mps2, g / std::cos(in.roll_rad), 0.01);  // eq. 2.37
}

TEST(LongitudinalController, TracksDemandedAccelerationShiftsAndStops) {
  const auto v = vehicle();
  Motorcycle bike(v, kRider);
  LongitudinalController ctrl(v, bike.totalMass_kg());
  ctrl.reset(0.0);
  Motorcycle::Inputs in;
  bike.settle(in);
  int max_gear = 0;
  const auto run = [&](double a_dem, double seconds) {
    for (double t = 0; t < seconds; t += kDt) {
      const auto cmd = ctrl.update(kDt, a_dem, bike.state().v_mps, 0.0);
      in.engine_torque_Nm = cmd.engine_torque_Nm;
      in.gear = cmd.gear;
      in.brake_pressure_ft_Pa = cmd.brake_pressure_ft_Pa;
      in.brake_pressure_rr_Pa = cmd.brake_pressure_rr_Pa;
      bike.step(kDt, in);
      max_gear = std::max(max_gear, cmd.gear);
      EXPECT_GE(cmd.engine_torque_Nm, 0.0);
      EXPECT_LE(cmd.engine_torque_Nm, ctrl.maxTorque_Nm(bike.outputs().n_engine_rpm) + 1e-9);
    }
  };
  run(1.5, 20.0);
  std::printf("after 20 s at 1.5 m/s^2: %.2f m/s in gear %d, %.0f 1/min\n", bike.state().v_mps, ctrl.gear(),
              bike.outputs().n_engine_rpm);
  EXPECT_NEAR(bike.state().v_mps, 30.0, 0.5);
  EXPECT_GE(max_gear, 3);
  EXPECT_LE(bike.outputs().n_engine_rpm, 6500.0);
  const double v_before = bike.state().v_mps;
  run(-3.0, 2.0);
  EXPECT_NEAR(bike.state().v_mps, v_before - 6.0, 0.3);
  run(-3.0, 8.0);
  EXPECT_TRUE(bike.state().at_rest);
  EXPECT_EQ(ctrl.gear(), 1);
  EXPECT_DOUBLE_EQ(ctrl.maxTorque_Nm(5000.0), 125.0);
  EXPECT_DOUBLE_EQ(ctrl.maxTorque_Nm(2000.0), 92.5);
  EXPECT_DOUBLE_EQ(ctrl.maxTorque_Nm(10000.0), 0.0);
}

// Regression: a hard stop must not excite the wheel-spin mode when the wheels come to rest.
TEST(Motorcycle, EmergencyStopComesToRestWithoutOscillation) {
  Motorcycle bike(vehicle(), kRider);
  bike.setSpeed(10.0);
  Motorcycle::Inputs in;
  bike.settle(in);
  // ≈ 9 m/s² of brake force, 70/30, far beyond what the smoothing alone could carry.
  const double F = 9.0 * bike.totalMass_kg();
  in.brake_pressure_ft_Pa = 0.7 * F * 0.31 / 1.5e-3;
  in.brake_pressure_rr_Pa = 0.3 * F * 0.33 / 4e-4;
  double worst_spin = 0.0;
  for (int i = 0; i < 3000; ++i) {
    bike.step(kDt, in);
    worst_spin = std::max({worst_spin, std::abs(bike.state().omega_ft_radps), std::abs(bike.state().omega_rr_radps)});
    ASSERT_TRUE(std::isfinite(bike.state().v_mps));
    EXPECT_GE(bike.state().omega_ft_radps, -0.5);
  }
  EXPECT_TRUE(bike.state().at_rest);
  EXPECT_LT(worst_spin, 10.0 / 0.31 + 1.0);
}

}  // namespace
}  // namespace ridescope::sim
