#pragma once
// Linear-phase FIR filters and numerical differentiators of the preprocessor (thesis
// section 2.3.6: "Linear finite impulse response filters (FIR) were implemented. They are
// designed to have a linear phase delay, which makes the synchronisation of all required
// signals feasible"; Hamming [25]).
//
// Design: windowed sinc with a Hamming window, w[n] = 0.54 − 0.46 cos(2πn / (N − 1)),
// N odd. The low-pass h[n] = 2 f_c/f_s · sinc(2 f_c/f_s · (n − M)) · w[n], M = (N − 1)/2,
// is scaled to a DC gain of exactly 1; the high-pass is its spectral inversion
// δ[n − M] − h_lp[n] (DC gain exactly 0). Both gains are 1/2 (−6 dB) at the cut-off, and
// low-pass plus high-pass of the same design is a pure delay of M samples: what one
// filter removes the other keeps (the two domains of Figure 2.3 split at f_c without a gap
// or an overlap). The Hamming window gives ≈ 53 dB stop-band attenuation and a transition
// band ≈ 3.3 f_s / N wide. The taps are symmetric, so the phase is linear and every
// frequency is delayed by the same group delay M = (N − 1)/2 samples.
//
// Online: push() takes one sample and returns one; the first sample primes the history
// (as if the signal had always had that value), so a low-pass starts at its input and a
// high-pass at 0, without a start-up transient.

#include <array>
#include <cstddef>
#include <vector>

namespace ridescope::loads {

enum class FirType { LowPass, HighPass };

// Odd number of taps for a Hamming-windowed sinc whose transition band is
// `transition_hz` wide at `sample_rate_hz`: N ≥ 3.3 f_s / Δf, at least 3.
int hammingTapsForTransition(double transition_hz, double sample_rate_hz);

// The taps of the windowed-sinc design above. Throws std::invalid_argument for a
// non-positive `taps`, an even `taps` for a high-pass or a cut-off outside (0, f_s/2). An
// even number of taps (low-pass only: its response is zero at f_s/2) is linear-phase too,
// with the half-integer group delay (N − 1)/2: it lines up a signal that already lags by
// half a sample (an IMU that reports the mean over its frame) with the sampled ones.
std::vector<double> designWindowedSinc(FirType type, double cutoff_hz, double sample_rate_hz, int taps);

// A band-pass of the same design, h_lp(high) − h_lp(low) (DC gain exactly 0, −6 dB at
// both edges, linear phase with group delay (N − 1)/2).
std::vector<double> designBandPass(double low_hz, double high_hz, double sample_rate_hz, int taps);

class FirFilter {
 public:
  FirFilter(FirType type, double cutoff_hz, double sample_rate_hz, int taps);
  // Any symmetric (linear-phase) set of taps; throws std::invalid_argument when empty.
  explicit FirFilter(std::vector<double> taps);

  double push(double x);
  // Forget the history; the next sample primes it again.
  void reset() { primed_ = false; }

  int taps() const { return static_cast<int>(taps_.size()); }
  // Group delay (N − 1)/2 samples (exact for symmetric taps), rounded down for even taps.
  int delay_samples() const { return (taps() - 1) / 2; }
  double group_delay_samples() const { return 0.5 * (taps() - 1); }
  const std::vector<double>& coefficients() const { return taps_; }
  // |H(e^{jω})| at f_hz for sampling at sample_rate_hz (for tests and plots).
  double amplitudeResponse(double f_hz, double sample_rate_hz) const;

 private:
  std::vector<double> taps_;
  std::vector<double> history_;  // 2N: every sample is written twice for a contiguous dot product
  std::size_t newest_ = 0;
  bool primed_ = false;
  bool symmetric_ = false;  // the taps read the same backwards: push() folds them
};

// Numerical derivative by central differences at a fixed sample rate. The 3-point stencils,
// first order y[n] = (x[n] − x[n−2]) / (2 Δt), second order y[n] = (x[n] − 2 x[n−1] +
// x[n−2]) / Δt², are the derivative at sample n − 1 (delay 1). Their gain falls with the
// frequency: sinc(f Δt)-like, 0.88 for the second derivative at 20 Hz, 0.74 at 30 Hz at
// 100 Hz sampling. The 5-point stencils (−x[n] + 8 x[n−1] − 8 x[n−3] + x[n−4]) / 12Δt and
// (−x[n] + 16 x[n−1] − 30 x[n−2] + 16 x[n−3] − x[n−4]) / 12Δt² (fourth-order accurate) are
// the derivative at n − 2 (delay 2) and keep 0.98 at 20 Hz, 0.90 at 30 Hz. All stencils are
// symmetric about their centre: no phase error beyond the delay. The 2-point first
// difference (x[n] − x[n−1]) / Δt is the mean derivative over the last sample interval
// (delay 0 by this class' count; for a smooth signal it is the derivative at n − ½). The
// first sample primes the history (derivative 0).
class Differentiator {
 public:
  // order 1 or 2; points 3 or 5 (or 2 for order 1).
  Differentiator(double sample_rate_hz, int order, int points = 3);
  double push(double x);
  void reset() { primed_ = false; }
  int order() const { return order_; }
  int points() const { return points_; }
  int delay_samples() const { return points_ == 5 ? 2 : points_ == 3 ? 1 : 0; }

 private:
  double rate_hz_;
  int order_;
  int points_;
  std::array<double, 4> x_{};  // x[n−1] … x[n−4]
  bool primed_ = false;
};

}  // namespace ridescope::loads
