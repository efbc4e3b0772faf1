#include "ridescope/engine/sim/motorcycle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ridescope::sim {

namespace {

constexpr double kRpmPerRadps = 60.0 / (2.0 * std::numbers::pi);

}  // namespace

// ---------------------------------------------------------------------------------------
// Spring and damper laws (sim_extras.h).

double springForce(const SpringLaw& law, double t) {
  if (t < 0.0) return law.preload_N + law.topout_k_N_per_m * t;  // topping out
  double F = law.preload_N + law.k_N_per_m * t;
  const double d = t - law.knee_m;
  if (d > 0.0) F += law.k_N_per_m * d * d * d / (3.0 * law.progression_m * law.progression_m);
  const double bs = t - (law.travel_max_m - law.bump_length_m);
  if (bs > 0.0) F += law.bump_k_N_per_m * bs * (1.0 + bs / law.bump_ref_m);
  return F;
}

double springEnergy(const SpringLaw& law, double t) {
  if (t < 0.0) return law.preload_N * t + 0.5 * law.topout_k_N_per_m * t * t;
  double E = law.preload_N * t + 0.5 * law.k_N_per_m * t * t;
  const double d = t - law.knee_m;
  if (d > 0.0) E += law.k_N_per_m * d * d * d * d / (12.0 * law.progression_m * law.progression_m);
  const double bs = t - (law.travel_max_m - law.bump_length_m);
  if (bs > 0.0) E += law.bump_k_N_per_m * (0.5 * bs * bs + bs * bs * bs / (3.0 * law.bump_ref_m));
  return E;
}

double springTravel(const SpringLaw& law, double F) {
  if (F < law.preload_N) return (F - law.preload_N) / law.topout_k_N_per_m;
  // springForce is increasing: bisection on a bracket that surely holds the answer.
  double lo = 0.0, hi = std::max(law.travel_max_m, law.knee_m) + 0.05;
  while (springForce(law, hi) < F) hi *= 2.0;
  for (int i = 0; i < 100 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (springForce(law, mid) < F ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double damperForce(const DamperLaw& law, double rate) {
  const double r = law.rebound_ratio;
  const double c = rate > 0.0 ? 2.0 * law.c_Ns_per_m / (1.0 + r) : 2.0 * r * law.c_Ns_per_m / (1.0 + r);
  const double speed = std::abs(rate);
  const double F = speed <= law.knee_mps ? c * speed : c * (law.knee_mps + law.blowoff_slope * (speed - law.knee_mps));
  return rate > 0.0 ? F : -F;
}

SimExtras SimExtras::linear() {
  SimExtras e;
  e.knee_ft_m = e.knee_rr_m = 1e3;
  e.bump_k_N_per_m = 0.0;
  e.rebound_ratio = 1.0;
  e.damper_knee_mps = 1e3;
  e.tyre_enveloping = false;
  return e;
}

// ---------------------------------------------------------------------------------------
// Tyre enveloping (sim_extras.h): z_eff = max over the window of z(ξ) − (r − √(r² − ξ²)),
// the sagitta as its series ξ²/2r + ξ⁴/8r³ + ξ⁶/16r⁵ (1 mm short at ξ = 0.8 r, exact near
// the centre). Samples are kept about w/32 apart (the newest one moves with the wheel until
// it is that far from the one before); the road between them is linear, so the centre
// of the window is interpolated rather than taken from the nearest sample.

void Motorcycle::Envelope::reset(double s_m, double z_m, double half_width_m) {
  count_ = 0;
  newest_ = kSize - 1;
  for (int k = 0; k < 9; ++k) {
    newest_ = (newest_ + 1) % kSize;
    s_[newest_] = s_m - 2.0 * half_width_m * (8 - k) / 8.0;  // the flat road behind
    z_[newest_] = z_m;
    ++count_;
  }
}

double Motorcycle::Envelope::push(double s_m, double z_m, double half_width_m, double r) {
  const int previous = (newest_ + kSize - 1) % kSize;
  if (count_ > 1 && s_m - s_[previous] < half_width_m / 32.0) {
    s_[newest_] = s_m;  // not a sample spacing past the one before: move the newest along
    z_[newest_] = z_m;
  } else {
    newest_ = (newest_ + 1) % kSize;
    s_[newest_] = s_m;
    z_[newest_] = z_m;
    count_ = std::min(count_ + 1, kSize);
  }
  const double centre = s_m - half_width_m, back = s_m - 2.0 * half_width_m;
  const double c2 = 0.5 / r, c4 = 0.125 / (r * r * r), c6 = 0.0625 / (r * r * r * r * r);
  double best = -std::numeric_limits<double>::infinity();
  int idx = newest_;
  double s_after = 0.0, z_after = 0.0;
  bool have_after = false, centred = false;
  for (int k = 0; k < count_; ++k) {
    const double s = s_[idx], z = z_[idx];
    if (!centred && s <= centre && have_after) {  // interpolate the patch centre
      const double w = s_after > s ? (centre - s) / (s_after - s) : 0.0;
      best = std::max(best, z + w * (z_after - z));
      centred = true;
    }
    if (s < back) break;
    const double xi2 = (s - centre) * (s - centre);
    best = std::max(best, z - xi2 * (c2 + xi2 * (c4 + xi2 * c6)));
    s_after = s;
    z_after = z;
    have_after = true;
    idx = (idx + kSize - 1) % kSize;
  }
  return best;
}

// ---------------------------------------------------------------------------------------

Motorcycle::Motorcycle(const VehicleParameters& vehicle, double load_kg, const SimExtras& extras)
    : veh_(vehicle), ex_(extras) {
  if (const auto fault = checkVehicle(veh_)) {
    throw std::invalid_argument("Motorcycle: " + fault->key + " " + fault->problem);
  }
  rebuildLaws();
  setLoad(load_kg);
  settle();
  imu_pitch0_rad_ = state_.theta_rad;
}

void Motorcycle::rebuildLaws() {
  const auto spring = [this](double k, double preload, double knee, double travel) {
    SpringLaw law;
    law.k_N_per_m = k;
    law.preload_N = preload;
    law.knee_m = knee;
    law.progression_m = ex_.progression_m;
    law.travel_max_m = travel;
    law.bump_length_m = ex_.bump_length_m;
    law.bump_k_N_per_m = ex_.bump_k_N_per_m;
    law.bump_ref_m = ex_.bump_ref_m;
    law.topout_k_N_per_m = ex_.topout_k_N_per_m;
    return law;
  };
  spring_ft_ = spring(veh_.stiffness_front_N_per_m, ex_.preload_ft_N, ex_.knee_ft_m, ex_.travel_max_ft_m);
  spring_rr_ = spring(veh_.stiffness_rear_N_per_m, ex_.preload_rr_N, ex_.knee_rr_m, ex_.travel_max_rr_m);
  const auto damper = [this](double c) {
    DamperLaw law;
    law.c_Ns_per_m = c;
    law.rebound_ratio = ex_.rebound_ratio;
    law.knee_mps = ex_.damper_knee_mps;
    law.blowoff_slope = ex_.damper_blowoff_slope;
    return law;
  };
  damper_ft_ = damper(veh_.damping_front_Ns_per_m);
  damper_rr_ = damper(veh_.damping_rear_Ns_per_m);
}

void Motorcycle::setLoad(double load_kg) {
  if (!(load_kg >= 0.0)) throw std::invalid_argument("Motorcycle::setLoad: the load must be ≥ 0 kg");
  load_kg_ = load_kg;
  m_total_ = veh_.vehicleMass_kg() + load_kg;
  m_sprung_ = veh_.unladenSprungMass_kg() + load_kg;
}

double Motorcycle::equivalentMass_kg(int gear) const {
  const double rf = veh_.wheel_radius_front_m, rr = veh_.wheel_radius_rear_m, i_f = veh_.final_drive_ratio;
  double I_rr = veh_.wheel_inertia_rear_kgm2 + veh_.final_drive_inertia_kgm2 * i_f * i_f;
  if (const auto i_t = veh_.gearRatio(gear)) {
    const double i_tf = *i_t * i_f;
    I_rr += (veh_.engine_inertia_kgm2 + veh_.transmission_inertia_kgm2) * i_tf * i_tf;  // eq. 2.14
  }
  return m_total_ + veh_.wheel_inertia_front_kgm2 / (rf * rf) + I_rr / (rr * rr);
}

Motorcycle::StepContext Motorcycle::context(const Inputs& in, double omega_rr) const {
  StepContext c;
  const double ca = std::cos(in.slope_rad), sa = std::sin(in.slope_rad);
  c.cos_roll = std::max(std::cos(in.roll_rad), 0.1);  // beyond 84° the model is meaningless
  c.sin_roll = std::sin(in.roll_rad);
  c.g_plane = kGravity * ca / c.cos_roll;
  c.g_sin = kGravity * sa;
  c.h = veh_.cog_height_m * c.cos_roll;  // eq. 2.35
  const double i_f = veh_.final_drive_ratio;
  c.inertia_rr_kgm2 = veh_.wheel_inertia_rear_kgm2 + veh_.final_drive_inertia_kgm2 * i_f * i_f;
  if (const auto i_t = veh_.gearRatio(in.gear)) {
    const double i_tf = *i_t * i_f;
    const double engine_from_wheel_rpm = omega_rr * i_tf * kRpmPerRadps;
    c.clutch_slipping = engine_from_wheel_rpm < ex_.clutch_engage_rpm;
    // eq. 2.9–2.13: T_w = T_e i_t i_f µ_eff; the inertias I_e, I_t reflected by i_tf².
    c.drive_torque_Nm = std::max(in.engine_torque_Nm, 0.0) * i_tf * veh_.driveline_efficiency;
    c.inertia_rr_kgm2 += veh_.transmission_inertia_kgm2 * i_tf * i_tf;
    if (!c.clutch_slipping) c.inertia_rr_kgm2 += veh_.engine_inertia_kgm2 * i_tf * i_tf;
    c.engine_rpm = c.clutch_slipping ? ex_.clutch_engage_rpm : engine_from_wheel_rpm;
  } else {
    c.engine_rpm = ex_.idle_rpm;
  }
  c.brake_ft_Nm = veh_.brake_coefficient_front_Nm_per_Pa * std::max(in.brake_pressure_ft_Pa, 0.0);  // eq. 2.48
  c.brake_rr_Nm = veh_.brake_coefficient_rear_Nm_per_Pa * std::max(in.brake_pressure_rr_Pa, 0.0);  // eq. 2.49
  // The smoothing of the brake moment near ω = 0 is a stiffness T_b / (ω_s I); widen ω_s
  // so that it stays below kMaxSpinStiffness (RK4 stability, see SimExtras).
  c.spin_scale_ft = std::max(ex_.spin_smoothing_radps,
                             c.brake_ft_Nm / (veh_.wheel_inertia_front_kgm2 * SimExtras::kMaxSpinStiffness));
  c.spin_scale_rr = std::max(ex_.spin_smoothing_radps, c.brake_rr_Nm / (c.inertia_rr_kgm2 * SimExtras::kMaxSpinStiffness));
  return c;
}

void Motorcycle::derivative(const Vec& y, const StepContext& c, const Road& road, Vec& dy, Forces* out) const {
  const double a = veh_.wheelbase_m - veh_.cog_to_rear_axle_m, b = veh_.cog_to_rear_axle_m;
  const double v = y[1];
  const double zs = y[2], th = y[3], zft = y[4], zrr = y[5];
  const double zsd = y[6], thd = y[7], zftd = y[8], zrrd = y[9];
  const double wft = y[10], wrr = y[11];

  // Suspension: travel compression positive (−s of eq. 3.27–3.28).
  const double t_ft = zft - zs - a * th, td_ft = zftd - zsd - a * thd;
  const double t_rr = zrr - zs + b * th, td_rr = zrrd - zsd + b * thd;
  const double Fs_ft = springForce(spring_ft_, t_ft) + damperForce(damper_ft_, td_ft);
  const double Fs_rr = springForce(spring_rr_, t_rr) + damperForce(damper_rr_, td_rr);

  // Tyres, vertical: push, never pull (lift-off).
  const auto tyre = [this](double d, double dd) {
    if (!ex_.tyre_lift_off) return veh_.tyre_stiffness_N_per_m * d + veh_.tyre_damping_Ns_per_m * dd;
    if (d <= 0.0) return 0.0;
    return std::max(0.0, veh_.tyre_stiffness_N_per_m * d + veh_.tyre_damping_Ns_per_m * dd);
  };
  const double FT_ft = tyre(road.z_ft - zft, road.rate_ft - zftd);
  const double FT_rr = tyre(road.z_rr - zrr, road.rate_rr - zrrd);
  // In the vehicle plane → road normal and lateral (Fy = Fz tan φ).
  const double Fz_ft = FT_ft * c.cos_roll, Fz_rr = FT_rr * c.cos_roll;
  const double Fy_ft = FT_ft * c.sin_roll, Fy_rr = FT_rr * c.sin_roll;

  double Fx_ft = 0.0, Fx_rr = 0.0;
  const double rf = veh_.wheel_radius_front_m, rr = veh_.wheel_radius_rear_m;
  if (c.hold) {
    // Held at rest: the brakes carry the slope force in the ratio of their capacities.
    const double need = m_total_ * c.g_sin;
    const double cap_ft = c.brake_ft_Nm / rf, cap_rr = c.brake_rr_Nm / rr;
    const double share = cap_ft + cap_rr > 0.0 ? cap_ft / (cap_ft + cap_rr) : 0.5;
    Fx_ft = need * share;
    Fx_rr = need * (1.0 - share);
  } else {
    const double mu = ex_.friction_mu, C = ex_.slip_stiffness_N;
    const double v_ref = std::max(std::abs(v), ex_.slip_speed_min_mps);
    const auto longitudinal = [&](double slip_speed, double Fz, double Fy) {
      double Fmax2 = mu * mu * Fz * Fz;
      if (ex_.friction_circle) Fmax2 = std::max(0.0, Fmax2 - Fy * Fy);
      if (Fmax2 <= 0.0) return 0.0;
      const double F_lin = C * slip_speed / v_ref;  // C · slip
      const double u2 = F_lin * F_lin / Fmax2;         // (C s / F_max)²
      return F_lin / std::sqrt(std::sqrt(1.0 + u2 * u2));  // F_max sat(C s / F_max)
    };
    Fx_ft = longitudinal(wft * rf - v, Fz_ft, Fy_ft);
    Fx_rr = longitudinal(wrr * rr - v, Fz_rr, Fy_rr);
  }

  dy[0] = v;
  if (c.hold) {
    dy[1] = dy[10] = dy[11] = 0.0;
  } else {
    // eq. 2.15–2.16 with the tyre forces: m v̇ = F_x,ft + F_x,rr − κ v|v| − m g sin α.
    dy[1] = (Fx_ft + Fx_rr - veh_.drag_coefficient_kg_per_m * v * std::abs(v)) / m_total_ - c.g_sin;
    // Wheel spin (eq. 2.12, 2.48–2.49, 2.55): brake and rolling-resistance moments (eq. 2.46–
    // 2.47 as moments f_r F_z r) oppose the rotation.
    const double wsf = c.spin_scale_ft, wsr = c.spin_scale_rr;
    const double dir_ft = wft / std::sqrt(wft * wft + wsf * wsf), dir_rr = wrr / std::sqrt(wrr * wrr + wsr * wsr);
    const double fr = veh_.rolling_resistance;
    dy[10] = (-Fx_ft * rf - (c.brake_ft_Nm + fr * Fz_ft * rf) * dir_ft) / veh_.wheel_inertia_front_kgm2;
    dy[11] = (c.drive_torque_Nm - Fx_rr * rr - (c.brake_rr_Nm + fr * Fz_rr * rr) * dir_rr) / c.inertia_rr_kgm2;
  }
  // Vertical dynamics in the vehicle plane (eq. 3.15–3.18 with non-linear elements).
  const double M_pitch = ex_.load_transfer_pitch ? c.h * (Fx_ft + Fx_rr) : 0.0;
  dy[2] = zsd;
  dy[3] = thd;
  dy[4] = zftd;
  dy[5] = zrrd;
  dy[6] = (Fs_ft + Fs_rr) / m_sprung_ - c.g_plane;
  dy[7] = (a * Fs_ft - b * Fs_rr + M_pitch) / veh_.pitch_inertia_kgm2;
  dy[8] = (FT_ft - Fs_ft) / veh_.unsprung_mass_front_kg - c.g_plane;
  dy[9] = (FT_rr - Fs_rr) / veh_.unsprung_mass_rear_kg - c.g_plane;

  if (out) *out = Forces{Fs_ft, Fs_rr, Fx_ft, Fx_rr, Fz_ft, Fz_rr, Fy_ft, Fy_rr};
}

Motorcycle::Vec Motorcycle::pack() const {
  const State& s = state_;
  return {s.s_m, s.v_mps, s.zs_m, s.theta_rad, s.zft_m, s.zrr_m, s.zs_rate_mps, s.theta_rate_radps,
          s.zft_rate_mps, s.zrr_rate_mps, s.omega_ft_radps, s.omega_rr_radps};
}

void Motorcycle::unpack(const Vec& y) {
  State& s = state_;
  s.s_m = y[0];
  s.v_mps = y[1];
  s.zs_m = y[2];
  s.theta_rad = y[3];
  s.zft_m = y[4];
  s.zrr_m = y[5];
  s.zs_rate_mps = y[6];
  s.theta_rate_radps = y[7];
  s.zft_rate_mps = y[8];
  s.zrr_rate_mps = y[9];
  s.omega_ft_radps = y[10];
  s.omega_rr_radps = y[11];
}

void Motorcycle::setSpeed(double v_mps) {
  state_.v_mps = v_mps;
  state_.omega_ft_radps = v_mps / veh_.wheel_radius_front_m;
  state_.omega_rr_radps = v_mps / veh_.wheel_radius_rear_m;
  state_.at_rest = false;
}

void Motorcycle::settle(const Inputs& in) {
  StepContext c = context(in, state_.v_mps / veh_.wheel_radius_rear_m);
  const double p = veh_.wheelbase_m, b = veh_.cog_to_rear_axle_m, a = p - b;
  // Steady state: the ground forces carry drag and slope (eq. 2.16) and pitch the body by
  // h ΣF_x, shifting the spring loads as in eq. 2.50–2.51.
  const double v = state_.v_mps;
  const double sum_Fx = veh_.drag_coefficient_kg_per_m * v * std::abs(v) + m_total_ * c.g_sin;
  const double M = ex_.load_transfer_pitch ? c.h * sum_Fx : 0.0;
  const double W = m_sprung_ * c.g_plane;
  const double F_ft = (W * b - M) / p, F_rr = (W * a + M) / p;
  const double t_ft = springTravel(spring_ft_, F_ft), t_rr = springTravel(spring_rr_, F_rr);
  const double FT_ft = F_ft + veh_.unsprung_mass_front_kg * c.g_plane;
  const double FT_rr = F_rr + veh_.unsprung_mass_rear_kg * c.g_plane;
  env_ft_.reset(state_.s_m, in.road_ft_m, ex_.envelope_half_width_m);
  env_rr_.reset(state_.s_m, in.road_rr_m, ex_.envelope_half_width_m);
  road_ft_ = in.road_ft_m;
  road_rr_ = in.road_rr_m;
  road_rate_ft_ = road_rate_rr_ = 0.0;
  state_.zft_m = road_ft_ - FT_ft / veh_.tyre_stiffness_N_per_m;
  state_.zrr_m = road_rr_ - FT_rr / veh_.tyre_stiffness_N_per_m;
  const double front = state_.zft_m - t_ft, rear = state_.zrr_m - t_rr;  // body points
  state_.theta_rad = (front - rear) / p;
  state_.zs_m = front - a * state_.theta_rad;
  state_.zs_rate_mps = state_.theta_rate_radps = state_.zft_rate_mps = state_.zrr_rate_mps = 0.0;
  setSpeed(v);
  const double capacity = c.brake_ft_Nm / veh_.wheel_radius_front_m + c.brake_rr_Nm / veh_.wheel_radius_rear_m;
  state_.at_rest = v == 0.0 && capacity > 0.0 &&
                   std::abs(c.drive_torque_Nm / veh_.wheel_radius_rear_m - m_total_ * c.g_sin) <= capacity;
  c.hold = state_.at_rest;
  last_in_ = in;
  last_ctx_ = c;
}

void Motorcycle::step(double dt, const Inputs& in) {
  StepContext c = context(in, state_.omega_rr_radps);
  // Standstill clamp: held while the brakes can carry the drive and slope forces.
  const double capacity = c.brake_ft_Nm / veh_.wheel_radius_front_m + c.brake_rr_Nm / veh_.wheel_radius_rear_m;
  const double demand = c.drive_torque_Nm / veh_.wheel_radius_rear_m - m_total_ * c.g_sin;
  const bool can_hold = capacity > 0.0 && std::abs(demand) <= capacity;
  state_.at_rest = state_.at_rest && can_hold;
  c.hold = state_.at_rest;

  // Effective road under each wheel (enveloping), linear over the step.
  double z_ft = in.road_ft_m, z_rr = in.road_rr_m;
  if (ex_.tyre_enveloping) {
    z_ft = env_ft_.push(state_.s_m, z_ft, ex_.envelope_half_width_m, veh_.wheel_radius_front_m);
    z_rr = env_rr_.push(state_.s_m, z_rr, ex_.envelope_half_width_m, veh_.wheel_radius_rear_m);
  }
  const double rate_ft = (z_ft - road_ft_) / dt, rate_rr = (z_rr - road_rr_) / dt;
  // The tyre damper sees a rate no steeper than a rolling wheel can meet (sim_extras.h).
  const double rate_max = ex_.max_road_slope * std::max(std::abs(state_.v_mps), 1.0);
  const double damper_rate_ft = std::clamp(rate_ft, -rate_max, rate_max);
  const double damper_rate_rr = std::clamp(rate_rr, -rate_max, rate_max);
  const Road r0{road_ft_, damper_rate_ft, road_rr_, damper_rate_rr};
  const Road rh{road_ft_ + 0.5 * (z_ft - road_ft_), damper_rate_ft, road_rr_ + 0.5 * (z_rr - road_rr_),
                damper_rate_rr};
  const Road r1{z_ft, damper_rate_ft, z_rr, damper_rate_rr};

  // Classic RK4.
  const Vec y = pack();
  Vec k1, k2, k3, k4, tmp;
  derivative(y, c, r0, k1, nullptr);
  for (int i = 0; i < kStates; ++i) tmp[i] = y[i] + 0.5 * dt * k1[i];
  derivative(tmp, c, rh, k2, nullptr);
  for (int i = 0; i < kStates; ++i) tmp[i] = y[i] + 0.5 * dt * k2[i];
  derivative(tmp, c, rh, k3, nullptr);
  for (int i = 0; i < kStates; ++i) tmp[i] = y[i] + dt * k3[i];
  derivative(tmp, c, r1, k4, nullptr);
  Vec next;
  for (int i = 0; i < kStates; ++i) next[i] = y[i] + dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  unpack(next);

  road_ft_ = z_ft;
  road_rr_ = z_rr;
  road_rate_ft_ = damper_rate_ft;
  road_rate_rr_ = damper_rate_rr;
  if (!state_.at_rest && can_hold && std::abs(state_.v_mps) < ex_.standstill_speed_mps) {
    state_.at_rest = true;
    state_.v_mps = state_.omega_ft_radps = state_.omega_rr_radps = 0.0;
  }
  c.hold = state_.at_rest;
  last_in_ = in;
  last_ctx_ = c;
}

Motorcycle::Outputs Motorcycle::outputs() const {
  Vec dy;
  Forces f;
  derivative(pack(), last_ctx_, Road{road_ft_, road_rate_ft_, road_rr_, road_rate_rr_}, dy, &f);
  const State& s = state_;
  const double a = veh_.wheelbase_m - veh_.cog_to_rear_axle_m, b = veh_.cog_to_rear_axle_m;
  Outputs o;
  o.v_mps = s.v_mps;
  o.s_m = s.s_m;
  o.omega_ft_radps = s.omega_ft_radps;
  o.omega_rr_radps = s.omega_rr_radps;
  o.n_engine_rpm = last_ctx_.engine_rpm;
  o.clutch_slipping = last_ctx_.clutch_slipping;
  o.accel_mps2 = dy[1];
  // Specific force at the COG: acceleration minus gravity, in the road frame (x along the
  // road, z normal in the vehicle plane), then turned by the body pitch Θ into vehicle X/Z.
  // The roll motion adds the centripetal −h φ̇² of the COG about the contact line.
  const double phid = last_in_.roll_rate_radps;
  const double fx = dy[1] + last_ctx_.g_sin;
  const double fz = dy[6] + last_ctx_.g_plane - veh_.cog_height_m * phid * phid;
  const double imu_pitch = s.theta_rad - imu_pitch0_rad_;
  const double ct = std::cos(imu_pitch), st = std::sin(imu_pitch);
  o.ax_mps2 = fx * ct + fz * st;
  o.az_mps2 = -fx * st + fz * ct;
  o.pitch_rate_radps = s.theta_rate_radps;
  o.pitch_rad = s.theta_rad;
  o.travel_ft_m = s.zft_m - s.zs_m - a * s.theta_rad;
  o.travel_rr_m = s.zrr_m - s.zs_m + b * s.theta_rad;
  o.s_ft_m = veh_.velocity_ratio_front * o.travel_ft_m;
  o.s_rr_m = veh_.velocity_ratio_rear * o.travel_rr_m;
  o.Fx_ft_N = f.Fx_ft;
  o.Fx_rr_N = f.Fx_rr;
  o.Fy_ft_N = f.Fy_ft;
  o.Fy_rr_N = f.Fy_rr;
  o.Fz_ft_N = f.Fz_ft;
  o.Fz_rr_N = f.Fz_rr;
  return o;
}

double Motorcycle::verticalEnergy_J() const {
  const State& s = state_;
  const double a = veh_.wheelbase_m - veh_.cog_to_rear_axle_m, b = veh_.cog_to_rear_axle_m;
  const double kinetic = 0.5 * (m_sprung_ * s.zs_rate_mps * s.zs_rate_mps +
                                veh_.pitch_inertia_kgm2 * s.theta_rate_radps * s.theta_rate_radps +
                                veh_.unsprung_mass_front_kg * s.zft_rate_mps * s.zft_rate_mps +
                                veh_.unsprung_mass_rear_kg * s.zrr_rate_mps * s.zrr_rate_mps);
  const double springs = springEnergy(spring_ft_, s.zft_m - s.zs_m - a * s.theta_rad) +
                         springEnergy(spring_rr_, s.zrr_m - s.zs_m + b * s.theta_rad);
  const auto tyre = [this](double d) {
    if (ex_.tyre_lift_off && d <= 0.0) return 0.0;
    return 0.5 * veh_.tyre_stiffness_N_per_m * d * d;
  };
  const double tyres = tyre(road_ft_ - s.zft_m) + tyre(road_rr_ - s.zrr_m);
  const double gravity = last_ctx_.g_plane * (m_sprung_ * s.zs_m + veh_.unsprung_mass_front_kg * s.zft_m +
                                              veh_.unsprung_mass_rear_kg * s.zrr_m);
  return kinetic + springs + tyres + gravity;
}

// ---------------------------------------------------------------------------------------

LongitudinalController::LongitudinalController(const VehicleParameters& vehicle, double total_mass_kg,
                                               const ControllerSettings& settings)
    : veh_(vehicle), set_(settings), mass_kg_(total_mass_kg) {
  if (veh_.gear_ratios.empty()) throw std::invalid_argument("LongitudinalController: no gears");
}

double LongitudinalController::engineRpm(int gear, double v_mps) const {
  const auto i_t = veh_.gearRatio(gear);
  if (!i_t) return 0.0;
  return v_mps / veh_.wheel_radius_rear_m * *i_t * veh_.final_drive_ratio * kRpmPerRadps;
}

double LongitudinalController::maxTorque_Nm(double n) const {
  const ControllerSettings& s = set_;
  const auto ramp = [](double x, double x0, double x1, double y0, double y1) {
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
  };
  if (n <= s.low_rpm) return s.torque_low_Nm;
  if (n < s.plateau_start_rpm) return ramp(n, s.low_rpm, s.plateau_start_rpm, s.torque_low_Nm, s.torque_max_Nm);
  if (n <= s.plateau_end_rpm) return s.torque_max_Nm;
  if (n <= s.high_rpm) return ramp(n, s.plateau_end_rpm, s.high_rpm, s.torque_max_Nm, s.torque_high_Nm);
  if (n <= s.limiter_rpm) return s.torque_high_Nm;
  return 0.0;
}

void LongitudinalController::reset(double v_mps) {
  v_ref_ = v_mps;
  since_shift_s_ = 1e9;
  gear_ = 1;
  const int n = static_cast<int>(veh_.gear_ratios.size());
  // The lowest gear that keeps the engine below the upshift speed.
  while (gear_ < n && engineRpm(gear_, v_mps) > set_.upshift_rpm) ++gear_;
}

ControlCommand LongitudinalController::update(double dt, double a_dem, double v, double slope_rad) {
  const ControllerSettings& s = set_;
  since_shift_s_ += dt;
  v_ref_ = std::clamp(v_ref_ + a_dem * dt, v - 1.0, v + 1.0);
  v_ref_ = std::max(v_ref_, 0.0);
  const double a_cmd = a_dem + s.speed_gain_per_s * (v_ref_ - v);

  // Gear choice.
  const int n_gears = static_cast<int>(veh_.gear_ratios.size());
  if (v < s.launch_speed_mps) {
    gear_ = 1;
  } else if (since_shift_s_ >= s.shift_hold_s) {
    const double n = engineRpm(gear_, v);
    if (n > s.upshift_rpm && gear_ < n_gears) {
      ++gear_;
      since_shift_s_ = 0.0;
    } else if (n < s.downshift_rpm && gear_ > 1) {
      --gear_;
      since_shift_s_ = 0.0;
    }
  }

  const double g = Motorcycle::kGravity, m = mass_kg_;
  const double rf = veh_.wheel_radius_front_m, rr = veh_.wheel_radius_rear_m, i_f = veh_.final_drive_ratio;
  const double i_tf = *veh_.gearRatio(gear_) * i_f;
  // Equivalent mass of eq. 2.14 (rotational mass) plus the front wheel.
  const double I_rr = veh_.wheel_inertia_rear_kgm2 + veh_.final_drive_inertia_kgm2 * i_f * i_f +
                      (veh_.engine_inertia_kgm2 + veh_.transmission_inertia_kgm2) * i_tf * i_tf;
  const double m_eq = m + veh_.wheel_inertia_front_kgm2 / (rf * rf) + I_rr / (rr * rr);
  double F = m_eq * a_cmd + veh_.drag_coefficient_kg_per_m * v * std::abs(v) +
             veh_.rolling_resistance * m * g * std::cos(slope_rad) + m * g * std::sin(slope_rad);
  if (v < s.hold_speed_mps && a_dem <= 0.0) {
    // Stopping or stopped: at least enough brake to hold the vehicle on the slope.
    F = std::min(F, -(m * g * std::abs(std::sin(slope_rad)) + s.hold_margin * m * g));
    v_ref_ = std::min(v_ref_, v);
  }

  ControlCommand cmd;
  cmd.gear = gear_;
  if (F >= 0.0) {
    const double n = std::max(engineRpm(gear_, v), s.low_rpm);
    cmd.engine_torque_Nm = std::clamp(F * rr / (i_tf * veh_.driveline_efficiency), 0.0, maxTorque_Nm(n));
  } else {
    const double Fb = -F;
    cmd.brake_pressure_ft_Pa = std::min(s.front_brake_share * Fb * rf / veh_.brake_coefficient_front_Nm_per_Pa,
                                        s.max_brake_pressure_Pa);
    cmd.brake_pressure_rr_Pa = std::min((1.0 - s.front_brake_share) * Fb * rr / veh_.brake_coefficient_rear_Nm_per_Pa,
                                        s.max_brake_pressure_Pa);
  }
  return cmd;
}

}  // namespace ridescope::sim
