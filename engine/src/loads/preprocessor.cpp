#include "ridescope/engine/loads/preprocessor.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ridescope::loads {
namespace {

// Channels of the signal buffer.
enum Channel : std::size_t {
  kV, kAx, kAz, kRoll, kRollRate, kRollAccel, kTravelFt, kTravelRr, kTravelAccelFt, kTravelAccelRr,
  kPFt, kPRr, kTe, kGear, kOmegaFt, kOmegaRr, kOmegaDotFt, kOmegaDotRr, kPitchRate, kPitchAccel, kEngineSpeed,
  kSlope, kMass, kChannels
};

int tapsFor(const VehicleParameters& vehicle, double rate_hz, const PreprocessorSettings& s) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("Preprocessor: the sample rate must be positive");
  if (s.estimator_delay_samples < 0) throw std::invalid_argument("Preprocessor: negative estimator delay");
  if (s.filter_taps != 0) {
    if (s.filter_taps < 3 || s.filter_taps % 2 == 0) throw std::invalid_argument("Preprocessor: filter_taps must be odd and ≥ 3");
    return s.filter_taps;
  }
  return hammingTapsForTransition(0.5 * vehicle.crossover_frequency_hz, rate_hz);
}

int meanHalfWidth(const PreprocessorSettings& s) {
  if (s.wheel_accel_half_width < 0) throw std::invalid_argument("Preprocessor: negative wheel_accel_half_width");
  if (!(s.command_step_torque_Nm >= 0.0) || !(s.command_step_pressure_Pa >= 0.0)) {
    throw std::invalid_argument("Preprocessor: the command steps must not be negative");
  }
  return s.wheel_accel_half_width;
}

// A cut-off of the settings: 0 picks `fallback_hz`.
double cutoff(double setting_hz, double fallback_hz, double rate_hz, const char* name) {
  const double f = setting_hz == 0.0 ? fallback_hz : setting_hz;
  if (!(f > 0.0 && f < 0.5 * rate_hz)) {
    throw std::invalid_argument(std::string("Preprocessor: ") + name + " must lie in (0, f_s/2)");
  }
  return f;
}

std::array<int, kChannels> arrivalDelays(int M, int D1, int Dw, bool filter_omega, int mean_h, int estimator_delay) {
  std::array<int, kChannels> d{};  // unfiltered: 0
  d[kAx] = d[kAz] = d[kRollRate] = d[kPitchRate] = d[kTravelFt] = d[kTravelRr] = M;
  d[kRollAccel] = d[kPitchAccel] = d[kTravelAccelFt] = d[kTravelAccelRr] = M + D1;
  d[kOmegaDotFt] = (filter_omega ? M : 0) + Dw;
  d[kOmegaDotRr] = d[kOmegaDotFt] + mean_h;
  d[kTe] = mean_h;
  d[kSlope] = d[kMass] = estimator_delay;
  return d;
}

// The IMU's low-passes: one tap fewer (even, delay M − ½) when the IMU reports its frame's
// mean, which lags the sampled signals by half a sample (header).
std::vector<double> imuLowPass(double cutoff_hz, double rate_hz, int taps, bool frame_mean) {
  return designWindowedSinc(FirType::LowPass, cutoff_hz, rate_hz, frame_mean ? taps - 1 : taps);
}

std::vector<double> travelFilter(const PreprocessorSettings& s, double fc_hz, double rate_hz, int taps) {
  const double low = cutoff(s.travel_highpass_hz, fc_hz, rate_hz, "travel_highpass_hz");
  if (s.travel_lowpass_hz == 0.0) return designWindowedSinc(FirType::HighPass, low, rate_hz, taps);
  return designBandPass(low, cutoff(s.travel_lowpass_hz, fc_hz, rate_hz, "travel_lowpass_hz"), rate_hz, taps);
}

}  // namespace

Preprocessor::Preprocessor(const VehicleParameters& vehicle, double sample_rate_hz, const PreprocessorSettings& settings)
    : rate_hz_(sample_rate_hz),
      fc_hz_(vehicle.crossover_frequency_hz),
      h0_m_(vehicle.cog_height_m),
      inv_beta_ft_(1.0 / vehicle.velocity_ratio_front),
      inv_beta_rr_(1.0 / vehicle.velocity_ratio_rear),
      taps_(tapsFor(vehicle, sample_rate_hz, settings)),
      lp_ax_(imuLowPass(cutoff(0.0, fc_hz_, sample_rate_hz, "crossover_frequency_hz"), sample_rate_hz, taps_,
                        settings.imu_frame_mean)),
      lp_az_(imuLowPass(cutoff(settings.vertical_accel_cutoff_hz, fc_hz_, sample_rate_hz, "vertical_accel_cutoff_hz"),
                        sample_rate_hz, taps_, settings.imu_frame_mean)),
      lp_roll_rate_(lp_ax_.coefficients()),
      lp_pitch_rate_(imuLowPass(cutoff(settings.pitch_rate_cutoff_hz, fc_hz_, sample_rate_hz, "pitch_rate_cutoff_hz"),
                                sample_rate_hz, taps_, settings.imu_frame_mean)),
      hp_s_ft_(travelFilter(settings, fc_hz_, sample_rate_hz, taps_)),
      hp_s_rr_(hp_s_ft_.coefficients()),
      lp_omega_ft_(settings.wheel_speed_cutoff_hz == 0.0
                       ? std::vector<double>{1.0}
                       : designWindowedSinc(FirType::LowPass,
                                            cutoff(settings.wheel_speed_cutoff_hz, fc_hz_, sample_rate_hz,
                                                   "wheel_speed_cutoff_hz"),
                                            sample_rate_hz, taps_)),
      lp_omega_rr_(lp_omega_ft_.coefficients()),
      filter_omega_(settings.wheel_speed_cutoff_hz != 0.0),
      d_roll_rate_(sample_rate_hz, 1, settings.derivative_points),
      d_pitch_rate_(sample_rate_hz, 1, settings.derivative_points),
      dd_s_ft_(sample_rate_hz, 2, settings.derivative_points),
      dd_s_rr_(sample_rate_hz, 2, settings.derivative_points),
      d_omega_ft_(sample_rate_hz, 1, settings.wheel_derivative_points),
      d_omega_rr_(sample_rate_hz, 1, settings.wheel_derivative_points),
      step_rr_((filter_omega_ ? (taps_ - 1) / 2 : 0) + d_omega_rr_.delay_samples()),
      mean_omega_dot_rr_(meanHalfWidth(settings)),
      mean_te_(meanHalfWidth(settings)),
      step_torque_Nm_(settings.command_step_torque_Nm),
      step_pressure_Pa_(settings.command_step_pressure_Pa),
      buffer_(arrivalDelays((taps_ - 1) / 2, d_roll_rate_.delay_samples(), d_omega_ft_.delay_samples(), filter_omega_,
                            mean_omega_dot_rr_.delay_samples(), settings.estimator_delay_samples)),
      in_(kChannels, 0.0),
      out_(kChannels, 0.0) {}

PreprocessedSample Preprocessor::push(const OnboardSample& s) {
  // Filter (Table 2.1) and differentiate; each value carries its own delay here.
  in_[kV] = s.v_mps;
  in_[kAx] = lp_ax_.push(s.ax_mps2);
  in_[kAz] = lp_az_.push(s.az_mps2);
  in_[kRoll] = s.roll_rad;
  in_[kRollRate] = lp_roll_rate_.push(s.roll_rate_radps);
  in_[kRollAccel] = d_roll_rate_.push(in_[kRollRate]);  // ω̇_x, eq. 2.42
  // Wheel travel from the sensor's (eq. 4.2), compression positive; high-pass at f_c, then
  // s̈ for eq. 2.44–2.45.
  in_[kTravelFt] = hp_s_ft_.push(s.s_ft_m * inv_beta_ft_);
  in_[kTravelRr] = hp_s_rr_.push(s.s_rr_m * inv_beta_rr_);
  in_[kTravelAccelFt] = dd_s_ft_.push(in_[kTravelFt]);
  in_[kTravelAccelRr] = dd_s_rr_.push(in_[kTravelRr]);
  in_[kGear] = static_cast<double>(s.gear);
  in_[kOmegaFt] = s.omega_ft_radps;
  in_[kOmegaRr] = s.omega_rr_radps;
  // The rear wheel's ω̇ and T_e within the segments of its commands (segment_mean.h). The
  // difference quotients of the first samples have no earlier speed and count as unknown.
  const bool first = count_ == 0;
  const bool step_rr = !first && (std::abs(s.Te_Nm - previous_.Te_Nm) > step_torque_Nm_ ||
                                  std::abs(s.p_rr_Pa - previous_.p_rr_Pa) > step_pressure_Pa_ || s.gear != previous_.gear);
  previous_ = s;
  const bool omega_dot_known = count_ >= d_omega_rr_.points() - 1 + (filter_omega_ ? taps_ - 1 : 0);
  const double omega_dot_ft = d_omega_ft_.push(filter_omega_ ? lp_omega_ft_.push(s.omega_ft_radps) : s.omega_ft_radps);
  const double omega_dot_rr = d_omega_rr_.push(filter_omega_ ? lp_omega_rr_.push(s.omega_rr_radps) : s.omega_rr_radps);
  in_[kOmegaDotFt] = omega_dot_ft;
  in_[kOmegaDotRr] = mean_omega_dot_rr_.push(omega_dot_rr, omega_dot_known, step_rr_.push(step_rr ? 1.0 : 0.0) != 0.0);
  in_[kPFt] = s.p_ft_Pa;
  in_[kPRr] = s.p_rr_Pa;
  in_[kTe] = mean_te_.push(s.Te_Nm, true, step_rr);
  // ω_y and θ̈ for the pitch inertia; a ride without the channel has no pitch part.
  in_[kPitchRate] = lp_pitch_rate_.push(std::isfinite(s.pitch_rate_radps) ? s.pitch_rate_radps : 0.0);
  in_[kPitchAccel] = d_pitch_rate_.push(in_[kPitchRate]);
  in_[kEngineSpeed] = std::isfinite(s.engine_speed_rpm) && s.engine_speed_rpm >= 0.0 ? s.engine_speed_rpm : -1.0;
  in_[kSlope] = s.slope_rad;
  in_[kMass] = s.mass_kg;

  // Align (Figure 2.8, signal buffer).
  buffer_.push(in_, out_);

  // Correct (eq. 2.35–2.37) at the common instant.
  PreprocessedSample p;
  p.index = count_ - buffer_.total_delay();
  ++count_;
  p.v_mps = out_[kV];
  p.ax_mps2 = out_[kAx];
  p.az_raw_mps2 = out_[kAz];
  p.roll_rad = out_[kRoll];
  const double c = std::cos(p.roll_rad), sn = std::sin(p.roll_rad);
  p.az_mps2 = p.az_raw_mps2 * c;  // eq. 2.37
  p.cog_height_m = h0_m_ * c;     // eq. 2.35
  p.cog_depth_m = h0_m_ * sn;     // eq. 2.36
  p.roll_rate_radps = out_[kRollRate];
  p.roll_accel_radps2 = out_[kRollAccel];
  p.travel_ft_m = out_[kTravelFt];
  p.travel_rr_m = out_[kTravelRr];
  p.travel_accel_ft_mps2 = out_[kTravelAccelFt];
  p.travel_accel_rr_mps2 = out_[kTravelAccelRr];
  p.p_ft_Pa = out_[kPFt];
  p.p_rr_Pa = out_[kPRr];
  p.Te_Nm = out_[kTe];
  p.gear = static_cast<int>(std::lround(out_[kGear]));
  p.omega_ft_radps = out_[kOmegaFt];
  p.omega_rr_radps = out_[kOmegaRr];
  p.omega_dot_ft_radps2 = out_[kOmegaDotFt];
  p.omega_dot_rr_radps2 = out_[kOmegaDotRr];
  p.pitch_rate_radps = out_[kPitchRate];
  p.pitch_accel_radps2 = out_[kPitchAccel];
  p.engine_speed_rpm = out_[kEngineSpeed];
  p.slope_rad = out_[kSlope];
  p.mass_kg = out_[kMass];
  return p;
}

void Preprocessor::reset() {
  for (FirFilter* f : {&lp_ax_, &lp_az_, &lp_roll_rate_, &lp_pitch_rate_, &hp_s_ft_, &hp_s_rr_, &lp_omega_ft_, &lp_omega_rr_}) {
    f->reset();
  }
  for (Differentiator* d : {&d_roll_rate_, &d_pitch_rate_, &dd_s_ft_, &dd_s_rr_, &d_omega_ft_, &d_omega_rr_}) d->reset();
  step_rr_.reset();
  mean_omega_dot_rr_.reset();
  mean_te_.reset();
  previous_ = {};
  buffer_.reset();
  count_ = 0;
}

}  // namespace ridescope::loads
