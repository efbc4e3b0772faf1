// Unit tests of the load estimators of section 2.3 on synthetic signals whose truth is
// known in closed form, and the EKF Jacobians (eq. 2.32–2.34) against central differences.

#include "ridescope/engine/loads/driveline.h"
#include "ridescope/engine/loads/mass_estimator.h"
#include "ridescope/engine/loads/slope_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

namespace ridescope::loads {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.01;

VehicleParameters testVehicle() {
  VehicleParameters v;
  v.name = "test";
  v.wheel_radius_rear_m = 0.31;
  v.wheel_radius_front_m = 0.32;
  v.wheel_inertia_rear_kgm2 = 0.8;
  v.gear_ratios = {4.235, 2.977, 2.251, 1.839, 1.638, 1.473};
  v.final_drive_ratio = 2.91;
  v.engine_inertia_kgm2 = 0.05;
  v.transmission_inertia_kgm2 = 0.01;
  v.final_drive_inertia_kgm2 = 0.02;
  v.driveline_efficiency = 0.92;
  v.drag_coefficient_kg_per_m = 0.35;
  v.rolling_resistance = 0.015;
  v.initial_mass_kg = 100.0;
  return v;
}

// ---- Slope estimator ---------------------------------------------------------------------

TEST(SlopeEstimator, ConstantGradeAtConstantSpeedGivesPhiEqualAxOverG) {
  SlopeEstimator est;
  const double alpha = std::atan(0.12);
  const double ax = kG * std::sin(alpha);  // IMU at constant speed reads g sin α
  for (int k = 0; k < 6000; ++k) est.step({kDt, ax, 12.0, 0.0});
  EXPECT_TRUE(est.active());
  EXPECT_NEAR(est.phi(), ax / kG, 1e-4);
  EXPECT_NEAR(est.slope_rad(), alpha, 1e-4);
}

TEST(SlopeEstimator, PureAccelerationOnTheFlatGivesZeroSlope) {
  SlopeEstimator est;
  const double a = 0.3;  // below the on/off threshold: the filter runs
  double v = 5.0;
  for (int k = 0; k < 6000; ++k) {
    est.step({kDt, a, v, 0.0});
    v += a * kDt;
  }
  EXPECT_TRUE(est.active());
  EXPECT_NEAR(est.slope_rad(), 0.0, 1e-3);
}

// ---- a_x offset from the GPS altitude -----------------------------------------------------

// A straight road of constant grade α ridden at constant speed v, the IMU's a_x carrying a
// constant offset b: a_x = g sin α + b, and the true altitude h = h_0 + v sin α t. The GPS
// altitude is h plus a first-order Gauss–Markov error of std `gps_std_m` and 60 s (as the
// simulator's), one fix every 0.1 s.
struct GradeRide {
  double alpha_rad;
  double offset_mps2;
  double v_mps = 15.0;
  double gps_std_m = 0.0;
  double h0_m = 500.0;
  unsigned state = 12345u;  // a fixed linear congruential generator: the test is repeatable
  double gps_error_m = 0.0;
  int k = 0;

  double gauss() {  // Box–Muller on the generator above
    auto uniform = [this] {
      state = state * 1664525u + 1013904223u;
      return (static_cast<double>(state) + 1.0) / 4294967297.0;
    };
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  SlopeInput next(bool with_altitude = true) {
    SlopeInput in{kDt, kG * std::sin(alpha_rad) + offset_mps2, v_mps, 0.0};
    if (with_altitude && k % 10 == 0) {
      const double phi = std::exp(-0.1 / 60.0);
      gps_error_m = phi * gps_error_m + gps_std_m * std::sqrt(1.0 - phi * phi) * gauss();
      in.altitude_m = h0_m + v_mps * std::sin(alpha_rad) * k * kDt + gps_error_m;
    }
    ++k;
    return in;
  }
};

TEST(SlopeEstimator, WithoutAltitudeAConstantOffsetReadsAsSlopeAsEq2_2To2_8Predict) {
  // Without GPS altitude the offset is not observable: Φ settles at (g sin α + b) / g.
  SlopeEstimator est;
  GradeRide ride{std::atan(0.05), 0.08};
  for (int n = 0; n < 6000; ++n) est.step(ride.next(false));
  EXPECT_NEAR(est.phi(), std::sin(ride.alpha_rad) + 0.08 / kG, 1e-4);
  EXPECT_FALSE(est.altitude_aided());
  EXPECT_DOUBLE_EQ(est.ax_offset_mps2(), 0.0);
}

TEST(SlopeEstimator, WithoutAltitudeTheFilterIsEq2_7And2_8SampleForSample) {
  // The thesis' filter written out from A_s, B_s, H_s against the estimator, on a ride with
  // changing grade, speed and an on/off pause: identical while no altitude comes in.
  SlopeEstimatorTuning tuning;
  SlopeEstimator est(tuning);
  Eigen::Vector2d x(10.0, 0.0);
  Eigen::Matrix2d P = Eigen::Vector2d(tuning.initial_velocity_variance_m2_per_s2, tuning.initial_slope_variance)
                          .asDiagonal();
  double v = 10.0, prev_ax = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double alpha = 0.08 * std::sin(k * kDt / 15.0);
    const double vdot = 0.2 * std::sin(k * kDt / 7.0);
    const double ax = vdot + kG * std::sin(alpha) + 0.05;
    const SlopeEstimate e = est.step({k == 0 ? 0.0 : kDt, ax, v, 0.0});
    if (k > 0) {
      ASSERT_TRUE(e.active || k * kDt < tuning.reactivation_delay_s + 0.5) << k;
      if (e.active) {
        x = SlopeEstimator::systemMatrix(kDt) * x + SlopeEstimator::inputMatrix(kDt) * prev_ax;
        Eigen::Matrix2d Q = Eigen::Vector2d(tuning.velocity_process_density_m2_per_s3 * kDt,
                                            tuning.slope_process_density_per_s * kDt)
                                .asDiagonal();
        P = SlopeEstimator::systemMatrix(kDt) * P * SlopeEstimator::systemMatrix(kDt).transpose() + Q;
        const Eigen::RowVector2d H = SlopeEstimator::measurementMatrix();
        const double S = (H * P * H.transpose())(0, 0) + tuning.velocity_noise_variance_m2_per_s2;
        const Eigen::Vector2d K = P * H.transpose() / S;
        x += K * (v - (H * x)(0));
        P = (Eigen::Matrix2d::Identity() - K * H) * P;
      } else {
        x(0) = v;
        P(0, 0) = tuning.velocity_noise_variance_m2_per_s2;
        P(0, 1) = P(1, 0) = 0.0;
      }
      ASSERT_NEAR(est.phi(), x(1), 1e-12) << k;
    }
    prev_ax = ax;
    v += vdot * kDt;
  }
  EXPECT_DOUBLE_EQ(est.ax_offset_mps2(), 0.0);
}

TEST(SlopeEstimator, ExactGpsAltitudeRevealsAConstantOffsetAndTheTrueGrade) {
  // Closed form: the IMU altitude drifts from the GPS by b/g per metre travelled, all else
  // exact, so b̂ → b and Φ → sin α.
  SlopeEstimator est;
  GradeRide ride{std::atan(0.05), 0.08};
  for (int n = 0; n < 60000; ++n) est.step(ride.next());  // 10 min, 9 km
  EXPECT_TRUE(est.altitude_aided());
  EXPECT_NEAR(est.ax_offset_mps2(), 0.08, 0.002);
  EXPECT_LT(est.ax_offset_std_mps2(), 0.01);
  EXPECT_NEAR(est.phi(), std::sin(ride.alpha_rad), 0.0003);
}

TEST(SlopeEstimator, AWanderingGpsAltitudeErrorDoesNotLeakIntoTheOffset) {
  // The GPS altitude with a 2 m, 60 s Gauss–Markov error: over 20 min (18 km) the offset is
  // found within 0.01 m/s² (0.1 percentage points of grade), for either sign of b.
  for (const double b : {0.06, -0.05}) {
    SlopeEstimator est;
    GradeRide ride{std::atan(-0.03), b, 15.0, 2.0};
    for (int n = 0; n < 120000; ++n) est.step(ride.next());
    EXPECT_NEAR(est.ax_offset_mps2(), b, 0.01) << b;
    EXPECT_NEAR(est.phi(), std::sin(ride.alpha_rad), 0.001) << b;
  }
}

TEST(SlopeEstimator, TheAltitudeRunsOnWhileTheSlopeFilterIsOff) {
  // Accelerating up a 6 % grade (filter off: |v̇| above its threshold) the IMU altitude
  // follows ∫ v (a_x − b − v̇)/g dt, so the offset learnt before still holds after it and
  // the altitude state matches the true altitude gained meanwhile.
  SlopeEstimator est;
  const double alpha = std::atan(0.06), b = 0.07;
  double v = 12.0, h = 100.0;
  for (int k = 0; k < 90000; ++k) {
    const double t = k * kDt;
    const double vdot = (t > 600.0 && t < 610.0) ? 1.5 : (t > 610.0 && t < 620.0 ? -1.5 : 0.0);
    SlopeInput in{kDt, vdot + kG * std::sin(alpha) + b, v, 0.0};
    if (k % 10 == 0) in.altitude_m = h;
    est.step(in);
    if (t > 601.0 && t < 620.0) {
      EXPECT_FALSE(est.active()) << t;
    }
    const double v_next = v + vdot * kDt;
    h += 0.5 * (v + v_next) * std::sin(alpha) * kDt;
    v = v_next;
  }
  EXPECT_NEAR(est.ax_offset_mps2(), b, 0.003);
  EXPECT_NEAR(est.phi(), std::sin(alpha), 0.0005);
  EXPECT_NEAR(est.altitude_state()(SlopeEstimator::H) + est.altitude_state()(SlopeEstimator::E), h, 0.5);
}

TEST(SlopeEstimator, AltitudePredictionIsTheModelAndAPATransposedPlusQ) {
  // One prediction of the estimator against altitudeModel() and A_h P A_hᵀ + Q_h.
  SlopeEstimatorTuning tuning;
  SlopeEstimator est(tuning);
  SlopeInput first{0.0, 0.3, 15.0, 0.0};
  first.altitude_m = 640.0;
  est.step(first);
  SlopeInput fix{kDt, 0.4, 15.02, 0.0};
  fix.altitude_m = 641.0;
  for (int k = 0; k < 250; ++k) est.step(fix);  // a few updates: P is full
  const SlopeEstimator::AltitudeState x0 = est.altitude_state();
  const Eigen::Matrix3d P0 = est.altitude_covariance();
  est.step({kDt, 0.55, 15.1, 0.0});  // no fix: prediction only
  const double tau = tuning.gps_altitude_error_time_constant_s;
  const Eigen::Vector3d x1 = SlopeEstimator::altitudeModel(x0, 0.55, 15.02, 15.1, kDt, tau);
  const Eigen::Matrix3d A = SlopeEstimator::altitudeSystemMatrix(15.02, 15.1, kDt, tau);
  Eigen::Matrix3d P1 = A * P0 * A.transpose();
  P1(0, 0) += tuning.altitude_process_density_m2_per_s * kDt;
  P1(1, 1) += tuning.ax_offset_process_density_m2_per_s5 * kDt;
  P1(2, 2) += tuning.gps_altitude_error_std_m * tuning.gps_altitude_error_std_m * (1.0 - A(2, 2) * A(2, 2));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(est.altitude_state()(i), x1(i), 1e-12) << i;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(est.altitude_covariance()(i, j), P1(i, j), 1e-15) << i << "," << j;
  }
}

TEST(SlopeEstimator, AltitudeSystemMatrixMatchesCentralDifferences) {
  const SlopeEstimator::AltitudeState x(432.0, 0.04, 1.3);
  for (const auto& [ax, v0, v1] : {std::tuple{0.8, 12.0, 12.02}, std::tuple{-1.2, 25.0, 24.9}}) {
    const Eigen::Matrix3d A = SlopeEstimator::altitudeSystemMatrix(v0, v1, kDt, 60.0);
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-4;
      SlopeEstimator::AltitudeState xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const Eigen::Vector3d d = (SlopeEstimator::altitudeModel(xp, ax, v0, v1, kDt, 60.0) -
                                 SlopeEstimator::altitudeModel(xm, ax, v0, v1, kDt, 60.0)) / (2.0 * h);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(A(i, j), d(i), 1e-9) << i << "," << j;
    }
  }
  EXPECT_EQ(SlopeEstimator::altitudeMeasurementMatrix(), Eigen::RowVector3d(1.0, 0.0, 1.0));
}

TEST(SlopeEstimator, StrongAccelerationSwitchesOffAndHoldsTheLastValue) {
  SlopeEstimator est;
  const double alpha = std::atan(0.08);
  for (int k = 0; k < 4000; ++k) est.step({kDt, kG * std::sin(alpha), 10.0, 0.0});
  ASSERT_TRUE(est.active());
  // 2 m/s² on the same grade: the IMU reads v̇ + g sin α, the filter must pause once the
  // filtered v̇ crosses the threshold (a few samples) and hold from then on.
  double v = 10.0;
  int k = 0;
  for (; k < 20 && est.active(); ++k) {
    v += 2.0 * kDt;
    est.step({kDt, 2.0 + kG * std::sin(alpha), v, 0.0});
  }
  ASSERT_FALSE(est.active());
  EXPECT_LE(k, 10);
  EXPECT_NEAR(est.slope_rad(), alpha, 2e-3);
  const double held = est.slope_rad();
  const double held_var = est.covariance()(SlopeEstimator::PHI, SlopeEstimator::PHI);
  for (; k < 300; ++k) {
    v += 2.0 * kDt;
    est.step({kDt, 2.0 + kG * std::sin(alpha), v, 0.0});
  }
  EXPECT_FALSE(est.active());
  EXPECT_GT(est.acceleration_mps2(), 1.5);
  EXPECT_DOUBLE_EQ(est.slope_rad(), held);
  EXPECT_DOUBLE_EQ(est.covariance()(SlopeEstimator::PHI, SlopeEstimator::PHI), held_var);
  EXPECT_DOUBLE_EQ(est.state()(SlopeEstimator::V), v);  // the velocity follows the measurement
}

TEST(SlopeEstimator, YawRateSwitchesOffAndTheFilterResumesAfterTheDelay) {
  SlopeEstimator est;
  const double ax = kG * std::sin(std::atan(0.05));
  for (int k = 0; k < 3000; ++k) est.step({kDt, ax, 15.0, 0.0});
  const double held = est.slope_rad();
  for (int k = 0; k < 200; ++k) est.step({kDt, 0.0, 15.0, 0.3});  // cornering, junk a_x
  EXPECT_FALSE(est.active());
  EXPECT_DOUBLE_EQ(est.slope_rad(), held);
  est.step({kDt, ax, 15.0, 0.0});
  EXPECT_TRUE(est.conditions_met());
  EXPECT_FALSE(est.active());  // reactivation delay
  for (int k = 0; k < 100; ++k) est.step({kDt, ax, 15.0, 0.0});
  EXPECT_TRUE(est.active());
  EXPECT_NEAR(est.slope_rad(), held, 1e-3);
}

TEST(SlopeEstimator, SlopeVarianceIsPhiVariancePropagatedThroughArcsin) {
  SlopeEstimator est;
  const double ax = kG * 0.2;
  for (int k = 0; k < 3000; ++k) est.step({kDt, ax, 8.0, 0.0});
  const double phi = est.phi();
  const double var_phi = est.covariance()(SlopeEstimator::PHI, SlopeEstimator::PHI);
  EXPECT_GT(var_phi, 0.0);
  EXPECT_NEAR(est.slope_variance_rad2(), var_phi / (1.0 - phi * phi), 1e-18);
  // Numerically: asin(Φ ± σ) spreads by σ / √(1 − Φ²).
  const double sigma = std::sqrt(var_phi);
  const double spread = (std::asin(phi + 1e-3 * sigma) - std::asin(phi - 1e-3 * sigma)) / 2e-3;
  EXPECT_NEAR(spread * spread, est.slope_variance_rad2(), 1e-6 * est.slope_variance_rad2());
}

TEST(SlopeEstimator, PitchComplianceRemovesTheBodysPitchOnItsSprings) {
  VehicleParameters v = testVehicle();
  v.wheelbase_m = 1.5;
  v.cog_height_m = 0.6;
  v.stiffness_front_N_per_m = 17000;
  v.stiffness_rear_N_per_m = 16000;
  const double C = pitchCompliance_rad_per_N(v);
  EXPECT_NEAR(C, 0.6 / 2.25 * (1.0 / 17000 + 1.0 / 16000), 1e-15);
  // Constant speed on 20 %: the ground carries m g sin α + κ v² and the body pitches by C
  // times that; the IMU reads g sin(α + θ).
  const double m = 330.0, speed = 20.0, alpha = std::atan(0.2);
  const double theta = C * (m * kG * std::sin(alpha) + 0.35 * speed * speed);
  const double ax = kG * std::sin(alpha + theta);
  SlopeEstimator rigid;
  SlopeEstimator sprung(withPitchCompliance({}, v, m));
  for (int k = 0; k < 6000; ++k) {
    rigid.step({kDt, ax, speed, 0.0});
    sprung.step({kDt, ax, speed, 0.0});
  }
  EXPECT_GT(rigid.slope_rad() - alpha, 0.015);           // the rigid model reads the pitch as slope
  EXPECT_NEAR(sprung.slope_rad(), alpha, 2e-3);          // small-angle model of the correction
}

TEST(SlopeEstimator, MatricesAreThoseOfEq2_7And2_8) {
  const Eigen::Matrix2d A = SlopeEstimator::systemMatrix(0.01);
  EXPECT_DOUBLE_EQ(A(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(A(0, 1), -0.01 * kG);
  EXPECT_DOUBLE_EQ(A(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(A(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(SlopeEstimator::inputMatrix(0.01)(0), 0.01);
  EXPECT_DOUBLE_EQ(SlopeEstimator::measurementMatrix()(0), 1.0);
  EXPECT_DOUBLE_EQ(SlopeEstimatorTuning{}.velocity_noise_variance_m2_per_s2, 0.01);  // R_s
}

// ---- Driveline ---------------------------------------------------------------------------

TEST(Driveline, NeutralGivesNoTraction) {
  Driveline d(testVehicle());
  const auto out = d.step({kDt, 80.0, 0, 40.0, -1.0});
  EXPECT_DOUBLE_EQ(out.traction_force_N, 0.0);
  EXPECT_FALSE(out.engaged);
}

TEST(Driveline, ConstantWheelSpeedGivesTheSteadyStateForce) {
  const VehicleParameters v = testVehicle();
  Driveline d(v);
  DrivelineOutput out;
  for (int k = 0; k < 100; ++k) out = d.step({kDt, 50.0, 3, 40.0, -1.0});
  const double u = 2.251 * 2.91 / 0.31;
  EXPECT_NEAR(out.traction_force_N, 50.0 * u * 0.92, 1e-9);
  EXPECT_TRUE(out.engaged);
}

TEST(Driveline, AccelerationSubtractsTheRotationalMassOfEq2_14) {
  const VehicleParameters v = testVehicle();
  Driveline d(v);
  const int gear = 2;
  const double i_t = 2.977, i_tf = i_t * 2.91, r = 0.31, u = i_tf / r;
  const double m_rot = (0.05 + 0.01 + 0.02 / (i_t * i_t) + 0.8 / (i_tf * i_tf)) * u * u;
  EXPECT_NEAR(d.rotationalMass_kg(gear), m_rot, 1e-9);
  // The same mass as every inertia reflected to the wheel: (I_e + I_t) i_tf² + I_f i_f² + I_rr.
  EXPECT_NEAR(m_rot, ((0.05 + 0.01) * i_tf * i_tf + 0.02 * 2.91 * 2.91 + 0.8) / (r * r), 1e-9);
  const double vdot = 1.5;
  double omega = 20.0;
  DrivelineOutput out;
  for (int k = 0; k < 300; ++k) {
    omega += vdot / r * kDt;
    out = d.step({kDt, 60.0, gear, omega, -1.0});
  }
  EXPECT_NEAR(d.vehicle_acceleration_mps2(), vdot, 1e-6);
  EXPECT_NEAR(out.traction_force_N, 60.0 * u * 0.92 - m_rot * vdot, 1e-4);
}

TEST(Driveline, SlippingClutchIsNotEngaged) {
  Driveline d(testVehicle());
  const double omega = 30.0, i_tf = 4.235 * 2.91;
  const double rpm_locked = omega * i_tf * 60.0 / (2.0 * M_PI);
  EXPECT_TRUE(d.step({kDt, 40.0, 1, omega, rpm_locked}).engaged);
  EXPECT_FALSE(d.step({kDt, 40.0, 1, omega, 1.3 * rpm_locked}).engaged);
}

// ---- Mass estimator: the model and its Jacobians -------------------------------------------

MassModel testModel() {
  MassModel m;
  m.drag_kg_per_m = 0.35;
  m.rolling_resistance = 0.015;
  return m;
}

void expectRelativeNear(double analytic, double numeric, double rel) {
  const double scale = std::max(std::abs(analytic), std::abs(numeric));
  if (scale == 0.0) return;
  EXPECT_LE(std::abs(analytic - numeric), rel * scale) << analytic << " vs " << numeric;
}

TEST(MassModel, JacobianAOfEq2_32MatchesCentralDifferences) {
  const MassModel model = testModel();
  for (const auto& [v, theta, F, alpha] : {std::tuple{12.0, 1.0 / 330, 900.0, 0.05},
                                          std::tuple{25.0, 1.0 / 100, 1500.0, -0.1},
                                          std::tuple{3.0, 1.0 / 450, 300.0, 0.28}}) {
    const MassModel::State x(v, theta);
    const Eigen::Matrix2d A = model.jacobianA(x, F, alpha, kDt);
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-6 * std::max(std::abs(x(j)), 1e-3);
      MassModel::State xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      const MassModel::State d = (model.f(xp, F, alpha, MassModel::Noise::Zero(), kDt) -
                                  model.f(xm, F, alpha, MassModel::Noise::Zero(), kDt)) / (2.0 * h);
      for (int i = 0; i < 2; ++i) expectRelativeNear(A(i, j), d(i), 1e-6);
    }
  }
}

TEST(MassModel, JacobianWOfEq2_33MatchesCentralDifferences) {
  const MassModel model = testModel();
  for (const auto& [v, theta, F, alpha] : {std::tuple{12.0, 1.0 / 330, 900.0, 0.05},
                                          std::tuple{25.0, 1.0 / 100, 1500.0, -0.1},
                                          std::tuple{3.0, 1.0 / 450, 300.0, 0.28}}) {
    const MassModel::State x(v, theta);
    const Eigen::Matrix<double, 2, 4> W = model.jacobianW(x, F, alpha, kDt);
    for (int j = 0; j < 4; ++j) {
      // f is linear in q_m1, q_m4 and quadratic in q_m2 (exact central differences at any
      // step); h = 1e-3 keeps rounding of v (≈ 10 m/s) far below the tolerance.
      const double h = 1e-3;
      MassModel::Noise qp = MassModel::Noise::Zero(), qm = MassModel::Noise::Zero();
      qp(j) += h;
      qm(j) -= h;
      const MassModel::State d =
          (model.f(x, F, alpha, qp, kDt) - model.f(x, F, alpha, qm, kDt)) / (2.0 * h);
      for (int i = 0; i < 2; ++i) expectRelativeNear(W(i, j), d(i), 1e-6);
    }
  }
}

TEST(MassModel, JacobiansHAndNOfEq2_34MatchCentralDifferences) {
  const MassModel model = testModel();
  const MassModel::State x(14.0, 1.0 / 330);
  const Eigen::RowVector2d H = model.jacobianH();
  for (int j = 0; j < 2; ++j) {
    const double h = 1e-6 * std::abs(x(j));
    MassModel::State xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    expectRelativeNear(H(j), (model.h(xp) - model.h(xm)) / (2.0 * h), 1e-6);
  }
  expectRelativeNear(model.jacobianN(), (model.h(x, 1e-6) - model.h(x, -1e-6)) / 2e-6, 1e-6);
}

// ---- Mass estimator on synthetic rides -----------------------------------------------------

// F_T = m v̇ + κ v² + m g (sin α + f_r cos α) (eq. 2.15–2.16): accelerating at 1 m/s² from
// 8 to 20 m/s, then coasting back with no traction, over and over.
struct SyntheticRide {
  double mass_kg;
  double slope_rad;
  double v = 8.0;
  bool accelerating = true;

  MassInput next() {
    const double kappa = 0.35, fr = 0.015;
    const double vdot = accelerating ? 1.0 : -1.0;
    MassInput in;
    in.dt_s = kDt;
    in.v_mps = v;
    in.vdot_mps2 = vdot;
    in.slope_rad = slope_rad;
    in.traction_force_N =
        accelerating ? mass_kg * vdot + kappa * v * v + mass_kg * kG * (std::sin(slope_rad) + fr * std::cos(slope_rad))
                     : 0.0;
    v += vdot * kDt;
    if (v >= 20.0) accelerating = false;
    if (v <= 8.0) accelerating = true;
    return in;
  }
};

TEST(MassEstimator, StartsAtTheStartValue) {
  const MassEstimator est(testVehicle());
  EXPECT_DOUBLE_EQ(est.mass_kg(), 100.0);
  EXPECT_FALSE(est.converged());
  EXPECT_DOUBLE_EQ(est.valid_event_time_s(), 0.0);
}

TEST(MassEstimator, FindsAKnownMassFromItsDrivingResistances) {
  for (const double slope : {0.0, 0.06, -0.04}) {
    MassEstimator est(testVehicle());
    SyntheticRide ride{330.0, slope};
    for (int k = 0; k < 30000; ++k) est.step(ride.next());
    EXPECT_NEAR(est.mass_kg(), 330.0, 0.01 * 330.0) << "slope " << slope;
    EXPECT_NEAR(est.ekf_mass_kg(), 330.0, 0.005 * 330.0);
    EXPECT_TRUE(est.converged());
    // Only the accelerations count: about half of the 300 s, less the reactivation delays.
    EXPECT_GT(est.valid_event_time_s(), 0.3 * 300.0);
    EXPECT_LT(est.valid_event_time_s(), 0.55 * 300.0);
  }
}

TEST(MassEstimator, CorneringAndLowTractionAreNoValidEvents) {
  MassEstimator est(testVehicle());
  SyntheticRide ride{330.0, 0.0};
  for (int k = 0; k < 5000; ++k) {
    MassInput in = ride.next();
    in.yaw_rate_radps = 0.3;
    est.step(in);
  }
  EXPECT_DOUBLE_EQ(est.valid_event_time_s(), 0.0);
  EXPECT_DOUBLE_EQ(est.mass_kg(), 100.0);
}

TEST(MassEstimator, ReopensAtAStandstillForANewLoad) {
  MassEstimator est(testVehicle());
  SyntheticRide solo{330.0, 0.0};
  for (int k = 0; k < 30000; ++k) est.step(solo.next());
  ASSERT_TRUE(est.converged());
  for (int k = 0; k < 1000; ++k) est.step({kDt, 0.0, false, 0.0, 0.0, 0.0, 0.0});  // 10 s standing
  EXPECT_FALSE(est.converged());
  SyntheticRide two_up{424.0, 0.0};
  for (int k = 0; k < 30000; ++k) est.step(two_up.next());
  EXPECT_NEAR(est.mass_kg(), 424.0, 0.01 * 424.0);
}

}  // namespace
}  // namespace ridescope::loads
