// Hilliness of section 3.4 against closed-form elevation: on a grade of p percent the
// elevation changes by sin(atan p) per metre of road (eq. 3.8–3.10).

#include "ridescope/engine/road/hilliness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ridescope::road {
namespace {

TEST(Hilliness, ClimbAndDescentAccumulateSeparately) {
  HillinessCounter h;
  const double up = std::atan(0.08), down = std::atan(-0.05);
  for (int k = 0; k < 1500; ++k) h.step(1.0, up);      // 1.5 km at +8 %
  for (int k = 0; k < 2000; ++k) h.step(0.5, down);    // 1 km at −5 %, half-metre steps
  h.finish();
  EXPECT_NEAR(h.hp_m(), 1500.0 * std::sin(up), 1e-9);
  EXPECT_NEAR(h.hn_m(), 1000.0 * std::sin(down), 1e-9);
  EXPECT_LT(h.hn_m(), 0.0);
  EXPECT_DOUBLE_EQ(h.distance_m(), 2500.0);
  ASSERT_EQ(h.segments().size(), 3u);
  EXPECT_NEAR(h.segments()[0].Hp_m, 1000.0 * std::sin(up), 1e-9);
  EXPECT_DOUBLE_EQ(h.segments()[0].Hn_m, 0.0);
  EXPECT_NEAR(h.segments()[1].Hp_m, 500.0 * std::sin(up), 1e-9);
  EXPECT_NEAR(h.segments()[1].Hn_m, 500.0 * std::sin(down), 1e-9);
  EXPECT_NEAR(h.segments()[2].Hn_m, 500.0 * std::sin(down), 1e-9);
  EXPECT_DOUBLE_EQ(h.segments()[2].start_m, 2000.0);
  EXPECT_DOUBLE_EQ(h.segments()[2].length_m, 500.0);
}

TEST(Hilliness, AStepAcrossTheBoundaryIsSplit) {
  HillinessCounter h;
  h.step(999.0, 0.1);
  h.step(2.0, 0.1);  // 1 m in each kilometre
  h.finish();
  ASSERT_EQ(h.segments().size(), 2u);
  EXPECT_NEAR(h.segments()[0].Hp_m, 1000.0 * std::sin(0.1), 1e-9);
  EXPECT_NEAR(h.segments()[1].Hp_m, std::sin(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(h.segments()[1].length_m, 1.0);
}

TEST(Hilliness, NoEstimateAddsDistanceButNoElevation) {
  HillinessCounter h;
  h.step(100.0, std::numeric_limits<double>::quiet_NaN());
  h.step(100.0, 0.2);
  h.finish();
  EXPECT_DOUBLE_EQ(h.distance_m(), 200.0);
  EXPECT_NEAR(h.hp_m(), 100.0 * std::sin(0.2), 1e-12);
}

TEST(Hilliness, ARoundTripOnAConstantGradeBalances) {
  HillinessCounter h;
  for (int k = 0; k < 3000; ++k) h.step(1.0, 0.06);
  for (int k = 0; k < 3000; ++k) h.step(1.0, -0.06);
  h.finish();
  EXPECT_NEAR(h.hp_m() + h.hn_m(), 0.0, 1e-9);
  EXPECT_EQ(h.segments().size(), 6u);
}

}  // namespace
}  // namespace ridescope::road
