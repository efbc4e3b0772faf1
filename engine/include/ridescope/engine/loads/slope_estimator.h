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

#include "ridescope/engine/vehicle.h"

#include <Eigen/Core>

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
};

struct SlopeEstimate {
  double slope_rad = 0.0;
  double slope_variance_rad2 = 0.0;
  bool active = false;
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

  // The model of eq. 2.7–2.8, for tests and views.
  static Eigen::Matrix2d systemMatrix(double dt_s);   // A_s
  static Eigen::Vector2d inputMatrix(double dt_s);    // B_s
  static Eigen::RowVector2d measurementMatrix();      // H_s

 private:
  double correctedAx(const SlopeInput& in) const;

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
};

}  // namespace ridescope::loads
