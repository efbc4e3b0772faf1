// The online road profile estimator (Figure 3.7, section 4.4.2): its windows, its on/off
// logic, and the class it gives for the linear model of eq. 3.15 ridden at constant speed
// over a generated profile of a known class.

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/model/linear_ride.h"
#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/roughness_estimator.h"

#include "../model/test_vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace ridescope::road {
namespace {

constexpr double kRate = 100.0;

// The linear model at constant speed v over a profile of class c for `seconds`.
model::LinearRide rideClass(RoadClass c, double v, double seconds, std::uint64_t seed) {
  const VehicleParameters vehicle = testing::table32Vehicle();
  const double dx = 0.02;
  std::vector<double> z(static_cast<std::size_t>(v * seconds / dx) + 200);
  ProfileGenerator(c, seed).sample(0.0, dx, z);
  const std::vector<double> speed(static_cast<std::size_t>(seconds * kRate), v);
  return model::rideLinearModel(model::LinearInPlaneModel(vehicle, vehicle.sprung_mass_kg), speed, z, dx);
}

std::vector<RoughnessWindow> estimate(const model::LinearRide& ride, RoughnessEstimator& estimator,
                                      double yaw_rate = 0.0) {
  std::vector<RoughnessWindow> windows;
  for (std::size_t k = 0; k < ride.t_s.size(); ++k) {
    if (auto w = estimator.step({1.0 / kRate, ride.v_mps[k], ride.s_ft_m[k], ride.s_rr_m[k], yaw_rate}))
      windows.push_back(*w);
  }
  return windows;
}

TEST(RoughnessEstimator, WindowsOfOneSecondMostlyGiveTheRoadsClass) {
  for (const RoadClass c : {RoadClass::B, RoadClass::D}) {
    const auto ride = rideClass(c, 15.0, 60.0, 5);
    RoughnessEstimator estimator(testing::table32Vehicle(), kRate);
    const auto windows = estimate(ride, estimator);
    ASSERT_EQ(windows.size(), 60u);
    std::map<int, int> histogram;
    for (const RoughnessWindow& w : windows) {
      ASSERT_TRUE(w.road_class.has_value());
      ++histogram[static_cast<int>(index(*w.road_class)) - static_cast<int>(index(c))];
      EXPECT_GE(w.octaves.bands_used, 4u);  // Figure 4.7: at least five bands reachable (ISO range: four at 15 m/s from 2 Hz)
      EXPECT_GE(w.confidence, 0.0);
      EXPECT_NEAR(w.mean_speed_mps, 15.0, 1e-12);
    }
    // Most windows on the class, none more than one class off.
    EXPECT_GE(histogram[0], 48) << "class " << letter(c);
    EXPECT_EQ(histogram[0] + histogram[-1] + histogram[1], 60);
  }
}

TEST(RoughnessEstimator, DistancePerClassAddsUpToTheDistanceTravelled) {
  const auto ride = rideClass(RoadClass::C, 12.0, 30.0, 9);
  RoughnessEstimator estimator(testing::table32Vehicle(), kRate);
  estimate(ride, estimator);
  double total = 0.0;
  for (const double d : estimator.distance_per_class_m()) total += d;
  EXPECT_NEAR(total, 12.0 * 30.0, 1e-6);
  EXPECT_DOUBLE_EQ(estimator.distance_per_class_m()[kRoadClassCount], 0.0);  // nothing unknown
}

TEST(RoughnessEstimator, OnOffLogicMakesWindowsUnknown) {
  const VehicleParameters vehicle = testing::table32Vehicle();
  {  // slower than 3 m/s
    const auto ride = rideClass(RoadClass::C, 2.5, 5.0, 1);
    RoughnessEstimator estimator(vehicle, kRate);
    for (const auto& w : estimate(ride, estimator)) {
      EXPECT_FALSE(w.road_class.has_value());
      EXPECT_EQ(w.off, RoughnessOff::kTooSlow);
    }
    EXPECT_NEAR(estimator.distance_per_class_m()[kRoadClassCount], 12.5, 1e-9);
  }
  {  // cornering: yaw rate above the threshold
    const auto ride = rideClass(RoadClass::C, 10.0, 5.0, 1);
    RoughnessEstimator estimator(vehicle, kRate);
    for (const auto& w : estimate(ride, estimator, 0.3)) {
      EXPECT_FALSE(w.road_class.has_value());
      EXPECT_EQ(w.off, RoughnessOff::kYawRate);
    }
  }
  {  // braking at 2 m/s² (the vehicle's own v̇, not a_x)
    model::LinearRide ride = rideClass(RoadClass::C, 10.0, 3.0, 1);
    for (std::size_t k = 0; k < ride.v_mps.size(); ++k) ride.v_mps[k] = 10.0 - 2.0 * static_cast<double>(k) / kRate;
    RoughnessEstimator estimator(vehicle, kRate);
    for (const auto& w : estimate(ride, estimator)) {
      EXPECT_FALSE(w.road_class.has_value());
      EXPECT_EQ(w.off, RoughnessOff::kAcceleration);
    }
  }
  {  // a missing sample spoils its window only
    model::LinearRide ride = rideClass(RoadClass::C, 10.0, 3.0, 1);
    ride.s_rr_m[150] = std::nan("");
    RoughnessEstimator estimator(vehicle, kRate);
    const auto windows = estimate(ride, estimator);
    ASSERT_EQ(windows.size(), 3u);
    EXPECT_TRUE(windows[0].road_class.has_value());
    EXPECT_EQ(windows[0].off, RoughnessOff::kNone);
    EXPECT_FALSE(windows[1].road_class.has_value());
    EXPECT_EQ(windows[1].off, RoughnessOff::kMissingSignal);
    EXPECT_TRUE(windows[2].road_class.has_value());
  }
}

TEST(RoughnessEstimator, WindowsMergeIntoSegmentsOfOneClass) {
  auto window = [](double t0, std::optional<RoadClass> c) {
    RoughnessWindow w;
    w.t_start_s = t0;
    w.t_end_s = t0 + 1.0;
    w.road_class = c;
    return w;
  };
  const auto segments = mergeWindows({window(0, RoadClass::B), window(1, RoadClass::B), window(2, std::nullopt),
                                      window(3, RoadClass::C), window(5, RoadClass::C)});
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_DOUBLE_EQ(segments[0].t_end_s, 2.0);
  EXPECT_FALSE(segments[1].road_class.has_value());
  EXPECT_DOUBLE_EQ(segments[3].t_start_s, 5.0);  // not contiguous with the window before
}

// The analysis with details keeps every window's raw road PSD points, exactly those the
// estimator computed for it (the PSD view draws them); without details it keeps none.
TEST(RoughnessEstimator, AnalysisDetailsKeepEachWindowsPsdPoints) {
  const VehicleParameters vehicle = testing::table32Vehicle();
  model::LinearRide lin = rideClass(RoadClass::C, 12.0, 8.0, 3);
  for (std::size_t k = 300; k < 400; ++k) lin.v_mps[k] = 2.0;  // window 3 too slow: unknown
  Ride ride;
  auto t = std::make_shared<SampleVector>(toSamples(lin.t_s));
  auto add = [&](const char* name, const std::vector<double>& v) {
    ride.addChannel(Channel(name, "", t, toSamples(v), ChannelGroup::Onboard, Interpolation::Linear));
  };
  add("v", lin.v_mps);
  add("s_ft", lin.s_ft_m);
  add("s_rr", lin.s_rr_m);
  add("yaw_rate", std::vector<double>(lin.t_s.size(), 0.0));
  AnalysisOptions options;
  options.vehicle = vehicle;
  const AnalysisResult plain = analyzeRide(ride, options);
  ASSERT_TRUE(plain.roughness.has_value());
  EXPECT_TRUE(plain.roughness->points.empty());
  options.details = true;
  const AnalysisResult r = analyzeRide(ride, options);
  ASSERT_TRUE(r.roughness.has_value());
  const RoughnessSummary& rough = *r.roughness;
  ASSERT_EQ(rough.windows.size(), 8u);
  ASSERT_EQ(rough.points.size(), rough.windows.size());

  // The estimator run by hand over the analysis series, window by window.
  const std::vector<double>& v = *r.series.column("v");
  const std::vector<double>& s_ft = *r.series.column("s_ft");
  const std::vector<double>& s_rr = *r.series.column("s_rr");
  RoughnessEstimator estimator(vehicle, r.series.rate_hz, options.loads.roughness);
  std::size_t i = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto w = estimator.step({1.0 / r.series.rate_hz, v[k], s_ft[k], s_rr[k], 0.0});
    if (!w) continue;
    ASSERT_LT(i, rough.points.size());
    const auto n = estimator.last_n_cpm();
    const auto g = estimator.last_gd_m3();
    ASSERT_EQ(rough.points[i].n_cpm.size(), n.size()) << "window " << i;
    ASSERT_EQ(rough.points[i].gd_m3.size(), g.size()) << "window " << i;
    for (std::size_t j = 0; j < n.size(); ++j) {
      EXPECT_EQ(rough.points[i].n_cpm[j], n[j]) << "window " << i << " point " << j;
      EXPECT_EQ(rough.points[i].gd_m3[j], g[j]) << "window " << i << " point " << j;
    }
    EXPECT_EQ(rough.windows[i].road_class, w->road_class);
    ++i;
  }
  EXPECT_EQ(i, rough.windows.size());
  // Two wheels, the bins of 2 … 50 Hz of a 1 s window: 2 × 49 points; none where the
  // window was switched off.
  EXPECT_EQ(rough.points[0].n_cpm.size(), 2u * 49u);
  EXPECT_FALSE(rough.windows[3].road_class.has_value());
  EXPECT_TRUE(rough.points[3].n_cpm.empty());
}

}  // namespace
}  // namespace ridescope::road
