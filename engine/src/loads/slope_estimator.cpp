#include "ridescope/engine/loads/slope_estimator.h"

#include <algorithm>
#include <cmath>

namespace ridescope::loads {
namespace {
constexpr double kGravity = 9.81;  // g of eq. 2.3, m/s²
}

// a_x without the body's pitch on its springs (see the header): (a_x − g C κ v²) / (1 + m g C).
double SlopeEstimator::correctedAx(const SlopeInput& in) const {
  const double C = tuning_.pitch_compliance_rad_per_N;
  if (C == 0.0) return in.ax_mps2;
  return (in.ax_mps2 - kGravity * C * tuning_.compliance_drag_kg_per_m * in.v_mps * in.v_mps) /
         (1.0 + tuning_.compliance_mass_kg * kGravity * C);
}

SlopeEstimator::SlopeEstimator(SlopeEstimatorTuning tuning) : tuning_(tuning) { reset(); }

void SlopeEstimator::reset() {
  x_.setZero();
  P_.setZero();
  P_(V, V) = tuning_.initial_velocity_variance_m2_per_s2;
  P_(PHI, PHI) = tuning_.initial_slope_variance;
  initialised_ = false;
  active_ = false;
  conditions_met_ = false;
  since_conditions_s_ = 0.0;
  last_v_ = 0.0;
  vdot_mps2_ = 0.0;
  innovation_ = 0.0;
  prev_ax_ = 0.0;
  xa_.setZero();
  Pa_.setZero();
  Pa_(B, B) = tuning_.ax_offset_initial_std_mps2 * tuning_.ax_offset_initial_std_mps2;
  alt_initialised_ = false;
  since_alt_update_s_ = 0.0;
  altitude_innovation_ = 0.0;
  gm_dt_s_ = -1.0;
  gm_phi_ = 1.0;
}

// ---- The a_x offset from the GPS altitude (header comment) ------------------------------

SlopeEstimator::AltitudeState SlopeEstimator::altitudeModel(const AltitudeState& x, double ax_mps2,
                                                            double v_prev_mps, double v_mps, double dt_s,
                                                            double gps_error_time_constant_s) {
  const double v_mean = 0.5 * (v_prev_mps + v_mps);
  AltitudeState next;
  next(H) = x(H) + dt_s * v_mean * (ax_mps2 - x(B)) / kGravity -
            (v_mps * v_mps - v_prev_mps * v_prev_mps) / (2.0 * kGravity);
  next(B) = x(B);
  next(E) = std::exp(-dt_s / gps_error_time_constant_s) * x(E);
  return next;
}

Eigen::Matrix3d SlopeEstimator::altitudeSystemMatrix(double v_prev_mps, double v_mps, double dt_s,
                                                     double gps_error_time_constant_s) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  A(H, B) = -dt_s * 0.5 * (v_prev_mps + v_mps) / kGravity;
  A(E, E) = std::exp(-dt_s / gps_error_time_constant_s);
  return A;
}

// z_h = h + e (+ r_h).
Eigen::RowVector3d SlopeEstimator::altitudeMeasurementMatrix() { return {1.0, 0.0, 1.0}; }

double SlopeEstimator::ax_offset_std_mps2() const { return std::sqrt(std::max(Pa_(B, B), 0.0)); }

void SlopeEstimator::stepAltitude(const SlopeInput& in, double ax_corrected, double v_prev) {
  const double dt = in.dt_s;
  const double tau = tuning_.gps_altitude_error_time_constant_s;
  const double sigma_e = tuning_.gps_altitude_error_std_m;
  const double r = tuning_.gps_altitude_noise_std_m * tuning_.gps_altitude_noise_std_m;
  const bool fix = std::isfinite(in.altitude_m);
  if (!alt_initialised_) {
    if (!fix) return;
    // The first fix: h = z − e − r_h with e ~ N(0, σ_e²), so Var h = σ_e² + R_h, Cov(h, e) = −σ_e².
    xa_(H) = in.altitude_m;
    xa_(E) = 0.0;
    Pa_(H, H) = sigma_e * sigma_e + r;
    Pa_(E, E) = sigma_e * sigma_e;
    Pa_(H, E) = Pa_(E, H) = -sigma_e * sigma_e;
    Pa_(H, B) = Pa_(B, H) = Pa_(E, B) = Pa_(B, E) = 0.0;
    alt_initialised_ = true;
    since_alt_update_s_ = 0.0;
    return;
  }
  // Prediction, x = f_h(x), P = A_h P A_hᵀ + Q_h. A_h (altitudeSystemMatrix) is the identity
  // but for A(H, B) and A(E, E): P is updated in place by those two (same result, fewer flops).
  if (dt != gm_dt_s_) {
    gm_dt_s_ = dt;
    gm_phi_ = std::exp(-dt / tau);
  }
  const double a = -dt * 0.5 * (v_prev + in.v_mps) / kGravity;
  const double phi = gm_phi_;
  const double v_mean = 0.5 * (v_prev + in.v_mps);
  xa_(H) += dt * v_mean * (ax_corrected - xa_(B)) / kGravity -
            (in.v_mps * in.v_mps - v_prev * v_prev) / (2.0 * kGravity);
  xa_(E) *= phi;
  Pa_.row(H) += a * Pa_.row(B);
  Pa_.col(H) += a * Pa_.col(B);
  Pa_.row(E) *= phi;
  Pa_.col(E) *= phi;
  Pa_(H, H) += tuning_.altitude_process_density_m2_per_s * dt;
  Pa_(B, B) += tuning_.ax_offset_process_density_m2_per_s5 * dt;
  Pa_(E, E) += sigma_e * sigma_e * (1.0 - phi * phi);
  since_alt_update_s_ += dt;
  altitude_innovation_ = 0.0;
  if (!fix || since_alt_update_s_ + 1e-9 < tuning_.gps_altitude_update_interval_s) return;
  // Correction with the GPS altitude (scalar innovation).
  since_alt_update_s_ = 0.0;
  const Eigen::RowVector3d Hh = altitudeMeasurementMatrix();
  altitude_innovation_ = in.altitude_m - Hh * xa_;
  const double S = (Hh * Pa_ * Hh.transpose())(0, 0) + r;
  const Eigen::Vector3d K = Pa_ * Hh.transpose() / S;
  xa_ += K * altitude_innovation_;
  const Eigen::Matrix3d IKH = Eigen::Matrix3d::Identity() - K * Hh;
  Pa_ = IKH * Pa_ * IKH.transpose() + K * r * K.transpose();  // Joseph form
}

// eq. 2.7: A_s = [1 −s g; 0 1].
Eigen::Matrix2d SlopeEstimator::systemMatrix(double dt_s) {
  Eigen::Matrix2d A;
  A << 1.0, -dt_s * kGravity, 0.0, 1.0;
  return A;
}

// eq. 2.7: B_s = [s; 0].
Eigen::Vector2d SlopeEstimator::inputMatrix(double dt_s) { return {dt_s, 0.0}; }

// eq. 2.8: H_s = [1 0].
Eigen::RowVector2d SlopeEstimator::measurementMatrix() { return {1.0, 0.0}; }

SlopeEstimate SlopeEstimator::step(const SlopeInput& in) {
  const double dt = in.dt_s;
  if (!initialised_ || !(dt > 0.0)) {
    x_(V) = in.v_mps;
    last_v_ = in.v_mps;
    prev_ax_ = correctedAx(in);
    initialised_ = true;
    if (!alt_initialised_) stepAltitude(in, prev_ax_, in.v_mps);
    return {slope_rad(), slope_variance_rad2(), active_, xa_(B)};
  }
  const double ax_now = correctedAx(in);
  const double v_prev = last_v_;
  stepAltitude(in, ax_now, v_prev);

  // v̇ from the wheel speed, low-pass filtered (thesis-notes.md: not raw a_x).
  const double raw_vdot = (in.v_mps - v_prev) / dt;
  last_v_ = in.v_mps;
  const double a = dt / (tuning_.acceleration_filter_time_constant_s + dt);
  vdot_mps2_ += a * (raw_vdot - vdot_mps2_);

  // On/off logic of section 2.3.1.
  conditions_met_ = std::abs(in.yaw_rate_radps) < tuning_.max_yaw_rate_radps &&
                    std::abs(vdot_mps2_) < tuning_.max_acceleration_mps2;
  since_conditions_s_ = conditions_met_ ? since_conditions_s_ + dt : 0.0;
  active_ = conditions_met_ && since_conditions_s_ >= tuning_.reactivation_delay_s;

  const double R = tuning_.velocity_noise_variance_m2_per_s2;
  if (active_) {
    // Prediction, eq. 2.7 (explicit Euler of eq. 2.3 with a_x|k−1 as in eq. 2.4).
    const Eigen::Matrix2d A = systemMatrix(dt);
    // u_s = a_x|k−1 less the offset b̂ (0 without GPS altitude).
    x_ = A * x_ + inputMatrix(dt) * (prev_ax_ - xa_(B));
    Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
    Q(V, V) = tuning_.velocity_process_density_m2_per_s3 * dt;
    Q(PHI, PHI) = tuning_.slope_process_density_per_s * dt;
    P_ = A * P_ * A.transpose() + Q;
    // Correction with z_s = v, eq. 2.8 (scalar innovation: S is 1×1).
    const Eigen::RowVector2d H = measurementMatrix();
    innovation_ = in.v_mps - H * x_;
    const double S = (H * P_ * H.transpose())(0, 0) + R;
    const Eigen::Vector2d K = P_ * H.transpose() / S;
    x_ += K * innovation_;
    // Joseph form keeps P symmetric and positive.
    const Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
    x_(PHI) = std::clamp(x_(PHI), -0.99, 0.99);
  } else {
    // Held: Φ and P_ΦΦ unchanged; the velocity state follows the measurement.
    x_(V) = in.v_mps;
    P_(V, V) = R;
    P_(V, PHI) = P_(PHI, V) = 0.0;
    innovation_ = 0.0;
  }
  prev_ax_ = ax_now;
  return {slope_rad(), slope_variance_rad2(), active_, xa_(B)};
}

double pitchCompliance_rad_per_N(const VehicleParameters& vehicle) {
  const double p = vehicle.wheelbase_m;
  return vehicle.cog_height_m / (p * p) *
         (1.0 / vehicle.stiffness_front_N_per_m + 1.0 / vehicle.stiffness_rear_N_per_m);
}

SlopeEstimatorTuning withPitchCompliance(SlopeEstimatorTuning tuning, const VehicleParameters& vehicle,
                                         double mass_kg) {
  tuning.pitch_compliance_rad_per_N = pitchCompliance_rad_per_N(vehicle);
  tuning.compliance_mass_kg = mass_kg;
  tuning.compliance_drag_kg_per_m = vehicle.drag_coefficient_kg_per_m;
  return tuning;
}

double SlopeEstimator::slope_rad() const { return std::asin(x_(PHI)); }

double SlopeEstimator::slope_variance_rad2() const {
  // α = asin Φ: dα/dΦ = 1/√(1 − Φ²), so Var α = Var Φ / (1 − Φ²).
  const double phi = x_(PHI);
  return P_(PHI, PHI) / (1.0 - phi * phi);
}

}  // namespace ridescope::loads
