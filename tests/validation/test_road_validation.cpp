// Validation of the road curve estimator (thesis section 3.6.1) against the virtual test
// rider: a curvy road with the fourteen curves of Table 3.4 (mean radius, mean angle),
// clothoid entries and exits, ridden with the simulator's lean lag and roll noise. The
// estimator sees only the onboard `v` and `roll`; the route's curves are the truth.

#include "importers/simulation_files.h"
#include "importers/validation_scenarios.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/road/curve_estimator.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/validation/road_validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace ridescope {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Table 3.4: r̄_c (m) and γ̄ (°) of the fourteen curves of Figure 3.9.
constexpr double kRadius_m[] = {43, 49, 35, 98, 38, 77, 35, 42, 70, 35, 61, 33, 28, 30};
constexpr double kAngle_deg[] = {113, 85, 254, 119, 218, 103, 208, 78, 74, 112, 182, 184, 237, 130};
constexpr double kClothoid_m = 15.0;  // of the shipped curvy road, each side

// The curvy road is the shipped validation ride (resources/validation, `validation`:
// "curves") that `ridescope validate road` rides too: 15 m clothoids, 80 m straights, 50 km/h.
const validation::CurveRun& curveRun() {
  static const validation::CurveRun run =
      validation::rideCurves(loadValidationScenarios("curves").front(), loadVehicle("reference"));
  return run;
}

using validation::trueCurveOf;

TEST(CurveValidation, ShippedCurvyRoadHasTheCurvesOfTable3_4) {
  const auto& truth = curveRun().route.curves();
  ASSERT_EQ(truth.size(), std::size(kRadius_m));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_DOUBLE_EQ(truth[i].radius_m, kRadius_m[i]) << "curve " << i + 1;
    EXPECT_NEAR(truth[i].angle_rad, kAngle_deg[i] * kDeg, 1e-9) << "curve " << i + 1;
  }
}

TEST(CurveValidation, Table3_4EveryCurveIsFoundOnceAndNothingElse) {
  const validation::CurveRun& run = curveRun();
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
  const validation::CurveRun& run = curveRun();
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

// What `ridescope validate road` reports for Table 3.4: every curve found once, r̄_c within
// 25 % of the radius of the curve's mean curvature (its length over its angle, clothoids
// included) and γ̄ within 25 % of its angle.
TEST(CurveValidation, Table3_4MeanRadiusAndAngleWithinAQuarter) {
  const validation::CurveValidation v = validation::validateCurves("curvy road", curveRun());
  ASSERT_EQ(v.rows.size(), std::size(kRadius_m));
  EXPECT_EQ(v.spurious, 0);
  for (std::size_t i = 0; i < v.rows.size(); ++i) {
    const validation::CurveRow& r = v.rows[i];
    const double angle = kAngle_deg[i] * kDeg;
    const double mean_radius = (kRadius_m[i] * angle + kClothoid_m) / angle;  // whole length R angle + clothoid
    EXPECT_NEAR(r.radius_mean_m, mean_radius, 1e-6) << "curve " << i + 1;
    EXPECT_EQ(r.found, 1) << "curve " << i + 1;
    EXPECT_NEAR(r.radius_estimated_m, mean_radius, 0.25 * mean_radius) << "curve " << i + 1;
    EXPECT_NEAR(r.angle_estimated_deg, kAngle_deg[i], 0.25 * kAngle_deg[i]) << "curve " << i + 1;
  }
  EXPECT_TRUE(v.passed());
}

// ---- Hilliness (section 3.4) on the mountain ride of Figure 2.10 ----------------------

// h_p and h_n of eq. 3.9 from the analysis' slope estimate against the same sums over the
// simulator's true slope: within 5 % (issue: road classification).
TEST(HillinessValidation, MountainRideClimbAndDescentWithinFivePercent) {
  const VehicleFile vehicle = loadVehicleFile("reference");
  const sim::Scenario mountain = loadValidationScenarios("elevation").front();
  sim::SimulationResult r = sim::simulate(mountain, vehicle.vehicle);
  addGpsChannels(r, mountain);
  const validation::HillinessRow h = validation::validateHilliness(mountain.name, r.ride, vehicle.vehicle, vehicle.tuning);
  std::printf("  h_p %.1f m (true %.1f m), h_n %.1f m (true %.1f m)\n", h.hp_estimated_m, h.hp_true_m, h.hn_estimated_m,
              h.hn_true_m);
  EXPECT_GT(h.hp_true_m, 300.0);   // the mountain ride climbs about 360 m and comes back
  EXPECT_LT(h.hn_true_m, -300.0);
  EXPECT_NEAR(h.hp_estimated_m, h.hp_true_m, 0.05 * h.hp_true_m);
  EXPECT_NEAR(h.hn_estimated_m, h.hn_true_m, 0.05 * std::abs(h.hn_true_m));
  EXPECT_TRUE(h.pass);
}

// ---- Table 3.5: the road profile estimator on the linear model's A–H test track --------

// Figure 3.13 with the model of eq. 3.15 as the truth: validation::rideLinearRoadTrack,
// which `ridescope validate road` prints as Table 3.5.

void printConfusion(const validation::ClassConfusion& m) {
  std::printf("  actual \\ predicted   A    B    C    D    E    F    G    H    unknown\n");
  for (std::size_t a = 0; a < 8; ++a) {
    std::printf("  %c                 ", road::letter(road::kAllRoadClasses[a]));
    for (std::size_t p = 0; p < 9; ++p) std::printf("%4d ", m.counts[a][p]);
    std::printf("\n");
  }
  std::printf("  correct: %.1f %%\n", 100.0 * m.share());
}

TEST(RoughnessValidation, Table3_5LinearModelTrackClassifiedAsItsClasses) {
  const validation::RoadTrackRun run = validation::rideLinearRoadTrack(loadVehicle("reference"));
  ASSERT_EQ(run.predicted.size(), 800u);
  const validation::ClassConfusion m = validation::confusionOf(run);
  printConfusion(m);
  EXPECT_GE(m.share(), validation::kClassShare);  // Table 3.5: 99.5 %
  EXPECT_EQ(m.far_off, 0);  // the thesis' four errors were each one class off
}

// The share is no accident of the one road: the same track over five other roads of the
// same classes meets the share too. A window more than one class off occurs there only as
// the first window of a class: Figure 3.13's speed drops at once from the last class' v_max
// to 3 m/s, and the suspension's free response to the faster, other road still rings in
// that window (it read about one decade high in every band).
TEST(RoughnessValidation, Table3_5HoldsOnOtherRoadsOfTheSameClasses) {
  const VehicleParameters vehicle = loadVehicle("reference");
  for (const std::uint64_t seed : {200u, 300u, 400u, 500u, 600u}) {
    const validation::RoadTrackRun run = validation::rideLinearRoadTrack(vehicle, seed);
    const validation::ClassConfusion m = validation::confusionOf(run);
    std::printf("  seed %u: %.1f %% correct, %d more than one class off\n", static_cast<unsigned>(seed),
                100.0 * m.share(), m.far_off);
    EXPECT_GE(m.share(), validation::kClassShare) << "seed " << seed;
    for (std::size_t i = 0; i < run.predicted.size(); ++i) {
      const int actual = static_cast<int>(road::index(run.actual[i]));
      const bool far = !run.predicted[i] || std::abs(static_cast<int>(road::index(*run.predicted[i])) - actual) > 1;
      const bool first_of_class = i > 0 && run.actual[i - 1] != run.actual[i];
      EXPECT_TRUE(!far || first_of_class) << "seed " << seed << ", window " << i;
    }
  }
}

}  // namespace
}  // namespace ridescope
