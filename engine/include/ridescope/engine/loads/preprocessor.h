#pragma once
// The preprocessor of Figure 2.8 ("Filter, Differentiation, Correction", section 2.3.6)
// for the wheel force calculation of section 2.3.4: it filters the onboard signals of
// Table 2.1 at the crossover frequency f_c of section 2.2, differentiates what eq. 2.42–2.45
// and eq. 2.14/2.55 need, applies the roll corrections of eq. 2.35–2.37, and buffers every
// signal so that one output holds all of them at the same input instant.
//
// Filters (Table 2.1), all linear-phase FIR of fir_filter.h with the same number of taps N
// (group delay M = (N − 1)/2):
//   * sprung-mass signals a_x, a_z,raw, ω_x: low-pass at f_c (domain I of Figure 2.3);
//   * spring deflections s_ft, s_rr: high-pass at f_c (domain II), then differentiated
//     twice for the unsprung-mass accelerations s̈ of eq. 2.44–2.45 (delay M + 1);
//   * ω̇_x = d/dt of the low-passed roll rate, for M_Roll of eq. 2.42 (delay M + 1);
//   * ω̇_ft, ω̇_rr: central differences of the ABS wheel speeds, for the wheel dynamics of
//     eq. 2.55 and the rotational mass of eq. 2.14 (delay 1; Table 2.1: no filter);
//   * v, φ, p, T_e, gear: unfiltered (delay 0);
//   * slope α and mass m: from their estimators, which arrive estimator_delay_samples late.
// The signal buffer (signal_buffer.h) holds each back to the largest of these delays, D =
// max(M + 1, estimator delay) = total_delay_samples(): the output of the push of input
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
#include "ridescope/engine/loads/signal_buffer.h"
#include "ridescope/engine/vehicle.h"

#include <cstdint>
#include <vector>

namespace ridescope::loads {

// One sample of the onboard signals (channels.md names, SI units) and of the estimators.
struct OnboardSample {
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
  double slope_rad = 0.0;
  double mass_kg = 0.0;
  double cog_height_m = 0.0;  // h_cog = h_cog|0 cos φ, eq. 2.35
  double cog_depth_m = 0.0;   // d_cog = h_cog|0 sin φ, eq. 2.36
};

class Preprocessor {
 public:
  // Throws std::invalid_argument for a sample rate ≤ 0, a crossover frequency outside
  // (0, f_s/2), even taps or a negative estimator delay.
  Preprocessor(const VehicleParameters& vehicle, double sample_rate_hz, const PreprocessorSettings& settings = {});

  PreprocessedSample push(const OnboardSample& in);
  void reset();

  // D: the output of a push belongs to the input sample total_delay_samples() earlier.
  int total_delay_samples() const { return buffer_.total_delay(); }
  int filter_taps() const { return lp_ax_.taps(); }
  int filter_delay_samples() const { return lp_ax_.delay_samples(); }
  double crossover_hz() const { return fc_hz_; }
  double sample_rate_hz() const { return rate_hz_; }

 private:
  double rate_hz_;
  double fc_hz_;
  double h0_m_;
  double inv_beta_ft_, inv_beta_rr_;
  FirFilter lp_ax_, lp_az_, lp_roll_rate_, hp_s_ft_, hp_s_rr_;
  Differentiator d_roll_rate_, dd_s_ft_, dd_s_rr_, d_omega_ft_, d_omega_rr_;
  SignalBuffer buffer_;
  std::vector<double> in_, out_;
  std::int64_t count_ = 0;
};

}  // namespace ridescope::loads
