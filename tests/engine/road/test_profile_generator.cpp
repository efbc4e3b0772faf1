// Generator of eq. 3.13-3.14: determinism, streaming equals batch, variance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "ridescope/engine/road/profile_generator.h"

namespace ridescope::road {
namespace {

TEST(ProfileGenerator, SameSeedSameProfileBitForBit) {
  const auto a = generateProfile(RoadClass::C, 200.0, 0.05, 42);
  const auto b = generateProfile(RoadClass::C, 200.0, 0.05, 42);
  ASSERT_EQ(a.size(), 4001u);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << k;
}

TEST(ProfileGenerator, DifferentSeedDifferentProfile) {
  const auto a = generateProfile(RoadClass::C, 200.0, 0.05, 42);
  const auto b = generateProfile(RoadClass::C, 200.0, 0.05, 43);
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == b[k] ? 1 : 0;
  EXPECT_LT(same, 10u);
}

TEST(ProfileGenerator, UniformFromRawBitsIsInUnitInterval) {
  EXPECT_EQ(uniform01(0), 0.0);
  EXPECT_LT(uniform01(std::numeric_limits<std::uint64_t>::max()), 1.0);
  EXPECT_DOUBLE_EQ(uniform01(std::uint64_t{1} << 63), 0.5);
  // The phases are the first raw outputs of mt19937_64 (the standard fixes its sequence:
  // the 10000th output for the default seed is 9981545732273789042).
  std::mt19937_64 rng(5489u);
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
  const ProfileGenerator gen(RoadClass::A, 7, GeneratorOptions{.jitter = false});
  std::mt19937_64 ref(7);
  EXPECT_DOUBLE_EQ(gen.phases_rad()[0], 2.0 * std::numbers::pi * uniform01(ref()));
  EXPECT_DOUBLE_EQ(gen.phases_rad()[1], 2.0 * std::numbers::pi * uniform01(ref()));
}

TEST(ProfileGenerator, StreamingEqualsBatch) {
  const ProfileGenerator gen(RoadClass::D, 11);
  const double dx = 0.05;
  std::vector<double> batch(3000);
  gen.sample(0.0, dx, batch);
  const auto whole = generateProfile(RoadClass::D, (3000 - 1) * dx, dx, 11);
  ASSERT_EQ(whole.size(), batch.size());
  const double sigma = std::sqrt(gen.variance_m2());
  ProfileStream stream(gen);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    const double x = static_cast<double>(k) * dx;
    ASSERT_EQ(whole[k], batch[k]);
    ASSERT_NEAR(gen.elevation(x), batch[k], 1e-10 * sigma) << k;
    ASSERT_NEAR(stream.elevation(x), batch[k], 1e-10 * sigma) << k;
  }
}

TEST(ProfileGenerator, StreamingWithVaryingSteps) {
  const ProfileGenerator gen(RoadClass::B, 3);
  const double sigma = std::sqrt(gen.variance_m2());
  ProfileStream stream(gen);
  double x = 10.0;
  std::uint64_t s = 1;
  for (int k = 0; k < 2000; ++k) {
    // constant steps with occasional changes, as a simulator at changing speed
    if (k % 300 == 0) s = s * 3 + 1;
    x += 0.01 * static_cast<double>(s % 7 + 1);
    ASSERT_NEAR(stream.elevation(x), gen.elevation(x), 1e-10 * sigma) << k;
  }
}

TEST(ProfileGenerator, VarianceIsTheIntegralOfTheClassPsd) {
  // Closed form: integral of G_d(n0) (n/n0)^-2 over [n1, n2] = G_d(n0) n0^2 (1/n1 - 1/n2).
  const GeneratorOptions opt;
  const double gd = gdN0Mean_m3(RoadClass::C);
  const double expected =
      gd * kN0_cpm * kN0_cpm * (1.0 / opt.n_min_cpm - 1.0 / opt.n_max_cpm);
  const ProfileGenerator gen(RoadClass::C, 1, GeneratorOptions{.jitter = false});
  // midpoint sum of a 1/n^2 integrand: a few per mille from the integral at 2000 cells
  EXPECT_NEAR(gen.variance_m2() / expected, 1.0, 0.01);
  const auto& n = gen.frequencies_cpm();
  EXPECT_EQ(n.size(), opt.sinusoids);
  EXPECT_NEAR(gen.deltaN_cpm(), (opt.n_max_cpm - opt.n_min_cpm) / 2000.0, 1e-15);
  // amplitude with the factor 2 of the one-sided PSD (thesis notes on eq. 3.14)
  const double gd0 = gd * std::pow(n[0] / kN0_cpm, -2.0);
  EXPECT_DOUBLE_EQ(gen.amplitudes_m()[0], std::sqrt(2.0 * gd0 * gen.deltaN_cpm()));
}

TEST(ProfileGenerator, RejectsBadArguments) {
  EXPECT_THROW(generateProfile(RoadClass::A, 10.0, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(ProfileGenerator(-1.0, 1), std::invalid_argument);
  EXPECT_THROW(ProfileGenerator(1e-6, 1, GeneratorOptions{.sinusoids = 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace ridescope::road
