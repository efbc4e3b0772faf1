#pragma once
// Rides of closed-form signals for the impact labelling tests: smooth riding (v, ω_ft and
// s_ft slow sines) at 100 Hz with sharp bumps at known times. At a bump of height h the
// suspension travel rises h in 30 ms and falls back in 120 ms while the front wheel is
// slowed by 2 rad/s · h / 3 cm (eq. 4.7): ṡ_ft peaks at h / 30 ms on the rise, up to 30 ms
// before the bump's top. The default ride: 60 s with bumps of 3, 4.5 and 6 cm at 10, 25 and
// 40 s.

#include "ridescope/engine/ride.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace ridescope::test {

inline constexpr double kBumpyRate_hz = 100.0;
inline constexpr double kBumps_s[] = {10.0, 25.0, 40.0};
inline constexpr double kBumpHeights_m[] = {0.03, 0.045, 0.06};
inline constexpr double kBumpRise_s = 0.03;
inline constexpr double kBumpFall_s = 0.12;

struct Bump {
  double t_s = 0.0;  // the top
  double height_m = 0.03;
};

struct BumpySpec {
  double duration_s = 60.0;
  std::vector<Bump> bumps{{kBumps_s[0], kBumpHeights_m[0]}, {kBumps_s[1], kBumpHeights_m[1]}, {kBumps_s[2], kBumpHeights_m[2]}};
  std::size_t samples() const { return static_cast<std::size_t>(std::llround(duration_s * kBumpyRate_hz)) + 1; }
};

struct BumpySample {
  double t_s, v_mps, omega_radps, s_m;
};

inline BumpySample bumpySample(const BumpySpec& spec, std::size_t k) {
  const double t = static_cast<double>(k) / kBumpyRate_hz;
  double omega = 20.0 + 0.2 * std::sin(2 * std::numbers::pi * 1.3 * t);
  double s = 0.02 * std::sin(2 * std::numbers::pi * 0.7 * t) + 0.002 * std::sin(2 * std::numbers::pi * 3.1 * t);
  for (const Bump& b : spec.bumps) {
    const double u = t - (b.t_s - kBumpRise_s);
    if (u >= 0.0 && u <= kBumpRise_s) s += b.height_m * u / kBumpRise_s;
    if (u > kBumpRise_s && u <= kBumpRise_s + kBumpFall_s) s += b.height_m * (1.0 - (u - kBumpRise_s) / kBumpFall_s);
    if (u >= 0.0 && u <= kBumpRise_s + kBumpFall_s) omega -= 2.0 * b.height_m / 0.03;
  }
  return {t, 0.3 * omega, omega, s};
}

inline Ride bumpyRide(const BumpySpec& spec = {}) {
  const std::size_t n = spec.samples();
  auto t = std::make_shared<SampleVector>(n);
  SampleVector v(n), omega(n), s(n);
  for (std::size_t k = 0; k < n; ++k) {
    const BumpySample x = bumpySample(spec, k);
    (*t)[k] = x.t_s;
    v[k] = x.v_mps;
    omega[k] = x.omega_radps;
    s[k] = x.s_m;
  }
  Ride ride;
  ride.addChannel(Channel("v", "m/s", t, std::move(v), ChannelGroup::Onboard, Interpolation::Linear));
  ride.addChannel(Channel("omega_ft", "rad/s", t, std::move(omega), ChannelGroup::Onboard, Interpolation::Linear));
  ride.addChannel(Channel("s_ft", "m", t, std::move(s), ChannelGroup::Onboard, Interpolation::Linear));
  return ride;
}

// The same ride as a CSV log (channels.md), `t,v,omega_ft,s_ft` in SI units.
inline std::string bumpyRideCsv(const BumpySpec& spec = {}) {
  std::string csv = "t,v,omega_ft,s_ft\n";
  char line[128];
  for (std::size_t k = 0; k < spec.samples(); ++k) {
    const BumpySample x = bumpySample(spec, k);
    std::snprintf(line, sizeof line, "%.2f,%.6f,%.6f,%.7f\n", x.t_s, x.v_mps, x.omega_radps, x.s_m);
    csv += line;
  }
  return csv;
}

}  // namespace ridescope::test
