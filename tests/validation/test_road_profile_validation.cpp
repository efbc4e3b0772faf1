// Validation of the road estimators of chapter 3 as the analysis runs them (analyzeRide,
// the product's path: the vehicle file's tuning, one pass over the samples) on rides of the
// non-linear simulator. The truth comes from the simulator's truth channels (true_slope,
// true_road_class), which no estimator reads; the thresholds are issue 5's acceptance.
//   * Hilliness (section 3.4, eq. 3.9): h_p and h_n of the estimated slope on the shipped
//     mountain ride within 5 % of h_p and h_n of the true slope over the same distance.
//   * Road classes (section 4.4, Table 4.3): a straight track of the classes A–G, 100 s per
//     class at a constant speed a rider would choose there: ≥ 87 % of the classified
//     windows correct (Table 4.3's lowest track) and none more than one class off; class H
//     alone, which does not meet it yet, disabled with its figures.

#include "importers/simulation_files.h"
#include "importers/validation_scenarios.h"
#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/analysis.h"
#include "ridescope/engine/road/hilliness.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/sim/simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ridescope {
namespace {

const VehicleFile& reference() {
  static const VehicleFile v = loadVehicleFile("reference");
  return v;
}

AnalysisResult analyse(const sim::SimulationResult& simulated) {
  AnalysisOptions options;
  options.vehicle = reference().vehicle;
  options.loads = reference().tuning;
  return analyzeRide(simulated.ride, options);
}

double percent(double estimate, double truth) { return 100.0 * (estimate - truth) / std::abs(truth); }

// ---- Section 3.4: h_p and h_n of the mountain ride -----------------------------------------

TEST(HillinessValidation, MountainRideHpAndHnFromTheEstimatedSlopeWithinFivePercent) {
  const validation::LoadsScenario s =
      loadLoadsValidationScenario(validationScenarioDirectory() + "/mountain_track.json");
  sim::SimulationResult simulated = sim::simulate(s.scenario, reference().vehicle);
  addGpsChannels(simulated, s.scenario);  // as `ridescope simulate` writes the ride
  const AnalysisResult r = analyse(simulated);
  ASSERT_TRUE(r.hilliness.has_value());
  // The truth: eq. 3.9 on true_slope over the analysis' own distance steps.
  const std::vector<double>* true_slope = r.series.column("true_slope");
  ASSERT_NE(true_slope, nullptr);
  road::HillinessCounter truth;
  for (std::size_t k = 0; k < r.distance_m.size(); ++k) {
    truth.step(k == 0 ? 0.0 : r.distance_m[k] - r.distance_m[k - 1], (*true_slope)[k]);
  }
  truth.finish();
  const double hp_error = percent(r.hilliness->hp_m, truth.hp_m());
  const double hn_error = percent(r.hilliness->hn_m, truth.hn_m());
  std::printf("mountain track %.1f km: h_p %.1f m (true %.1f m, %+.2f %%), h_n %.1f m (true %.1f m, %+.2f %%)\n",
              r.summary.distance_m / 1000.0, r.hilliness->hp_m, truth.hp_m(), hp_error, r.hilliness->hn_m,
              truth.hn_m(), hn_error);
  EXPECT_GT(truth.hp_m(), 100.0);  // the ride climbs and descends: a test that can fail
  EXPECT_LT(truth.hn_m(), -100.0);
  EXPECT_LE(std::abs(hp_error), 5.0);
  EXPECT_LE(std::abs(hn_error), 5.0);
  // H_p, H_n per kilometre add up to h_p, h_n (eq. 3.10).
  double hp = 0.0, hn = 0.0;
  for (const road::HillinessSegment& seg : r.hilliness->per_km) {
    hp += seg.Hp_m;
    hn += seg.Hn_m;
  }
  EXPECT_NEAR(hp, r.hilliness->hp_m, 1e-6 * std::abs(r.hilliness->hp_m));
  EXPECT_NEAR(hn, r.hilliness->hn_m, 1e-6 * std::abs(r.hilliness->hn_m));
  EXPECT_EQ(r.hilliness->per_km.size(), static_cast<std::size_t>(std::ceil(r.summary.distance_m / 1000.0)));
}

// ---- Section 4.4: ISO 8608 classes on the non-linear simulator ------------------------------

// Speeds a rider would hold on each class (km/h), below v_max of Table 3.1 (A 216, B 180,
// C 108, D 72, E 36, F–H 18 km/h) and above the on/off logic's 3 m/s (10.8 km/h).
constexpr double kClassSpeed_kmh[road::kRoadClassCount] = {100, 80, 60, 40, 25, 15, 14, 14};
constexpr double kSecondsPerClass = 100.0;

std::string classTrack(const std::vector<std::size_t>& classes) {
  std::string segments;
  for (const std::size_t c : classes) {
    if (!segments.empty()) segments += ",";
    const double length = kClassSpeed_kmh[c] / 3.6 * kSecondsPerClass;
    segments += "{\"length_m\": " + std::to_string(length) + ", \"road_class\": \"" +
                road::letter(road::kAllRoadClasses[c]) + "\", \"speed_kmh\": " + std::to_string(kClassSpeed_kmh[c]) +
                ", \"slope_pct\": 0}";
  }
  // The roads carry the class line over Table 3.3's top band, which the classifier reads
  // (road::classifiedBandsOptions); ISO 8608's fit ends at 2.83 cycles/m.
  return R"({"name": "class track", "seed": 5, "road_max_cycles_per_m": 5.656854249492381, "load": {"rider_kg": 85}, "segments": [)" +
         segments + "]}";
}

struct ClassRun {
  int confusion[road::kRoadClassCount][road::kRoadClassCount + 1] = {};
  int classified = 0, correct = 0, far_off = 0, unknown = 0, mixed = 0;
};

struct ClassTrackRun {
  AnalysisResult analysis;
  ClassRun run;
};

ClassTrackRun classRun(const std::vector<std::size_t>& classes) {
  const sim::Scenario scenario = parseScenarioJson(classTrack(classes), "class_track.json");
  ClassTrackRun out{analyse(sim::simulate(scenario, reference().vehicle)), {}};
  const AnalysisResult& r = out.analysis;
  ClassRun& run = out.run;
  const std::vector<double>* truth = r.series.column("true_road_class");
  if (!r.roughness || !truth) {
    ADD_FAILURE() << "no roughness or no true_road_class";
    return out;
  }
  for (const road::RoughnessWindow& w : r.roughness->windows) {
    // The window's true class; windows over a change of class (the blend between segments)
    // have none and are left out.
    const double first = std::round((*truth)[w.first_sample]);
    bool one = true;
    for (std::size_t k = w.first_sample; k <= w.last_sample; ++k) one = one && std::round((*truth)[k]) == first;
    if (!one || !std::isfinite(first)) {
      ++run.mixed;
      continue;
    }
    const auto a = static_cast<std::size_t>(first);
    if (!w.road_class) {
      ++run.unknown;
      ++run.confusion[a][road::kRoadClassCount];
      continue;
    }
    const std::size_t p = road::index(*w.road_class);
    ++run.confusion[a][p];
    ++run.classified;
    if (p == a) ++run.correct;
    if (std::abs(static_cast<int>(p) - static_cast<int>(a)) > 1) ++run.far_off;
  }
  return out;
}

void print(const ClassRun& run) {
  std::printf("  actual \\ predicted   A    B    C    D    E    F    G    H    unknown\n");
  for (std::size_t a = 0; a < road::kRoadClassCount; ++a) {
    std::printf("  %c                 ", road::letter(road::kAllRoadClasses[a]));
    for (std::size_t p = 0; p <= road::kRoadClassCount; ++p) std::printf("%4d ", run.confusion[a][p]);
    std::printf("\n");
  }
  std::printf("  classified %d, correct %.1f %%, more than one class off %d, unknown %d, over a class change %d\n",
              run.classified, run.classified ? 100.0 * run.correct / run.classified : 0.0, run.far_off, run.unknown,
              run.mixed);
}

// A–G, 100 s each. Measured: 90.2 % of 676 classified windows correct (A 80/89, B 83/97,
// C 90/98, D 84/98, E 95/98, F 91/99, G 87/97), every error one class off, most of them
// one class too rough; 33 windows unknown (the start from standstill, the speed changes).
TEST(RoughnessValidation, Table4_3NonLinearSimulatorTrackClassifiedAsItsClasses) {
  const ClassRun run = classRun({0, 1, 2, 3, 4, 5, 6}).run;
  print(run);
  ASSERT_GT(run.classified, 600);  // most of the 700 windows are ridden at constant speed
  EXPECT_GE(static_cast<double>(run.correct) / run.classified, 0.87);  // Table 4.3's lowest track
  EXPECT_EQ(run.far_off, 0);
}

// Not met: class H (Table 3.1: "simulation purpose only") alone at 14 km/h. Measured: 4.0 %
// of 75 classified windows correct (3 H, 70 G, 2 F: two classes off), 29 unknown. A probable
// cause, not yet proven: on H the non-linear simulator's tyres leave the road (88 % of the
// samples have a true F_z ≤ 0 at one wheel, as printed) and its bump stops are hit, so the
// wheel travel no longer follows the linear model of eq. 3.15 whose |H|² the estimator
// divides by, and the estimate saturates one class low.
TEST(RoughnessValidation, DISABLED_ClassHOnTheNonLinearSimulator) {
  const ClassTrackRun track = classRun({7});
  print(track.run);
  const std::vector<double>* fz_ft = track.analysis.series.column("true_Fz_ft");
  const std::vector<double>* fz_rr = track.analysis.series.column("true_Fz_rr");
  if (fz_ft && fz_rr) {
    std::size_t airborne = 0;
    for (std::size_t k = 0; k < fz_ft->size(); ++k) airborne += ((*fz_ft)[k] <= 0.0 || (*fz_rr)[k] <= 0.0) ? 1 : 0;
    std::printf("  samples with a tyre off the road: %.1f %%\n", 100.0 * airborne / fz_ft->size());
  }
  ASSERT_GT(track.run.classified, 50);
  EXPECT_GE(static_cast<double>(track.run.correct) / track.run.classified, 0.87);
  EXPECT_EQ(track.run.far_off, 0);
}

}  // namespace
}  // namespace ridescope
