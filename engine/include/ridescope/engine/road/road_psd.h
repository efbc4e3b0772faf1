#pragma once
// Displacement PSD of a longitudinal road profile and its ISO 8608 classification
// (thesis sections 3.5.1, 3.5.5 and 4.4).
//
// 1. displacementPsd(): each segment is detrended (least-squares line) and windowed with
//    a Tukey window of taper ratio r = 0.05 (section 4.4.2), then transformed with an FFTW
//    real FFT; the one-sided PSD
//      G_d(n_k) = c_k |Z_k|^2 dx / (N U),  c_k = 2 (1 for n = 0 and the Nyquist bin),
//    U = mean(w^2), is in m^3 and satisfies Parseval: sum_k G_d(n_k) dn = mean(z^2) of the
//    detrended record (exactly for r = 0, to the window's leakage otherwise). Long
//    profiles may be split into Welch segments (50 % overlap, periodograms averaged); the
//    default is one segment, whose raw periodogram is then stabilised by the octave
//    smoothing below, which averages hundreds of bins per octave on a 1 km profile.
// 2. smoothOctaves(): the ten octave bands of Table 3.3, centre n_c = 2^EXP cycles/m,
//    EXP = -7 .. 2, band [n_c / sqrt 2, n_c sqrt 2). In each band the PSD values are
//    averaged with a normalised Gaussian weight centred on n_c (section 3.5.5), in log2(n)
//    with sigma = 0.25 octave by default. On a G_d ~ n^-2 spectrum the Gaussian average
//    reads up to about 5 % high (exp(0.5 (2 ln2 sigma)^2) - 1 for an untruncated window).
// 3. G_d(n0) from a least-squares fit of log G_d = log G_d(n0) - w log(n / n0), w fixed at
//    2 (eq. 3.12), over the octave values of the bands in use (each octave counts once, as
//    ISO 8608 reports octave bands; a fit over raw bins would weigh the high octaves by
//    their bin count and inherit the -2.5 dB bias of the log of a chi^2_2 periodogram).
// 4. The minimum-distance classifier of eq. 3.33: the class minimising
//      sum_i |log10 G_smoothed(n_c,i) - log10 M(n_c,i, class)|
//    over the bands in use, with M of Table 3.3 (the class mean on the line of eq. 3.12).
//
// Bands in use: those whose centre lies inside the evaluation range (by default the ISO
// 8608 range 0.011 - 2.83 cycles/m of eq. 3.12, i.e. EXP = -6 .. 1) and that hold at least
// one PSD value. Section 4.4.2 (Figure 4.7) evaluates only the bands the window's
// frequencies reach; set the range to [0, inf) to use all ten bands of Table 3.3.

#include <array>
#include <cstddef>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "ridescope/engine/road/road_class.h"

namespace ridescope::road {

struct PsdOptions {
  double tukey_r = 0.05;      // Tukey taper ratio (section 4.4.2); 0 = rectangular window
  std::size_t segment = 0;    // Welch segment length in samples; 0 = one segment
  std::size_t fft_size = 0;   // FFT length; 0 = the segment length, larger = zero padding
  bool detrend = true;        // remove the least-squares line of each segment
};

// One-sided displacement PSD on n_k = k dn, k = 0 .. fft_size / 2.
struct Psd {
  double dn_cpm = 0.0;
  std::vector<double> n_cpm;
  std::vector<double> gd_m3;
  std::size_t segments = 0;
  // 1 / (segment length): the lowest frequency the record resolves. Zero-padded bins
  // below it interpolate the detrended segment's residue and are not smoothed.
  double n_resolved_cpm = 0.0;
};

Psd displacementPsd(std::span<const double> z, double dx_m, const PsdOptions& options = {});

// The one-sided periodogram of one record of a fixed length, with its FFTW plan and
// buffers made once: what displacementPsd does per segment, without allocating, for an
// online estimator that transforms a window every second. G(k dn) for k = 0 .. m / 2,
// dn = 1 / (m_fft dx), with the window's power U divided out (see displacementPsd); an FFT
// longer than the record zero-pads it.
class Periodogram {
 public:
  Periodogram(std::size_t length, double tukey_r = 0.05, bool detrend = true, std::size_t fft_size = 0);
  ~Periodogram();
  Periodogram(const Periodogram&) = delete;
  Periodogram& operator=(const Periodogram&) = delete;

  std::size_t length() const { return length_; }
  std::size_t fft_size() const { return fft_size_; }
  std::size_t bins() const { return fft_size_ / 2 + 1; }
  // record.size() == length(), out.size() == bins(); dx the sample spacing (m or s).
  void compute(std::span<const double> record, double dx, std::span<double> out);

 private:
  std::size_t length_, fft_size_;
  bool detrend_;
  std::vector<double> window_;
  double scale_ = 0.0;  // 1 / (m U), m the record length
  void* plan_ = nullptr;
  double* in_ = nullptr;
  void* out_ = nullptr;
};

inline constexpr std::size_t kOctaveCount = 10;
struct OctaveBand {
  int exponent;       // EXP of Table 3.3
  double n_c_cpm;     // 2^EXP
  double n_lo_cpm;    // n_c / sqrt 2
  double n_hi_cpm;    // n_c * sqrt 2
};
const std::array<OctaveBand, kOctaveCount>& octaveBands();

// M(n_c, class) of Table 3.3 in m^3.
double classOctavePsd_m3(RoadClass c, std::size_t band);

struct OctaveOptions {
  double sigma_octaves = 0.25;     // Gaussian weight width in log2(n)
  double n_min_cpm = kIsoBandMin_cpm;  // evaluation range: bands with n_c inside are used
  double n_max_cpm = kIsoBandMax_cpm;
  // A band is used only with at least this many PSD values in it: a band that holds one
  // periodogram value carries its χ²₂ scatter (±0.56 decades) into eq. 3.33 unsmoothed.
  std::size_t min_points_per_band = 1;
  // Each value is carried to its band's centre along eq. 3.12's line before it is
  // weighted, G(n) (n / n_c)^w: section 3.5.5 asks the smoothing for "a correct value of
  // the PSD at the respective centre frequency n_c, even if only a few values are
  // available", and the mean of a falling PSD's values is that only when they lie
  // symmetrically about n_c. A window that reaches only the upper half of its lowest band
  // (n ≥ f_min / v̄) read it 0.2 decades low without this.
  bool slope_compensation = true;
};

struct OctavePsd {
  std::array<double, kOctaveCount> n_c_cpm{};
  std::array<double, kOctaveCount> gd_m3{};   // smoothed PSD; NaN where the band is empty
  std::array<bool, kOctaveCount> used{};      // band enters the fit and eq. 3.33
  std::size_t bands_used = 0;
  double gd_n0_m3 = 0.0;                       // fitted G_d(n0); NaN without bands
  std::array<double, kRoadClassCount> distance{};  // eq. 3.33 sums per class
  std::optional<RoadClass> class_by_octaves;       // eq. 3.33; empty without bands
  std::optional<RoadClass> class_by_gd_n0;         // classify(gd_n0)
};

OctavePsd smoothOctaves(const Psd& psd, const OctaveOptions& options = {});
// The same over any set of PSD points (n_i, G_i), in any order: several estimates of one
// road (the front and the rear wheel's, section 4.4.1) smoothed into one spectrum.
OctavePsd smoothOctavePoints(std::span<const double> n_cpm, std::span<const double> gd_m3,
                             const OctaveOptions& options = {});

// displacementPsd + smoothOctaves.
OctavePsd estimatePsd(std::span<const double> z, double dx_m, const PsdOptions& psd = {},
                      const OctaveOptions& octaves = {});

// FFTW's planner is not thread-safe: every creation or destruction of an FFTW plan in the
// process takes this lock. Executing an existing plan needs no lock.
std::mutex& fftwPlannerMutex();

}  // namespace ridescope::road
