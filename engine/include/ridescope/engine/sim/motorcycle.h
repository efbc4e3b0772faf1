#pragma once
// The ride simulator's motorcycle: in-plane vertical dynamics (the 4 DOF of eq. 3.15–3.18,
// made non-linear by the laws of sim_extras.h), longitudinal dynamics with the driveline of
// eq. 2.9–2.14, the external forces of eq. 2.38–2.55 and spinning wheels with slipping
// tyres, and a controller that turns a demanded acceleration into torque, gear and brakes.
//
// Frames and signs.
//   * Road frame: x along the road (forward), z normal to the road plane (up); the road
//     rises with slope α > 0. Vertical coordinates live in the vehicle's plane of symmetry,
//     which is tilted by the roll angle φ; in it gravity acts with g cos α / cos φ (the
//     cornering equilibrium: weight and centrifugal force add up in the vehicle plane).
//   * z_s, z_ft, z_rr: up positive, 0 = the unloaded vehicle on undeflected tyres at road
//     elevation 0 with the suspension fully extended. Θ: pitch of the sprung mass, nose up.
//   * Wheel travel t: compression positive, 0 = fully extended (t_ft = z_ft − z_s − (p−b)Θ,
//     i.e. −s_ft of eq. 3.27). Sensor travel = β · t (eq. 4.2).
//   * Wheel forces: F_x along the road, F_z normal to the road plane, F_y in the road
//     plane across the vehicle (positive towards the inside of the curve for φ > 0).
//
// Integration: classic RK4 with a fixed step (1 ms by default). The stiffest parts are the
// bump stops (20–45 Hz with the wheel as the rubber progresses), wheel hop (≈ 13 Hz) and the wheel-spin/slip mode
// (real eigenvalue ≈ −1600 1/s at the slip-speed floor, see SimExtras); RK4 is stable
// for λ dt < 2.78. The road input is linearly interpolated between the value of the
// previous step and the value passed now (a one-step delay), so its rate is continuous
// within the step. Driveline engagement and the standstill clamp are decided once a step.
//
// The load (rider, passenger, luggage) is lumped in the sprung mass at the COG, as in the
// linear model (linear_inplane.h).

#include "ridescope/engine/sim/sim_extras.h"
#include "ridescope/engine/vehicle.h"

#include <array>

namespace ridescope::sim {

struct MotorcycleInputs {
  double engine_torque_Nm = 0.0;      // T_e ≥ 0 (internal engine torque)
  int gear = 1;                       // 0 neutral, 1 … number of gears
  double brake_pressure_ft_Pa = 0.0;  // p_ft, eq. 2.48
  double brake_pressure_rr_Pa = 0.0;  // p_rr, eq. 2.49
  double slope_rad = 0.0;             // α, uphill positive
  double road_ft_m = 0.0;             // road elevation under the front wheel (at s)
  double road_rr_m = 0.0;             // road elevation under the rear wheel (at s − p)
  double roll_rad = 0.0;              // φ, from the rider model
  double roll_rate_radps = 0.0;       // φ̇
};

struct MotorcycleState {
  double s_m = 0.0;    // distance travelled along the road
  double v_mps = 0.0;  // speed along the road
  double zs_m = 0.0, theta_rad = 0.0, zft_m = 0.0, zrr_m = 0.0;
  double zs_rate_mps = 0.0, theta_rate_radps = 0.0, zft_rate_mps = 0.0, zrr_rate_mps = 0.0;
  double omega_ft_radps = 0.0, omega_rr_radps = 0.0;  // wheel spin
  bool at_rest = false;  // held by the brakes at standstill
};

struct MotorcycleOutputs {
  double v_mps = 0.0;
  double s_m = 0.0;
  double omega_ft_radps = 0.0, omega_rr_radps = 0.0;
  double n_engine_rpm = 0.0;
  bool clutch_slipping = false;
  // Specific force an IMU at the COG measures along vehicle X and Z (m/s²): ≈ g sin α
  // along X at constant speed uphill, ≈ g along Z at rest. The IMU is mounted level with
  // the road at the static equilibrium of the load given at construction (flat road, at
  // rest); it turns with the body's pitch from there.
  double ax_mps2 = 0.0, az_mps2 = 0.0;
  double accel_mps2 = 0.0;         // v̇, the vehicle's own acceleration
  double pitch_rate_radps = 0.0;   // Θ̇, nose up positive
  double pitch_rad = 0.0;          // Θ
  // Wheel travel at the wheel, compression positive, 0 = fully extended.
  double travel_ft_m = 0.0, travel_rr_m = 0.0;
  // What the suspension sensors report: β · wheel travel (eq. 4.2), compression positive.
  double s_ft_m = 0.0, s_rr_m = 0.0;
  // Wheel forces in the road frame, N (eq. 2.50–2.55 are their estimates).
  double Fx_ft_N = 0.0, Fx_rr_N = 0.0;
  double Fy_ft_N = 0.0, Fy_rr_N = 0.0;
  double Fz_ft_N = 0.0, Fz_rr_N = 0.0;
};

class Motorcycle {
 public:
  using Inputs = MotorcycleInputs;
  using State = MotorcycleState;
  using Outputs = MotorcycleOutputs;

  Motorcycle(const VehicleParameters& vehicle, double load_kg, const SimExtras& extras = {});

  // Rider, passenger and luggage in kg (lumped at the COG). Takes effect at once; call
  // settle() for the new equilibrium or let the dynamics find it.
  void setLoad(double load_kg);
  double load_kg() const { return load_kg_; }
  double totalMass_kg() const { return m_total_; }
  double sprungMass_kg() const { return m_sprung_; }

  // Puts the vehicle in static equilibrium for `in` (road elevations, slope, roll) at the
  // current speed, with free-rolling wheels and zero vertical rates; fills the enveloping
  // windows with the current road elevations.
  void settle(const Inputs& in = {});
  // Sets the speed (and free-rolling wheel speeds) without touching the vertical state.
  void setSpeed(double v_mps);

  void step(double dt_s, const Inputs& in);

  // How far ahead of each wheel the caller may evaluate the road for a delay-free tyre
  // envelope (SimExtras::envelope_half_width_m; 0 without enveloping), m.
  double roadLookahead_m() const { return ex_.tyre_enveloping ? ex_.envelope_half_width_m : 0.0; }

  const State& state() const { return state_; }
  // The outputs at the current state for the last inputs (costs one model evaluation).
  Outputs outputs() const;

  // Mechanical energy of the vertical dynamics in the vehicle plane: kinetic energy of the
  // three bodies, the springs' and tyres' stored work and the potential of gravity, J.
  // Constant over time when every damper is zero and the vehicle stands still.
  double verticalEnergy_J() const;

  // The effective mass of the longitudinal motion in `gear` with the clutch engaged
  // (gear 0: neutral): m + Σ I / r², with the driveline inertias of eq. 2.14 reflected to
  // the rear wheel.
  double equivalentMass_kg(int gear) const;

  const SpringLaw& springFront() const { return spring_ft_; }
  const SpringLaw& springRear() const { return spring_rr_; }
  const DamperLaw& damperFront() const { return damper_ft_; }
  const DamperLaw& damperRear() const { return damper_rr_; }
  const VehicleParameters& vehicle() const { return veh_; }
  const SimExtras& extras() const { return ex_; }

  static constexpr double kGravity = 9.81;

 private:
  static constexpr int kStates = 12;
  using Vec = std::array<double, kStates>;

  // Precomputed once a step from the inputs.
  struct StepContext {
    double g_plane = kGravity;  // g cos α / cos φ
    double g_sin = 0.0;         // g sin α
    double cos_roll = 1.0, sin_roll = 0.0;
    double h = 0.0;             // moment arm of the longitudinal forces, h_cog cos φ
    double drive_torque_Nm = 0.0;   // at the rear wheel
    double inertia_rr_kgm2 = 0.0;   // rear wheel plus the driveline coupled to it
    double brake_ft_Nm = 0.0, brake_rr_Nm = 0.0;
    double spin_scale_ft = 1.0, spin_scale_rr = 1.0;  // ω_s of the brake smoothing, rad/s
    bool hold = false;          // standstill clamp active
    bool clutch_slipping = false;
    double engine_rpm = 0.0;
  };
  struct Road {
    double z_ft, rate_ft, z_rr, rate_rr;
  };
  struct Forces {
    double F_sus_ft, F_sus_rr;
    double Fx_ft, Fx_rr, Fz_ft, Fz_rr, Fy_ft, Fy_rr;
  };

  // Upper envelope of a rigid circle over the road samples of one window (sim_extras.h).
  class Envelope {
   public:
    void reset(double s_m, double z_m, double half_width_m);
    double push(double s_m, double z_m, double half_width_m, double radius_m);

   private:
    static constexpr int kSize = 80;  // > 2w / (w / 32) samples
    std::array<double, kSize> s_{}, z_{};
    int newest_ = 0, count_ = 0;
  };

  void derivative(const Vec& y, const StepContext& ctx, const Road& road, Vec& dy, Forces* forces) const;
  StepContext context(const Inputs& in, double omega_rr) const;
  Vec pack() const;
  void unpack(const Vec& y);
  void rebuildLaws();

  VehicleParameters veh_;
  SimExtras ex_;
  double load_kg_ = 0.0;
  double m_total_ = 0.0, m_sprung_ = 0.0;
  SpringLaw spring_ft_, spring_rr_;
  DamperLaw damper_ft_, damper_rr_;

  State state_;
  Inputs last_in_;
  StepContext last_ctx_;
  Envelope env_ft_, env_rr_;
  double road_ft_ = 0.0, road_rr_ = 0.0;            // effective road at the current time
  double road_rate_ft_ = 0.0, road_rate_rr_ = 0.0;  // over the last step
  double imu_pitch0_rad_ = 0.0;                      // body pitch at which the IMU is level
};

// ---------------------------------------------------------------------------------------
// Longitudinal controller: a demanded acceleration → engine torque, gear and brake
// pressures.
//   * Force demand F = m_eq a_cmd + κ v² + f_r m g cos α + m g sin α (eq. 2.14–2.16), with
//     m_eq the equivalent mass of the current gear and a_cmd = a_dem + K_v (v_ref − v),
//     v_ref the integral of a_dem (kept within ±1 m/s of v and ≥ 0): a feedforward with a
//     speed feedback that removes model errors.
//   * F ≥ 0: T_e = F r_rr / (i_t i_f µ_eff), limited to [0, T_max(n)] (eq. 2.14).
//   * F < 0: no engine torque; the brakes share −F front/rear (70/30), p = share · F r / c
//     (eq. 2.48–2.49).
//   * Stopping (below 0.5 m/s with a_dem ≤ 0): at least enough brake to hold on the slope.
//   * Gears: first below 2 m/s (the motorcycle's clutch slips at low engine speed); up at
//     6000 1/min, down at 2500 1/min, at most one shift per shift_hold_s.
//   * Torque curve T_max(n): 60 N m at 1000 1/min rising linearly to 125 N m at 3000, flat to
//     7000, falling linearly to 100 N m at 9000, 0 above the 9500 1/min limiter.
struct ControllerSettings {
  double torque_low_Nm = 60.0, low_rpm = 1000.0;
  double torque_max_Nm = 125.0, plateau_start_rpm = 3000.0, plateau_end_rpm = 7000.0;
  double torque_high_Nm = 100.0, high_rpm = 9000.0, limiter_rpm = 9500.0;
  double upshift_rpm = 6000.0, downshift_rpm = 2500.0;
  double launch_speed_mps = 2.0;
  double shift_hold_s = 0.5;
  double front_brake_share = 0.7;
  double speed_gain_per_s = 2.0;  // K_v
  double max_brake_pressure_Pa = 2.0e7;
  // Below hold_speed_mps with a_dem ≤ 0 the brakes hold at least m g |sin α| + hold_margin m g.
  double hold_speed_mps = 0.5;
  double hold_margin = 0.2;
};

struct ControlCommand {
  double engine_torque_Nm = 0.0;
  int gear = 1;
  double brake_pressure_ft_Pa = 0.0;
  double brake_pressure_rr_Pa = 0.0;
};

class LongitudinalController {
 public:
  LongitudinalController(const VehicleParameters& vehicle, double total_mass_kg, const ControllerSettings& settings = {});

  void setMass(double total_mass_kg) { mass_kg_ = total_mass_kg; }
  // Forget the speed reference and the shift timer; start in the gear for `v_mps`.
  void reset(double v_mps);
  ControlCommand update(double dt_s, double a_dem_mps2, double v_mps, double slope_rad);

  double maxTorque_Nm(double engine_rpm) const;
  // Engine speed in `gear` at road speed v with the clutch engaged.
  double engineRpm(int gear, double v_mps) const;
  int gear() const { return gear_; }
  const ControllerSettings& settings() const { return set_; }

 private:
  VehicleParameters veh_;
  ControllerSettings set_;
  double mass_kg_ = 0.0;
  int gear_ = 1;
  double since_shift_s_ = 1e9;
  double v_ref_ = 0.0;
};

}  // namespace ridescope::sim
