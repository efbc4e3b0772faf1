#include "ridescope/engine/channel_catalog.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace ridescope;

TEST(ChannelCatalog, KnowsEveryChannelOfTheSpec) {
  for (const char* name : {"t", "v", "omega_ft", "omega_rr", "ax", "ay", "az", "roll_rate", "pitch_rate",
                           "yaw_rate", "roll", "s_ft", "s_rr", "p_ft", "p_rr", "Te", "gear", "n_engine", "lat",
                           "lon", "alt", "true_slope", "true_mass", "true_road_class", "true_zr",
                           "true_curve_id", "true_event", "true_Fx_ft", "true_Fx_rr", "true_Fy_ft",
                           "true_Fy_rr", "true_Fz_ft", "true_Fz_rr"}) {
    EXPECT_NE(findCanonicalChannel(name), nullptr) << name;
  }
  EXPECT_EQ(findCanonicalChannel("speed"), nullptr);
  EXPECT_EQ(findCanonicalChannel("true_mass")->group, ChannelGroup::Truth);
  EXPECT_TRUE(findCanonicalChannel("true_road_class")->categorical);
}

TEST(UnitConversion, TheUnitsOfChannelsMd) {
  auto to = [](const char* from, const char* si) { return unitConversion(from, si)->apply(1.0); };
  EXPECT_DOUBLE_EQ(to("ms", "s"), 1e-3);
  EXPECT_DOUBLE_EQ(unitConversion("km/h", "m/s")->apply(36.0), 10.0);
  EXPECT_DOUBLE_EQ(to("g", "m/s²"), 9.80665);
  EXPECT_DOUBLE_EQ(unitConversion("deg/s", "rad/s")->apply(180.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(unitConversion("deg", "rad")->apply(90.0), std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(to("mm", "m"), 1e-3);
  EXPECT_DOUBLE_EQ(to("kPa", "Pa"), 1e3);
  EXPECT_DOUBLE_EQ(to("bar", "Pa"), 1e5);
  EXPECT_DOUBLE_EQ(to("Nm", "N m"), 1.0);
  EXPECT_DOUBLE_EQ(to("rpm", "1/min"), 1.0);
  EXPECT_DOUBLE_EQ(to("deg", "deg"), 1.0);  // lat/lon stay in degrees
  EXPECT_DOUBLE_EQ(to("", "m/s"), 1.0);
}

TEST(UnitConversion, RefusesAnotherQuantity) {
  EXPECT_FALSE(unitConversion("km/h", "m").has_value());
  EXPECT_FALSE(unitConversion("furlong", "m").has_value());
  EXPECT_FALSE(unitConversion("deg", "m/s").has_value());
}
