#pragma once
// Pseudo-random longitudinal road profiles of an ISO 8608 class (thesis section 3.5.2):
// a sum of N sinusoids, eq. 3.13,
//   z_R(x) = sum_i A_i sin(2 pi n_i x + Phi_i),
// with A_i = sqrt(2 G_d(n_i) dn) and Phi_i = U[0, 2 pi). The thesis prints eq. 3.14 as
// A_i = sqrt(G_d(n_i) dn); a sinusoid of amplitude A carries the variance A^2 / 2, so the
// one-sided PSD G_d is met only with the factor 2 (ISO 8608 convention). A profile
// generated for class X therefore has its G_d(n0) at the class mean and classifies as X.
//
// Frequencies: the band [n_min, n_max] is cut into N equal cells of width
// dn = (n_max - n_min) / N; sinusoid i sits at a uniformly random position inside cell i
// (jitter, default) or at the cell centre. Jitter keeps the profile from repeating with
// the period 1/dn. G_d(n_i) is eq. 3.12 at that frequency.
//
// Random numbers: one std::mt19937_64 seeded with `seed`; per sinusoid, in order, the
// phase draw and (with jitter) the position draw. A uniform u in [0, 1) is the top 53 bits
// of one raw 64-bit output times 2^-53, so the same seed gives the same profile bit for
// bit on any platform with IEEE doubles and the same libm.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ridescope/engine/road/road_class.h"

namespace ridescope::road {

struct GeneratorOptions {
  double n_min_cpm = kIsoBandMin_cpm;  // lower end of the band, eq. 3.12: 0.011 cycles/m
  double n_max_cpm = kIsoBandMax_cpm;  // upper end of the band, eq. 3.12: 2.83 cycles/m
  std::size_t sinusoids = 2000;        // N of eq. 3.13; dn = (n_max - n_min) / N
  bool jitter = true;                  // random position inside each frequency cell
  double waviness = kWaviness;         // w of eq. 3.12
};

// The default options with the band's upper end at n_max_cpm and N scaled so that the
// spacing Δn stays the default's.
GeneratorOptions optionsUpTo(double n_max_cpm);

// Eq. 3.12's line carried over every octave band the road classifier reads: Table 3.3 up to
// the upper edge of its top band (n_c = 4 cycles/m, edge 4 √2 = 5.66 cycles/m), past the
// 2.83 cycles/m where ISO 8608 ends its straight-line fit. A road with nothing above
// 2.83 cycles/m reads that band empty and a class too smooth wherever it is one of the few
// bands a slow window reaches (Figure 4.7). The Table 3.5 test track is generated with it;
// a scenario asks for it with `road_max_cycles_per_m`.
inline constexpr double kClassifiedBandsMax_cpm = 5.656854249492381;  // 4 √2
GeneratorOptions classifiedBandsOptions();

// The sinusoids of one profile; the profile itself is evaluated on demand.
//
// Cost: elevation(x) is O(N) sin() calls (about 10-20 ns each); sample() evaluates a whole
// grid in blocks of kBlock samples with an exact sin/cos at the start of every block and an
// angle-addition recurrence inside it, O(N) multiply-adds per sample. The recurrence's
// rounding error grows with the number of steps; restarting it every block keeps the
// result within about 1e-13 of the direct sum relative to the profile's amplitude.
class ProfileGenerator {
 public:
  static constexpr std::size_t kBlock = 256;

  ProfileGenerator(double gd_n0_m3, std::uint64_t seed, const GeneratorOptions& options = {});
  ProfileGenerator(RoadClass road_class, std::uint64_t seed,
                   const GeneratorOptions& options = {});

  // z_R(x) of eq. 3.13 in m, for any x (m); const and thread-safe.
  double elevation(double x_m) const;

  // z_R(x0 + k dx) for k = 0 .. out.size()-1, into `out`.
  void sample(double x0_m, double dx_m, std::span<double> out) const;

  double gdN0_m3() const { return gd_n0_m3_; }
  double deltaN_cpm() const { return dn_; }
  std::span<const double> frequencies_cpm() const { return n_; }
  std::span<const double> amplitudes_m() const { return amp_; }
  std::span<const double> phases_rad() const { return phase_; }
  // Variance of the profile, sum A_i^2 / 2 (m^2).
  double variance_m2() const;

 private:
  double gd_n0_m3_;
  double dn_;
  std::vector<double> n_;
  std::vector<double> amp_;
  std::vector<double> phase_;
};

// Stream form for a simulator moving along the road: elevations at increasing x, each
// O(N), without the profile in memory. While x advances by a constant step (x = anchor +
// k step within 1e-9 step) the angle-addition recurrence is used (N multiply-adds); any
// other step re-evaluates sin/cos exactly (2N-4N libm calls), and so does every kBlock-th
// step, so results agree with ProfileGenerator::elevation() to about 1e-13 relative.
class ProfileStream {
 public:
  explicit ProfileStream(const ProfileGenerator& generator);
  // z_R(x) for x >= the previous x (a smaller x is evaluated directly as well).
  double elevation(double x_m);

 private:
  void resync(double x_m);
  const ProfileGenerator* gen_;
  std::vector<double> s_, c_;    // sin and cos of the phase of each sinusoid at x_
  std::vector<double> ds_, dc_;  // sin and cos of the phase step for step_
  double anchor_ = 0.0;  // x of the last exact evaluation
  double last_x_ = 0.0;
  double step_ = 0.0;
  std::size_t since_sync_ = 0;
  bool started_ = false;
};

// A whole profile z(k dx), k = 0 .. floor(length / dx), from x = 0.
std::vector<double> generateProfile(double gd_n0_m3, double length_m, double dx_m,
                                    std::uint64_t seed, const GeneratorOptions& options = {});
std::vector<double> generateProfile(RoadClass road_class, double length_m, double dx_m,
                                    std::uint64_t seed, const GeneratorOptions& options = {});

// Uniform double in [0, 1) from one raw 64-bit integer (top 53 bits).
constexpr double uniform01(std::uint64_t raw) {
  return static_cast<double>(raw >> 11) * 0x1.0p-53;
}

}  // namespace ridescope::road
