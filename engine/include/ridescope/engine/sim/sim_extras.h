#pragma once
// What the ride simulator's motorcycle has beyond the vehicle file: the non-linear parts
// that make it richer than the estimators' linear model (section 3.5.3) and the choices
// of the tyre and driveline models. Every default is documented; `SimExtras::linear()`
// switches the non-linearities off (for comparisons with the linear model).
//
// Coordinates. Wheel travel t is in the reduced coordinates of the vehicle file (at the
// wheel, eq. 4.6), compression positive, t = 0 fully extended. Forces of the suspension are
// positive when they push the body up and the wheel down.

namespace ridescope::sim {

// Spring of one suspension at the wheel:
//   F(t) = F_0 + k t                                 0 ≤ t ≤ t_knee
//        + k (t − t_knee)³ / (3 x_prog²)             t > t_knee (rising rate: the local
//                                                    stiffness is k (1 + ((t − t_knee)/x_prog)²))
//        + k_bump δ (1 + δ / δ_ref)                  δ = t − (t_max − bump_length) > 0
//   F(t) = F_0 + k_top t                             t < 0 (topping out: the extension stop)
// k comes from the vehicle file (stiffness_*), the rest from here. Below the knee the spring
// is linear with the vehicle file's stiffness, so at the static sag the simulator and the
// linear model share the same small-signal stiffness.
struct SpringLaw {
  double k_N_per_m = 0.0;         // from the vehicle file
  double preload_N = 0.0;         // F_0 at full extension
  double knee_m = 0.09;           // start of the rising rate
  double progression_m = 0.06;    // x_prog
  double travel_max_m = 0.19;     // end of travel (bump stop fully compressed at ≈ t_max)
  double bump_length_m = 0.02;    // the bump rubber engages this far before t_max
  double bump_k_N_per_m = 2.0e5;  // k_bump
  double bump_ref_m = 0.005;      // δ_ref: the rubber's progression
  double topout_k_N_per_m = 2.0e5;
};

// Force of the spring at travel t (compression positive), N.
double springForce(const SpringLaw& law, double travel_m);
// Work done on the spring from t = 0 to t, ∫₀ᵗ F(t') dt' (preload included), J.
double springEnergy(const SpringLaw& law, double travel_m);
// Travel at which the spring carries `force_N` (the inverse of springForce), m.
double springTravel(const SpringLaw& law, double force_N);

// Damper of one suspension at the wheel (c from the vehicle file is the mean of the two
// directions, so that at small symmetric motion the equivalent linear damping is c):
//   c_comp = 2c / (1 + r),  c_reb = 2 r c / (1 + r),  r = rebound_ratio;
//   above the blow-off knee |ṫ| > v_knee the slope drops to blowoff_slope · c_dir.
struct DamperLaw {
  double c_Ns_per_m = 0.0;      // from the vehicle file
  double rebound_ratio = 1.6;   // rebound : compression
  double knee_mps = 0.3;        // blow-off knee (wheel speed relative to the body)
  double blowoff_slope = 0.4;   // damping slope above the knee, fraction of below
};

// Damper force at travel rate ṫ (compression positive), N; opposes ṫ.
double damperForce(const DamperLaw& law, double travel_rate_mps);

struct SimExtras {
  // Suspension. Travel limits at the wheel: front 0.19 m, rear 0.20 m. The preloads give a
  // static sag of about 0.058 m front / 0.064 m rear (30 % of travel) with the Table 3.2
  // stiffnesses, the vehicle file's sprung mass and an 85 kg rider.
  double travel_max_ft_m = 0.19;
  double travel_max_rr_m = 0.20;
  double preload_ft_N = 700.0;
  double preload_rr_N = 900.0;
  double knee_ft_m = 0.09;
  double knee_rr_m = 0.10;
  double progression_m = 0.06;
  double bump_length_m = 0.02;
  double bump_k_N_per_m = 2.0e5;
  double bump_ref_m = 0.005;
  double topout_k_N_per_m = 2.0e5;
  double rebound_ratio = 1.6;
  double damper_knee_mps = 0.3;
  double damper_blowoff_slope = 0.4;

  // Tyre, vertical. The tyre pushes and never pulls: F = max(0, k_T d + c_T ḋ) for a
  // deflection d > 0, and 0 once the tyre has left the road (lift-off).
  // Enveloping: the wheel is driven by the upper envelope of a rigid circle of the wheel's
  // radius r laid over the road:
  //   z_eff(x) = max_{|ξ| ≤ w} ( z(x + ξ) − (r − √(r² − ξ²)) ),
  // so the tyre meets the edge of a kerb before its centre is above it (the kerb becomes a
  // circular ramp), bridges a gap narrower than its contact (sinking by the sagitta only)
  // and leaves long waves untouched (for a wave of amplitude A and wavenumber k the
  // envelope equals the road when A k² < 1/r). w = 0.25 m lets obstacles up to
  // r − √(r² − w²) ≈ 0.13 m be met on the arc. The window is built from the road samples
  // the caller passes; a caller that evaluates the road `Motorcycle::roadLookahead_m()`
  // ahead of each wheel gets the envelope without delay, one that evaluates it under the
  // wheel gets it w later in distance (a pure delay: no effect on gains).
  // The tyre damper sees the envelope's rate limited to max_road_slope · max(|v|, 1 m/s),
  // steeper than any arc of the envelope (≈ 1.4 at first contact) but finite at a step.
  double envelope_half_width_m = 0.25;  // w
  double max_road_slope = 3.0;
  bool tyre_enveloping = true;
  bool tyre_lift_off = true;

  // Tyre, longitudinal: F_x = F_max · sat(C s / F_max), sat(u) = u / (1 + u⁴)^¼ (linear,
  // then a sharp saturation: 0.99 F_max at u = 2), with the
  // slip s = (ω r − v) / max(|v|, v_slip_min) and F_max = √((µ F_z)² − F_y²) (friction
  // ellipse reduced to a circle; F_y from the roll angle). C is a constant longitudinal
  // slip stiffness. The floor v_slip_min keeps the wheel-spin dynamics non-stiff at low
  // speed (their eigenvalue is ≈ C r² / (I v_slip_min) ≈ 1600 1/s front, inside the RK4
  // stability limit 2.8/dt at dt = 1 ms).
  double friction_mu = 1.0;            // dry asphalt
  double slip_stiffness_N = 40000.0;   // C, per unit slip (≈ 20 × the static wheel load)
  double slip_speed_min_mps = 4.0;     // v_slip_min
  bool friction_circle = true;

  // Brakes and rolling resistance are moments that oppose the wheel's rotation, smoothed
  // near ω = 0 by ω / √(ω² + ω_s²) (ω_s below), so a wheel can come to rest without
  // chattering. For hard braking ω_s is widened to T_b / (I kMaxSpinStiffness), which keeps
  // the smoothing's stiffness inside the RK4 stability limit together with the slip mode. A vehicle below standstill_speed_mps whose brakes can hold it is clamped at
  // rest until they no longer can.
  double spin_smoothing_radps = 0.5;   // ω_s
  static constexpr double kMaxSpinStiffness = 1000.0;  // 1/s
  double standstill_speed_mps = 0.1;

  // Driveline (eq. 2.9–2.14, rigid, losses in µ_eff). The clutch slips while the
  // wheel-driven engine speed is below clutch_engage_rpm: it then passes the engine torque,
  // the engine runs at clutch_engage_rpm and its inertia (and the clutch side of the
  // transmission) is decoupled from the wheel. In neutral (gear 0) the engine idles at
  // idle_rpm and only the final drive turns with the rear wheel.
  double clutch_engage_rpm = 1800.0;
  double idle_rpm = 1200.0;

  // Pitch from load transfer: the longitudinal tyre forces act at the ground, h_cog cos φ
  // below the COG, and pitch the body by M = h (F_x,ft + F_x,rr) (eq. 2.50–2.51; no
  // anti-dive or anti-squat geometry).
  bool load_transfer_pitch = true;

  // The non-linearities inside the travel off: linear springs (preload kept, no rising
  // rate, no bump rubber), symmetric dampers without blow-off, no enveloping. Top-out and
  // lift-off stay (they act only at full extension and when the tyre leaves the road).
  static SimExtras linear();
};

}  // namespace ridescope::sim
