// The linear model ridden in the time domain (linear_ride.h) against its own transfer
// functions: on a sinusoidal road at constant speed the steady-state strut travel is a
// sinusoid of amplitude β |H(f, v)| A (eq. 3.29, 4.2).

#include "ridescope/engine/model/linear_ride.h"

#include "test_vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace ridescope::model {
namespace {

struct Case {
  double f_hz, v_mps;
};

class LinearRideSteadyState : public ::testing::TestWithParam<Case> {};

TEST_P(LinearRideSteadyState, AmplitudeIsTheTransferFunctionTimesTheRoad) {
  const auto [f, v] = GetParam();
  const LinearInPlaneModel model(testing::table32Vehicle(), 283.0);
  const double amplitude = 0.01, wavelength = v / f, dx = 0.002;
  const double duration = 30.0;
  std::vector<double> z(static_cast<std::size_t>(v * duration / dx) + 10);
  for (std::size_t i = 0; i < z.size(); ++i)
    z[i] = amplitude * std::sin(2.0 * std::numbers::pi * static_cast<double>(i) * dx / wavelength);
  const std::vector<double> speed(static_cast<std::size_t>(duration * 100.0), v);
  LinearRideOptions options;
  options.sample_rate_hz = 100.0;
  options.substeps = 50;
  const LinearRide ride = rideLinearModel(model, speed, z, dx, options);
  // The last 10 s: transients of the lightest-damped mode (pitch, ~1.5 s) have died out.
  auto peak = [&](const std::vector<double>& s) {
    double m = 0.0;
    for (std::size_t k = s.size() - 1000; k < s.size(); ++k) m = std::max(m, std::abs(s[k]));
    return m;
  };
  const double expected_ft = 0.9 * std::abs(model.response(Output::TravelFt, f, v)) * amplitude;
  const double expected_rr = 0.6 * std::abs(model.response(Output::TravelRr, f, v)) * amplitude;
  // 100 Hz samples of the peak: the sampled maximum lies within 1 - cos(π f / 100).
  const double sampling = 1.0 - std::cos(std::numbers::pi * f / 100.0);
  EXPECT_NEAR(peak(ride.s_ft_m), expected_ft, expected_ft * (0.01 + sampling));
  EXPECT_LE(peak(ride.s_ft_m), expected_ft * 1.01);
  EXPECT_NEAR(peak(ride.s_rr_m), expected_rr, expected_rr * (0.01 + sampling));
  EXPECT_NEAR(ride.x_m.back(), v * duration, 1e-6 * v * duration);
}

INSTANTIATE_TEST_SUITE_P(Bode, LinearRideSteadyState,
                         ::testing::Values(Case{1.5, 15.0}, Case{3.0, 10.0}, Case{8.0, 20.0}, Case{12.0, 15.0},
                                           Case{20.0, 30.0}));

}  // namespace
}  // namespace ridescope::model
