#pragma once
// Stiff driveline model of section 2.3.2 (eq. 2.9–2.14): the traction force F_T at the
// rear wheel from the internal engine torque T_e, the gear and the rear wheel speed ω_rr.
//
//   F_T = T_e u µ_eff − (I_e + I_t + I_f / i_t² + I_rr / i_tf²) u² v̇,   u = i_tf / r_rr,
//
// with v̇ = r_rr ω̇_rr (eq. 2.13). ω̇_rr is the difference quotient of ω_rr through two
// cascaded first-order low-passes (a numerically differentiated, filtered signal).
//
// Neutral and clutch: in gear 0 (or a gear the vehicle does not have) there is no traction,
// F_T = 0 and engaged() is false. When the engine speed is given, a clutch that slips
// (|n_e − i_tf ω_rr| above `max_clutch_slip` of i_tf ω_rr) or a rear wheel slower than
// `min_wheel_speed_radps` also marks the sample as not engaged: F_T is then still
// T_e u µ_eff minus the wheel's inertia, but the mass estimator must not trust it.
//
// Online: one sample in, the state updated.

#include "ridescope/engine/vehicle.h"

namespace ridescope::loads {

struct DrivelineTuning {
  // Time constant of each of the two low-passes on the differentiated ω_rr.
  double wheel_acceleration_filter_time_constant_s = 0.05;
  // Relative clutch slip above which the driveline counts as not engaged (needs n_e).
  double max_clutch_slip = 0.05;
  // Below this rear wheel speed the rolling condition of eq. 2.13 is not trusted.
  double min_wheel_speed_radps = 3.0;
};

struct DrivelineInput {
  double dt_s = 0.01;
  double engine_torque_Nm = 0.0;  // T_e, engine ECU
  int gear = 0;                   // 0 neutral, 1 … n
  double omega_rr_radps = 0.0;    // ω_rr, ABS
  double engine_speed_rpm = -1.0; // n_e; negative or NaN: not available
};

struct DrivelineOutput {
  double traction_force_N = 0.0;      // F_T, eq. 2.14
  double steady_state_force_N = 0.0;  // T_e u µ_eff
  double inertia_force_N = 0.0;       // rotational mass · v̇
  bool engaged = false;
};

class Driveline {
 public:
  explicit Driveline(const VehicleParameters& vehicle, DrivelineTuning tuning = {});

  DrivelineOutput step(const DrivelineInput& in);
  void reset();

  double traction_force_N() const { return out_.traction_force_N; }
  bool engaged() const { return out_.engaged; }
  const DrivelineOutput& output() const { return out_; }
  // Internals for the views.
  double wheel_acceleration_radps2() const { return omega_dot_; }   // ω̇_rr, filtered
  double vehicle_acceleration_mps2() const;                          // v̇ = r_rr ω̇_rr
  // u = i_t i_f / r_rr of eq. 2.13 and the rotational mass of eq. 2.14 for `gear`; 0 in
  // neutral.
  double transmissionCoefficient_per_m(int gear) const;
  double rotationalMass_kg(int gear) const;
  const DrivelineTuning& tuning() const { return tuning_; }

 private:
  VehicleParameters vehicle_;
  DrivelineTuning tuning_;
  DrivelineOutput out_;
  bool initialised_ = false;
  double last_omega_ = 0.0;
  double stage1_ = 0.0;
  double omega_dot_ = 0.0;
};

}  // namespace ridescope::loads
