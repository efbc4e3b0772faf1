// Validation of the road curve estimator (thesis section 3.6.1) against the virtual test
// rider: a curvy road with the fourteen curves of Table 3.4 (mean radius, mean angle),
// clothoid entries and exits, ridden with the simulator's lean lag and roll noise. The
// estimator sees only the onboard `v` and `roll`; the route's curves are the truth.

#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/road/curve_estimator.h"
#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace ridescope {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Table 3.4: r̄_c (m) and γ̄ (°) of the fourteen curves of Figure 3.9.
constexpr double kRadius_m[] = {43, 49, 35, 98, 38, 77, 35, 42, 70, 35, 61, 33, 28, 30};
constexpr double kAngle_deg[] = {113, 85, 254, 119, 218, 103, 208, 78, 74, 112, 182, 184, 237, 130};
constexpr double kClothoid_m = 15.0;
constexpr double kStraight_m = 80.0;

std::string curvyRoad() {
  std::string curves;
  double at = kStraight_m;
  for (std::size_t i = 0; i < std::size(kRadius_m); ++i) {
    if (!curves.empty()) curves += ",";
    curves += "{\"at_m\": " + std::to_string(at) + ", \"radius_m\": " + std::to_string(kRadius_m[i]) +
              ", \"angle_deg\": " + std::to_string(kAngle_deg[i]) + ", \"direction\": \"" +
              (i % 2 ? "right" : "left") + "\", \"clothoid_m\": " + std::to_string(kClothoid_m) + "}";
    at += kRadius_m[i] * kAngle_deg[i] * kDeg + kClothoid_m + kStraight_m;
  }
  return R"({"name": "curvy road", "seed": 11, "load": {"rider_kg": 85},
             "segments": [{"length_m": )" + std::to_string(at + 100.0) +
         R"(, "road_class": "A", "speed_kmh": 50, "curves": [)" + curves + "]}]}";
}

struct CurveRun {
  sim::Route route;
  road::CurveAnalysis estimated;
  std::vector<double> true_curve_id;
};

const CurveRun& curveRun() {
  static const CurveRun run = [] {
    const sim::Scenario scenario = parseScenarioJson(curvyRoad(), "curvy_road.json");
    const sim::SimulationResult r = sim::simulate(scenario, loadVehicle("reference"));
    const Channel& v = *r.ride.find("v");
    const auto t = v.time_s();
    const auto roll = r.ride.find("roll")->values();
    const auto id = r.ride.find("true_curve_id")->values();
    return CurveRun{sim::Route::build(scenario),
                    road::estimateCurves({t.begin(), t.end()}, {v.values().begin(), v.values().end()},
                                         {roll.begin(), roll.end()}),
                    {id.begin(), id.end()}};
  }();
  return run;
}

// The true curve an estimated one lies in: the id most of its samples carry.
int trueCurveOf(const road::CurveEvent& e, const std::vector<double>& true_id) {
  std::vector<int> votes(32, 0);
  for (std::size_t k = e.first_sample; k <= e.last_sample; ++k) {
    const int id = static_cast<int>(true_id[k]);
    if (id > 0 && id < 32) ++votes[id];
  }
  const auto best = std::max_element(votes.begin(), votes.end());
  return *best > 0 ? static_cast<int>(best - votes.begin()) : 0;
}

TEST(CurveValidation, Table3_4EveryCurveIsFoundOnceAndNothingElse) {
  const CurveRun& run = curveRun();
  const auto& truth = run.route.curves();
  ASSERT_EQ(truth.size(), std::size(kRadius_m));
  std::vector<int> found(truth.size() + 1, 0);
  for (const road::CurveEvent& e : run.estimated.curves) {
    const int id = trueCurveOf(e, run.true_curve_id);
    ASSERT_GT(id, 0) << "a curve at t = " << e.t_start_s << " s where the road is straight";
    ++found[static_cast<std::size_t>(id)];
  }
  for (std::size_t i = 1; i < found.size(); ++i) EXPECT_EQ(found[i], 1) << "curve " << i;
}

TEST(CurveValidation, Table3_4CurvinessRadiusAndAngleOfEveryCurve) {
  const CurveRun& run = curveRun();
  const auto& truth = run.route.curves();
  std::printf("  curve  R (m)  r_est (m)  angle (deg)  angle_est  c (rad)  c_est\n");
  for (const road::CurveEvent& e : run.estimated.curves) {
    const int id = trueCurveOf(e, run.true_curve_id);
    ASSERT_GT(id, 0);
    const sim::CurveTruth& c = truth[static_cast<std::size_t>(id) - 1];
    std::printf("  %5d  %5.0f  %9.1f  %11.0f  %9.0f  %7.2f  %5.2f\n", id, c.radius_m, e.mean_radius_m,
                c.angle_rad / kDeg, e.mean_angle_rad / kDeg, c.angle_rad, e.curviness_rad);
    // The curviness integrates the curvature along the whole curve, clothoids included, so
    // it is the curve's heading change (eq. 3.5, 3.6): within 10 %.
    EXPECT_NEAR(e.curviness_rad, c.angle_rad, 0.10 * c.angle_rad) << "curve " << id;
    // The running mean of the roll is a compromise between the arc and its clothoids
    // (section 3.6.1, Figure 3.10: the estimate overestimates the radius): r̄_c lies between
    // the arc's radius and the radius of a circle with the curve's mean curvature over its
    // whole length.
    const double whole_length = c.end_s_m - c.start_s_m;
    const double mean_curvature_radius = whole_length / c.angle_rad;
    EXPECT_GE(e.mean_radius_m, 0.95 * c.radius_m) << "curve " << id;
    EXPECT_LE(e.mean_radius_m, 1.10 * mean_curvature_radius) << "curve " << id;
  }
}

}  // namespace
}  // namespace ridescope
