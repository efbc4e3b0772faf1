// PSD estimate, octave smoothing (Table 3.3), G_d(n0) fit and eq. 3.33 classifier.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "reference_json.h"
#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/road_psd.h"

namespace ridescope::road {
namespace {

double meanSquareAboutLine(std::vector<double> z) {
  // variance about the least-squares line, computed independently of the engine
  const double m = static_cast<double>(z.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double x = static_cast<double>(k);
    sx += x; sy += z[k]; sxx += x * x; sxy += x * z[k];
  }
  const double b = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  const double a = (sy - b * sx) / m;
  double s = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double r = z[k] - a - b * static_cast<double>(k);
    s += r * r;
  }
  return s / m;
}

double integral(const Psd& psd) {
  double s = 0;
  for (double g : psd.gd_m3) s += g * psd.dn_cpm;
  return s;
}

TEST(RoadPsd, ParsevalRectangularIsExact) {
  const auto z = generateProfile(RoadClass::D, 500.0, 0.05, 5);
  const double var = meanSquareAboutLine(z);
  const Psd psd = displacementPsd(z, 0.05, PsdOptions{.tukey_r = 0.0});
  EXPECT_NEAR(integral(psd) / var, 1.0, 1e-10);
  // zero padding keeps the integral
  const Psd padded = displacementPsd(z, 0.05, PsdOptions{.tukey_r = 0.0, .fft_size = 16384});
  EXPECT_EQ(padded.n_cpm.size(), 8193u);
  EXPECT_NEAR(integral(padded) / var, 1.0, 1e-10);
  // odd length: no Nyquist bin
  std::vector<double> odd(z.begin(), z.begin() + 1001);
  EXPECT_NEAR(integral(displacementPsd(odd, 0.05, PsdOptions{.tukey_r = 0.0})) /
                  meanSquareAboutLine(odd), 1.0, 1e-10);
}

TEST(RoadPsd, ParsevalTukeyAndWelchWithinLeakage) {
  const auto z = generateProfile(RoadClass::C, 2000.0, 0.05, 9);
  const double var = meanSquareAboutLine(z);
  // The taper weighs 5 % of the record less; with the variance carried by a few dozen
  // long waves the windowed mean square differs from the record's by a few per cent.
  EXPECT_NEAR(integral(displacementPsd(z, 0.05)) / var, 1.0, 0.06);
  // Welch segments detrend separately and lose the longest waves: a looser check
  const Psd welch = displacementPsd(z, 0.05, PsdOptions{.segment = 8192});
  EXPECT_EQ(welch.segments, 8u);  // (40001 - 8192) / 4096 + 1
  EXPECT_NEAR(integral(welch) / var, 1.0, 0.25);
}

TEST(RoadPsd, SinusoidLandsInItsBin) {
  // a = 0.01 m at n = 0.5 cycles/m on an integer number of periods: all variance a^2/2
  // in one bin with the rectangular window
  const double dx = 0.1, a = 0.01;
  std::vector<double> z(4000);
  for (std::size_t k = 0; k < z.size(); ++k) {
    z[k] = a * std::sin(2.0 * std::numbers::pi * 0.5 * static_cast<double>(k) * dx);
  }
  const Psd psd = displacementPsd(z, dx, PsdOptions{.tukey_r = 0.0, .detrend = false});
  const std::size_t bin = 200;  // 0.5 / (1 / 400 m)
  EXPECT_NEAR(psd.n_cpm[bin], 0.5, 1e-12);
  EXPECT_NEAR(psd.gd_m3[bin] * psd.dn_cpm, a * a / 2.0, 1e-12);
}

TEST(RoadPsd, IdealClassSpectrumReproducesTheClass) {
  // an exact eq. 3.12 spectrum: octave values close to Table 3.3 (Gaussian-average bias
  // below 6 %), fitted G_d(n0) close to the mean, classified as itself
  for (RoadClass c : kAllRoadClasses) {
    Psd psd;
    psd.dn_cpm = 0.001;
    for (int k = 0; k < 10000; ++k) {
      psd.n_cpm.push_back(k * psd.dn_cpm);
      psd.gd_m3.push_back(k == 0 ? 0.0 : classPsd_m3(c, k * psd.dn_cpm));
    }
    const OctavePsd oct = smoothOctaves(psd, OctaveOptions{.n_min_cpm = 0, .n_max_cpm = 100});
    for (std::size_t b = 1; b < kOctaveCount; ++b) {
      EXPECT_NEAR(oct.gd_m3[b] / classOctavePsd_m3(c, b), 1.0, 0.06) << b;
    }
    EXPECT_NEAR(oct.gd_n0_m3 / gdN0Mean_m3(c), 1.0, 0.06);
    EXPECT_EQ(oct.class_by_octaves, c);
    EXPECT_EQ(oct.class_by_gd_n0, c);
  }
}

// 2 km at dx = 0.05 m, several seeds per class; one test per class.
class GeneratedProfile : public ::testing::TestWithParam<RoadClass> {};

TEST_P(GeneratedProfile, ClassifiesAsItsClass) {
  const RoadClass c = GetParam();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto z = generateProfile(c, 2000.0, 0.05, seed * 1000 + index(c));
    const OctavePsd oct = estimatePsd(z, 0.05);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(oct.bands_used, 8u);  // EXP = -6 .. 1 inside 0.011 - 2.83 cycles/m
    EXPECT_GT(oct.gd_n0_m3, gdN0Mean_m3(c) / 2.0);
    EXPECT_LT(oct.gd_n0_m3, gdN0Mean_m3(c) * 2.0);
    EXPECT_EQ(oct.class_by_gd_n0, c);
    EXPECT_EQ(oct.class_by_octaves, c);
    RecordProperty("gd_n0_ratio_seed_" + std::to_string(seed),
                   std::to_string(oct.gd_n0_m3 / gdN0Mean_m3(c)));
  }
}

INSTANTIATE_TEST_SUITE_P(AllClasses, GeneratedProfile, ::testing::ValuesIn(kAllRoadClasses),
                         [](const auto& info) { return std::string(1, letter(info.param)); });

TEST(RoadPsd, ShortWindowUsesTheBandsItReaches) {
  // 1 s at 100 Hz and 20 m/s: 100 samples at dx = 0.2 m, zero-padded to 256
  const auto z = generateProfile(RoadClass::C, 19.8, 0.2, 77);
  ASSERT_EQ(z.size(), 100u);
  const OctavePsd oct = estimatePsd(z, 0.2, PsdOptions{.fft_size = 256});
  EXPECT_FALSE(oct.used[0]);  // 0.0078 cycles/m: outside the ISO range and below 1/L
  EXPECT_TRUE(oct.used[7]);
  EXPECT_GE(oct.bands_used, 4u);
  ASSERT_TRUE(oct.class_by_octaves.has_value());
  // a single 20 m window is a noisy estimate: within one class of the truth
  EXPECT_LE(std::abs(static_cast<int>(index(*oct.class_by_octaves)) -
                     static_cast<int>(index(RoadClass::C))), 1);
}

TEST(RoadPsd, NoBandsNoClass) {
  std::vector<double> z(64, 0.0);
  const OctavePsd oct = estimatePsd(z, 0.01);
  EXPECT_EQ(oct.bands_used, 0u);
  EXPECT_FALSE(oct.class_by_octaves.has_value());
  EXPECT_TRUE(std::isnan(oct.gd_n0_m3));
}

TEST(RoadPsd, ConcurrentEstimatesAgree) {
  const auto z = generateProfile(RoadClass::B, 300.0, 0.05, 21);
  const OctavePsd ref = estimatePsd(z, 0.05);
  std::vector<std::thread> threads;
  std::vector<double> got(4);
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      // different lengths make the threads plan concurrently
      std::vector<double> part(z.begin(), z.end() - static_cast<std::ptrdiff_t>(t));
      got[t] = estimatePsd(part, 0.05).gd_n0_m3;
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_DOUBLE_EQ(got[0], ref.gd_n0_m3);
  for (double g : got) EXPECT_NEAR(g / ref.gd_n0_m3, 1.0, 0.05);
}

}  // namespace
}  // namespace ridescope::road
