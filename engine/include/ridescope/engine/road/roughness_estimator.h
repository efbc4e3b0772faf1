#pragma once
// Road profile estimator of section 3.5.4 (Figure 3.7) with the extensions of section 4.4.2:
// the ISO 8608 class of the road from the suspension's response, one window at a time.
//
//   1. A buffer of Δt_buf = 1 s of the onboard signals (v, s_ft, s_rr, yaw rate).
//   2. Suspension travel to wheel travel with the velocity ratio β (eq. 4.2: β = ∂l_s/∂z,
//      so z = l_s / β; both compression positive, channels.md).
//   3. Each wheel's window detrended, Tukey-windowed (r = 0.05), FFT (FFTW) → PSD_Res(f).
//   4. The road's PSD in the spatial domain at the window's mean speed v̄ (eq. 3.30–3.32,
//      4.1):  PSD_Road(n) = v̄ PSD_Res(f) / |H(f, v̄)|²,  n = f / v̄,
//      with H_ft, H_rr the wheel-travel transfer functions of the linear full-vehicle model
//      (eq. 3.15–3.29, the rear wheel's input delayed by τ = p / v), read from the velocity
//      function stack (section 3.5.4) built in advance on the window's FFT frequencies.
//   5. The front and rear estimates smoothed together in the ten octave bands of Table 3.3
//      with the normalised Gaussian weights (section 4.4.1) — only the bands whose centre
//      lies in the spatial range the window reaches (f_min / v̄ … f_max / v̄, Figure 4.7)
//      and in the ISO 8608 range of eq. 3.12 — and classified by the minimum distance of
//      eq. 3.33.
//   On/off logic (section 4.4.2): a window is `unknown` when the speed falls below 3 m/s,
//   the vehicle's own acceleration v̇ (the least-squares slope of v over the window;
//   thesis-notes.md: not raw a_x, which carries g sin α) or the yaw rate exceeds its
//   threshold anywhere in it, or a signal is missing.
//
// Confidence of a window: the margin of eq. 3.33's distance between the second-nearest and
// the nearest class, per band used (in decades of PSD); 0 means a tie. A class is one factor
// of 4 (0.6 decades) from its neighbours in every band, so a margin near 0.6 is a clear case.
//
// Online: one sample in; every Δt_buf a window is classified (the buffer is then refilled:
// consecutive windows do not overlap, as in section 3.6.3's 100 windows per 100 s). An ECU
// could run it: after construction no allocation.

#include "ridescope/engine/model/linear_inplane.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/road/road_psd.h"
#include "ridescope/engine/vehicle.h"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ridescope::road {

struct RoughnessTuning {
  double window_s = 1.0;          // Δt_buf (sections 3.6.3, 4.4.1)
  double tukey_r = 0.05;          // taper ratio of the Tukey window (section 4.4.2)
  double min_speed_mps = 3.0;     // v ≥ 3 m/s (section 4.4.2)
  // On/off thresholds of section 4.4.2 ("a certain value"): the window's mean v̇ and the
  // largest |yaw rate| in it.
  double max_acceleration_mps2 = 1.0;
  double max_yaw_rate_radps = 0.15;
  // Frequencies of the response used, within the window's FFT bins (1 Hz … 50 Hz at
  // 100 Hz and 1 s, section 4.4.2). The 1 Hz bin is left out: detrending a 1 s record
  // removes the least-squares line, which takes 61 % of the power of a one-cycle sine with
  // it (the bin read 0.38 decades low on the linear model's track); from 2 Hz on it is
  // below 15 %.
  double min_frequency_hz = 2.0;
  double max_frequency_hz = 50.0;
  // The highest octave band centre used: Table 3.3's top band, n_c = 4 cycles/m (EXP 2).
  // eq. 3.12's straight line ends at 2.83 cycles/m, but Table 3.3 lists the band above it,
  // and only with it does every speed reach the "minimum of five octave bands" of
  // Figure 4.7 (at 3–5 m/s the bands n_c = 0.5, 1 and 2 are all eq. 3.12 leaves).
  double max_band_centre_cpm = 4.0;
  // Width of the Gaussian weights in log2(n), and the PSD values a band needs to be used.
  // A 1 s window holds few values per band, each χ²₂-scattered: weights half an octave
  // wide use a band's edge values too, and a band of one or two values (±0.5 decades) is
  // left out rather than given the same say in eq. 3.33 as a band of twenty (docs/road.md
  // has the shares of the Table 3.5 track with each step).
  double sigma_octaves = 0.5;
  std::size_t min_points_per_band = 3;
  // Pre-whitening (Blackman and Tukey): the record is differenced this many times before
  // the window and the FFT, and the periodogram divided by the differences' gain
  // |2 sin(π f Δt)|^(2 d) after. The first differences reach back into the previous
  // window's last d samples (the first window of a ride repeats its first difference).
  // The wheel travel's spectrum falls by about f⁻⁶ above the wheel hop; the Tukey window with r = 0.05 is nearly rectangular, and its side lobes
  // (falling only by f⁻²) leak the strong low-frequency power into the top bins, which read
  // up to 0.4 decades high at 30–50 Hz on the linear model's track. Two differences
  // flatten the spectrum enough for the leakage to vanish; 0 is the thesis' plain
  // periodogram.
  int prewhitening_differences = 2;
  bool use_front = true;          // which wheels' estimates are smoothed together
  bool use_rear = true;
  // Sprung mass of the model in kg (0: the vehicle file's m_s, which includes the rider,
  // Table 3.2) and the velocity grid of the function stack.
  double model_sprung_mass_kg = 0.0;
  double stack_min_speed_mps = 2.0;
  double stack_max_speed_mps = 70.0;
  double stack_speed_step_mps = 0.5;
};

// Why a window has no class (the on/off logic of section 4.4.2, in the order it checks).
enum class RoughnessOff {
  kNone,            // classified
  kMissingSignal,   // a sample of v, s_ft, s_rr or the yaw rate is missing
  kTooSlow,         // a sample below min_speed_mps
  kYawRate,         // |yaw rate| above max_yaw_rate_radps (cornering)
  kAcceleration,    // |v̇| above max_acceleration_mps2
  kNoBands,         // no octave band reached with enough values
};

// One classified window (profile.md `roughness.segments`, Figure 3.13).
struct RoughnessWindow {
  double t_start_s = 0.0, t_end_s = 0.0;
  double x_start_m = 0.0, x_end_m = 0.0;
  std::size_t first_sample = 0, last_sample = 0;
  double mean_speed_mps = 0.0;
  std::optional<RoadClass> road_class;  // empty: unknown (on/off logic or no bands)
  RoughnessOff off = RoughnessOff::kNone;  // why road_class is empty
  double confidence = 0.0;
  OctavePsd octaves;                    // smoothed road PSD (valid when classified)
};

struct RoughnessSample {
  double dt_s = 0.01;
  double v_mps = 0.0;
  double s_ft_m = 0.0;  // suspension (strut) travel, compression positive
  double s_rr_m = 0.0;
  double yaw_rate_radps = 0.0;
};

class RoughnessEstimator {
 public:
  RoughnessEstimator(const VehicleParameters& vehicle, double sample_rate_hz, const RoughnessTuning& tuning = {});
  ~RoughnessEstimator();
  RoughnessEstimator(RoughnessEstimator&&) noexcept;
  RoughnessEstimator& operator=(RoughnessEstimator&&) noexcept;

  // One sample in; the window it completes, if it completes one.
  std::optional<RoughnessWindow> step(const RoughnessSample& s);

  std::size_t window_samples() const { return window_; }
  // Distance travelled per class (A … H) and unknown (index 8), eq. profile.md.
  const std::array<double, kRoadClassCount + 1>& distance_per_class_m() const { return distance_; }
  // The road PSD points of the last window (front then rear, n in cycles/m, G in m³),
  // unsmoothed: the PSD view draws them beneath the octave values.
  std::span<const double> last_n_cpm() const { return {n_.data(), points_}; }
  std::span<const double> last_gd_m3() const { return {g_.data(), points_}; }
  const model::TransferStack& transfer_stack() const { return stack_; }
  const RoughnessTuning& tuning() const { return tuning_; }

 private:
  RoughnessWindow classify();

  RoughnessTuning tuning_;
  double dt_ = 0.01;
  double beta_ft_ = 1.0, beta_rr_ = 1.0;
  std::size_t window_ = 100;
  model::TransferStack stack_;
  std::unique_ptr<Periodogram> periodogram_;
  std::vector<double> v_, z_ft_, z_rr_, psd_;
  std::vector<double> differenced_;     // d samples before the record, then the record, pre-whitened
  std::vector<double> history_ft_, history_rr_;  // the previous window's last d samples
  std::vector<double> whitening_gain_;  // |2 sin(π f Δt)|^(2 d) on the stack's frequencies
  std::vector<double> n_, g_;
  std::size_t points_ = 0;
  std::size_t fill_ = 0, k_ = 0;
  double t_ = 0.0, x_ = 0.0, window_t0_ = 0.0, window_x0_ = 0.0, max_yaw_ = 0.0;
  bool window_missing_ = false, window_slow_ = false;
  std::array<double, kRoadClassCount + 1> distance_{};
};

// The windows of a ride merged into segments of one class (profile.md `roughness.segments`).
struct RoughnessSegment {
  double t_start_s = 0.0, t_end_s = 0.0;
  std::optional<RoadClass> road_class;
};
std::vector<RoughnessSegment> mergeWindows(const std::vector<RoughnessWindow>& windows);

}  // namespace ridescope::road
