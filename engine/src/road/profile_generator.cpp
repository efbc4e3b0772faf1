#include "ridescope/engine/road/profile_generator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace ridescope::road {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Sinusoids handled together in the inner loop of sample(): independent recurrences the
// processor can overlap.
constexpr std::size_t kGroup = 8;

}  // namespace

ProfileGenerator::ProfileGenerator(RoadClass road_class, std::uint64_t seed,
                                   const GeneratorOptions& options)
    : ProfileGenerator(gdN0Mean_m3(road_class), seed, options) {}

ProfileGenerator::ProfileGenerator(double gd_n0_m3, std::uint64_t seed,
                                   const GeneratorOptions& options)
    : gd_n0_m3_(gd_n0_m3) {
  if (!(gd_n0_m3 >= 0.0) || options.sinusoids == 0 || !(options.n_min_cpm > 0.0) ||
      !(options.n_max_cpm > options.n_min_cpm)) {
    throw std::invalid_argument("ProfileGenerator: need G_d(n0) >= 0, N > 0, 0 < n_min < n_max");
  }
  const std::size_t count = options.sinusoids;
  dn_ = (options.n_max_cpm - options.n_min_cpm) / static_cast<double>(count);
  n_.resize(count);
  amp_.resize(count);
  phase_.resize(count);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    phase_[i] = kTwoPi * uniform01(rng());  // Phi_i = U[0, 2 pi), eq. 3.14
    const double offset = options.jitter ? uniform01(rng()) : 0.5;
    n_[i] = options.n_min_cpm + (static_cast<double>(i) + offset) * dn_;
    // eq. 3.12 and eq. 3.14 with the factor 2 of the one-sided PSD (see the header).
    const double gd = gd_n0_m3 * std::pow(n_[i] / kN0_cpm, -options.waviness);
    amp_[i] = std::sqrt(2.0 * gd * dn_);
  }
}

double ProfileGenerator::elevation(double x_m) const {
  double z = 0.0;
  for (std::size_t i = 0; i < n_.size(); ++i) {
    z += amp_[i] * std::sin(kTwoPi * n_[i] * x_m + phase_[i]);  // eq. 3.13
  }
  return z;
}

double ProfileGenerator::variance_m2() const {
  double v = 0.0;
  for (double a : amp_) v += 0.5 * a * a;
  return v;
}

void ProfileGenerator::sample(double x0_m, double dx_m, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  const std::size_t count = n_.size();
  for (std::size_t b0 = 0; b0 < out.size(); b0 += kBlock) {
    const std::size_t len = std::min(kBlock, out.size() - b0);
    const double xb = x0_m + static_cast<double>(b0) * dx_m;
    double* z = out.data() + b0;
    for (std::size_t g = 0; g < count; g += kGroup) {
      const std::size_t m = std::min(kGroup, count - g);
      double s[kGroup] = {}, c[kGroup] = {}, ds[kGroup] = {}, dc[kGroup] = {}, a[kGroup] = {};
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = g + j;
        const double theta = kTwoPi * n_[i] * xb + phase_[i];
        const double step = kTwoPi * n_[i] * dx_m;
        s[j] = std::sin(theta);
        c[j] = std::cos(theta);
        ds[j] = std::sin(step);
        dc[j] = std::cos(step);
        a[j] = amp_[i];
      }
      // Unused lanes keep a = 0 and contribute nothing.
      for (std::size_t k = 0; k < len; ++k) {
        double acc = 0.0;
        for (std::size_t j = 0; j < kGroup; ++j) {
          acc += a[j] * s[j];
          const double sn = s[j] * dc[j] + c[j] * ds[j];  // sin(theta + step)
          const double cn = c[j] * dc[j] - s[j] * ds[j];  // cos(theta + step)
          s[j] = sn;
          c[j] = cn;
        }
        z[k] += acc;
      }
    }
  }
}

ProfileStream::ProfileStream(const ProfileGenerator& generator)
    : gen_(&generator),
      s_(generator.frequencies_cpm().size()),
      c_(s_.size()),
      ds_(s_.size()),
      dc_(s_.size()) {}

void ProfileStream::resync(double x_m) {
  const auto n = gen_->frequencies_cpm();
  const auto phase = gen_->phases_rad();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double theta = kTwoPi * n[i] * x_m + phase[i];
    s_[i] = std::sin(theta);
    c_[i] = std::cos(theta);
  }
  anchor_ = x_m;
  since_sync_ = 0;
}

double ProfileStream::elevation(double x_m) {
  const auto n = gen_->frequencies_cpm();
  const double expected = anchor_ + static_cast<double>(since_sync_ + 1) * step_;
  if (started_ && step_ > 0.0 && since_sync_ < ProfileGenerator::kBlock &&
      std::abs(x_m - expected) <= 1e-9 * step_) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const double sn = s_[i] * dc_[i] + c_[i] * ds_[i];
      const double cn = c_[i] * dc_[i] - s_[i] * ds_[i];
      s_[i] = sn;
      c_[i] = cn;
    }
    ++since_sync_;
  } else {
    const double step = started_ ? x_m - last_x_ : 0.0;
    if (step > 0.0 && step != step_) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        ds_[i] = std::sin(kTwoPi * n[i] * step);
        dc_[i] = std::cos(kTwoPi * n[i] * step);
      }
      step_ = step;
    }
    resync(x_m);
    started_ = true;
  }
  last_x_ = x_m;
  const auto amp = gen_->amplitudes_m();
  double z = 0.0;
  for (std::size_t i = 0; i < amp.size(); ++i) z += amp[i] * s_[i];
  return z;
}

std::vector<double> generateProfile(double gd_n0_m3, double length_m, double dx_m,
                                    std::uint64_t seed, const GeneratorOptions& options) {
  if (!(dx_m > 0.0) || !(length_m >= 0.0)) {
    throw std::invalid_argument("generateProfile: need dx > 0 and length >= 0");
  }
  const auto count = static_cast<std::size_t>(std::floor(length_m / dx_m + 1e-9)) + 1;
  std::vector<double> z(count);
  ProfileGenerator(gd_n0_m3, seed, options).sample(0.0, dx_m, z);
  return z;
}

std::vector<double> generateProfile(RoadClass road_class, double length_m, double dx_m,
                                    std::uint64_t seed, const GeneratorOptions& options) {
  return generateProfile(gdN0Mean_m3(road_class), length_m, dx_m, seed, options);
}

GeneratorOptions optionsUpTo(double n_max_cpm) {
  GeneratorOptions options;
  options.sinusoids = static_cast<std::size_t>(std::lround(
      static_cast<double>(options.sinusoids) * (n_max_cpm - options.n_min_cpm) / (options.n_max_cpm - options.n_min_cpm)));
  options.n_max_cpm = n_max_cpm;
  return options;
}

GeneratorOptions classifiedBandsOptions() { return optionsUpTo(kClassifiedBandsMax_cpm); }

}  // namespace ridescope::road
