#include "ridescope/engine/loads/fir_filter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace ridescope::loads {

int hammingTapsForTransition(double transition_hz, double sample_rate_hz) {
  if (!(transition_hz > 0.0) || !(sample_rate_hz > 0.0)) {
    throw std::invalid_argument("FIR design: transition width and sample rate must be positive");
  }
  auto n = static_cast<int>(std::ceil(3.3 * sample_rate_hz / transition_hz));
  if (n % 2 == 0) ++n;
  return n < 3 ? 3 : n;
}

std::vector<double> designWindowedSinc(FirType type, double cutoff_hz, double sample_rate_hz, int taps) {
  if (taps < 1 || (taps % 2 == 0 && type == FirType::HighPass)) {
    throw std::invalid_argument("FIR design: the number of taps must be positive, and odd for a high-pass");
  }
  if (!(sample_rate_hz > 0.0) || !(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument("FIR design: the cut-off must lie in (0, f_s/2)");
  }
  const double centre = 0.5 * (taps - 1);  // M, half-integer for even taps
  const double fn = 2.0 * cutoff_hz / sample_rate_hz;  // cut-off as a fraction of Nyquist
  std::vector<double> h(static_cast<std::size_t>(taps));
  double sum = 0.0;
  for (int n = 0; n < taps; ++n) {
    const double k = n - centre;
    const double x = std::numbers::pi * fn * k;
    const double sinc = k == 0 ? 1.0 : std::sin(x) / x;
    const double w = taps == 1 ? 1.0 : 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * n / (taps - 1));
    h[static_cast<std::size_t>(n)] = fn * sinc * w;
    sum += h[static_cast<std::size_t>(n)];
  }
  for (double& c : h) c /= sum;  // DC gain exactly 1
  if (type == FirType::HighPass) {
    for (double& c : h) c = -c;
    h[static_cast<std::size_t>((taps - 1) / 2)] += 1.0;  // δ[n − M] − h_lp[n]
  }
  return h;
}

std::vector<double> designBandPass(double low_hz, double high_hz, double sample_rate_hz, int taps) {
  if (!(low_hz < high_hz)) throw std::invalid_argument("FIR design: the band's lower edge must lie below its upper");
  std::vector<double> h = designWindowedSinc(FirType::LowPass, high_hz, sample_rate_hz, taps);
  const std::vector<double> low = designWindowedSinc(FirType::LowPass, low_hz, sample_rate_hz, taps);
  for (std::size_t n = 0; n < h.size(); ++n) h[n] -= low[n];  // DC gain exactly 0
  return h;
}

FirFilter::FirFilter(FirType type, double cutoff_hz, double sample_rate_hz, int taps)
    : FirFilter(designWindowedSinc(type, cutoff_hz, sample_rate_hz, taps)) {}

FirFilter::FirFilter(std::vector<double> taps) : taps_(std::move(taps)) {
  if (taps_.empty()) throw std::invalid_argument("FIR filter: no taps");
  history_.assign(2 * taps_.size(), 0.0);
  symmetric_ = std::equal(taps_.begin(), taps_.end(), taps_.rbegin());
}

double FirFilter::push(double x) {
  const std::size_t N = taps_.size();
  if (!primed_) {
    history_.assign(2 * N, x);
    newest_ = 0;
    primed_ = true;
  } else {
    newest_ = newest_ == 0 ? N - 1 : newest_ - 1;
    history_[newest_] = x;
    history_[newest_ + N] = x;
  }
  // history_[newest_ + k] = x[n − k]
  const double* h = history_.data() + newest_;
  double y = 0.0;
  if (symmetric_) {  // h[k] = h[N − 1 − k]: half the multiplications
    const std::size_t half = N / 2;
    for (std::size_t k = 0; k < half; ++k) y += taps_[k] * (h[k] + h[N - 1 - k]);
    if (N % 2 == 1) y += taps_[half] * h[half];
    return y;
  }
  for (std::size_t k = 0; k < N; ++k) y += taps_[k] * h[k];
  return y;
}

double FirFilter::amplitudeResponse(double f_hz, double sample_rate_hz) const {
  const double w = 2.0 * std::numbers::pi * f_hz / sample_rate_hz;
  std::complex<double> H = 0.0;
  for (std::size_t n = 0; n < taps_.size(); ++n) H += taps_[n] * std::polar(1.0, -w * static_cast<double>(n));
  return std::abs(H);
}

Differentiator::Differentiator(double sample_rate_hz, int order, int points)
    : rate_hz_(sample_rate_hz), order_(order), points_(points) {
  if (!(sample_rate_hz > 0.0)) throw std::invalid_argument("Differentiator: the sample rate must be positive");
  if (order != 1 && order != 2) throw std::invalid_argument("Differentiator: order 1 or 2");
  if (points != 3 && points != 5 && !(points == 2 && order == 1)) {
    throw std::invalid_argument("Differentiator: a stencil of 3 or 5 points (2 for the first order)");
  }
}

double Differentiator::push(double x) {
  if (!primed_) {
    x_.fill(x);
    primed_ = true;
  }
  // x_[i] = x[n − 1 − i]
  double y;
  if (points_ == 2) {  // (x[n] − x[n−1]) / Δt
    y = (x - x_[0]) * rate_hz_;
  } else if (points_ == 3) {
    y = order_ == 1 ? 0.5 * (x - x_[1]) * rate_hz_ : (x - 2.0 * x_[0] + x_[1]) * rate_hz_ * rate_hz_;
  } else if (order_ == 1) {  // (−x[n] + 8 x[n−1] − 8 x[n−3] + x[n−4]) / 12Δt, at n − 2
    y = (-x + 8.0 * x_[0] - 8.0 * x_[2] + x_[3]) * (rate_hz_ / 12.0);
  } else {  // (−x[n] + 16 x[n−1] − 30 x[n−2] + 16 x[n−3] − x[n−4]) / 12Δt², at n − 2
    y = (-x + 16.0 * x_[0] - 30.0 * x_[1] + 16.0 * x_[2] - x_[3]) * (rate_hz_ * rate_hz_ / 12.0);
  }
  x_[3] = x_[2];
  x_[2] = x_[1];
  x_[1] = x_[0];
  x_[0] = x;
  return y;
}

}  // namespace ridescope::loads
