#include "ridescope/engine/loads/wheel_forces.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ridescope::loads {

TractionForce tractionForce(const VehicleParameters& v, double engine_torque_Nm, int gear, double omega_dot_rr_radps2,
                            bool engine_coupled) {
  const double r = v.wheel_radius_rear_m, i_f = v.final_drive_ratio;
  TractionForce f;
  // Inertia turning with the rear wheel, reflected to it: I_rr + I_f i_f² (+ (I_e + I_t) i_tf²).
  double inertia = v.wheel_inertia_rear_kgm2 + v.final_drive_inertia_kgm2 * i_f * i_f;
  if (const auto i_t = v.gearRatio(gear)) {
    const double i_tf = *i_t * i_f;  // eq. 2.13
    const double u = i_tf / r;
    f.steady_state_N = engine_torque_Nm * u * v.driveline_efficiency;  // T_e u µ_eff, eq. 2.14
    inertia += ((engine_coupled ? v.engine_inertia_kgm2 : 0.0) + v.transmission_inertia_kgm2) * i_tf * i_tf;
  }
  // (I_e + I_t + I_f/i_t² + I_rr/i_tf²) u² v̇ = inertia / r² · (ω̇_rr r), eq. 2.13–2.14.
  f.rotational_mass_N = -inertia * omega_dot_rr_radps2 / r;
  return f;
}

WheelForceModel::WheelForceModel(const VehicleParameters& vehicle, const WheelForceSettings& settings)
    : veh_(vehicle), set_(settings) {
  if (!(veh_.wheelbase_m > 0.0)) throw std::invalid_argument("WheelForceModel: the wheelbase must be positive");
}

WheelForces WheelForceModel::compute(const PreprocessedSample& p) const {
  const VehicleParameters& v = veh_;
  const double m = p.mass_kg;
  const double wb = v.wheelbase_m;
  const double sa = std::sin(p.slope_rad);
  const double cr = std::cos(p.roll_rad), sr = std::sin(p.roll_rad);
  const double h = p.cog_height_m;  // eq. 2.35
  const double d = p.cog_depth_m;   // eq. 2.36

  WheelForces out;
  out.index = p.index;
  ResistanceForces& c = out.common;
  c.normal_N = m * p.az_mps2;                                   // eq. 2.38 (see header)
  c.slope_N = m * kGravity * sa;                                // eq. 2.39 (see header)
  c.drag_N = v.drag_coefficient_kg_per_m * p.v_mps * std::abs(p.v_mps);  // eq. 2.40
  c.inertial_N = m * (p.ax_mps2 - kGravity * sa);               // eq. 2.41 (see header)
  c.roll_moment_Nm = v.roll_inertia_kgm2 * p.roll_accel_radps2;  // eq. 2.42
  const double tan_roll = sr / std::max(cr, 0.1);  // beyond 84° the model is meaningless
  c.centrifugal_N = c.normal_N * tan_roll - (h > 1e-9 ? c.roll_moment_Nm / h : 0.0);  // eq. 2.43
  const double m_sprung = m - v.unsprung_mass_front_kg - v.unsprung_mass_rear_kg;
  c.cog_to_rear_m = m > 0.0 ? std::clamp((m_sprung * v.cog_to_rear_axle_m + v.unsprung_mass_front_kg * wb) / m, 0.0, wb)
                            : v.cog_to_rear_axle_m;
  const double l_ft = c.cog_to_rear_m / wb, l_rr = 1.0 - l_ft;

  // Unsprung masses, eq. 2.44–2.45.
  const double F_un_ft = v.unsprung_mass_front_kg * p.travel_accel_ft_mps2;
  const double F_un_rr = v.unsprung_mass_rear_kg * p.travel_accel_rr_mps2;

  // Vertical, eq. 2.50–2.51.
  VerticalParts& zf = out.front.z;
  zf.normal_N = c.normal_N * l_ft;
  zf.slope_N = -c.slope_N * h / wb;
  zf.drag_N = -c.drag_N * h / wb;
  zf.inertial_N = -c.inertial_N * h / wb;
  zf.unsprung_N = F_un_ft * cr;
  VerticalParts& zr = out.rear.z;
  zr.normal_N = c.normal_N * l_rr;
  zr.slope_N = c.slope_N * h / wb;
  zr.drag_N = c.drag_N * h / wb;
  zr.inertial_N = c.inertial_N * h / wb;
  zr.unsprung_N = F_un_rr * cr;
  // Pitch inertia of the sprung mass and the wheels it guides (header).
  if (set_.pitch_inertia) {
    const double a = wb - v.cog_to_rear_axle_m, b = v.cog_to_rear_axle_m;
    const double pitch_ft = (v.pitch_inertia_kgm2 / wb + v.unsprung_mass_front_kg * a) * p.pitch_accel_radps2;
    const double pitch_rr = -(v.pitch_inertia_kgm2 / wb + v.unsprung_mass_rear_kg * b) * p.pitch_accel_radps2;
    zf.pitch_N = pitch_ft * cr;
    zr.pitch_N = pitch_rr * cr;
    out.front.y.pitch_N = pitch_ft * sr;
    out.rear.y.pitch_N = pitch_rr * sr;
  }

  // Lateral, eq. 2.52–2.53.
  LateralParts& yf = out.front.y;
  yf.centrifugal_N = c.centrifugal_N * l_ft;
  yf.slope_N = -c.slope_N * d / wb;
  yf.drag_N = -c.drag_N * d / wb;
  yf.inertial_N = -c.inertial_N * d / wb;
  yf.unsprung_N = F_un_ft * sr;
  LateralParts& yr = out.rear.y;
  yr.centrifugal_N = c.centrifugal_N * l_rr;
  yr.slope_N = c.slope_N * d / wb;
  yr.drag_N = c.drag_N * d / wb;
  yr.inertial_N = c.inertial_N * d / wb;
  yr.unsprung_N = F_un_rr * sr;

  out.front.Fz_N = zf.total();
  out.rear.Fz_N = zr.total();
  out.front.Fy_N = yf.total();
  out.rear.Fy_N = yr.total();

  // Longitudinal, eq. 2.54–2.55. The moments of brake and rolling resistance oppose the
  // rotation (header); at standstill the held brakes carry the slope force.
  const double ws = set_.spin_smoothing_radps;
  const auto direction = [ws](double omega) { return ws > 0.0 ? omega / std::hypot(omega, ws) : (omega > 0 ? 1.0 : omega < 0 ? -1.0 : 0.0); };
  const double dir_ft = direction(p.omega_ft_radps), dir_rr = direction(p.omega_rr_radps);
  const double rf = v.wheel_radius_front_m, rr = v.wheel_radius_rear_m;
  const double cap_ft = v.brake_coefficient_front_Nm_per_Pa * std::max(p.p_ft_Pa, 0.0) / rf;  // M_B|ft / r, eq. 2.48
  const double cap_rr = v.brake_coefficient_rear_Nm_per_Pa * std::max(p.p_rr_Pa, 0.0) / rr;   // M_B|rr / r, eq. 2.49
  const double rest = 1.0 - std::max(std::abs(dir_ft), std::abs(dir_rr));  // 1 at standstill
  const double hold = cap_ft + cap_rr > 0.0 ? rest * m * kGravity * sa : 0.0;
  const double share_ft = cap_ft + cap_rr > 0.0 ? cap_ft / (cap_ft + cap_rr) : 0.0;

  LongitudinalParts& xf = out.front.x;
  xf.traction_N = 0.0;
  // A wheel at rest does not accelerate: the difference quotient of the sample where the
  // held brakes stop it is the stop itself.
  const double moving = 1.0 - rest;
  const double omega_dot_ft = moving * p.omega_dot_ft_radps2;
  const double omega_dot_rr = moving * p.omega_dot_rr_radps2;
  xf.wheel_dynamics_N = -v.wheel_inertia_front_kgm2 * omega_dot_ft / rf;
  xf.brake_N = -cap_ft * dir_ft + hold * share_ft;
  xf.rolling_resistance_N = -v.rolling_resistance * out.front.Fz_N * dir_ft;  // eq. 2.46
  LongitudinalParts& xr = out.rear.x;
  // A slipping clutch decouples the engine (needs n_e; header).
  bool engine_coupled = true;
  if (const auto i_t = v.gearRatio(p.gear); i_t && p.engine_speed_rpm >= 0.0) {
    const double n_wheel = std::abs(p.omega_rr_radps) * *i_t * v.final_drive_ratio * 60.0 / (2.0 * std::numbers::pi);
    engine_coupled = std::abs(p.engine_speed_rpm - n_wheel) <= set_.clutch_slip_tolerance * n_wheel;
  }
  const TractionForce ft = tractionForce(v, p.Te_Nm, p.gear, omega_dot_rr, engine_coupled);
  xr.traction_N = ft.steady_state_N;
  xr.wheel_dynamics_N = ft.rotational_mass_N;
  xr.brake_N = -cap_rr * dir_rr + hold * (1.0 - share_ft);
  xr.rolling_resistance_N = -v.rolling_resistance * out.rear.Fz_N * dir_rr;  // eq. 2.47
  out.front.Fx_N = xf.total();
  out.rear.Fx_N = xr.total();

  out.front.Fyz_N = std::hypot(out.front.Fy_N, out.front.Fz_N);
  out.rear.Fyz_N = std::hypot(out.rear.Fy_N, out.rear.Fz_N);
  return out;
}

WheelForceEstimator::WheelForceEstimator(const VehicleParameters& vehicle, double sample_rate_hz,
                                         const PreprocessorSettings& preprocessing, const WheelForceSettings& forces)
    : pre_(vehicle, sample_rate_hz, preprocessing), model_(vehicle, forces) {}

WheelForces WheelForceEstimator::push(const OnboardSample& in) { return model_.compute(pre_.push(in)); }

std::vector<WheelForces> estimateWheelForces(std::span<const OnboardSample> samples, const VehicleParameters& vehicle,
                                             double sample_rate_hz, const PreprocessorSettings& preprocessing,
                                             const WheelForceSettings& forces) {
  std::vector<WheelForces> out;
  if (samples.empty()) return out;
  out.reserve(samples.size());
  WheelForceEstimator chain(vehicle, sample_rate_hz, preprocessing, forces);
  const auto D = static_cast<std::size_t>(chain.total_delay_samples());
  for (std::size_t k = 0; k < samples.size() + D; ++k) {
    WheelForces f = chain.push(samples[std::min(k, samples.size() - 1)]);
    if (k >= D) out.push_back(f);
  }
  return out;
}

}  // namespace ridescope::loads
