// Preprocessor and wheel force calculation (thesis sections 2.3.4, 2.3.6) against closed
// forms: the FIR filters' gains and delay, the signal buffer's alignment, static axle loads,
// load transfer under braking and the cornering equilibrium.

#include "ridescope/engine/loads/fir_filter.h"

#include "ridescope/engine/loads/preprocessor.h"
#include "ridescope/engine/loads/segment_mean.h"
#include "ridescope/engine/loads/signal_buffer.h"
#include "ridescope/engine/loads/wheel_forces.h"
#include "../model/test_vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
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
  // s̈, ω̇_x, θ̈: two more for the 5-point differences (fir_filter.h), one for 3 points.
  EXPECT_EQ(pre.total_delay_samples(), 57);
  PreprocessorSettings three;
  three.derivative_points = 3;
  EXPECT_EQ(Preprocessor(referenceLike(), kRate, three).total_delay_samples(), 56);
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

TEST(FirFilter, RefusesAnEvenHighPassAndACutOffBeyondNyquist) {
  EXPECT_THROW(designWindowedSinc(FirType::HighPass, 6.0, kRate, 10), std::invalid_argument);
  EXPECT_THROW(designWindowedSinc(FirType::LowPass, 6.0, kRate, 0), std::invalid_argument);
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
    settings.imu_frame_mean = false;  // a_x sampled like the others here (the IMU's mean: below)
    Preprocessor pre(referenceLike(), kRate, settings);
    EXPECT_EQ(pre.total_delay_samples(), std::max(57, estimator_delay));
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

TEST(Preprocessor, TheImuFrameMeanArrivesAtTheInstantOfTheSampledSignals) {
  // A ramp x(t) = c t: sampled, it reads c k Δt at sample k; the IMU's mean over the frame
  // (k − 1, k] reads c (k − ½) Δt. After the preprocessor both belong to the same instant.
  const double c = 0.8;
  Preprocessor pre(referenceLike(), kRate);
  for (int k = 0; k < 500; ++k) {
    OnboardSample s;
    s.mass_kg = 330;
    s.ax_mps2 = c * (k - 0.5) / kRate;  // IMU, frame mean
    s.az_mps2 = kG + c * (k - 0.5) / kRate;
    s.pitch_rate_radps = c * (k - 0.5) / kRate;
    s.v_mps = c * k / kRate;  // sampled
    const PreprocessedSample p = pre.push(s);
    if (p.index < 200) continue;
    ASSERT_NEAR(p.ax_mps2, p.v_mps, 1e-9) << p.index;
    ASSERT_NEAR(p.az_raw_mps2 - kG, p.v_mps, 1e-9) << p.index;
    ASSERT_NEAR(p.pitch_rate_radps, p.v_mps, 1e-9) << p.index;
    ASSERT_NEAR(p.pitch_accel_radps2, c, 1e-9) << p.index;
  }
}

TEST(Differentiator, FivePointStencilsAreExactForQuarticsAndKeepTheHighFrequencies) {
  // Fourth-order accurate: exact for a polynomial of degree 4 (first derivative) and of
  // degree 5 (second, by symmetry), delayed by 2 samples.
  Differentiator d1(kRate, 1, 5), d2(kRate, 2, 5);
  EXPECT_EQ(d1.delay_samples(), 2);
  const auto x = [](double t) { return 1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t + 0.25 * t * t * t * t; };
  const auto dx = [](double t) { return 2.0 - 6.0 * t + 1.5 * t * t + t * t * t; };
  const auto ddx = [](double t) { return -6.0 + 3.0 * t + 3.0 * t * t; };
  for (int n = 0; n < 50; ++n) {
    const double y1 = d1.push(x(n / kRate)), y2 = d2.push(x(n / kRate));
    if (n < 4) continue;
    EXPECT_NEAR(y1, dx((n - 2) / kRate), 1e-9) << n;
    EXPECT_NEAR(y2, ddx((n - 2) / kRate), 1e-7) << n;
  }
  // Gain of the second difference at 30 Hz, 100 Hz sampling, against −ω²:
  // 3 points (2 cos θ − 2)/θ², 5 points (−2 cos 2θ + 32 cos θ − 30)/(12 θ²), θ = ω Δt.
  const double theta = 2 * kPi * 30.0 / kRate;
  for (const int points : {3, 5}) {
    Differentiator d(kRate, 2, points);
    double sum2 = 0.0;  // over 400 samples = 120 periods
    for (int n = 0; n < 410; ++n) {
      const double y = d.push(std::sin(theta * n));
      if (n >= 10) sum2 += y * y;
    }
    const double peak = std::sqrt(2.0 * sum2 / 400.0);
    const double expected = points == 3 ? (2 - 2 * std::cos(theta)) / (theta * theta)
                                        : (-2 * std::cos(2 * theta) + 32 * std::cos(theta) - 30) / (-12 * theta * theta);
    EXPECT_NEAR(peak / (theta * theta * kRate * kRate), expected, 1e-9) << points;
    EXPECT_GT(expected, points == 3 ? 0.73 : 0.89);
  }
}

TEST(FirFilter, BandPassHasNoDcAndPassesTheWheelHopBand) {
  const FirFilter bp(designBandPass(1.0, 35.0, kRate, 111));
  EXPECT_NEAR(std::accumulate(bp.coefficients().begin(), bp.coefficients().end(), 0.0), 0.0, 1e-12);
  EXPECT_NEAR(bp.amplitudeResponse(13.0, kRate), 1.0, 0.005);
  EXPECT_NEAR(bp.amplitudeResponse(35.0, kRate), 0.5, 0.02);
  EXPECT_LT(bp.amplitudeResponse(45.0, kRate), 0.005);
  EXPECT_THROW(designBandPass(35.0, 1.0, kRate, 111), std::invalid_argument);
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

TEST(WheelForces, ConstantPitchAccelerationTransfersJOverPBetweenTheAxles) {
  // A rigid sprung mass turning about its COG with θ̈ needs the moment J θ̈ from the axles,
  // a F_ft − b F_rr = J θ̈ with F_ft + F_rr = 0: F_ft = −F_rr = J θ̈ / p. The wheels, guided
  // by the body, accelerate by +a θ̈ (front) and −b θ̈ (rear) and add m_un of that.
  VehicleParameters v = referenceLike();
  v.pitch_inertia_kgm2 = 55.0;
  const double theta_dd = 4.0, phi = 0.3;
  const double a = v.wheelbase_m - v.cog_to_rear_axle_m, b = v.cog_to_rear_axle_m;
  PreprocessedSample p;
  p.mass_kg = 330;
  p.az_mps2 = kG;
  p.roll_rad = phi;
  p.pitch_accel_radps2 = theta_dd;
  const WheelForces f = WheelForceModel(v).compute(p);
  const double front = (55.0 / 1.5 + 26 * a) * theta_dd, rear = -(55.0 / 1.5 + 32 * b) * theta_dd;
  EXPECT_NEAR(f.front.z.pitch_N, front * std::cos(phi), 1e-9);
  EXPECT_NEAR(f.rear.z.pitch_N, rear * std::cos(phi), 1e-9);
  EXPECT_NEAR(f.front.y.pitch_N, front * std::sin(phi), 1e-9);
  EXPECT_NEAR(f.rear.y.pitch_N, rear * std::sin(phi), 1e-9);
  // The sprung part is a pure couple: the axle loads add up to the wheels' own inertia.
  EXPECT_NEAR(f.front.z.pitch_N + f.rear.z.pitch_N, (26 * a - 32 * b) * theta_dd * std::cos(phi), 1e-9);
  // Off, as eq. 2.50–2.51 stand.
  WheelForceSettings off;
  off.pitch_inertia = false;
  EXPECT_EQ(WheelForceModel(v, off).compute(p).front.z.pitch_N, 0.0);
}

TEST(WheelForces, PitchRateRampThroughTheChainGivesItsConstantAcceleration) {
  // ω_y = c t: the linear-phase low-pass passes a ramp unchanged (delayed), its central
  // difference is c exactly, and the load transfer is the closed form above.
  VehicleParameters v = referenceLike();
  v.pitch_inertia_kgm2 = 55.0;
  const double c = 2.5;  // rad/s²
  WheelForceEstimator chain(v, kRate);
  WheelForces f;
  for (int k = 0; k < 400; ++k) {
    OnboardSample s;
    s.mass_kg = 330;
    s.az_mps2 = kG;
    s.pitch_rate_radps = c * k / kRate;
    f = chain.push(s);
  }
  const double a = v.wheelbase_m - v.cog_to_rear_axle_m;
  EXPECT_NEAR(f.front.z.pitch_N, (55.0 / 1.5 + 26 * a) * c, 1e-6);
  // A ride without ω_y has no pitch part.
  WheelForceEstimator without(v, kRate);
  OnboardSample s;
  s.mass_kg = 330;
  s.az_mps2 = kG;
  for (int k = 0; k < 200; ++k) f = without.push(s);
  EXPECT_EQ(f.front.z.pitch_N, 0.0);
  EXPECT_TRUE(std::isfinite(f.front.Fz_N));
}

TEST(WheelForces, ASlippingClutchLeavesTheEngineInertiaOut) {
  const VehicleParameters v = referenceLike();
  const double i_tf = 2.977 * 2.91, u = i_tf / 0.31, omega_dot = -20.0;  // braking, 2nd gear
  const double engaged = (0.05 + 0.01 + 0.02 / (2.977 * 2.977) + 0.8 / (i_tf * i_tf)) * u * u * omega_dot * 0.31;
  const double slipping = (0.01 + 0.02 / (2.977 * 2.977) + 0.8 / (i_tf * i_tf)) * u * u * omega_dot * 0.31;
  EXPECT_NEAR(tractionForce(v, 0.0, 2, omega_dot, true).rotational_mass_N, -engaged, 1e-9);
  EXPECT_NEAR(tractionForce(v, 0.0, 2, omega_dot, false).rotational_mass_N, -slipping, 1e-9);
  // Through the model: the engine speed decides (eq. 2.14 needs n_e = i_tf ω_rr).
  PreprocessedSample p;
  p.mass_kg = 330;
  p.az_mps2 = kG;
  p.gear = 2;
  p.omega_rr_radps = 20.0;
  p.omega_dot_rr_radps2 = omega_dot;
  const double n_wheel = 20.0 * i_tf * 60.0 / (2.0 * kPi);
  const WheelForceModel model(v);
  const double rolling = 20.0 / std::hypot(20.0, 0.5);  // the wheel-at-rest fade (header)
  p.engine_speed_rpm = n_wheel * 1.002;  // within the tolerance of 0.5 %
  EXPECT_NEAR(model.compute(p).rear.x.wheel_dynamics_N, -engaged * rolling, 1e-9);
  p.engine_speed_rpm = 1800.0;  // the engine held at the clutch's speed above the wheel's
  ASSERT_GT(1800.0, n_wheel * 1.005);
  EXPECT_NEAR(model.compute(p).rear.x.wheel_dynamics_N, -slipping * rolling, 1e-9);
  p.engine_speed_rpm = -1.0;  // not logged: coupled
  EXPECT_NEAR(model.compute(p).rear.x.wheel_dynamics_N, -engaged * rolling, 1e-9);
}

TEST(Preprocessor, LowPassedWheelSpeedsGiveTheDecelerationWithoutTheQuantisationNoise) {
  // A constant deceleration of the wheel, quantised to 0.01 rad/s as the ABS sends it: the
  // plain difference quotient jumps by ±0.5 rad/s² per sample, the low-passed one stays at
  // the true ω̇ within the quantum's share left above the cut-off.
  const VehicleParameters v = referenceLike();
  const double omega_dot = -3.37;
  for (const double cutoff : {0.0, 10.0}) {
    PreprocessorSettings settings;
    settings.wheel_speed_cutoff_hz = cutoff;
    settings.wheel_accel_half_width = 0;  // the difference quotient alone
    Preprocessor pre(v, kRate, settings);
    double worst = 0.0;
    for (int k = 0; k < 800; ++k) {
      OnboardSample s;
      s.mass_kg = 330;
      s.omega_ft_radps = 0.01 * std::round((80.0 + omega_dot * k / kRate) / 0.01);
      const PreprocessedSample p = pre.push(s);
      if (p.index > 200) worst = std::max(worst, std::abs(p.omega_dot_ft_radps2 - omega_dot));
    }
    if (cutoff == 0.0) {
      EXPECT_GT(worst, 0.3);
    } else {
      EXPECT_LT(worst, 0.1);
    }
  }
}

// ---- Means within the segments of the commands (segment_mean.h) ------------------------

TEST(SegmentMean, AveragesTheCentredWindowWithoutCrossingAStep) {
  // 1 2 3 4 5 | 10 10 13 ...: a step before the sixth value.
  const std::vector<double> x{1, 2, 3, 4, 5, 10, 10, 13, 13, 10, 10};
  std::vector<bool> step(x.size(), false);
  step[5] = true;
  SegmentMean mean(2);
  EXPECT_EQ(mean.delay_samples(), 2);
  std::vector<double> out;
  for (std::size_t k = 0; k < x.size(); ++k) out.push_back(mean.push(x[k], true, step[k]));
  // out[k] belongs to sample k − 2.
  EXPECT_DOUBLE_EQ(out[2], (1 + 2 + 3) / 3.0);       // sample 0: the ride has no earlier one
  EXPECT_DOUBLE_EQ(out[4], (1 + 2 + 3 + 4 + 5) / 5.0);  // sample 2
  EXPECT_DOUBLE_EQ(out[5], (2 + 3 + 4 + 5) / 4.0);   // sample 3: sample 5 lies behind the step
  EXPECT_DOUBLE_EQ(out[6], (3 + 4 + 5) / 3.0);       // sample 4
  EXPECT_DOUBLE_EQ(out[7], (10 + 10 + 13) / 3.0);    // sample 5: the step's own sample starts its segment
  EXPECT_DOUBLE_EQ(out[10], (10 + 13 + 13 + 10 + 10) / 5.0);  // sample 8
}

TEST(SegmentMean, LeavesUnknownValuesOutAndPassesThroughWithoutAWindow) {
  SegmentMean mean(1);
  EXPECT_EQ(mean.push(99.0, false, false), 0.0);  // before the ride
  EXPECT_DOUBLE_EQ(mean.push(4.0, true, false), 4.0);  // sample 0 (unknown) takes its neighbour's
  EXPECT_DOUBLE_EQ(mean.push(6.0, true, false), 5.0);  // sample 1: 4 and 6
  SegmentMean none(0);
  EXPECT_EQ(none.push(3.5, true, true), 3.5);
  EXPECT_EQ(none.push(-2.0, true, false), -2.0);
  EXPECT_EQ(none.push(7.0, false, false), 0.0);
  EXPECT_THROW(SegmentMean(-1), std::invalid_argument);
}

TEST(Preprocessor, WheelAccelerationIsAveragedWithinTheCommandsButKeepsTheirStep) {
  // The engine torque steps from 20 to 60 N m at sample 300 and the rear wheel's
  // acceleration with it, from 2.37 to 6.37 rad/s²; ω is quantised to 0.01 rad/s as the ABS
  // sends it, so the plain difference quotient reads 2 or 3 (6 or 7) rad/s², 0.63 off. The
  // mean of n difference quotients is off by at most a quantum over n samples: 0.2 rad/s²
  // for the five of a full window, 0.33 for the three next to the step, where each sample
  // keeps its own segment's acceleration (a mean across the step would be 2 rad/s² off).
  const VehicleParameters v = referenceLike();
  auto run = [&](int half_width) {
    PreprocessorSettings settings;
    settings.wheel_accel_half_width = half_width;
    Preprocessor pre(v, kRate, settings);
    std::vector<double> omega_dot(600, 0.0);
    std::vector<double> torque(600, 0.0);
    double omega = 30.0;
    for (int k = 0; k < 600 + pre.total_delay_samples(); ++k) {
      const int j = std::min(k, 599);
      const double a = j < 300 ? 2.37 : 6.37;
      if (k > 0 && k < 600) omega += a / kRate;  // the frame ending at sample k
      OnboardSample s;
      s.mass_kg = 330;
      s.gear = 2;
      s.Te_Nm = j < 300 ? 20.0 : 60.0;
      s.omega_rr_radps = 0.01 * std::round(omega / 0.01);
      const PreprocessedSample p = pre.push(s);
      if (p.index >= 0 && p.index < 600) {
        omega_dot[static_cast<std::size_t>(p.index)] = p.omega_dot_rr_radps2;
        torque[static_cast<std::size_t>(p.index)] = p.Te_Nm;
      }
    }
    double worst = 0.0;
    for (int k = 50; k < 550; ++k) {
      const double truth = k < 300 ? 2.37 : 6.37;
      worst = std::max(worst, std::abs(omega_dot[static_cast<std::size_t>(k)] - truth));
      EXPECT_EQ(torque[static_cast<std::size_t>(k)], k < 300 ? 20.0 : 60.0) << k;
    }
    return worst;
  };
  EXPECT_GT(run(0), 0.6);
  EXPECT_LT(run(2), 0.34);
}

TEST(Preprocessor, VerticalAccelerationKeepsTheWheelHopBandAboveTheCrossover) {
  const VehicleParameters v = referenceLike();
  const double w = 2 * kPi * 13.0;  // wheel hop, above f_c = 6 Hz
  for (const double cutoff : {0.0, 30.0}) {
    PreprocessorSettings settings;
    settings.vertical_accel_cutoff_hz = cutoff;
    Preprocessor pre(v, kRate, settings);
    double peak = 0.0;
    for (int k = 0; k < 800; ++k) {
      OnboardSample s;
      s.mass_kg = 330;
      s.az_mps2 = kG + std::sin(w * k / kRate);
      const PreprocessedSample p = pre.push(s);
      if (p.index > 200) peak = std::max(peak, std::abs(p.az_raw_mps2 - kG));
    }
    if (cutoff == 0.0) {
      EXPECT_LT(peak, 0.005);  // at f_c as Table 2.1: the stop band
    } else {
      EXPECT_NEAR(peak, 1.0, 0.01);
    }
  }
  PreprocessorSettings bad;
  bad.vertical_accel_cutoff_hz = 50.0;  // the Nyquist frequency
  EXPECT_THROW(Preprocessor(v, kRate, bad), std::invalid_argument);
}

TEST(WheelForces, AWheelAtRestAddsNoWheelDynamics) {
  // The sample where the held brakes stop the wheel: ω drops to 0 and the difference
  // quotient reads the stop, but a wheel at rest does not accelerate.
  const VehicleParameters v = referenceLike();
  PreprocessedSample p;
  p.mass_kg = 330;
  p.az_mps2 = kG;
  p.gear = 1;
  p.omega_ft_radps = p.omega_rr_radps = 0.0;
  p.omega_dot_ft_radps2 = p.omega_dot_rr_radps2 = -30.0;
  const WheelForces f = WheelForceModel(v).compute(p);
  EXPECT_EQ(f.front.x.wheel_dynamics_N, 0.0);
  EXPECT_EQ(f.rear.x.wheel_dynamics_N, 0.0);
  // Rolling (ω ≫ ω_s) the part is the full −I ω̇ / r of eq. 2.55.
  p.omega_ft_radps = p.omega_rr_radps = 500.0;
  const double dir = 500.0 / std::hypot(500.0, 0.5);
  EXPECT_NEAR(WheelForceModel(v).compute(p).front.x.wheel_dynamics_N,
              v.wheel_inertia_front_kgm2 * 30.0 / v.wheel_radius_front_m * dir, 1e-9);
}

TEST(Differentiator, TheBackwardDifferenceIsTheMeanOverTheLastInterval) {
  Differentiator d(kRate, 1, 2);
  EXPECT_EQ(d.delay_samples(), 0);
  EXPECT_EQ(d.push(3.0), 0.0);  // primed
  EXPECT_NEAR(d.push(3.5), 50.0, 1e-12);
  EXPECT_NEAR(d.push(3.5), 0.0, 1e-12);
  EXPECT_THROW(Differentiator(kRate, 2, 2), std::invalid_argument);
  // Through the preprocessor the wheel speed's step shows at the sample of the step, not
  // half on the one before (a central difference). No mean within the commands' segments:
  // a step of ω without a step of its commands would be spread over the window.
  PreprocessorSettings plain;
  plain.wheel_accel_half_width = 0;
  Preprocessor pre(referenceLike(), kRate, plain);
  for (int k = 0; k < 300; ++k) {
    OnboardSample s;
    s.mass_kg = 330;
    s.omega_ft_radps = k >= 150 ? 40.0 : 40.5;
    const PreprocessedSample p = pre.push(s);
    if (p.index == 149) {
      EXPECT_EQ(p.omega_dot_ft_radps2, 0.0);
    }
    if (p.index == 150) {
      EXPECT_NEAR(p.omega_dot_ft_radps2, -50.0, 1e-9);
    }
  }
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
