#include "ridescope/engine/ride.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string_view>

using namespace ridescope;

namespace {
TimeBase times(SampleVector t) { return std::make_shared<const SampleVector>(std::move(t)); }
}  // namespace

TEST(Channel, RefusesTimeThatDoesNotIncrease) {
  EXPECT_THROW(Channel("v", "m/s", times({0.0, 0.01, 0.01}), {1, 2, 3}, ChannelGroup::Onboard,
                       Interpolation::Linear),
               std::invalid_argument);
  EXPECT_THROW(Channel("v", "m/s", times({0.0, 0.02, 0.01}), {1, 2, 3}, ChannelGroup::Onboard,
                       Interpolation::Linear),
               std::invalid_argument);
}

TEST(Channel, RefusesValuesOfAnotherLength) {
  EXPECT_THROW(Channel("v", "m/s", times({0.0, 0.01}), {1, 2, 3}, ChannelGroup::Onboard, Interpolation::Linear),
               std::invalid_argument);
}

TEST(Ride, ChannelsShareOneTimeBase) {
  const TimeBase t = times({0.0, 0.01, 0.02});
  Ride ride;
  ride.addChannel(Channel("v", "m/s", t, {1, 2, 3}, ChannelGroup::Onboard, Interpolation::Linear));
  ride.addChannel(Channel("ax", "m/s²", t, {0, 0, 0}, ChannelGroup::Onboard, Interpolation::Linear));
  EXPECT_EQ(ride.find("v")->timeBase().get(), ride.find("ax")->timeBase().get());
  EXPECT_THROW(ride.addChannel(Channel("v", "m/s", t, {1, 2, 3}, ChannelGroup::Onboard, Interpolation::Linear)),
               std::invalid_argument);
}

TEST(Ride, NamesTheMissingChannels) {
  Ride ride;
  ride.addChannel(Channel("v", "m/s", times({0.0}), {1}, ChannelGroup::Onboard, Interpolation::Linear));
  constexpr std::array<std::string_view, 3> needed{"v", "ax", "Te"};
  EXPECT_EQ(ride.missing(needed), (std::vector<std::string>{"ax", "Te"}));
}

TEST(Ride, SpansAllItsChannels) {
  Ride ride;
  ride.addChannel(Channel("v", "m/s", times({1.0, 2.0}), {1, 2}, ChannelGroup::Onboard, Interpolation::Linear));
  ride.addChannel(Channel("lat", "deg", times({0.5, 3.0}), {48, 48}, ChannelGroup::Onboard, Interpolation::Linear));
  EXPECT_DOUBLE_EQ(ride.startTime_s(), 0.5);
  EXPECT_DOUBLE_EQ(ride.endTime_s(), 3.0);
  EXPECT_DOUBLE_EQ(Ride{}.startTime_s(), 0.0);
}
