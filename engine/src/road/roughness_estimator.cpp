#include "ridescope/engine/road/roughness_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ridescope::road {

RoughnessEstimator::RoughnessEstimator(const VehicleParameters& vehicle, double sample_rate_hz,
                                       const RoughnessTuning& tuning)
    : tuning_(tuning), dt_(1.0 / sample_rate_hz), beta_ft_(vehicle.velocity_ratio_front),
      beta_rr_(vehicle.velocity_ratio_rear) {
  if (!(sample_rate_hz > 0.0)) throw std::invalid_argument("RoughnessEstimator: sample rate must be > 0");
  if (!(beta_ft_ > 0.0) || !(beta_rr_ > 0.0)) {
    throw std::invalid_argument("RoughnessEstimator: velocity ratios must be > 0");
  }
  window_ = static_cast<std::size_t>(std::lround(tuning.window_s * sample_rate_hz));
  if (window_ < 4) throw std::invalid_argument("RoughnessEstimator: the window needs at least 4 samples");
  periodogram_ = std::make_unique<Periodogram>(window_, tuning.tukey_r, true);

  // The FFT bins the estimate uses, and the function stack on exactly those frequencies.
  std::vector<double> f_grid;
  const double df = 1.0 / (static_cast<double>(window_) * dt_);
  for (std::size_t k = 1; k < periodogram_->bins(); ++k) {
    const double f = static_cast<double>(k) * df;
    if (f >= tuning.min_frequency_hz * (1.0 - 1e-9) && f <= tuning.max_frequency_hz * (1.0 + 1e-9)) f_grid.push_back(f);
  }
  if (f_grid.empty()) throw std::invalid_argument("RoughnessEstimator: no FFT bin between the frequency limits");
  std::vector<double> v_grid;
  for (double v = tuning.stack_min_speed_mps; v <= tuning.stack_max_speed_mps + 1e-9; v += tuning.stack_speed_step_mps)
    v_grid.push_back(v);
  if (v_grid.size() < 2) throw std::invalid_argument("RoughnessEstimator: the velocity grid needs two speeds");
  const double m_s = tuning.model_sprung_mass_kg > 0.0 ? tuning.model_sprung_mass_kg : vehicle.sprung_mass_kg;
  stack_.build(vehicle, m_s, std::move(v_grid), std::move(f_grid));

  v_.resize(window_);
  z_ft_.resize(window_);
  z_rr_.resize(window_);
  psd_.resize(periodogram_->bins());
  if (tuning.prewhitening_differences < 0 ||
      static_cast<std::size_t>(tuning.prewhitening_differences) + 4 > window_) {
    throw std::invalid_argument("RoughnessEstimator: prewhitening_differences must be 0 or more and leave 4 samples");
  }
  const auto d = static_cast<std::size_t>(tuning.prewhitening_differences);
  differenced_.resize(d + window_);
  history_ft_.assign(d, std::numeric_limits<double>::quiet_NaN());
  history_rr_.assign(d, std::numeric_limits<double>::quiet_NaN());
  for (const double f : stack_.frequencies_hz()) {
    const double d = 2.0 * std::sin(std::numbers::pi * f * dt_);
    whitening_gain_.push_back(std::pow(d * d, tuning.prewhitening_differences));
  }
  n_.resize(2 * stack_.frequencies_hz().size());
  g_.resize(n_.size());
}

RoughnessEstimator::~RoughnessEstimator() = default;
RoughnessEstimator::RoughnessEstimator(RoughnessEstimator&&) noexcept = default;
RoughnessEstimator& RoughnessEstimator::operator=(RoughnessEstimator&&) noexcept = default;

std::optional<RoughnessWindow> RoughnessEstimator::step(const RoughnessSample& s) {
  const double dt = std::isfinite(s.dt_s) && s.dt_s > 0.0 ? s.dt_s : 0.0;
  if (fill_ == 0) {
    window_t0_ = t_;
    window_x0_ = x_;
    window_missing_ = false;
    window_slow_ = false;
    max_yaw_ = 0.0;
  }
  t_ += dt;
  const bool finite = std::isfinite(s.v_mps) && std::isfinite(s.s_ft_m) && std::isfinite(s.s_rr_m) &&
                      std::isfinite(s.yaw_rate_radps);
  if (std::isfinite(s.v_mps)) x_ += std::abs(s.v_mps) * dt;
  if (!finite) window_missing_ = true;
  if (s.v_mps < tuning_.min_speed_mps) window_slow_ = true;
  if (std::isfinite(s.yaw_rate_radps)) max_yaw_ = std::max(max_yaw_, std::abs(s.yaw_rate_radps));
  v_[fill_] = s.v_mps;
  z_ft_[fill_] = s.s_ft_m / beta_ft_;  // eq. 4.2: wheel travel from strut travel
  z_rr_[fill_] = s.s_rr_m / beta_rr_;
  ++fill_;
  ++k_;
  if (fill_ < window_) return std::nullopt;
  fill_ = 0;
  RoughnessWindow w = classify();
  const std::size_t d = history_ft_.size();
  std::copy(z_ft_.end() - static_cast<std::ptrdiff_t>(d), z_ft_.end(), history_ft_.begin());
  std::copy(z_rr_.end() - static_cast<std::ptrdiff_t>(d), z_rr_.end(), history_rr_.begin());
  distance_[w.road_class ? index(*w.road_class) : kRoadClassCount] += w.x_end_m - w.x_start_m;
  return w;
}

RoughnessWindow RoughnessEstimator::classify() {
  RoughnessWindow w;
  w.t_start_s = window_t0_;
  w.t_end_s = t_;
  w.x_start_m = window_x0_;
  w.x_end_m = x_;
  w.last_sample = k_ - 1;
  w.first_sample = k_ - window_;
  points_ = 0;
  if (window_missing_ || window_slow_ || max_yaw_ > tuning_.max_yaw_rate_radps) {
    w.off = window_missing_ ? RoughnessOff::kMissingSignal
            : window_slow_  ? RoughnessOff::kTooSlow
                            : RoughnessOff::kYawRate;
    return w;
  }

  // Mean speed and the least-squares slope of v over the window: the vehicle's own v̇.
  const double m = static_cast<double>(window_);
  double v_mean = 0.0;
  for (const double v : v_) v_mean += v;
  v_mean /= m;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < window_; ++k) {
    const double dk = static_cast<double>(k) - (m - 1.0) / 2.0;
    sxy += dk * (v_[k] - v_mean);
    sxx += dk * dk;
  }
  w.mean_speed_mps = v_mean;
  if (std::abs(sxy / sxx / dt_) > tuning_.max_acceleration_mps2) {
    w.off = RoughnessOff::kAcceleration;
    return w;
  }

  // eq. 3.32 / 4.1 for each wheel, into one set of points (section 4.4.1).
  const auto& f = stack_.frequencies_hz();
  const std::size_t k0 = static_cast<std::size_t>(std::lround(f.front() * m * dt_));
  const std::size_t d = history_ft_.size();
  auto addWheel = [&](const std::vector<double>& z, const std::vector<double>& history, model::Output output) {
    // Pre-whitened: d differences in place, y_k = y_k − y_(k−1), over the previous
    // window's last d samples and the record; without them (the ride's first window) the
    // record's first d values repeat the first one that has its predecessors.
    std::copy(history.begin(), history.end(), differenced_.begin());
    std::copy(z.begin(), z.end(), differenced_.begin() + static_cast<std::ptrdiff_t>(d));
    const bool continued = std::all_of(history.begin(), history.end(), [](double x) { return std::isfinite(x); });
    const std::size_t first = continued ? 0 : d;  // the first sample the differences start from
    for (std::size_t r = 1; r <= d; ++r) {
      for (std::size_t k = d + window_ - 1; k >= first + r; --k) differenced_[k] -= differenced_[k - 1];
    }
    if (!continued) {
      for (std::size_t k = d; k < 2 * d && 2 * d < d + window_; ++k) differenced_[k] = differenced_[2 * d];
    }
    const std::span<const double> record(differenced_.data() + d, window_);
    periodogram_->compute(record, dt_, psd_);
    for (std::size_t j = 0; j < f.size(); ++j) {
      const double h2 = stack_.gain2(output, f[j], v_mean);
      if (!(h2 > 0.0)) continue;
      n_[points_] = f[j] / v_mean;
      g_[points_] = v_mean * psd_[k0 + j] / whitening_gain_[j] / h2;
      ++points_;
    }
  };
  if (tuning_.use_front) addWheel(z_ft_, history_ft_, model::Output::TravelFt);
  if (tuning_.use_rear) addWheel(z_rr_, history_rr_, model::Output::TravelRr);

  OctaveOptions options;
  options.sigma_octaves = tuning_.sigma_octaves;
  options.min_points_per_band = tuning_.min_points_per_band;
  options.n_min_cpm = std::max(kIsoBandMin_cpm, f.front() / v_mean);
  options.n_max_cpm = std::min(tuning_.max_band_centre_cpm, f.back() / v_mean);
  w.octaves = smoothOctavePoints(std::span(n_).first(points_), std::span(g_).first(points_), options);
  if (!w.octaves.class_by_octaves) {
    w.off = RoughnessOff::kNoBands;
    return w;
  }
  w.road_class = w.octaves.class_by_octaves;
  auto distance = w.octaves.distance;
  std::sort(distance.begin(), distance.end());
  w.confidence = (distance[1] - distance[0]) / static_cast<double>(w.octaves.bands_used);
  return w;
}

std::vector<RoughnessSegment> mergeWindows(const std::vector<RoughnessWindow>& windows) {
  std::vector<RoughnessSegment> segments;
  for (const RoughnessWindow& w : windows) {
    if (!segments.empty() && segments.back().road_class == w.road_class &&
        std::abs(segments.back().t_end_s - w.t_start_s) < 1e-9) {
      segments.back().t_end_s = w.t_end_s;
    } else {
      segments.push_back({w.t_start_s, w.t_end_s, w.road_class});
    }
  }
  return segments;
}

}  // namespace ridescope::road
