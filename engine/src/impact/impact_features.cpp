#include "ridescope/engine/impact/impact_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ridescope::impact {
namespace {

std::size_t samplesOf(double seconds, double rate_hz) {
  return static_cast<std::size_t>(std::llround(seconds * rate_hz));
}

}  // namespace

void RideSignals::check() const {
  if (omega_ft_radps.size() != t_s.size() || s_ft_m.size() != t_s.size()) {
    throw std::invalid_argument("impact detection: t (" + std::to_string(t_s.size()) + "), omega_ft (" +
                                std::to_string(omega_ft_radps.size()) + ") and s_ft (" +
                                std::to_string(s_ft_m.size()) + ") differ in length");
  }
}

// ---- Standardisation (eq. 4.8) ----

Features Standardisation::apply(const RawFeatures& raw) const {
  return {(raw.alpha_pp_radps2 - mean[0]) / stddev[0], (raw.sdot_pp_mps - mean[1]) / stddev[1]};
}

RawFeatures Standardisation::unapply(const Features& x) const {
  return {mean[0] + x[0] * stddev[0], mean[1] + x[1] * stddev[1]};
}

Standardisation Standardisation::fit(const std::vector<RawFeatures>& raw) {
  if (raw.size() < 2) {
    throw std::invalid_argument("standardisation: needs at least two windows, got " + std::to_string(raw.size()));
  }
  Standardisation s;
  const auto n = static_cast<double>(raw.size());
  for (int f = 0; f < 2; ++f) {
    auto value = [f](const RawFeatures& r) { return f == 0 ? r.alpha_pp_radps2 : r.sdot_pp_mps; };
    double sum = 0.0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const double v = value(raw[i]);
      if (!std::isfinite(v)) {
        throw std::invalid_argument("standardisation: window " + std::to_string(i) + " has a non-finite " +
                                    (f == 0 ? "alpha_pp" : "sdot_pp"));
      }
      sum += v;
    }
    const double mean = sum / n;
    double ss = 0.0;
    for (const RawFeatures& r : raw) ss += (value(r) - mean) * (value(r) - mean);
    const double sd = std::sqrt(ss / (n - 1.0));
    if (!(sd > 0.0)) {
      throw std::invalid_argument(std::string("standardisation: ") + (f == 0 ? "alpha_pp" : "sdot_pp") +
                                  " has no spread over the windows");
    }
    s.mean[static_cast<std::size_t>(f)] = mean;
    s.stddev[static_cast<std::size_t>(f)] = sd;
  }
  return s;
}

// ---- the monotonic queue ----

ImpactFeatureExtractor::ExtremeQueue::ExtremeQueue(std::size_t capacity, bool maximum)
    : index_(capacity), value_(capacity), maximum_(maximum) {}

void ImpactFeatureExtractor::ExtremeQueue::push(std::uint64_t index, double value) {
  const std::size_t cap = index_.size();
  // Values the new one dominates can never be the extreme again.
  while (size_ > 0) {
    std::size_t back = head_ + size_ - 1;
    if (back >= cap) back -= cap;
    if (maximum_ ? value_[back] > value : value_[back] < value) break;
    --size_;
  }
  std::size_t slot = head_ + size_;
  if (slot >= cap) slot -= cap;
  index_[slot] = index;
  value_[slot] = value;
  ++size_;
}

void ImpactFeatureExtractor::ExtremeQueue::expire(std::uint64_t oldest_kept) {
  while (size_ > 0 && index_[head_] < oldest_kept) {
    if (++head_ == index_.size()) head_ = 0;
    --size_;
  }
}

// ---- the feature extractor (section 4.5.2) ----

namespace {
std::size_t checkedWindow(double rate_hz, const ImpactTuning& t) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("impact features: sample rate must be positive");
  if (!(t.window_s > 0.0) || !std::isfinite(t.window_s)) throw std::invalid_argument("impact features: window_s must be positive");
  if (!(t.hop_s > 0.0) || !std::isfinite(t.hop_s)) throw std::invalid_argument("impact features: hop_s must be positive");
  const std::size_t n = samplesOf(t.window_s, rate_hz);
  if (n < 2) throw std::invalid_argument("impact features: the window must hold at least two samples");
  return n;
}
}  // namespace

ImpactFeatureExtractor::ImpactFeatureExtractor(double sample_rate_hz, const ImpactTuning& tuning)
    : rate_hz_(sample_rate_hz),
      dt_s_(1.0 / sample_rate_hz),
      n_(checkedWindow(sample_rate_hz, tuning)),
      hop_(std::max<std::size_t>(1, samplesOf(tuning.hop_s, sample_rate_hz))),
      time_ring_(n_ + 1, 0.0),
      sdot_ring_(n_, 0.0),
      alpha_max_(n_ + 1, true),
      alpha_min_(n_ + 1, false),
      sdot_max_(n_ + 1, true),
      sdot_min_(n_ + 1, false) {}

void ImpactFeatureExtractor::reset() {
  std::fill(time_ring_.begin(), time_ring_.end(), 0.0);
  std::fill(sdot_ring_.begin(), sdot_ring_.end(), 0.0);
  alpha_max_.clear();
  alpha_min_.clear();
  sdot_max_.clear();
  sdot_min_.clear();
  sdot_sum_ = 0.0;
  samples_ = 0;
  time_pos_ = sdot_pos_ = hop_phase_ = 0;
  last_invalid_ = 0;
  prev_omega_ = prev_s_ = 0.0;
  window_ = FeatureWindow{};
}

const FeatureWindow& ImpactFeatureExtractor::window() const { return window_; }

bool ImpactFeatureExtractor::step(double t_s, double omega_ft_radps, double s_ft_m) {
  const std::uint64_t k = samples_++;  // raw sample index
  // Ring positions of sample k (k mod N + 1) and of difference k (k mod N), kept by counting:
  // no division a sample.
  if (k > 0 && ++time_pos_ == n_ + 1) time_pos_ = 0;
  if (k > 0 && ++sdot_pos_ == n_) sdot_pos_ = 0;
  time_ring_[time_pos_] = t_s;
  const double prev_omega = prev_omega_, prev_s = prev_s_;
  prev_omega_ = omega_ft_radps;
  prev_s_ = s_ft_m;
  if (k == 0) return false;  // a difference needs two samples

  // Difference k: the slope over [t_{k−1}, t_k] (eq. 4.7 and ṡ_ft).
  const double alpha = (omega_ft_radps - prev_omega) / dt_s_;
  const double sdot = (s_ft_m - prev_s) / dt_s_;
  const bool valid = std::isfinite(alpha) && std::isfinite(sdot);
  const std::size_t slot = sdot_pos_;
  sdot_sum_ -= sdot_ring_[slot];  // the difference k − N leaves the window
  sdot_ring_[slot] = valid ? sdot : 0.0;
  if (valid) {
    sdot_sum_ += sdot;
    alpha_max_.push(k, alpha);
    alpha_min_.push(k, alpha);
    sdot_max_.push(k, sdot);
    sdot_min_.push(k, sdot);
  } else {
    last_invalid_ = k;
  }
  if (slot == 0) {  // once a window's length, the running sum is summed afresh (no drift)
    sdot_sum_ = 0.0;
    for (const double v : sdot_ring_) sdot_sum_ += v;
  }
  if (k < n_) return false;
  const std::uint64_t first_difference = k - n_ + 1;
  alpha_max_.expire(first_difference);
  alpha_min_.expire(first_difference);
  sdot_max_.expire(first_difference);
  sdot_min_.expire(first_difference);
  const bool hop = hop_phase_ == 0;
  if (++hop_phase_ == hop_) hop_phase_ = 0;
  if (!hop) return false;
  if (last_invalid_ != 0 && last_invalid_ >= first_difference) return false;  // a NaN inside

  FeatureWindow& w = window_;
  w.first_sample = static_cast<std::size_t>(k - n_);
  w.last_sample = static_cast<std::size_t>(k);
  w.t_start_s = time_ring_[time_pos_ + 1 == n_ + 1 ? 0 : time_pos_ + 1];  // sample k − N
  w.t_end_s = t_s;
  w.raw.alpha_pp_radps2 = alpha_max_.value() - alpha_min_.value();
  w.raw.sdot_pp_mps = sdot_max_.value() - sdot_min_.value();
  const double mean = sdot_sum_ / static_cast<double>(n_);
  const std::uint64_t peak = sdot_max_.value() - mean >= mean - sdot_min_.value() ? sdot_max_.index() : sdot_min_.index();
  w.peak_sample = static_cast<std::size_t>(peak);
  w.t_peak_s = 0.5 * (time_ring_[(peak - 1) % (n_ + 1)] + time_ring_[peak % (n_ + 1)]);
  return true;
}

// ---- batch views ----

std::vector<FeatureWindow> featureWindows(const RideSignals& ride, const ImpactTuning& tuning) {
  ride.check();
  ImpactFeatureExtractor x(ride.sample_rate_hz, tuning);
  std::vector<FeatureWindow> out;
  out.reserve(ride.t_s.size() / std::max<std::size_t>(1, x.hopSamples()) + 1);
  for (std::size_t k = 0; k < ride.t_s.size(); ++k) {
    if (x.step(ride.t_s[k], ride.omega_ft_radps[k], ride.s_ft_m[k])) out.push_back(x.window());
  }
  return out;
}

std::vector<LabelledWindow> trainingWindows(const RideSignals& ride, const std::vector<LabelledTime>& labels,
                                            const TrainingWindowOptions& options, const ImpactTuning& tuning) {
  ride.check();
  const std::size_t n_samples = ride.t_s.size();
  ImpactFeatureExtractor extractor(ride.sample_rate_hz, tuning);
  const std::size_t n = extractor.windowSamples();
  const double dt = 1.0 / ride.sample_rate_hz;
  std::vector<LabelledWindow> out;

  // The labelled events: the ṡ_ft peak near each mark, the window centred on it.
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double t = labels[i].t_s;
    if (!std::isfinite(t) || n_samples < n + 1) continue;
    const auto lo_it = std::lower_bound(ride.t_s.begin(), ride.t_s.end(), t - options.search_s);
    const auto hi_it = std::upper_bound(ride.t_s.begin(), ride.t_s.end(), t + options.search_s);
    std::size_t lo = static_cast<std::size_t>(lo_it - ride.t_s.begin());
    const std::size_t hi = static_cast<std::size_t>(hi_it - ride.t_s.begin());  // one past
    lo = std::max<std::size_t>(lo, 1);
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      const double sdot = (ride.s_ft_m[k] - ride.s_ft_m[k - 1]) / dt;
      if (std::isfinite(sdot)) sum += sdot, ++count;
    }
    if (count == 0) continue;
    const double mean = sum / static_cast<double>(count);
    std::size_t peak = 0;
    double largest = -1.0;
    for (std::size_t k = lo; k < hi; ++k) {
      const double d = std::abs((ride.s_ft_m[k] - ride.s_ft_m[k - 1]) / dt - mean);
      if (std::isfinite(d) && d > largest) largest = d, peak = k;
    }
    // Differences peak − N/2 … peak + N/2 − 1 over the raw samples first … first + N.
    if (peak < n / 2 + 1) continue;
    const std::size_t first = peak - n / 2 - 1;
    if (first + n >= n_samples) continue;
    extractor.reset();
    bool complete = false;
    for (std::size_t k = first; k <= first + n; ++k) {
      complete = extractor.step(ride.t_s[k], ride.omega_ft_radps[k], ride.s_ft_m[k]);
    }
    if (!complete) continue;  // a NaN in the window
    LabelledWindow lw{extractor.window(), labels[i].label, i};
    lw.window.first_sample += first;
    lw.window.last_sample += first;
    lw.window.peak_sample += first;
    out.push_back(lw);
  }

  if (options.service_windows) {
    std::vector<std::pair<double, double>> keep_off = options.exclude;
    for (const LabelledTime& l : labels) keep_off.emplace_back(l.t_s - options.clearance_s, l.t_s + options.clearance_s);
    ImpactTuning tiles = tuning;
    tiles.hop_s = tuning.window_s;  // hop = window: the windows follow one another
    ImpactFeatureExtractor tiler(ride.sample_rate_hz, tiles);
    for (std::size_t k = 0; k < n_samples; ++k) {
      if (!tiler.step(ride.t_s[k], ride.omega_ft_radps[k], ride.s_ft_m[k])) continue;
      const FeatureWindow& w = tiler.window();
      const bool near = std::any_of(keep_off.begin(), keep_off.end(), [&w](const std::pair<double, double>& span) {
        return w.t_end_s >= span.first && w.t_start_s <= span.second;
      });
      if (!near) out.push_back({w, ImpactClass::Service, kServiceWindow});
    }
  }
  return out;
}

StandardisedSet standardise(const std::vector<LabelledWindow>& windows) {
  std::vector<RawFeatures> raw;
  raw.reserve(windows.size());
  for (const LabelledWindow& w : windows) raw.push_back(w.window.raw);
  StandardisedSet out;
  out.standardisation = Standardisation::fit(raw);
  out.set.x.reserve(windows.size());
  out.set.y.reserve(windows.size());
  for (const LabelledWindow& w : windows) {
    out.set.x.push_back(out.standardisation.apply(w.window.raw));
    out.set.y.push_back(w.label);
  }
  return out;
}

}  // namespace ridescope::impact
