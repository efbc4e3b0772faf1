#pragma once
// The preprocessor of Figure 2.8 ("Filter, Differentiation, Correction", section 2.3.6)
// for the wheel force calculation of section 2.3.4: it filters the onboard signals of
// Table 2.1 at the crossover frequency f_c of section 2.2, differentiates what eq. 2.42–2.45
// and eq. 2.14/2.55 need, applies the roll corrections of eq. 2.35–2.37, and buffers every
// signal so that one output holds all of them at the same input instant.
//
// Filters (Table 2.1), all linear-phase FIR of fir_filter.h designed for N taps (group delay
// M = (N − 1)/2), so that every filtered channel arrives M samples late; the derivatives
// are central differences of PreprocessorSettings::derivative_points points (delay d = 1
// or 2). Each cut-off is a named setting (PreprocessorSettings):
//   * a_x and ω_x: low-pass at f_c (domain I of Figure 2.3);
//   * a_z,raw: low-pass at vertical_accel_cutoff_hz, above f_c: the suspension carries the
//     sprung mass' response above f_c (the damper forces of the wheel-hop band) to the
//     tyres, and F_N = m a_z of eq. 2.38 is where it arrives;
//   * spring deflections s_ft, s_rr: band-pass from travel_highpass_hz to
//     travel_lowpass_hz, then differentiated twice for the unsprung-mass accelerations s̈
//     of eq. 2.44–2.45 (delay M + d). With a_z above f_c this is no double count: s̈ is the
//     wheel's motion relative to the body, a_z the body's own, and the tyre carries
//     m_un (s̈ + z̈_body) + the suspension force;
//   * ω̇_x = d/dt of the low-passed roll rate, for M_Roll of eq. 2.42 (delay M + d);
//   * θ̈ = d/dt of the pitch rate ω_y (Table 2.1, low-pass at pitch_rate_cutoff_hz), for
//     the pitch inertia of the sprung mass on the axles (wheel_forces.h; delay M + d);
//   * ω̇_ft, ω̇_rr: differences (wheel_derivative_points, delay d_w: 0 for the backward
//     difference) of the ABS wheel speeds, low-passed at wheel_speed_cutoff_hz when it is
//     set, for the wheel dynamics of eq. 2.55 and the rotational mass of eq. 2.14 (delay
//     M + d_w; unfiltered as in Table 2.1: d_w); the rear wheel's then averaged within the
//     segments of its commands (wheel_accel_half_width h, segment_mean.h; delay + h);
//   * v, φ, p, gear, n_e: unfiltered (delay 0); T_e: averaged within the segments of the
//     rear wheel's commands as its ω̇ is (delay h);
//   * slope α and mass m: from their estimators, which arrive estimator_delay_samples late.
// The IMU's signals (a_x, a_z, ω_x, ω_y) are the means over their frame (imu_frame_mean):
// their low-passes have N − 1 taps, delay M − ½, which with the IMU's own half sample is M.
// The signal buffer (signal_buffer.h) holds each back to the largest of these delays, D =
// max(M + d, estimator delay) = total_delay_samples(): the output of the push of input
// sample k belongs to input sample k − D. A batch caller shifts it back by D (profile.md:
// estimates aligned to the input time base).
//
// Signs and frames. Suspension travel: the channels carry the sensor's travel, compression
// positive (channels.md); the outputs carry the wheel travel t = s_sensor / β (eq. 4.2),
// compression positive too, i.e. t = −s of eq. 3.27–3.28 (thesis-notes.md). Compression
// positive means the wheel moves up towards the body, so m_un ẗ is the force the wheel's
// acceleration adds to the tyre load (eq. 2.44–2.45). a_x, a_z: specific force of the IMU
// at the COG in vehicle X (forward) and Z (up, in the leaned plane of symmetry), m/s²; a_x
// includes g sin α and a_z reads g at rest. Roll φ > 0 and the lateral quantities share
// the sign of the simulator's (motorcycle.h).
//
// Online: push() takes one sample, updates the state and returns one output. The first
// sample primes every filter and buffer (as if the ride had started in that state), so
// there is no start-up transient; the first D outputs belong to instants before the ride.

#include "ridescope/engine/loads/fir_filter.h"
#include "ridescope/engine/loads/segment_mean.h"
#include "ridescope/engine/loads/signal_buffer.h"
#include "ridescope/engine/vehicle.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace ridescope::loads {

// One sample of the onboard signals (channels.md names, SI units) and of the estimators.
struct OnboardSample {
  static constexpr double kNotLogged = std::numeric_limits<double>::quiet_NaN();
  double v_mps = 0.0;            // v, ABS
  double ax_mps2 = 0.0;          // a_x, IMU, vehicle X
  double az_mps2 = 0.0;          // a_z,raw, IMU, vehicle Z
  double roll_rad = 0.0;         // φ, ECU banking angle
  double roll_rate_radps = 0.0;  // ω_x, IMU
  double s_ft_m = 0.0;           // suspension sensor, front, compression positive
  double s_rr_m = 0.0;           // suspension sensor, rear, compression positive
  double p_ft_Pa = 0.0;          // brake pressure front, eq. 2.48
  double p_rr_Pa = 0.0;          // brake pressure rear, eq. 2.49
  double Te_Nm = 0.0;            // internal engine torque, eq. 2.14
  int gear = 0;                  // 0 neutral, 1 … 6
  double omega_ft_radps = 0.0;   // wheel speeds, ABS
  double omega_rr_radps = 0.0;
  // Optional channels (channels.md): NaN or negative when the ride has not logged them.
  double pitch_rate_radps = kNotLogged;   // ω_y, IMU, nose up positive; NaN: no pitch part
  double engine_speed_rpm = kNotLogged;   // n_e; NaN or < 0: the engine counts as coupled
  // From the road slope and mass estimators (sections 2.3.1, 2.3.3), each arriving
  // PreprocessorSettings::estimator_delay_samples after the onboard signals of its instant.
  double slope_rad = 0.0;  // α, uphill positive
  double mass_kg = 0.0;    // m, total vehicle mass
};

struct PreprocessorSettings {
  // Taps N of every FIR filter (odd). 0: a Hamming design whose transition band is f_c/2
  // wide (hammingTapsForTransition(f_c / 2, f_s); 111 taps at f_c = 6 Hz, f_s = 100 Hz).
  int filter_taps = 0;
  // Delay of slope_rad and mass_kg behind the onboard signals, samples (0: they belong to
  // the sample they come with, e.g. the simulator's truth).
  int estimator_delay_samples = 0;
  // Every cut-off below is in Hz and must lie in (0, f_s/2); 0 picks the value named.
  // Low-pass on a_z,raw; 0: f_c (Table 2.1). Above f_c the suspension still passes the
  // body's response in the wheel-hop band to the tyres (F_N = m a_z of eq. 2.38 carries
  // it); 30 Hz keeps that band and removes the IMU's noise above it.
  double vertical_accel_cutoff_hz = 30.0;
  // Low-pass on the pitch rate ω_y before θ̈ is taken; 0: f_c.
  double pitch_rate_cutoff_hz = 30.0;
  // Band of the wheel travel before s̈ (eq. 2.44–2.45) is taken: high-pass edge (0: f_c,
  // Table 2.1) and low-pass edge (0: none). With a_z above f_c the two domains of Figure
  // 2.3 need no split: s̈ is the wheel's motion relative to the body and a_z the body's,
  // so the high-pass only has to remove the static travel; 1 Hz keeps the wheel's relative
  // motion at the body's own frequencies. The low-pass edge removes the noise of the 0.1 mm
  // sensor twice differentiated (≈ 2.5 m/s² RMS at 100 Hz, 70–100 N on the wheel loads),
  // which lies above the wheel-hop band.
  double travel_highpass_hz = 1.0;
  double travel_lowpass_hz = 35.0;
  // Low-pass on the ABS wheel speeds before ω̇_ft, ω̇_rr are taken; 0: none (Table 2.1).
  // A symmetric low-pass spreads the wheel's response to a step of the brake pressure or
  // the engine torque onto the samples before the step, where the truth has none.
  double wheel_speed_cutoff_hz = 0.0;
  // Points of the central differences of every derivative (ω̇_x, θ̈, s̈, ω̇): 3 (delay 1) or
  // 5 (delay 2; keeps 90 % of s̈ at 30 Hz where 3 points keep 74 %, fir_filter.h).
  int derivative_points = 5;
  // Points of the difference for ω̇_ft, ω̇_rr: 2, 3 or 5. 2: (ω[n] − ω[n−1]) / Δt, delay 0,
  // the mean over the frame that ends at the sample, whose brake pressures and engine
  // torque are the ones of that frame; a central difference takes in ω[n+1], i.e. the
  // response to the next frame's commands (a spike of ±100–300 N at each step of them).
  int wheel_derivative_points = 2;
  // The rear wheel's ω̇_rr and the engine torque T_e are then averaged over
  // ±wheel_accel_half_width samples of their own segment of the rear wheel's commands
  // (segment_mean.h): a new segment starts where T_e changes by more than
  // command_step_torque_Nm, the rear brake pressure by more than command_step_pressure_Pa
  // or the gear changes. 0: no mean. The rotational mass of eq. 2.14 (5–10 kg m² in the
  // low gears) turns the ABS speed's quantum into ±30 N, T_e's 0.5 N m into ±18 N; the
  // front wheel's 0.6 kg m² keeps its ω̇ below 2 N a quantum, and there ω̇ carries the
  // tyre's slip under braking, which a mean would smear (on a second ride the front's
  // damage ratio went from 0.97 to 1.13 with it). The steps lie above the CAN signals' own
  // steps (0.5 N m, 0.01 bar): two quanta of the torque, five of the pressure.
  double command_step_torque_Nm = 1.0;
  double command_step_pressure_Pa = 5000.0;
  int wheel_accel_half_width = 2;
  // Whether the IMU reports the mean over its frame (docs/simulator.md; so does an IMU
  // that averages an oversampled sensor): its signals then lag the sampled ones by half a
  // sample, and the IMU's low-passes have one tap fewer (even, group delay M − ½) so that
  // a_x, a_z, ω_x, ω_y arrive at the same instant as the rest. At 13 Hz half a sample is
  // 23° of phase.
  bool imu_frame_mean = true;
};

// All signals of one input instant, filtered, differentiated and corrected.
struct PreprocessedSample {
  std::int64_t index = 0;  // the input sample these values belong to (< 0: before the ride)
  double v_mps = 0.0;
  double ax_mps2 = 0.0;          // a_x, low-pass
  double az_raw_mps2 = 0.0;      // a_z,raw, low-pass
  double az_mps2 = 0.0;          // a_z = a_z,raw cos φ, eq. 2.37 (road-plane normal)
  double roll_rad = 0.0;         // φ
  double roll_rate_radps = 0.0;  // ω_x, low-pass
  double roll_accel_radps2 = 0.0;  // ω̇_x, eq. 2.42
  double travel_ft_m = 0.0;      // wheel travel, high-pass, compression positive
  double travel_rr_m = 0.0;
  double travel_accel_ft_mps2 = 0.0;  // s̈_ft of eq. 2.44 (compression positive)
  double travel_accel_rr_mps2 = 0.0;  // s̈_rr of eq. 2.45
  double p_ft_Pa = 0.0, p_rr_Pa = 0.0;
  double Te_Nm = 0.0;
  int gear = 0;
  double omega_ft_radps = 0.0, omega_rr_radps = 0.0;
  double omega_dot_ft_radps2 = 0.0, omega_dot_rr_radps2 = 0.0;
  double pitch_rate_radps = 0.0;     // ω_y, low-pass (0 when not logged)
  double pitch_accel_radps2 = 0.0;   // θ̈ = d/dt ω_y (0 when not logged)
  double engine_speed_rpm = -1.0;    // n_e; negative: not logged
  double slope_rad = 0.0;
  double mass_kg = 0.0;
  double cog_height_m = 0.0;  // h_cog = h_cog|0 cos φ, eq. 2.35
  double cog_depth_m = 0.0;   // d_cog = h_cog|0 sin φ, eq. 2.36
};

class Preprocessor {
 public:
  // Throws std::invalid_argument for a sample rate ≤ 0, a crossover frequency or cut-off
  // outside (0, f_s/2), even taps or a negative estimator delay.
  Preprocessor(const VehicleParameters& vehicle, double sample_rate_hz, const PreprocessorSettings& settings = {});

  PreprocessedSample push(const OnboardSample& in);
  void reset();

  // D: the output of a push belongs to the input sample total_delay_samples() earlier.
  int total_delay_samples() const { return buffer_.total_delay(); }
  int filter_taps() const { return taps_; }
  int filter_delay_samples() const { return (taps_ - 1) / 2; }
  double crossover_hz() const { return fc_hz_; }
  double sample_rate_hz() const { return rate_hz_; }

 private:
  double rate_hz_;
  double fc_hz_;
  double h0_m_;
  double inv_beta_ft_, inv_beta_rr_;
  int taps_;
  FirFilter lp_ax_, lp_az_, lp_roll_rate_, lp_pitch_rate_, hp_s_ft_, hp_s_rr_, lp_omega_ft_, lp_omega_rr_;
  bool filter_omega_;
  Differentiator d_roll_rate_, d_pitch_rate_, dd_s_ft_, dd_s_rr_, d_omega_ft_, d_omega_rr_;
  // The command steps, delayed to the instant of ω̇ as it leaves its differentiator.
  DelayLine step_rr_;
  SegmentMean mean_omega_dot_rr_, mean_te_;
  double step_torque_Nm_, step_pressure_Pa_;
  OnboardSample previous_{};
  SignalBuffer buffer_;
  std::vector<double> in_, out_;
  std::int64_t count_ = 0;
};

}  // namespace ridescope::loads
