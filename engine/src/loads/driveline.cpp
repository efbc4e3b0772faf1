#include "ridescope/engine/loads/driveline.h"

#include <cmath>
#include <numbers>

namespace ridescope::loads {

Driveline::Driveline(const VehicleParameters& vehicle, DrivelineTuning tuning)
    : vehicle_(vehicle), tuning_(tuning) {}

void Driveline::reset() {
  out_ = {};
  initialised_ = false;
  last_omega_ = 0.0;
  stage1_ = 0.0;
  omega_dot_ = 0.0;
}

double Driveline::vehicle_acceleration_mps2() const { return omega_dot_ * vehicle_.wheel_radius_rear_m; }

// u = i_tf / r_rr, i_tf = i_t i_f (eq. 2.13).
double Driveline::transmissionCoefficient_per_m(int gear) const {
  const auto i_t = vehicle_.gearRatio(gear);
  if (!i_t) return 0.0;
  return *i_t * vehicle_.final_drive_ratio / vehicle_.wheel_radius_rear_m;
}

// (I_e + I_t + I_f / i_t² + I_rr / i_tf²) u² of eq. 2.14.
double Driveline::rotationalMass_kg(int gear) const {
  const auto i_t = vehicle_.gearRatio(gear);
  if (!i_t) return 0.0;
  const double i_tf = *i_t * vehicle_.final_drive_ratio;
  const double u = i_tf / vehicle_.wheel_radius_rear_m;
  const double I = vehicle_.engine_inertia_kgm2 + vehicle_.transmission_inertia_kgm2 +
                   vehicle_.final_drive_inertia_kgm2 / (*i_t * *i_t) +
                   vehicle_.wheel_inertia_rear_kgm2 / (i_tf * i_tf);
  return I * u * u;
}

DrivelineOutput Driveline::step(const DrivelineInput& in) {
  const double dt = in.dt_s;
  // ω̇_rr: difference quotient through two first-order low-passes.
  if (!initialised_ || !(dt > 0.0)) {
    last_omega_ = in.omega_rr_radps;
    initialised_ = true;
  } else {
    const double raw = (in.omega_rr_radps - last_omega_) / dt;
    last_omega_ = in.omega_rr_radps;
    const double a = dt / (tuning_.wheel_acceleration_filter_time_constant_s + dt);
    stage1_ += a * (raw - stage1_);
    omega_dot_ += a * (stage1_ - omega_dot_);
  }

  out_ = {};
  const auto i_t = vehicle_.gearRatio(in.gear);
  if (!i_t) return out_;  // neutral: no traction

  const double u = transmissionCoefficient_per_m(in.gear);
  const double vdot = vehicle_acceleration_mps2();  // eq. 2.13: ω̇_rr = v̇ / r_rr
  // eq. 2.14: steady-state part and the losses to the rotational mass.
  out_.steady_state_force_N = in.engine_torque_Nm * u * vehicle_.driveline_efficiency;
  out_.inertia_force_N = rotationalMass_kg(in.gear) * vdot;
  out_.traction_force_N = out_.steady_state_force_N - out_.inertia_force_N;

  bool engaged = in.omega_rr_radps >= tuning_.min_wheel_speed_radps;
  if (engaged && std::isfinite(in.engine_speed_rpm) && in.engine_speed_rpm >= 0.0) {
    const double omega_e = in.engine_speed_rpm * 2.0 * std::numbers::pi / 60.0;
    const double omega_from_wheel = *i_t * vehicle_.final_drive_ratio * in.omega_rr_radps;
    engaged = std::abs(omega_e - omega_from_wheel) <= tuning_.max_clutch_slip * omega_from_wheel;
  }
  out_.engaged = engaged;
  return out_;
}

}  // namespace ridescope::loads
