// The circle fits of the curve map (Figure 3.10) against circles known in closed form.

#include "ridescope/engine/road/circle_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ridescope::road {
namespace {

TEST(CircleFit, CircleThroughExactPointsIsTheCircle) {
  // 40 points over 200° of the circle (1000, 200), r = 35 m: the fit is exact.
  std::vector<double> x, y;
  for (int k = 0; k < 40; ++k) {
    const double a = 0.3 + 200.0 / 180.0 * std::numbers::pi * k / 39.0;
    x.push_back(1000.0 + 35.0 * std::cos(a));
    y.push_back(200.0 + 35.0 * std::sin(a));
  }
  const auto c = fitCircle(x, y);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->east_m, 1000.0, 1e-7);
  EXPECT_NEAR(c->north_m, 200.0, 1e-7);
  EXPECT_NEAR(c->radius_m, 35.0, 1e-7);
  EXPECT_LT(c->rms_m, 1e-7);
  // With the radius given, the centre comes back from a start 10 m off.
  const auto fixed = fitCircleOfRadius(x, y, 35.0, {1008.0, 194.0, 35.0, 0.0});
  ASSERT_TRUE(fixed.has_value());
  EXPECT_NEAR(fixed->east_m, 1000.0, 1e-7);
  EXPECT_NEAR(fixed->north_m, 200.0, 1e-7);
  // Points on a line have no circle.
  const std::vector<double> line{0, 1, 2, 3};
  EXPECT_FALSE(fitCircle(line, line).has_value());
}

// Noisy points: the geometric fit's radius is the circle's within the noise, and its rms is
// the noise's (uniform in ±1 m: 1 / √3).
TEST(CircleFit, NoisyPointsGiveTheCircleAndTheNoise) {
  std::vector<double> x, y;
  unsigned state = 1;
  for (int k = 0; k < 400; ++k) {
    state = state * 1103515245u + 12345u;
    const double e = 2.0 * (static_cast<double>((state >> 8) & 0xFFFF) / 65535.0) - 1.0;
    const double a = 2.0 * std::numbers::pi * k / 400.0;
    x.push_back((60.0 + e) * std::cos(a) - 300.0);
    y.push_back((60.0 + e) * std::sin(a) + 50.0);
  }
  const auto c = fitCircle(x, y);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->radius_m, 60.0, 0.1);
  EXPECT_NEAR(c->east_m, -300.0, 0.1);
  EXPECT_NEAR(c->north_m, 50.0, 0.1);
  EXPECT_NEAR(c->rms_m, 1.0 / std::sqrt(3.0), 0.05);
}

}  // namespace
}  // namespace ridescope::road
