// Preprocessor and wheel force calculation (thesis sections 2.3.4, 2.3.6) against closed
// forms: the FIR filters' gains and delay, the signal buffer's alignment, static axle loads,
// load transfer under braking and the cornering equilibrium.

#include "ridescope/engine/loads/fir_filter.h"

#include "ridescope/engine/loads/preprocessor.h"
#include "ridescope/engine/loads/signal_buffer.h"
#include "ridescope/engine/loads/wheel_forces.h"
#include "../model/test_vehicle.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

namespace ridescope::loads {
namespace {

constexpr double kG = WheelForceModel::kGravity;
constexpr double kRate = 100.0;
constexpr double kPi = std::numbers::pi;

VehicleParameters referenceLike() { return testing::referenceLikeVehicle(); }

// Runs a constant sample through the chain until every filter has settled.
WheelForces settled(const VehicleParameters& v, const OnboardSample& s) {
  WheelForceEstimator chain(v, kRate);
  WheelForces f;
  for (int k = 0; k < 3 * chain.total_delay_samples(); ++k) f = chain.push(s);
  return f;
}

// ---- FIR filters ----------------------------------------------------------------------

TEST(FirFilter, DefaultTapsGiveATransitionOfHalfTheCutOff) {
  EXPECT_EQ(hammingTapsForTransition(3.0, 100.0), 111);  // 3.3 · 100 / 3 = 110 → odd
  const Preprocessor pre(referenceLike(), kRate);
  EXPECT_EQ(pre.filter_taps(), 111);
  EXPECT_EQ(pre.filter_delay_samples(), 55);
  EXPECT_EQ(pre.total_delay_samples(), 56);  // s̈ and ω̇_x: one more for the differentiator
}

TEST(FirFilter, LowPassHasDcGainOneAndHighPassZero) {
  const auto lp = designWindowedSinc(FirType::LowPass, 6.0, kRate, 111);
  const auto hp = designWindowedSinc(FirType::HighPass, 6.0, kRate, 111);
  EXPECT_NEAR(std::accumulate(lp.begin(), lp.end(), 0.0), 1.0, 1e-12);
  EXPECT_NEAR(std::accumulate(hp.begin(), hp.end(), 0.0), 0.0, 1e-12);
  FirFilter f(lp), g(hp);
  double y = 0, z = 0;
  for (int k = 0; k < 300; ++k) {
    y = f.push(3.5);
    z = g.push(3.5);
  }
  EXPECT_NEAR(y, 3.5, 1e-12);
  EXPECT_NEAR(z, 0.0, 1e-12);
}

TEST(FirFilter, MinusSixDecibelsAtTheCutOff) {
  for (const int taps : {31, 111, 201}) {
    const FirFilter lp(FirType::LowPass, 6.0, kRate, taps);
    const FirFilter hp(FirType::HighPass, 6.0, kRate, taps);
    EXPECT_NEAR(lp.amplitudeResponse(6.0, kRate), 0.5, 0.5 * 0.03) << taps;  // −6.02 dB within 3 %
    EXPECT_NEAR(hp.amplitudeResponse(6.0, kRate), 0.5, 0.5 * 0.03) << taps;
  }
  const FirFilter lp(FirType::LowPass, 6.0, kRate, 111);
  EXPECT_NEAR(lp.amplitudeResponse(1.0, kRate), 1.0, 0.005);   // pass band (bounce, pitch)
  EXPECT_LT(lp.amplitudeResponse(13.0, kRate), 0.005);          // wheel hop: stop band
  const FirFilter hp(FirType::HighPass, 6.0, kRate, 111);
  EXPECT_NEAR(hp.amplitudeResponse(13.0, kRate), 1.0, 0.005);
  EXPECT_LT(hp.amplitudeResponse(1.0, kRate), 0.005);
}

TEST(FirFilter, LowPassAndHighPassAddUpToAPureDelay) {
  FirFilter lp(FirType::LowPass, 6.0, kRate, 51), hp(FirType::HighPass, 6.0, kRate, 51);
  std::vector<double> x(400);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = std::sin(0.37 * n) + 0.2 * std::cos(2.1 * n) + (n > 200 ? 1.0 : 0.0);
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double y = lp.push(x[n]) + hp.push(x[n]);
    EXPECT_NEAR(y, n >= 25 ? x[n - 25] : x[0], 1e-12) << n;
  }
}

TEST(FirFilter, LinearPhaseDelaysEverySinusoidByHalfTheLength) {
  for (const int taps : {31, 111}) {
    const int M = (taps - 1) / 2;
    for (const double f_hz : {0.5, 2.0, 4.0}) {  // low-pass: pass band
      FirFilter lp(FirType::LowPass, 6.0, kRate, taps);
      const double gain = lp.amplitudeResponse(f_hz, kRate);
      const double w = 2 * kPi * f_hz / kRate;
      double worst = 0;
      for (int n = 0; n < 1000; ++n) {
        const double y = lp.push(std::sin(w * n));
        if (n > taps) worst = std::max(worst, std::abs(y - gain * std::sin(w * (n - M))));
      }
      EXPECT_LT(worst, 1e-9) << taps << " taps, " << f_hz << " Hz";
    }
    for (const double f_hz : {9.0, 13.0, 20.0}) {  // high-pass: pass band
      FirFilter hp(FirType::HighPass, 6.0, kRate, taps);
      const double gain = hp.amplitudeResponse(f_hz, kRate);
      const double w = 2 * kPi * f_hz / kRate;
      double worst = 0;
      for (int n = 0; n < 1000; ++n) {
        const double y = hp.push(std::sin(w * n));
        if (n > taps) worst = std::max(worst, std::abs(y - gain * std::sin(w * (n - M))));
      }
      EXPECT_LT(worst, 1e-9) << taps << " taps, " << f_hz << " Hz";
    }
  }
}

TEST(FirFilter, RefusesEvenTapsAndACutOffBeyondNyquist) {
  EXPECT_THROW(designWindowedSinc(FirType::LowPass, 6.0, kRate, 10), std::invalid_argument);
  EXPECT_THROW(designWindowedSinc(FirType::LowPass, 50.0, kRate, 11), std::invalid_argument);
  EXPECT_THROW(designWindowedSinc(FirType::HighPass, 0.0, kRate, 11), std::invalid_argument);
}

TEST(Differentiator, CentralDifferencesAreTheDerivativeOneSampleEarlier) {
  Differentiator d1(kRate, 1), d2(kRate, 2);
  const double w = 2 * kPi * 1.5;  // 1.5 Hz
  for (int n = 0; n < 300; ++n) {
    const double t = n / kRate;
    const double y1 = d1.push(std::sin(w * t));
    const double y2 = d2.push(std::sin(w * t));
    if (n < 2) continue;
    const double t1 = t - 1.0 / kRate;
    // Truncation error of the stencils: (w Δt)²/6 and (w Δt)²/12 relative.
    const double e = std::pow(w / kRate, 2);
    EXPECT_NEAR(y1, w * std::cos(w * t1), 1.01 * w * e / 6);
    EXPECT_NEAR(y2, -w * w * std::sin(w * t1), 1.01 * w * w * e / 12);
  }
}

// ---- Signal buffer ----------------------------------------------------------------------

TEST(SignalBuffer, AlignsAStepFedThroughDifferentDelays) {
  const std::array<int, 4> delays{0, 3, 7, 5};
  SignalBuffer buffer(delays, 2);
  EXPECT_EQ(buffer.total_delay(), 7);
  std::vector<DelayLine> upstream;
  for (int d : delays) upstream.emplace_back(d);  // the filters' delays
  std::array<double, 4> in{}, out{};
  for (int n = 0; n < 40; ++n) {
    const double x = n >= 10 ? 1.0 : 0.0;
    for (std::size_t k = 0; k < 4; ++k) in[k] = upstream[k].push(x * static_cast<double>(k + 1));
    buffer.push(in, out);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(out[k], n - 7 >= 10 ? static_cast<double>(k + 1) : 0.0) << "channel " << k << " at " << n;
    }
  }
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(buffer.delay(k) + buffer.arrival_delay(k), buffer.total_delay());
}

TEST(SignalBuffer, LeavesRoomForASlowerEstimator) {
  const std::array<int, 2> delays{0, 3};
  const SignalBuffer buffer(delays, 20);
  EXPECT_EQ(buffer.total_delay(), 20);
  EXPECT_EQ(buffer.delay(0), 20);
  EXPECT_EQ(buffer.delay(1), 17);
}

TEST(Preprocessor, AlignsFilteredUnfilteredAndEstimatedStepsToTheSameInstant) {
  for (const int estimator_delay : {0, 30, 120}) {
    PreprocessorSettings settings;
    settings.estimator_delay_samples = estimator_delay;
    Preprocessor pre(referenceLike(), kRate, settings);
    EXPECT_EQ(pre.total_delay_samples(), std::max(56, estimator_delay));
    constexpr int kStep = 200;  // the input sample where every signal steps
    for (int k = 0; k < 600; ++k) {
      OnboardSample s;
      s.mass_kg = 300;
      const bool after = k >= kStep;
      s.ax_mps2 = after ? 1.0 : 0.0;    // low-pass, delay M
      s.roll_rad = after ? 0.1 : 0.0;   // unfiltered
      s.p_ft_Pa = after ? 1e5 : 0.0;
      // The estimator reports the step `estimator_delay` samples late.
      s.slope_rad = k - estimator_delay >= kStep ? 0.05 : 0.0;
      const PreprocessedSample p = pre.push(s);
      EXPECT_EQ(p.index, k - pre.total_delay_samples());
      if (p.index == kStep - 1) {
        EXPECT_LT(p.ax_mps2, 0.5);  // a sampled step is centred half a sample before it
        EXPECT_EQ(p.roll_rad, 0.0);
        EXPECT_EQ(p.p_ft_Pa, 0.0);
        EXPECT_EQ(p.slope_rad, 0.0);
      }
      if (p.index == kStep) {
        EXPECT_GT(p.ax_mps2, 0.5);
        EXPECT_EQ(p.roll_rad, 0.1);
        EXPECT_EQ(p.p_ft_Pa, 1e5);
        EXPECT_EQ(p.slope_rad, 0.05);
      }
    }
  }
}

TEST(Preprocessor, HighPassedTravelIsTheWheelTravelAndLosesItsStaticPart) {
  const VehicleParameters v = referenceLike();
  Preprocessor pre(v, kRate);
  const double w = 2 * kPi * 13.0;  // wheel hop
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    OnboardSample s;
    s.mass_kg = 300;
    s.s_ft_m = v.velocity_ratio_front * (0.04 + 0.002 * std::sin(w * k / kRate));  // static + hop
    const PreprocessedSample p = pre.push(s);
    if (p.index > 200) {
      const double t = static_cast<double>(p.index) / kRate;
      worst = std::max(worst, std::abs(p.travel_accel_ft_mps2 + 0.002 * w * w * std::sin(w * t)));
    }
  }
  // The second difference's truncation error at 13 Hz, 100 Hz is (w Δt)²/12 ≈ 5.6 %.
  EXPECT_LT(worst, 0.002 * w * w * 0.07);
}

// ---- Wheel forces -----------------------------------------------------------------------

TEST(WheelForces, AtRestOnTheFlatTheAxleLoadsFollowTheLeverRule) {
  const VehicleParameters v = referenceLike();
  for (const double m : {330.0, 424.0}) {
    OnboardSample s;
    s.az_mps2 = kG;
    s.mass_kg = m;
    s.s_ft_m = 0.03;
    s.s_rr_m = 0.02;
    const WheelForces f = settled(v, s);
    // Sprung mass at b from the rear axle, unsprung masses on their wheels.
    const double m_s = m - v.unsprung_mass_front_kg - v.unsprung_mass_rear_kg;
    const double front = m_s * kG * v.cog_to_rear_axle_m / v.wheelbase_m + v.unsprung_mass_front_kg * kG;
    EXPECT_NEAR(f.front.Fz_N, front, 1e-9);
    EXPECT_NEAR(f.rear.Fz_N, m * kG - front, 1e-9);
    EXPECT_NEAR(f.front.Fz_N + f.rear.Fz_N, m * kG, 1e-9);
    EXPECT_NEAR(f.front.Fz_N, f.common.normal_N * f.common.cog_to_rear_m / v.wheelbase_m, 1e-9);
    EXPECT_NEAR(f.front.Fx_N, 0.0, 1e-9);
    EXPECT_NEAR(f.rear.Fx_N, 0.0, 1e-9);
    EXPECT_NEAR(f.front.Fy_N, 0.0, 1e-9);
    EXPECT_NEAR(f.rear.Fyz_N, f.rear.Fz_N, 1e-9);
  }
}

TEST(WheelForces, HeldOnASlopeTheBrakesCarryTheSlopeForce) {
  const VehicleParameters v = referenceLike();
  const double alpha = 0.1, m = 330;
  OnboardSample s;
  s.ax_mps2 = kG * std::sin(alpha);  // the IMU reads the grade
  s.az_mps2 = kG * std::cos(alpha);
  s.slope_rad = alpha;
  s.mass_kg = m;
  s.p_ft_Pa = 10e5;
  s.p_rr_Pa = 10e5;
  const WheelForces f = settled(v, s);
  EXPECT_NEAR(f.front.Fx_N + f.rear.Fx_N, m * kG * std::sin(alpha), 1e-9);
  EXPECT_NEAR(f.front.Fz_N + f.rear.Fz_N, m * kG * std::cos(alpha), 1e-9);
  EXPECT_NEAR(f.common.inertial_N, 0.0, 1e-9);
  // Uphill the front unloads: ΔF_z,ft = −m g sin α h / p.
  EXPECT_NEAR(f.front.z.slope_N, -m * kG * std::sin(alpha) * v.cog_height_m / v.wheelbase_m, 1e-9);
}

TEST(WheelForces, ConstantDecelerationTransfersMAHOverPToTheFront) {
  VehicleParameters v = referenceLike();
  v.drag_coefficient_kg_per_m = 0.0;
  const double m = 330, a = 6.0;
  OnboardSample rest;
  rest.az_mps2 = kG;
  rest.mass_kg = m;
  rest.omega_ft_radps = rest.omega_rr_radps = 40;  // rolling, wheels at constant speed
  const WheelForces f0 = settled(v, rest);
  OnboardSample braking = rest;
  braking.ax_mps2 = -a;
  const WheelForces f = settled(v, braking);
  const double transfer = m * a * v.cog_height_m / v.wheelbase_m;
  EXPECT_NEAR(f.front.Fz_N - f0.front.Fz_N, transfer, 1e-9);
  EXPECT_NEAR(f.rear.Fz_N - f0.rear.Fz_N, -transfer, 1e-9);
  EXPECT_NEAR(f.front.z.inertial_N, transfer, 1e-9);
  EXPECT_NEAR(f.front.Fz_N + f.rear.Fz_N, m * kG, 1e-9);
}

TEST(WheelForces, BrakeForceIsTheBrakeMomentOverTheRadiusAndRollingResistanceFollowsFz) {
  const VehicleParameters v = referenceLike();
  OnboardSample s;
  s.az_mps2 = kG;
  s.ax_mps2 = -5;
  s.mass_kg = 330;
  s.omega_ft_radps = s.omega_rr_radps = 50;  // ω ≫ ω_s
  s.p_ft_Pa = 40e5;
  s.p_rr_Pa = 10e5;
  const WheelForces f = settled(v, s);
  const double dir = 50 / std::hypot(50.0, 0.5);
  EXPECT_NEAR(f.front.x.brake_N, -v.brake_coefficient_front_Nm_per_Pa * 40e5 / v.wheel_radius_front_m * dir, 1e-9);
  EXPECT_NEAR(f.rear.x.brake_N, -v.brake_coefficient_rear_Nm_per_Pa * 10e5 / v.wheel_radius_rear_m * dir, 1e-9);
  EXPECT_NEAR(f.front.x.rolling_resistance_N, -v.rolling_resistance * f.front.Fz_N * dir, 1e-9);
  EXPECT_NEAR(f.front.Fx_N, f.front.x.brake_N + f.front.x.rolling_resistance_N, 1e-9);  // ω̇ = 0
}

TEST(WheelForces, SteadyCorneringGivesFyOverFzEqualToTanRollOnEachWheel) {
  VehicleParameters v = referenceLike();
  v.drag_coefficient_kg_per_m = 0.0;
  const double m = 330;
  for (const double roll_deg : {-40.0, -15.0, 10.0, 30.0, 45.0}) {
    const double phi = roll_deg * kPi / 180;
    OnboardSample s;
    s.roll_rad = phi;
    s.az_mps2 = kG / std::cos(phi);  // weight and centrifugal force in the vehicle plane
    s.mass_kg = m;
    s.v_mps = 20;
    const WheelForces f = settled(v, s);
    for (const WheelForce* w : {&f.front, &f.rear}) {
      EXPECT_NEAR(w->Fy_N / w->Fz_N, std::tan(phi), 1e-12) << roll_deg;
      EXPECT_NEAR(w->Fyz_N, w->Fz_N / std::cos(phi), 1e-9) << roll_deg;
    }
    EXPECT_NEAR(f.front.Fz_N + f.rear.Fz_N, m * kG, 1e-9);  // eq. 2.37: a_z = g
    EXPECT_NEAR(f.common.centrifugal_N, m * kG * std::tan(phi), 1e-9);
  }
}

TEST(WheelForces, RollAccelerationReducesTheCentrifugalForceByIxOverH) {
  const VehicleParameters v = referenceLike();
  PreprocessedSample p;
  p.mass_kg = 330;
  p.az_mps2 = kG;
  p.roll_rad = 0.3;
  p.cog_height_m = v.cog_height_m * std::cos(0.3);
  p.cog_depth_m = v.cog_height_m * std::sin(0.3);
  p.roll_accel_radps2 = 2.0;
  const WheelForces f = WheelForceModel(v).compute(p);
  EXPECT_NEAR(f.common.roll_moment_Nm, v.roll_inertia_kgm2 * 2.0, 1e-12);  // eq. 2.42
  EXPECT_NEAR(f.common.centrifugal_N, 330 * kG * std::tan(0.3) - 80.0 / p.cog_height_m, 1e-9);  // eq. 2.43
}

TEST(WheelForces, UnsprungMassForceFromTheWheelsAcceleration) {
  const VehicleParameters v = referenceLike();
  PreprocessedSample p;
  p.mass_kg = 330;
  p.az_mps2 = kG;
  p.roll_rad = 0.2;
  p.travel_accel_ft_mps2 = 30.0;  // wheel accelerating up towards the body
  p.travel_accel_rr_mps2 = -10.0;
  const WheelForces f = WheelForceModel(v).compute(p);
  EXPECT_NEAR(f.front.z.unsprung_N, 26 * 30.0 * std::cos(0.2), 1e-9);  // eq. 2.44, 2.50
  EXPECT_NEAR(f.front.y.unsprung_N, 26 * 30.0 * std::sin(0.2), 1e-9);  // eq. 2.52
  EXPECT_NEAR(f.rear.z.unsprung_N, -32 * 10.0 * std::cos(0.2), 1e-9);  // eq. 2.45, 2.51
}

TEST(WheelForces, SteadyTractionIsTorqueTimesOverallRatioAndEfficiency) {
  const VehicleParameters v = referenceLike();
  const TractionForce f = tractionForce(v, 100.0, 2, 0.0);
  EXPECT_NEAR(f.steady_state_N, 100.0 * 2.977 * 2.91 * 0.92 / 0.31, 1e-9);  // eq. 2.14
  EXPECT_EQ(f.rotational_mass_N, 0.0);
  // Rotational mass: (I_e + I_t + I_f/i_t² + I_rr/i_tf²) u² v̇ with v̇ = ω̇ r.
  const double i_tf = 2.977 * 2.91, u = i_tf / 0.31, vdot = 2.0;
  const double rotational = (0.05 + 0.01 + 0.02 / (2.977 * 2.977) + 0.8 / (i_tf * i_tf)) * u * u * vdot;
  EXPECT_NEAR(tractionForce(v, 0.0, 2, vdot / 0.31).rotational_mass_N, -rotational, 1e-9);
  EXPECT_EQ(tractionForce(v, 100.0, 0, 0.0).steady_state_N, 0.0);  // neutral
}

TEST(WheelForces, BatchEstimatesLieOnTheInputTimeBase) {
  const VehicleParameters v = referenceLike();
  std::vector<OnboardSample> ride(500);
  for (std::size_t k = 0; k < ride.size(); ++k) {
    ride[k].mass_kg = 330;
    ride[k].az_mps2 = kG;
    ride[k].roll_rad = k >= 250 ? 0.2 : 0.0;  // unfiltered: shows the alignment exactly
  }
  const std::vector<WheelForces> f = estimateWheelForces(ride, v, kRate);
  ASSERT_EQ(f.size(), ride.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(f[k].index, static_cast<std::int64_t>(k));
    EXPECT_EQ(f[k].front.Fy_N != 0.0, k >= 250) << k;
  }
}

}  // namespace
}  // namespace ridescope::loads
