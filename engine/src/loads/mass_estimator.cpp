#include "ridescope/engine/loads/mass_estimator.h"

#include <algorithm>
#include <cmath>

namespace ridescope::loads {

// ---- MassModel -------------------------------------------------------------------------

double MassModel::gamma(double traction_force_N, double v_mps) const {
  return traction_force_N - drag_kg_per_m * v_mps * v_mps;  // eq. 2.23
}

double MassModel::lambda(double slope_rad) const {
  return std::sin(slope_rad) + rolling_resistance * std::cos(slope_rad);  // eq. 2.23
}

MassModel::State MassModel::f(const State& x, double traction_force_N, double slope_rad, const Noise& q,
                              double s) const {
  const double v = x(V);
  const double theta = x(THETA);
  // eq. 2.26: Γ_k−1 = F_T (1 + q_m1) − κ (v + q_m2)².
  const double vw = v + q(Q_WIND);
  const double Gamma = traction_force_N * (1.0 + q(Q_TRACTION)) - drag_kg_per_m * vw * vw;
  // eq. 2.27: Λ_k−1 = sin(α + q_m3) + f_r cos(α + q_m3).
  const double Lambda = lambda(slope_rad + q(Q_SLOPE));
  // eq. 2.25.
  State next;
  next(V) = v + s * (theta * Gamma - kGravity * Lambda);
  next(THETA) = theta + q(Q_THETA);
  return next;
}

double MassModel::h(const State& x, double r) const { return x(V) + r; }  // eq. 2.29

Eigen::Matrix2d MassModel::jacobianA(const State& x, double traction_force_N, double /*slope_rad*/,
                                     double s) const {
  // eq. 2.32: A_m = [1 − 2κ s v Θ, s Γ; 0, 1].
  const double v = x(V);
  const double theta = x(THETA);
  Eigen::Matrix2d A;
  A << 1.0 - 2.0 * drag_kg_per_m * s * v * theta, s * gamma(traction_force_N, v), 0.0, 1.0;
  return A;
}

Eigen::Matrix<double, 2, 4> MassModel::jacobianW(const State& x, double traction_force_N, double slope_rad,
                                                 double s) const {
  // eq. 2.33: W_m = [s Θ F_T, −2 s κ Θ v, −s g (cos α − f_r sin α), 0; 0, 0, 0, 1].
  const double v = x(V);
  const double theta = x(THETA);
  Eigen::Matrix<double, 2, 4> W = Eigen::Matrix<double, 2, 4>::Zero();
  W(V, Q_TRACTION) = s * theta * traction_force_N;
  W(V, Q_WIND) = -2.0 * s * drag_kg_per_m * theta * v;
  W(V, Q_SLOPE) = -s * kGravity * (std::cos(slope_rad) - rolling_resistance * std::sin(slope_rad));
  W(THETA, Q_THETA) = 1.0;
  return W;
}

Eigen::RowVector2d MassModel::jacobianH() const { return {1.0, 0.0}; }  // eq. 2.34
double MassModel::jacobianN() const { return 1.0; }                     // eq. 2.34

// ---- MassEstimator ---------------------------------------------------------------------

MassEstimator::MassEstimator(const VehicleParameters& vehicle, MassEstimatorTuning tuning)
    : tuning_(tuning), initial_mass_kg_(vehicle.initial_mass_kg > 0.0 ? vehicle.initial_mass_kg : 100.0),
      mean_kg_(initial_mass_kg_) {
  model_.drag_kg_per_m = vehicle.drag_coefficient_kg_per_m;
  model_.rolling_resistance = vehicle.rolling_resistance;
  reset();
}

void MassEstimator::reset() {
  x_ << 0.0, 1.0 / initial_mass_kg_;
  P_.setZero();
  P_(MassModel::V, MassModel::V) = tuning_.velocity_noise_variance_m2_per_s2;
  P_(MassModel::THETA, MassModel::THETA) =
      tuning_.initial_reciprocal_mass_std_per_kg * tuning_.initial_reciprocal_mass_std_per_kg;
  initialised_ = false;
  active_ = false;
  conditions_met_ = false;
  converged_ = false;
  since_conditions_s_ = 0.0;
  standstill_s_ = 0.0;
  valid_time_s_ = 0.0;
  last_force_ = 0.0;
  force_rate_ = 0.0;
  innovation_ = 0.0;
  prev_force_ = 0.0;
  prev_slope_ = 0.0;
  mean_kg_ = initial_mass_kg_;
  mean_time_s_ = 0.0;
  next_history_s_ = 0.0;
  history_.clear();
}

void MassEstimator::reopen() {
  const double s0 = tuning_.initial_reciprocal_mass_std_per_kg;
  P_(MassModel::THETA, MassModel::THETA) = std::max(P_(MassModel::THETA, MassModel::THETA), s0 * s0);
  P_(MassModel::V, MassModel::THETA) = P_(MassModel::THETA, MassModel::V) = 0.0;
  mean_time_s_ = 0.0;
  converged_ = false;
  history_.clear();
  next_history_s_ = valid_time_s_;
}

double MassEstimator::mass_variance_kg2() const {
  // m = 1/Θ: dm/dΘ = −1/Θ², so Var m ≈ Var Θ / Θ⁴.
  const double theta = x_(MassModel::THETA);
  return P_(MassModel::THETA, MassModel::THETA) / (theta * theta * theta * theta);
}

void MassEstimator::updateConvergence() {
  if (valid_time_s_ >= next_history_s_) {
    history_.emplace_back(valid_time_s_, mean_kg_);
    next_history_s_ = valid_time_s_ + 1.0;
  }
  while (history_.size() > 1 && history_[1].first <= valid_time_s_ - tuning_.convergence_window_s) {
    history_.pop_front();
  }
  bool steady = !history_.empty() && valid_time_s_ - history_.front().first >= tuning_.convergence_window_s;
  for (const auto& [t, m] : history_) {
    if (std::abs(m - mean_kg_) > tuning_.convergence_max_change * mean_kg_) steady = false;
  }
  const double rel_std = std::sqrt(mass_variance_kg2()) / ekf_mass_kg();
  converged_ = steady && rel_std < tuning_.convergence_max_relative_std;
}

double MassEstimator::step(const MassInput& in) {
  const double dt = in.dt_s;
  if (!initialised_ || !(dt > 0.0)) {
    x_(MassModel::V) = in.v_mps;
    last_force_ = in.traction_force_N;
    prev_force_ = in.traction_force_N;
    prev_slope_ = in.slope_rad;
    initialised_ = true;
    return mass_kg();
  }

  // dF_T/dt: filtered difference quotient.
  const double raw_rate = (in.traction_force_N - last_force_) / dt;
  last_force_ = in.traction_force_N;
  const double a = dt / (tuning_.traction_force_rate_filter_time_constant_s + dt);
  force_rate_ += a * (raw_rate - force_rate_);

  // Standstill: the load may change.
  if (tuning_.reopen_after_standstill_s > 0.0) {
    if (std::abs(in.v_mps) < tuning_.standstill_speed_mps) {
      standstill_s_ += dt;
      if (standstill_s_ >= tuning_.reopen_after_standstill_s &&
          standstill_s_ - dt < tuning_.reopen_after_standstill_s) {
        reopen();
      }
    } else {
      standstill_s_ = 0.0;
    }
  }

  // On/off logic of section 2.3.3.
  conditions_met_ = in.traction_valid && std::abs(in.yaw_rate_radps) < tuning_.max_yaw_rate_radps &&
                    in.traction_force_N > tuning_.min_traction_force_N &&
                    std::abs(force_rate_) < tuning_.max_traction_force_rate_N_per_s &&
                    in.vdot_mps2 > tuning_.min_acceleration_mps2;
  since_conditions_s_ = conditions_met_ ? since_conditions_s_ + dt : 0.0;
  active_ = conditions_met_ && since_conditions_s_ >= tuning_.reactivation_delay_s;

  const double R = tuning_.velocity_noise_variance_m2_per_s2;
  if (active_) {
    // Prediction with u_m|k−1 = (F_T, α)|k−1 (eq. 2.25, 2.28) and P = A P Aᵀ + W Q Wᵀ.
    const Eigen::Matrix2d A = model_.jacobianA(x_, prev_force_, prev_slope_, dt);
    const Eigen::Matrix<double, 2, 4> W = model_.jacobianW(x_, prev_force_, prev_slope_, dt);
    Eigen::Vector4d q_var;
    q_var(MassModel::Q_TRACTION) = tuning_.traction_force_relative_std * tuning_.traction_force_relative_std;
    q_var(MassModel::Q_WIND) = tuning_.wind_speed_std_mps * tuning_.wind_speed_std_mps;
    q_var(MassModel::Q_SLOPE) = tuning_.slope_std_rad * tuning_.slope_std_rad;
    q_var(MassModel::Q_THETA) = tuning_.reciprocal_mass_density_per_kg2_s * dt;
    x_ = model_.f(x_, prev_force_, prev_slope_, MassModel::Noise::Zero(), dt);
    P_ = A * P_ * A.transpose() + W * q_var.asDiagonal() * W.transpose();
    // Correction with z_m = v (eq. 2.29, 2.34): S = H P Hᵀ + N R Nᵀ, a 1 × 1 matrix.
    const Eigen::RowVector2d H = model_.jacobianH();
    const double N = model_.jacobianN();
    innovation_ = in.v_mps - model_.h(x_);
    const double S = (H * P_ * H.transpose())(0, 0) + N * R * N;
    const Eigen::Vector2d K = P_ * H.transpose() / S;
    x_ += K * innovation_;
    const Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * (N * R * N) * K.transpose();  // Joseph form
    // Θ stays physical: between 1/5000 kg and 1/20 kg.
    x_(MassModel::THETA) = std::clamp(x_(MassModel::THETA), 1.0 / 5000.0, 1.0 / 20.0);

    // Running mean over valid-event time.
    valid_time_s_ += dt;
    mean_time_s_ += dt;
    const double w = std::max(dt / tuning_.running_mean_time_constant_s, dt / mean_time_s_);
    mean_kg_ += std::min(w, 1.0) * (ekf_mass_kg() - mean_kg_);
    updateConvergence();
  } else {
    x_(MassModel::V) = in.v_mps;
    P_(MassModel::V, MassModel::V) = R;
    P_(MassModel::V, MassModel::THETA) = P_(MassModel::THETA, MassModel::V) = 0.0;
    innovation_ = 0.0;
  }
  prev_force_ = in.traction_force_N;
  prev_slope_ = in.slope_rad;
  return mass_kg();
}

}  // namespace ridescope::loads
