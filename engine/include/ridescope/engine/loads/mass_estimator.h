#pragma once
// Mass estimator of section 2.3.3: an extended Kalman filter on x_m = (v, Θ), Θ = 1/m
// (eq. 2.21), process model eq. 2.25–2.27 with the inputs u_m = (F_T, α) (eq. 2.28) and
// the measurement z_m = v (eq. 2.29). The Jacobians A_m, W_m, H_m, N_m (eq. 2.30–2.34) are
// separate functions of MassModel so that tests can hold them against central differences.
//
// Online: one sample in, the state updated.
//
// On/off logic (section 2.3.3): the EKF runs only on valid acceleration events,
//   |yaw rate| < max_yaw_rate_radps,  F_T > min_traction_force_N,
//   |dF_T/dt| < max_traction_force_rate_N_per_s (filtered difference quotient),
// and, to ask for excitation, v̇ > min_acceleration_mps2 and a driveline that is engaged
// (a gear, no slipping clutch). The conditions must hold `reactivation_delay_s` before the
// filter updates. While off, Θ and P_ΘΘ are held and the velocity state follows the
// measurement (v := z, P_vv := R_m, P_vΘ := 0).
//
// A running mean (a first-order filter over valid-event time, time constant
// running_mean_time_constant_s, averaging uniformly while it holds fewer samples than one
// time constant) smooths the EKF's mass; mass_kg() is that running mean, the start value
// m_0 until the first valid event. A load can only change while the motorcycle stands: after
// `reopen_after_standstill_s` of standstill the filter re-opens (P_ΘΘ back to its initial
// value, the running mean restarts from the next valid event, converged() false again);
// a value ≤ 0 disables this and leaves adaptation to the random walk of Θ alone.
//
// converged(): the running mean changed by less than convergence_max_change (relative)
// over the last convergence_window_s of valid-event time, and the EKF's relative standard
// deviation of m is below convergence_max_relative_std.

#include "ridescope/engine/vehicle.h"

#include <Eigen/Core>

#include <deque>

namespace ridescope::loads {

// The process and measurement models of eq. 2.22–2.29 and their Jacobians eq. 2.32–2.34.
struct MassModel {
  static constexpr int V = 0;      // state index: velocity v, m/s
  static constexpr int THETA = 1;  // state index: reciprocal mass Θ = 1/m, 1/kg
  // Process noise indices of q_m (eq. 2.26–2.27, 2.25).
  static constexpr int Q_TRACTION = 0;  // q_m1: relative error of F_T
  static constexpr int Q_WIND = 1;      // q_m2: wind speed, m/s
  static constexpr int Q_SLOPE = 2;     // q_m3: slope error, rad
  static constexpr int Q_THETA = 3;     // q_m4: random walk of Θ, 1/kg
  static constexpr double kGravity = 9.81;

  using State = Eigen::Vector2d;
  using Noise = Eigen::Vector4d;

  double drag_kg_per_m = 0.0;     // κ, eq. 2.16
  double rolling_resistance = 0.0; // f_r, eq. 2.16

  // eq. 2.25–2.27: x_k = f(x_k−1, u_k−1, q_k−1) with time step s.
  State f(const State& x, double traction_force_N, double slope_rad, const Noise& q, double s) const;
  // eq. 2.29: z = h(x, r) = v + r.
  double h(const State& x, double r = 0.0) const;
  // eq. 2.32: A_m = ∂f/∂x at q = 0.
  Eigen::Matrix2d jacobianA(const State& x, double traction_force_N, double slope_rad, double s) const;
  // eq. 2.33: W_m = ∂f/∂q at q = 0 (2 × 4).
  Eigen::Matrix<double, 2, 4> jacobianW(const State& x, double traction_force_N, double slope_rad,
                                        double s) const;
  // eq. 2.34: H_m = ∂h/∂x, N_m = ∂h/∂r.
  Eigen::RowVector2d jacobianH() const;
  double jacobianN() const;
  // eq. 2.23: Γ = F_T − κ v², Λ = sin α + f_r cos α (noise-free).
  double gamma(double traction_force_N, double v_mps) const;
  double lambda(double slope_rad) const;
};

struct MassEstimatorTuning {
  // Process noise q_m of eq. 2.26–2.27 as standard deviations per sample.
  double traction_force_relative_std = 0.05;  // q_m1, fraction of F_T
  double wind_speed_std_mps = 1.0;            // q_m2
  double slope_std_rad = 0.01;                // q_m3
  // q_m4 as a spectral density: Var q_m4 = density · s (random walk of Θ), over valid-event
  // time. The mass changes while riding only as fuel burns (some 20 kg a tank, three hours,
  // a fifth of it in valid events: (20/330²)² / 2000 s ≈ 1.5e-11); a new load comes at a
  // standstill, where the filter re-opens (reopen_after_standstill_s). 1e-10 let Θ follow
  // each event's own error (held slope, wind) by ±5 % on the mass ride of Figure 2.11.
  double reciprocal_mass_density_per_kg2_s = 1e-11;
  // R_m: variance of the measured speed (as R_s of the slope estimator).
  double velocity_noise_variance_m2_per_s2 = 0.01;
  // Initial standard deviation of Θ around 1/m_0.
  double initial_reciprocal_mass_std_per_kg = 0.005;
  // On/off logic.
  double max_yaw_rate_radps = 0.10;
  double min_traction_force_N = 300.0;
  double max_traction_force_rate_N_per_s = 1500.0;
  double traction_force_rate_filter_time_constant_s = 0.1;
  double min_acceleration_mps2 = 0.3;
  double reactivation_delay_s = 0.3;
  // Running mean over valid-event time.
  double running_mean_time_constant_s = 30.0;
  // Standstill re-opening (see above); ≤ 0 disables it.
  double standstill_speed_mps = 0.3;
  double reopen_after_standstill_s = 5.0;
  // converged().
  double convergence_window_s = 20.0;
  double convergence_max_change = 0.02;
  double convergence_max_relative_std = 0.05;
};

struct MassInput {
  double dt_s = 0.01;
  double traction_force_N = 0.0;  // F_T, eq. 2.14
  bool traction_valid = true;     // the driveline is engaged (Driveline::engaged())
  double v_mps = 0.0;             // v, ABS
  double vdot_mps2 = 0.0;         // v̇ from the wheel speeds
  double slope_rad = 0.0;         // α from the SlopeEstimator
  double yaw_rate_radps = 0.0;    // ω_z, IMU
};

class MassEstimator {
 public:
  using State = MassModel::State;
  using Covariance = Eigen::Matrix2d;

  // κ, f_r and m_0 = initial_mass_kg from the vehicle.
  explicit MassEstimator(const VehicleParameters& vehicle, MassEstimatorTuning tuning = {});

  double step(const MassInput& in);  // returns mass_kg()
  void reset();

  double mass_kg() const { return mean_kg_; }              // running mean (m_0 at first)
  double mass_variance_kg2() const;                        // Var m ≈ Var Θ / Θ⁴
  bool converged() const { return converged_; }
  double valid_event_time_s() const { return valid_time_s_; }
  bool active() const { return active_; }

  // Internals for the views.
  double ekf_mass_kg() const { return 1.0 / x_(MassModel::THETA); }
  const State& state() const { return x_; }
  const Covariance& covariance() const { return P_; }
  double traction_force_rate_N_per_s() const { return force_rate_; }
  double innovation_mps() const { return innovation_; }
  bool conditions_met() const { return conditions_met_; }
  const MassModel& model() const { return model_; }
  const MassEstimatorTuning& tuning() const { return tuning_; }

 private:
  void reopen();
  void updateConvergence();

  MassModel model_;
  MassEstimatorTuning tuning_;
  double initial_mass_kg_;
  State x_;
  Covariance P_;
  bool initialised_ = false;
  bool active_ = false;
  bool conditions_met_ = false;
  bool converged_ = false;
  double since_conditions_s_ = 0.0;
  double standstill_s_ = 0.0;
  double valid_time_s_ = 0.0;
  double last_force_ = 0.0;
  double force_rate_ = 0.0;
  double innovation_ = 0.0;
  double prev_force_ = 0.0;
  double prev_slope_ = 0.0;
  double mean_kg_;
  double mean_time_s_ = 0.0;        // valid-event time in the running mean since (re)opening
  double next_history_s_ = 0.0;
  std::deque<std::pair<double, double>> history_;  // (valid-event time, running mean)
};

}  // namespace ridescope::loads
