// Validation of the impact detection (thesis sections 4.3.3, 4.5, 4.6.2) on the simulated
// obstacle set that `ridescope validate impacts` rides: the obstacles of Table 4.2 at its
// velocity ranges, service rides on A–C roads and dynamic manoeuvres; the simulator's
// judgement of every crossing is the truth. And the bundled model is what this set trains.

#include "importers/bundled_impact_model.h"
#include "importers/impact_model_file.h"
#include "importers/resources.h"
#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/analysis.h"
#include "ridescope/engine/validation/impact_validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstdlib>

namespace ridescope {
namespace {

using impact::ImpactClass;
using namespace validation;

const ImpactSet& obstacleSet() {
  static const ImpactSet set = simulateImpactSet(impactScenarios(), loadVehicle("reference"), {}, 2);
  return set;
}

const ImpactValidation& validationResult() {
  static const ImpactValidation v = validateImpacts(obstacleSet());
  return v;
}

// Table 4.2: the number of runs, the velocity range and the rider's labels of each obstacle
// (46 mild, 6 severe); the simulator's judgement of the same crossings (docs/simulator.md).
TEST(ImpactValidation, Table4_2CrossingsAreJudgedAsTheThesisRiderJudgedThem) {
  const ImpactValidation& v = validationResult();
  ASSERT_EQ(v.obstacles.size(), kTable42.size());
  int mild = 0, severe = 0;
  for (const ObstacleOutcome& o : v.obstacles) {
    SCOPED_TRACE(o.row.description);
    EXPECT_EQ(o.crossings, o.row.runs);
    EXPECT_NEAR(o.v_min_mps, o.row.v_min_mps, 0.2);
    EXPECT_NEAR(o.v_max_mps, o.row.v_max_mps, 0.2);
    EXPECT_EQ(o.labels[0], 0) << "every crossing is a special event";
    EXPECT_EQ(o.labels[1], o.row.thesis_mild);
    EXPECT_EQ(o.labels[2], o.row.thesis_severe);
    mild += o.labels[1];
    severe += o.labels[2];
  }
  EXPECT_EQ(mild, 46);
  EXPECT_EQ(severe, 6);
  // Every crossing gave its window; the service loads outnumber them as in section 4.5.3
  // (2459 service windows to 52 events).
  EXPECT_EQ(v.counts[1], 46u);
  EXPECT_EQ(v.counts[2], 6u);
  EXPECT_GT(v.counts[0], 2000u);
}

// Table 4.5: the tree's 5-fold stratified accuracy (thesis 99.6 %) at least 99 %, and
// every severe special event predicted severe (section 4.6.2).
TEST(ImpactValidation, Table4_5TreeFindsEverySevereEventWithNinetyNinePercent) {
  const ImpactValidation& v = validationResult();
  const impact::ConfusionMatrix& m = v.tree.confusion;
  EXPECT_EQ(m.total(), obstacleSet().windows.size());
  std::printf("tree: accuracy %.2f %%, TPR service %.1f %%, mild %.1f %%, severe %.1f %%\n", 100 * m.accuracy(),
              100 * m.tpr(ImpactClass::Service), 100 * m.tpr(ImpactClass::Mild), 100 * m.tpr(ImpactClass::Severe));
  for (const auto& row : m.counts) std::printf("  %6zu %6zu %6zu\n", row[0], row[1], row[2]);
  EXPECT_GE(m.accuracy(), kImpactAccuracy);
  EXPECT_EQ(m.tpr(ImpactClass::Severe), 1.0);
  EXPECT_TRUE(v.passed());
}

// Table 4.4: every classifier runs on the set; their accuracies are printed beside the
// thesis'.
TEST(ImpactValidation, Table4_4EveryClassifierIsCrossValidated) {
  const ImpactValidation& v = validationResult();
  ASSERT_EQ(v.classifiers.size(), impact::kAllClassifierKinds.size());
  for (const ClassifierAccuracy& c : v.classifiers) {
    EXPECT_TRUE(c.available) << impact::name(c.kind) << ": " << c.note;
    std::printf("%-36s thesis %6.2f %%  here %6.2f %%  %8.0f ns\n", std::string(impact::displayName(c.kind)).c_str(),
                100 * c.thesis_accuracy, 100 * c.accuracy, c.predict_ns);
  }
}

// The truth windows lie where the crossings are: each event's window holds its truth peak.
TEST(ImpactValidation, EveryEventWindowHoldsItsCrossing) {
  const ImpactSet& set = obstacleSet();
  std::size_t events = 0;
  for (std::size_t i = 0; i < set.windows.size(); ++i) {
    const ImpactObservation& o = set.observations[i];
    const impact::FeatureWindow& w = set.windows[i].window;
    if (o.event == impact::kServiceWindow) {
      for (const sim::TruthEvent& e : set.rides[o.ride].events) {
        EXPECT_FALSE(w.t_end_s >= e.t_start_s - kImpactEventMargin_s && w.t_start_s <= e.t_end_s + kImpactEventMargin_s);
      }
      continue;
    }
    ++events;
    const sim::TruthEvent& e = set.rides[o.ride].events[o.event];
    EXPECT_LE(w.t_start_s, e.t_peak_s);
    EXPECT_GE(w.t_end_s, e.t_peak_s);
    EXPECT_NEAR(w.t_peak_s, e.t_peak_s, 0.5);
  }
  EXPECT_EQ(events, 52u);
}

// The bundled model is the tree this set trains: retraining gives the same standardisation
// and the same tree, so the file cannot go stale unnoticed. RIDESCOPE_WRITE_IMPACT_MODEL=1
// rewrites resources/models/impact_default.json from the retrained model.
TEST(BundledImpactModel, RetrainingOnTheObstacleSetReproducesIt) {
  const ImpactValidation& v = validationResult();
  const std::string path = RIDESCOPE_SOURCE_DIR "/resources/models/impact_default.json";
  if (std::getenv("RIDESCOPE_WRITE_IMPACT_MODEL")) saveImpactModelFile(path, v.model, validationTrainingSummary(v));
  const ImpactModelFile bundled = loadImpactModelFile(path);
  const impact::ImpactModel& m = bundled.model;
  const char* hint = "resources/models/impact_default.json is stale: run this test with RIDESCOPE_WRITE_IMPACT_MODEL=1";
  EXPECT_DOUBLE_EQ(m.tuning.window_s, v.model.tuning.window_s) << hint;
  EXPECT_DOUBLE_EQ(m.tuning.hop_s, v.model.tuning.hop_s) << hint;
  EXPECT_DOUBLE_EQ(m.tuning.merge_gap_s, v.model.tuning.merge_gap_s) << hint;
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_NEAR(m.standardisation.mean[f], v.standardisation.mean[f], 1e-9 * std::abs(v.standardisation.mean[f])) << hint;
    EXPECT_NEAR(m.standardisation.stddev[f], v.standardisation.stddev[f], 1e-9 * v.standardisation.stddev[f]) << hint;
  }
  ASSERT_TRUE(m.classifier);
  const impact::ClassifierParameters a = m.classifier->parameters(), b = v.model.classifier->parameters();
  EXPECT_EQ(a.kind, impact::ClassifierKind::DecisionTree);
  ASSERT_EQ(a.values.size(), b.values.size()) << hint;
  for (const auto& [key, values] : b.values) {
    ASSERT_TRUE(a.values.contains(key)) << key << ": " << hint;
    const std::vector<double>& stored = a.values.at(key);
    ASSERT_EQ(stored.size(), values.size()) << key << ": " << hint;
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_NEAR(stored[i], values[i], 1e-9 * std::max(1.0, std::abs(values[i]))) << key << "[" << i << "]: " << hint;
    }
  }
  ASSERT_TRUE(bundled.training && bundled.training->class_counts);
  EXPECT_EQ(*bundled.training->class_counts, v.counts) << hint;
  // And what the application loads is that file.
  EXPECT_EQ(bundledImpactModelPath(), std::string(RIDESCOPE_SOURCE_DIR) + "/resources/models/impact_default.json");
}

// The bundled sample ride (resources/scenarios/sample_ride.json: every obstacle type, roads
// A–F, a passenger from minute 7 on) analysed as `ridescope analyze` does with the bundled
// model, against the truth's special events. The cross-validation estimated how many mild
// events the tree finds on rides it did not see (TPR(mild)); the sample ride is such a ride.
// Every severe event must be found (section 4.6.2).
TEST(BundledImpactModel, FindsTheSpecialEventsOfTheSampleRide) {
  const sim::SimulationResult sample = sim::simulate(loadScenario(sampleScenarioPath()), loadVehicle("reference"));
  AnalysisOptions options;
  options.vehicle = loadVehicle("reference");
  options.impact_model = bundledImpactModel();
  const AnalysisResult r = analyzeRide(sample.ride, options);
  ASSERT_TRUE(r.impacts);
  const DetectionMatch m = matchDetections(r.impacts->events, sample.events);
  const std::vector<double>& road = *r.series.column("true_road_class");
  auto roadAt = [&r, &road](double t) {
    const auto k = static_cast<std::size_t>(std::lower_bound(r.series.t_s.begin(), r.series.t_s.end(), t) -
                                            r.series.t_s.begin());
    return road::letter(static_cast<road::RoadClass>(static_cast<int>(road[std::min(k, road.size() - 1)])));
  };
  int mild = 0, mild_found = 0, severe = 0, severe_found = 0, same_class = 0;
  std::vector<bool> found(sample.events.size(), false);
  for (const DetectionMatch::Found& h : m.hits) {
    found[h.truth] = true;
    same_class += h.same_class;
  }
  for (std::size_t i = 0; i < sample.events.size(); ++i) {
    const sim::TruthEvent& e = sample.events[i];
    if (e.label == "none") continue;
    (e.label == "severe" ? severe : mild) += 1;
    (e.label == "severe" ? severe_found : mild_found) += found[i];
    std::printf("truth %-6s %-11s at %7.1f s on %c: %s\n", e.label.c_str(),
                e.obstacle == sim::ObstacleType::Kerb           ? "kerb"
                : e.obstacle == sim::ObstacleType::Pothole      ? "pothole"
                : e.obstacle == sim::ObstacleType::SpeedTable   ? "speed table"
                                                                : "rails",
                e.t_peak_s, roadAt(e.t_peak_s), found[i] ? "found" : "missed");
  }
  std::map<char, int> false_by_road;
  for (const std::size_t j : m.false_alarms) ++false_by_road[roadAt(r.impacts->events[j].t_s)];
  std::printf("special events %d: found %zu (%d of them in the truth's class), missed %zu; false alarms %zu:",
              m.special, m.hits.size(), same_class, m.misses.size(), m.false_alarms.size());
  for (const auto& [c, n] : false_by_road) std::printf(" %d on %c", n, c);
  std::printf("\n");

  EXPECT_EQ(severe_found, severe);
  EXPECT_GT(severe, 0);
  const double tpr_mild = validationResult().tree.confusion.tpr(ImpactClass::Mild);
  EXPECT_GE(mild_found, static_cast<int>(std::floor(tpr_mild * mild))) << "TPR(mild) of the cross-validation " << tpr_mild;
  // The series marks the events' samples with their class.
  const EstimatedSeries* impact = r.estimate("impact");
  ASSERT_NE(impact, nullptr);
  EXPECT_GT(std::count(impact->values.begin(), impact->values.end(), 2.0), 0);
}

}  // namespace
}  // namespace ridescope
