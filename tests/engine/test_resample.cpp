#include "ridescope/engine/resample.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ridescope;

namespace {
TimeBase times(SampleVector t) { return std::make_shared<const SampleVector>(std::move(t)); }
Channel linear(std::string name, SampleVector t, SampleVector y) {
  return Channel(std::move(name), "m/s", times(std::move(t)), std::move(y), ChannelGroup::Onboard,
                 Interpolation::Linear);
}
}  // namespace

TEST(AnalysisTimes, HundredHertzIncludesBothEnds) {
  const auto t = analysisTimes(2.0, 3.0, 100.0);
  ASSERT_EQ(t.size(), 101u);
  EXPECT_DOUBLE_EQ(t.front(), 2.0);
  EXPECT_NEAR(t.back(), 3.0, 1e-12);
  EXPECT_NEAR(t[37], 2.37, 1e-12);
}

TEST(Resample, InterpolatesLinearlyBetweenNeighbours) {
  // y = 2 t + 1 sampled at 20 Hz, read at 100 Hz: the line itself.
  SampleVector t, y;
  for (int i = 0; i <= 20; ++i) t.push_back(i * 0.05), y.push_back(2.0 * i * 0.05 + 1.0);
  const auto at = analysisTimes(0.0, 1.0, 100.0);
  const auto out = resampleChannel(linear("v", t, y), at);
  for (std::size_t k = 0; k < at.size(); ++k) EXPECT_NEAR(out[k], 2.0 * at[k] + 1.0, 1e-12) << k;
}

TEST(Resample, LostFrameStaysAGap) {
  // 100 Hz with the sample at 0.05 s lost: nothing is invented between 0.04 and 0.06.
  SampleVector t, y;
  for (int i = 0; i <= 10; ++i) {
    if (i == 5) continue;
    t.push_back(i * 0.01), y.push_back(i);
  }
  const auto at = analysisTimes(0.0, 0.1, 100.0);
  const auto out = resampleChannel(linear("v", t, y), at);
  EXPECT_TRUE(std::isnan(out[5]));
  EXPECT_DOUBLE_EQ(out[4], 4.0);
  EXPECT_DOUBLE_EQ(out[6], 6.0);
}

TEST(Resample, NaNSampleIsNotInterpolatedThrough) {
  const auto at = std::vector<double>{0.0, 0.005, 0.01, 0.015, 0.02};
  const auto nan = std::nan("");
  const auto out = resampleChannel(linear("v", {0.0, 0.01, 0.02}, {0.0, nan, 2.0}), at);
  EXPECT_DOUBLE_EQ(out[0], 0.0);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_TRUE(std::isnan(out[2]));
  EXPECT_TRUE(std::isnan(out[3]));
  EXPECT_DOUBLE_EQ(out[4], 2.0);
}

TEST(Resample, OutsideTheChannelIsNaN) {
  const auto out = resampleChannel(linear("v", {1.0, 1.01, 1.02}, {1, 2, 3}), std::vector<double>{0.99, 1.03});
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_TRUE(std::isnan(out[1]));
}

TEST(Resample, StepChannelsAreHeldNotBlended) {
  Channel gear("gear", "-", times({0.0, 0.01, 0.02}), {1, 2, 3}, ChannelGroup::Onboard, Interpolation::Step);
  const auto out = resampleChannel(gear, std::vector<double>{0.0, 0.004, 0.009, 0.01, 0.015});
  EXPECT_EQ(out, (std::vector<double>{1, 1, 1, 2, 2}));
}

TEST(Resample, TenHertzGpsFillsTheHundredHertzBase) {
  // GPS at 10 Hz: its own interval is the typical one, so 100 Hz samples lie between fixes.
  SampleVector t, y;
  for (int i = 0; i <= 10; ++i) t.push_back(0.1 * i), y.push_back(48.0 + 1e-5 * i);
  const auto at = analysisTimes(0.0, 1.0, 100.0);
  const auto out = resampleChannel(linear("lat", t, y), at);
  for (std::size_t k = 0; k < at.size(); ++k) EXPECT_NEAR(out[k], 48.0 + 1e-4 * at[k], 1e-9) << k;
}

TEST(Resample, RideSpansItsSpeedChannel) {
  Ride ride;
  ride.addChannel(linear("v", {0.5, 0.51, 0.52, 0.53}, {1, 1, 1, 1}));
  ride.addChannel(linear("lat", {0.0, 1.0}, {1, 1}));
  const SampledRide s = resampleRide(ride);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s.t_s.front(), 0.5);
  ASSERT_NE(s.column("lat"), nullptr);
  EXPECT_EQ(s.column("lat")->size(), 4u);
  EXPECT_EQ(s.column("nothing"), nullptr);
}

TEST(Distance, ConstantSpeedIsSpeedTimesTime) {
  const auto t = analysisTimes(0.0, 10.0, 100.0);
  const std::vector<double> v(t.size(), 12.5);
  const auto d = distanceTravelled_m(t, v);
  EXPECT_NEAR(d.back(), 125.0, 1e-9);
  EXPECT_NEAR(d[400], 50.0, 1e-9);
}

TEST(Distance, UniformAccelerationIsHalfATSquared) {
  // v = a t with a = 2 m/s²: s = t² exactly for the trapezoid rule on a linear speed.
  const auto t = analysisTimes(0.0, 5.0, 100.0);
  std::vector<double> v(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) v[k] = 2.0 * t[k];
  EXPECT_NEAR(distanceTravelled_m(t, v).back(), 25.0, 1e-9);
}
