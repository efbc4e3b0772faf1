#pragma once
// Road slope estimator of section 2.3.1: a linear Kalman filter on the state
// x_s = (v, Φ), Φ = sin α (eq. 2.2), driven by the IMU's longitudinal acceleration a_x
// (vehicle X, includes g sin α) and measured by the ABS speed v (eq. 2.3–2.8).
//
// Online: one sample in, the state updated; an ECU could run it.
//
// On/off logic (section 2.3.1): the filter runs only while |yaw rate| and |v̇| are below
// their thresholds. v̇ is the vehicle's own acceleration, differentiated from the wheel
// speed v and low-pass filtered, not raw a_x (thesis-notes.md: a_x carries g sin α and a
// test on it would switch the estimator off on every steep grade). After the conditions
// hold again the filter waits `reactivation_delay_s` (pitch motion from braking or
// accelerating decays) before it updates.
//
// While off: Φ and its variance P_ΦΦ are held (no prediction, no process noise: nothing is
// learnt about Φ, and nothing is forgotten either); the velocity state follows the
// measurement (v := z, P_vv := R_s, P_vΦ := 0) so that the filter restarts without a
// transient. slope_rad() delivers the last valid value meanwhile.
//
// Pitch compliance. The thesis assumes a rigid motorcycle, so that the pitch of the IMU is
// the road slope (Figure 2.4). On springs, the ground's longitudinal force
// F_x = m (v̇ + g sin α) + κ v² transfers the load F_x h / p from one wheel to the other and
// pitches the body by θ = C F_x, C = h / p² (1/k_ft + 1/k_rr); the IMU then reads
// a_x ≈ (v̇ + g sin α)(1 + m g C) + g C κ v². With a compliance C > 0 the filter takes as its
// input the specific force with that pitch removed, (a_x − g C κ v²) / (1 + m g C), and
// eq. 2.2–2.8 hold as printed. C = 0 is the thesis' rigid motorcycle; pitchCompliance()
// gives C from the vehicle's springs.
//
// Offset of a_x (an extension of eq. 2.2–2.8, not in the thesis). A real IMU has a constant
// offset b on a_x (mounting, calibration), and the filter of eq. 2.2–2.8 cannot tell it
// from slope: Φ settles at sin α + b/g (0.05 m/s² read as 0.5 percentage points of grade,
// which over a mountain road is metres of elevation and, through eq. 2.17, a few per cent of
// mass). The speed alone cannot see b; the GPS altitude can, over a long horizon. When a
// ride carries GPS altitude (SlopeInput::altitude_m finite at the fixes, channels.md `alt`),
// a second linear KF runs beside the first on x_h = (h, b, e):
//   h_k = h_k−1 + s v̄ (a_x|k − b)/g − (v_k² − v_k−1²)/(2g),   v̄ = (v_k−1 + v_k)/2,
//   b_k = b_k−1 + q_b,   e_k = exp(−s/τ) e_k−1 + q_e,   z_h = h + e + r_h (the GPS altitude).
// The altitude model is eq. 2.1 integrated along the road, ḣ = v sin α = v (a_x − b − v̇)/g,
// with the v̇ term integrated exactly (v v̇ = d(v²/2)/dt): it needs no differentiated speed
// and holds in curves and under braking too, so h runs on while the slope filter is off.
// e is the GPS altitude's slowly wandering error (first-order Gauss–Markov, τ and its std
// from the tuning), so that a GPS error lasting a minute is not read as offset; b is learnt
// from how the IMU's altitude drifts from the GPS over kilometres. The slope filter then
// takes a_x − b̂ as its input u_s of eq. 2.7, and eq. 2.2–2.8 hold as printed. Without GPS
// altitude (NaN), b̂ stays 0 and the filter is the thesis' one, sample for sample.

#include "ridescope/engine/vehicle.h"

#include <Eigen/Core>

#include <limits>

namespace ridescope::loads {

struct SlopeEstimatorTuning {
  // R_s of eq. 2.6: variance of the measured speed v (thesis: 0.01).
  double velocity_noise_variance_m2_per_s2 = 0.01;
  // Q_s of eq. 2.5 as spectral densities (Q_s = diag(q_v, q_Φ) · s, rate-independent):
  // velocity model error (a_x noise, pitch) and the random walk of Φ (how fast the grade
  // may change along the road).
  double velocity_process_density_m2_per_s3 = 1e-3;
  double slope_process_density_per_s = 2e-4;
  // Initial state variances; the start value of Φ is 0 (flat).
  double initial_velocity_variance_m2_per_s2 = 0.01;
  double initial_slope_variance = 0.01;
  // On/off logic: |yaw rate| and |v̇| must stay below these.
  double max_yaw_rate_radps = 0.10;
  double max_acceleration_mps2 = 0.4;
  // Time constant of the first-order low-pass on the differentiated wheel speed (v̇ for
  // the on/off test).
  double acceleration_filter_time_constant_s = 0.2;
  // Time the conditions must hold again before the filter updates.
  double reactivation_delay_s = 0.5;
  // C (rad/N): body pitch per newton of longitudinal ground force; 0 for a rigid motorcycle
  // (the thesis). See pitchCompliance().
  double pitch_compliance_rad_per_N = 0.0;
  // m and κ of the pitch correction: the mass the load transfer acts on and the drag.
  double compliance_mass_kg = 330.0;
  double compliance_drag_kg_per_m = 0.0;

  // The a_x offset from the GPS altitude (see above); used only on rides with altitude.
  // Initial standard deviation of the offset b around 0 (a consumer IMU's offset is a few
  // hundredths of g at most).
  double ax_offset_initial_std_mps2 = 0.1;
  // Random walk of b as a spectral density (Var q_b = density · s): how fast the offset may
  // drift (temperature). 1e-8 lets it wander about 0.006 m/s² in an hour.
  double ax_offset_process_density_m2_per_s5 = 1e-8;
  // Random walk of the IMU altitude h (Var = density · s): a_x noise integrated with v, the
  // pitch left over while braking and accelerating.
  double altitude_process_density_m2_per_s = 0.01;
  // The GPS altitude error e: stationary standard deviation and correlation time of its
  // slow part (Gauss–Markov), and the white noise of one fix.
  double gps_altitude_error_std_m = 3.0;
  double gps_altitude_error_time_constant_s = 60.0;
  double gps_altitude_noise_std_m = 0.5;
  // At most one GPS altitude per this interval is used: fixes closer together (10 Hz GPS,
  // an altitude interpolated onto every sample) carry no independent news.
  double gps_altitude_update_interval_s = 1.0;
};

// C = h / p² · (1/k_ft + 1/k_rr) (wheel rates of Table 3.2): the pitch of the body on its
// springs per newton of longitudinal ground force.
double pitchCompliance_rad_per_N(const VehicleParameters& vehicle);
// The tuning with the vehicle's pitch compliance, drag and `mass_kg` filled in.
SlopeEstimatorTuning withPitchCompliance(SlopeEstimatorTuning tuning, const VehicleParameters& vehicle,
                                         double mass_kg);

struct SlopeInput {
  double dt_s = 0.01;             // s of eq. 2.4: time since the previous sample
  double ax_mps2 = 0.0;           // a_x, IMU, vehicle X
  double v_mps = 0.0;             // v, ABS
  double yaw_rate_radps = 0.0;    // ω_z, IMU
  // GPS altitude (channels.md `alt`) at this sample; NaN between fixes and on rides without
  // GPS (then the filter is the thesis' one).
  double altitude_m = std::numeric_limits<double>::quiet_NaN();
};

struct SlopeEstimate {
  double slope_rad = 0.0;
  double slope_variance_rad2 = 0.0;
  bool active = false;
  double ax_offset_mps2 = 0.0;  // b̂, 0 without GPS altitude
};

class SlopeEstimator {
 public:
  // Named state indices of x_s (eq. 2.2).
  static constexpr int V = 0;
  static constexpr int PHI = 1;
  using State = Eigen::Vector2d;
  using Covariance = Eigen::Matrix2d;

  explicit SlopeEstimator(SlopeEstimatorTuning tuning = {});

  SlopeEstimate step(const SlopeInput& in);
  void reset();

  double slope_rad() const;            // α = asin Φ, last valid value while off
  double slope_variance_rad2() const;  // Var α ≈ Var Φ / (1 − Φ²) (first order)
  // The filter's input: a_x with the pitch on the springs removed (a_x itself for C = 0).
  double corrected_ax_mps2() const { return prev_ax_; }
  bool active() const { return active_; }

  // Internals for the views.
  const State& state() const { return x_; }
  const Covariance& covariance() const { return P_; }
  double phi() const { return x_(PHI); }
  double acceleration_mps2() const { return vdot_mps2_; }  // filtered v̇ of the on/off test
  double innovation_mps() const { return innovation_; }
  bool conditions_met() const { return conditions_met_; }  // before the reactivation delay
  const SlopeEstimatorTuning& tuning() const { return tuning_; }

  // The a_x offset from the GPS altitude (0 and its initial std until the first fix).
  static constexpr int H = 0;   // altitude state indices of x_h: IMU altitude h, m
  static constexpr int B = 1;   // offset b of a_x, m/s²
  static constexpr int E = 2;   // GPS altitude error e, m
  using AltitudeState = Eigen::Vector3d;
  using AltitudeCovariance = Eigen::Matrix3d;
  bool altitude_aided() const { return alt_initialised_; }
  double ax_offset_mps2() const { return xa_(B); }
  double ax_offset_std_mps2() const;
  const AltitudeState& altitude_state() const { return xa_; }
  const AltitudeCovariance& altitude_covariance() const { return Pa_; }
  double altitude_innovation_m() const { return altitude_innovation_; }

  // The altitude model (see the header comment): x_h|k from x_h|k−1 with a_x|k (corrected
  // for pitch) and the speeds v_k−1, v_k; its system matrix A_h = ∂f_h/∂x_h, and H_h.
  static AltitudeState altitudeModel(const AltitudeState& x, double ax_mps2, double v_prev_mps, double v_mps,
                                     double dt_s, double gps_error_time_constant_s);
  static Eigen::Matrix3d altitudeSystemMatrix(double v_prev_mps, double v_mps, double dt_s,
                                              double gps_error_time_constant_s);
  static Eigen::RowVector3d altitudeMeasurementMatrix();

  // The model of eq. 2.7–2.8, for tests and views.
  static Eigen::Matrix2d systemMatrix(double dt_s);   // A_s
  static Eigen::Vector2d inputMatrix(double dt_s);    // B_s
  static Eigen::RowVector2d measurementMatrix();      // H_s

 private:
  double correctedAx(const SlopeInput& in) const;
  void stepAltitude(const SlopeInput& in, double ax_corrected, double v_prev);

  SlopeEstimatorTuning tuning_;
  State x_;
  Covariance P_;
  bool initialised_ = false;
  bool active_ = false;
  bool conditions_met_ = false;
  double since_conditions_s_ = 0.0;
  double last_v_ = 0.0;
  double vdot_mps2_ = 0.0;
  double innovation_ = 0.0;
  double prev_ax_ = 0.0;
  // Altitude filter.
  AltitudeState xa_;
  AltitudeCovariance Pa_;
  bool alt_initialised_ = false;
  double since_alt_update_s_ = 0.0;
  double altitude_innovation_ = 0.0;
  double gm_dt_s_ = -1.0;  // exp(−s/τ) of the GPS error for the last s
  double gm_phi_ = 1.0;
};

}  // namespace ridescope::loads
