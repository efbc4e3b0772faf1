#pragma once
// Wheel force calculation of section 2.3.4: the six components F_X, F_Y, F_Z of the front
// and rear wheel (eq. 2.50–2.55) as a superposition of parts from the measured motions of
// the three rigid bodies of Figure 2.7, and the resultants F_YZ = √(F_Y² + F_Z²) in the
// Y-Z plane (section 2.4.3). Every part is kept separately (a struct of parts per component)
// so that each mechanical effect can be seen on its own.
//
// Frames and signs (the thesis' global frame of section 2.2, aligned with the road plane
// and not rolling with the vehicle):
//   * F_X along the road, forward positive (traction > 0, braking < 0);
//   * F_Z normal to the road plane, the road pushing the tyre up positive (a wheel load);
//   * F_Y in the road plane across the vehicle, positive towards the side the vehicle
//     leans to for φ > 0 (the inside of the curve).
// These are the simulator's conventions (motorcycle.h): FX_ft ↔ true_Fx_ft, FY_ft ↔
// true_Fy_ft, FZ_ft ↔ true_Fz_ft and the same for the rear, with no conversion.
// The simulator's vertical dynamics live in the leaned plane of symmetry: its F_Z and F_Y
// are the tyre force of that plane times cos φ and sin φ, and its load transfer from
// longitudinal forces has the arm h_cog cos φ in that plane (so cos²φ in F_Z where eq. 2.50
// has cos φ). The difference matters only when a leaned motorcycle brakes or accelerates
// hard; F_YZ is the same in both.
//
// Where the thesis and physics disagree the code follows physics (thesis-notes.md):
//   * eq. 2.38 F_N = m a_z cos α and eq. 2.39 F_S = m a_z sin α: the IMU's a_z (eq. 2.37)
//     already reads g cos α on a grade, so F_N = m a_z; the slope force is the weight's
//     component along the road, F_S = m g sin α.
//   * eq. 2.41 F_I|X = m a_x: the IMU's a_x includes g sin α (channels.md), which F_S
//     already carries, so the inertial part is F_I|X = m (a_x − g sin α) and F_S + F_I|X
//     = m a_x whatever the slope estimate.
//   * eq. 2.50–2.53 l_cog: the vehicle file's b is the sprung mass' COG (Table 3.2) and
//     F_N is the whole vehicle's; the unsprung masses stand on their own wheels, so
//     l_cog = ((m − m_un,ft − m_un,rr) b + m_un,ft p) / m (the lever rule of all three bodies).
//   * eq. 2.44–2.45: s is the wheel travel, compression positive (preprocessor.h), so that
//     F_un = m_un s̈ adds to the tyre load when the wheel accelerates upwards.
//   * eq. 2.50–2.51 split the sprung mass onto the axles as a rigid body at rest in pitch.
//     Its pitch acceleration θ̈ needs the moment J_s θ̈ from the suspension forces, i.e.
//     ±J_s θ̈ / p on the axle loads (nose up: front up, rear down), and the wheels, guided
//     by the body, follow it with ±m_un l θ̈ (l = p − b front, b rear). Both are the part
//     pitch_N = ±(J_s/p + m_un l) θ̈ cos φ of F_Z (and tan φ of it in F_Y), with θ̈ from the
//     pitch rate ω_y of Table 2.1.
//   * eq. 2.14: the engine's inertia turns with the rear wheel only while the clutch is
//     engaged; with the engine speed logged, a clutch whose engine side runs more than
//     WheelForceSettings::clutch_slip_tolerance off i_tf ω_rr slips and leaves I_e out.
//   * eq. 2.55, 2.14: a wheel at rest (ω / √(ω² + ω_s²) → 0, below) does not accelerate;
//     the wheel-dynamics parts fade out with it, so that the difference quotient of the
//     sample where the held brakes stop the wheel adds no force.
//   * eq. 2.46–2.49, 2.54–2.55: brake and rolling-resistance moments oppose the wheel's
//     rotation; they act with the direction ω / √(ω² + ω_s²), so a wheel at rest carries no
//     brake force from a held lever. At standstill the held brakes carry the slope force
//     instead, shared in the ratio of their capacities c_ft/r_ft : c_rr/r_rr.

#include "ridescope/engine/loads/preprocessor.h"
#include "ridescope/engine/vehicle.h"

#include <cstdint>
#include <span>
#include <vector>

namespace ridescope::loads {

// The forces common to both wheels, eq. 2.38–2.43 (N, N m).
struct ResistanceForces {
  double normal_N = 0.0;         // F_N = m a_z, eq. 2.38
  double slope_N = 0.0;          // F_S = m g sin α, eq. 2.39
  double drag_N = 0.0;           // F_D = κ v|v|, eq. 2.40
  double inertial_N = 0.0;       // F_I|X = m (a_x − g sin α), eq. 2.41
  double roll_moment_Nm = 0.0;   // M_Roll = I_x ω̇_x, eq. 2.42
  double centrifugal_N = 0.0;    // F_C = F_N tan φ − M_Roll / h_cog, eq. 2.43
  double cog_to_rear_m = 0.0;    // l_cog of the whole vehicle
};

// F_Z of one wheel, eq. 2.50–2.51.
struct VerticalParts {
  double normal_N = 0.0;     // F_N l/p (front), F_N (p − l)/p (rear): steady state
  double slope_N = 0.0;      // ∓ F_S h_cog / p
  double drag_N = 0.0;       // ∓ F_D h_cog / p
  double inertial_N = 0.0;   // ∓ F_I|X h_cog / p
  double unsprung_N = 0.0;   // F_un cos φ
  double pitch_N = 0.0;      // ±(J_s/p + m_un l) θ̈ cos φ, pitch inertia (see header)
  double total() const { return normal_N + slope_N + drag_N + inertial_N + unsprung_N + pitch_N; }
};

// F_Y of one wheel, eq. 2.52–2.53.
struct LateralParts {
  double centrifugal_N = 0.0;  // F_C l/p, F_C (p − l)/p
  double slope_N = 0.0;        // ∓ F_S d_cog / p
  double drag_N = 0.0;         // ∓ F_D d_cog / p
  double inertial_N = 0.0;     // ∓ F_I|X d_cog / p
  double unsprung_N = 0.0;     // F_un sin φ
  double pitch_N = 0.0;        // ±(J_s/p + m_un l) θ̈ sin φ
  double total() const { return centrifugal_N + slope_N + drag_N + inertial_N + unsprung_N + pitch_N; }
};

// F_X of one wheel, eq. 2.54–2.55.
struct LongitudinalParts {
  double traction_N = 0.0;        // rear: steady-state traction T_e u µ_eff of eq. 2.14; front: 0
  double wheel_dynamics_N = 0.0;  // front: −I_ft ω̇_ft / r_ft; rear: the rotational mass of eq. 2.14
  double brake_N = 0.0;           // −M_B / r, eq. 2.48–2.49 (the holding force at standstill)
  double rolling_resistance_N = 0.0;  // −F_R = −f_r F_Z, eq. 2.46–2.47
  double total() const { return traction_N + wheel_dynamics_N + brake_N + rolling_resistance_N; }
};

struct WheelForce {
  LongitudinalParts x;
  LateralParts y;
  VerticalParts z;
  double Fx_N = 0.0, Fy_N = 0.0, Fz_N = 0.0;
  double Fyz_N = 0.0;  // √(F_Y² + F_Z²), section 2.4.3
};

struct WheelForces {
  std::int64_t index = 0;  // input sample (PreprocessedSample::index)
  ResistanceForces common;
  WheelForce front, rear;
};

// The driveline model of section 2.3.2: F_T = T_e u µ_eff − (I_e + I_t + I_f/i_t² +
// I_rr/i_tf²) u² v̇ (eq. 2.14, u = i_t i_f / r_rr), with v̇ = ω̇_rr r_rr (eq. 2.13) taken
// from the rear wheel's own speed. In neutral (or a gear the vehicle does not have) only
// the rear wheel and the final drive turn with the wheel and no torque arrives. With
// `engine_coupled` false (a slipping clutch) the torque still arrives but I_e is left out.
struct TractionForce {
  double steady_state_N = 0.0;
  double rotational_mass_N = 0.0;  // −(…) u² v̇
  double total() const { return steady_state_N + rotational_mass_N; }
};
TractionForce tractionForce(const VehicleParameters& vehicle, double engine_torque_Nm, int gear,
                            double omega_dot_rr_radps2, bool engine_coupled = true);

struct WheelForceSettings {
  // ω_s of the direction ω / √(ω² + ω_s²) of the brake and rolling-resistance moments.
  double spin_smoothing_radps = 0.5;
  // Relative difference |n_e − i_tf ω_rr| / (i_tf ω_rr) above which the clutch counts as
  // slipping and the engine's inertia as decoupled (eq. 2.14; needs n_e).
  double clutch_slip_tolerance = 0.005;
  // Whether F_Z and F_Y carry the pitch inertia of the sprung mass (pitch_N, needs ω_y).
  bool pitch_inertia = true;
};

class WheelForceModel {
 public:
  explicit WheelForceModel(const VehicleParameters& vehicle, const WheelForceSettings& settings = {});

  // The wheel forces at the instant of `p` (eq. 2.38–2.55). p.mass_kg must be positive.
  WheelForces compute(const PreprocessedSample& p) const;

  static constexpr double kGravity = 9.81;

 private:
  VehicleParameters veh_;
  WheelForceSettings set_;
};

// The preprocessor and the wheel force model in one online chain: one onboard sample in,
// the wheel forces of input sample index = k − total_delay_samples() out.
class WheelForceEstimator {
 public:
  WheelForceEstimator(const VehicleParameters& vehicle, double sample_rate_hz,
                      const PreprocessorSettings& preprocessing = {}, const WheelForceSettings& forces = {});

  WheelForces push(const OnboardSample& in);
  void reset() { pre_.reset(); }
  int total_delay_samples() const { return pre_.total_delay_samples(); }
  const Preprocessor& preprocessor() const { return pre_; }

 private:
  Preprocessor pre_;
  WheelForceModel model_;
};

// Batch: the wheel forces of every input sample on the input time base (result[k] belongs
// to samples[k]). The online chain's delay is compensated by feeding the last sample
// total_delay_samples() more times (held at the end).
std::vector<WheelForces> estimateWheelForces(std::span<const OnboardSample> samples, const VehicleParameters& vehicle,
                                             double sample_rate_hz, const PreprocessorSettings& preprocessing = {},
                                             const WheelForceSettings& forces = {});

}  // namespace ridescope::loads
