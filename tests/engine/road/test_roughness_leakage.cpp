// Two properties of the road profile estimator's spectra, against closed forms:
//  * pre-whitening (RoughnessTuning::prewhitening_differences): a weak 40 Hz response beside
//    one 10³ times stronger at 2.3 Hz (the wheel travel's steep spectrum in small) reads as
//    it reads alone; the plain periodogram of the nearly rectangular Tukey window (r = 0.05)
//    reads it many times too high — the leakage the differences remove;
//  * slope compensation (OctaveOptions::slope_compensation): values of an exact class line
//    that fill only the upper half of an octave band smooth to the line's value at the band
//    centre, as section 3.5.5 asks.

#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/road/road_psd.h"
#include "ridescope/engine/road/roughness_estimator.h"

#include "../model/test_vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ridescope::road {
namespace {

constexpr double kRate = 100.0;
constexpr double kSpeed = 10.0;

// The estimator's road PSD value at the front wheel's f_hz bin, for the second window of
// the front wheel travel a1 sin(2π 2.3 t) + a2 sin(2π f_hz t + 0.4) (its differences reach
// back into the first).
double frontValueAt(double f_hz, double a1, double a2, int differences) {
  const VehicleParameters vehicle = testing::table32Vehicle();
  RoughnessTuning tuning;
  tuning.prewhitening_differences = differences;
  RoughnessEstimator estimator(vehicle, kRate, tuning);
  std::optional<RoughnessWindow> window;
  for (std::size_t k = 0; k < 2 * estimator.window_samples(); ++k) {
    const double t = static_cast<double>(k) / kRate;
    const double z = a1 * std::sin(2.0 * std::numbers::pi * 2.3 * t) +
                     a2 * std::sin(2.0 * std::numbers::pi * f_hz * t + 0.4);
    window = estimator.step({1.0 / kRate, kSpeed, z * vehicle.velocity_ratio_front, 0.0, 0.0});
  }
  EXPECT_TRUE(window.has_value());
  const auto n = estimator.last_n_cpm();
  const auto g = estimator.last_gd_m3();
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (std::abs(n[i] * kSpeed - f_hz) < 1e-9) return g[i];  // the front wheel's points come first
  }
  ADD_FAILURE() << "no point at " << f_hz << " Hz";
  return NAN;
}

TEST(RoughnessLeakage, PrewhiteningReadsAWeakHighResponseAsItReadsAlone) {
  // Power ratio 10⁶ between 2.3 and 40 Hz: harsher than the wheel travel's own (about
  // 10⁻⁴·⁶: f⁻² up to the wheel hop at 12 Hz, f⁻⁶ above).
  constexpr double kStrong = 1e-2, kWeak = 1e-5;  // m
  // Alone, the 40 Hz sine reads the same with and without the differences: a sine
  // differenced stays a sine, its gain divided out. Only its phase moves, and with it the
  // interference with its own image at f_s − 40 Hz = 60 Hz, 20 bins away, where the nearly
  // rectangular window's side lobe is 1 / (20 π) of the peak: at most ±2 / (20 π) = 3.2 %.
  const double alone_plain = frontValueAt(40.0, 0.0, kWeak, 0);
  const double alone = frontValueAt(40.0, 0.0, kWeak, 2);
  ASSERT_GT(alone_plain, 0.0);
  EXPECT_NEAR(alone / alone_plain, 1.0, 2.0 / (20.0 * std::numbers::pi));
  // Beside the strong 2.3 Hz sine: the plain periodogram leaks it into the 40 Hz bin, by
  // more than half a class (0.3 decades) …
  EXPECT_GT(frontValueAt(40.0, kStrong, kWeak, 0) / alone_plain, std::pow(10.0, 0.3));
  // … the pre-whitened one does not.
  EXPECT_NEAR(frontValueAt(40.0, kStrong, kWeak, 2) / alone, 1.0, 0.05);
}

TEST(RoughnessLeakage, ValuesInTheUpperHalfOfABandSmoothToTheLineAtItsCentre) {
  const RoadClass c = RoadClass::D;
  const std::size_t band = 7;  // n_c = 1 cycle/m (Table 3.3, EXP 0)
  const OctaveBand& b = octaveBands()[band];
  ASSERT_DOUBLE_EQ(b.n_c_cpm, 1.0);
  std::vector<double> n, g;
  for (double x = b.n_c_cpm; x < b.n_hi_cpm; x += 0.05) {
    n.push_back(x);
    g.push_back(classPsd_m3(c, x));  // eq. 3.12, w = 2
  }
  OctaveOptions options;
  options.n_max_cpm = 10.0;
  const OctavePsd compensated = smoothOctavePoints(n, g, options);
  ASSERT_TRUE(compensated.used[band]);
  EXPECT_NEAR(compensated.gd_m3[band] / classPsd_m3(c, b.n_c_cpm), 1.0, 1e-12);
  options.slope_compensation = false;
  const OctavePsd plain = smoothOctavePoints(n, g, options);
  EXPECT_LT(plain.gd_m3[band] / classPsd_m3(c, b.n_c_cpm), 0.8);  // the bias compensation removes
}

TEST(RoughnessLeakage, TooManyDifferencesAreRefused) {
  RoughnessTuning tuning;
  tuning.prewhitening_differences = -1;
  EXPECT_THROW(RoughnessEstimator(testing::table32Vehicle(), kRate, tuning), std::invalid_argument);
  tuning.prewhitening_differences = 97;  // leaves 3 of 100 samples
  EXPECT_THROW(RoughnessEstimator(testing::table32Vehicle(), kRate, tuning), std::invalid_argument);
}

}  // namespace
}  // namespace ridescope::road
