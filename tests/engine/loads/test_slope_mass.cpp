// Unit tests of the load estimators of section 2.3 on synthetic signals whose truth is
// known in closed form, and the EKF Jacobians (eq. 2.32–2.34) against central differences.

#include "ridescope/engine/loads/driveline.h"
#include "ridescope/engine/loads/mass_estimator.h"
#include "ridescope/engine/loads/slope_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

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
