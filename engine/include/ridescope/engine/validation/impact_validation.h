#pragma once
// The validation of the impact detection (thesis sections 4.3.3, 4.5.3, 4.6.2) on simulated
// rides: the six obstacles of Table 4.2 ridden at its velocity ranges, service-load rides on
// roads of ISO classes A–C and dynamic manoeuvres (hard braking, hard acceleration). The
// simulator judges every obstacle crossing none / mild / severe from its loads
// (docs/simulator.md, "Special events of the truth") in place of the thesis' rider.
//
// Training set (section 4.5.3): for every truth event the window centred on its peak,
// labelled by the truth (a crossing judged `none` is a service load); and the rides'
// non-overlapping Δt_buf windows away from every truth event as service loads. The
// features are standardised on the whole set (eq. 4.8).
//
// Acceptance (issue: impact detection): the decision tree's stratified 5-fold accuracy at
// least kImpactAccuracy, and every severe event found (TPR(severe) = 100 %, section 4.6.2:
// "It is important, that severe special events are predicted and classified 100 %
// correctly"). `ridescope validate impacts` and the validation tests run the same
// functions on the same rides.

#include "ridescope/engine/impact/classifier.h"
#include "ridescope/engine/impact/impact_detector.h"
#include "ridescope/engine/sim/scenario.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/vehicle.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ridescope::validation {

inline constexpr double kImpactAccuracy = 0.99;
inline constexpr int kImpactFolds = 5;
inline constexpr std::uint64_t kImpactFoldSeed = 1;
// Service windows keep this far from every truth event's span (the suspension rings on
// after the rear wheel has left the obstacle).
inline constexpr double kImpactEventMargin_s = 0.5;

// A row of Table 4.2 with the geometry of section 4.3.3 / Figure 4.5.
struct ObstacleRow {
  int number = 0;  // #1 … #6
  const char* description = "";
  sim::ObstacleType type = sim::ObstacleType::Pothole;
  double height_m = 0.0;  // depth for a pothole
  double length_m = 0.0;
  int runs = 0;  // Table 4.2's number of special events
  double v_min_mps = 0.0, v_max_mps = 0.0;
  int thesis_mild = 0, thesis_severe = 0;
};

// Table 4.2. The in-plane simulator rides every crossing at right angles, so the angular
// railway crossing (#2) is ridden as the lateral one (#1), at its own runs: rails standing
// 3 cm (the thesis gives no rail heights; the sample ride's). The speed table's plateau is
// 3 m (the thesis: "a relatively large speed table"); the kerb is a 14 cm step up onto a
// 3 m wide pavement and down again.
extern const std::array<ObstacleRow, 6> kTable42;

// Table 4.4's accuracies (%), in kAllClassifierKinds order.
inline constexpr std::array<double, 9> kTable44Accuracy_pct{99.60, 99.64, 99.57, 98.93, 99.01,
                                                             99.41, 99.53, 99.76, 99.37};

enum class ImpactRideKind { kObstacles, kService, kManoeuvres };

struct ImpactScenario {
  ImpactRideKind kind = ImpactRideKind::kService;
  int table_row = 0;  // Table 4.2's number for an obstacle ride, 0 otherwise
  sim::Scenario scenario;
};

struct ImpactSetOptions {
  // Each Table 4.2 row ridden runs × runs_factor times, the speeds spread evenly over its
  // range (every other crossing on a class B road, the others on class A). With 1 the set
  // has Table 4.2's 52 crossings. Denser kerb speeds (2 or 3) put kerbs at 3.6–3.9 m/s on
  // both sides of the bump rubber's edge with nearly the same features (docs/impacts.md).
  int runs_factor = 1;
  std::uint64_t seed = 4;
};

// The rides of the obstacle set: one per Table 4.2 row, then the service rides (classes
// A–C at 30–90 km/h with curves), then the manoeuvre rides.
std::vector<ImpactScenario> impactScenarios(const ImpactSetOptions& options = {});

// A simulated ride reduced to what the impact validation reads.
struct ImpactRide {
  std::string name;
  ImpactRideKind kind = ImpactRideKind::kService;
  int table_row = 0;
  double sample_rate_hz = 100.0;
  std::vector<double> t_s, omega_ft_radps, s_ft_m, v_mps;
  std::vector<sim::TruthEvent> events;
  std::vector<double> crossing_speed_mps;  // the onboard v at each event's peak
  impact::RideSignals rideSignals() const { return {sample_rate_hz, t_s, omega_ft_radps, s_ft_m}; }
  double duration_s() const { return t_s.size() > 1 ? t_s.back() - t_s.front() : 0.0; }
};
ImpactRide reduceRide(const ImpactScenario& scenario, const sim::SimulationResult& simulated);

// The training observations of one ride: each truth event's window at its peak (labelled
// by the truth), then the service windows kImpactEventMargin_s clear of every event.
std::vector<impact::LabelledWindow> truthWindows(const ImpactRide& ride, const impact::ImpactTuning& tuning = {});

struct ImpactObservation {
  std::size_t ride = 0;
  int table_row = 0;            // of the ride
  std::size_t event = impact::kServiceWindow;  // index into the ride's events
  double speed_mps = 0.0;       // crossing speed of an event
};

struct ImpactSet {
  std::vector<ImpactRide> rides;
  std::vector<impact::LabelledWindow> windows;
  std::vector<ImpactObservation> observations;  // one per window
  double simulated_s = 0.0;
  impact::StandardisedSet standardised() const { return impact::standardise(windows); }
};

// Simulates every scenario with `vehicle` on up to `threads` threads (0: the hardware's)
// and collects the training set. `progress` gets the fraction of rides done and may return
// false to stop (sim::SimulationCanceled).
ImpactSet simulateImpactSet(const std::vector<ImpactScenario>& scenarios, const VehicleParameters& vehicle,
                            const impact::ImpactTuning& tuning = {}, unsigned threads = 0,
                            const std::function<bool(double)>& progress = {});

// Table 4.2 as ridden: the crossings of each row, their speeds and the simulator's labels.
struct ObstacleOutcome {
  ObstacleRow row;
  int crossings = 0;
  double v_min_mps = 0.0, v_max_mps = 0.0;
  std::array<int, impact::kImpactClassCount> labels{};  // none (service), mild, severe
};

// One row of Table 4.4: a classifier's 5-fold accuracy; `available` is false when this
// version cannot build it (`note` says why).
struct ClassifierAccuracy {
  impact::ClassifierKind kind = impact::ClassifierKind::DecisionTree;
  bool available = false;
  std::string note;
  double accuracy = 0.0;
  double thesis_accuracy = 0.0;  // Table 4.4, fraction
  double predict_ns = 0.0;
};

struct ImpactValidation {
  std::vector<ObstacleOutcome> obstacles;
  std::array<std::size_t, impact::kImpactClassCount> counts{};  // the training set's classes
  impact::Standardisation standardisation;
  impact::CrossValidationResult tree;  // Table 4.5
  std::vector<ClassifierAccuracy> classifiers;  // Table 4.4
  // The decision tree (default options) trained on the whole set: the bundled model.
  impact::ImpactModel model;
  int rides = 0;
  double simulated_s = 0.0;
  bool passed() const;
};

// Cross-validates the tree and every classifier of Table 4.4 on the set and trains the
// final tree. `progress` as in impact::crossValidate.
ImpactValidation validateImpacts(const ImpactSet& set, const impact::ImpactTuning& tuning = {},
                                 const std::function<bool(double)>& progress = {});

// A decision tree's nodes as rules (Figure 4.14): from the tree's parameters
// ("feature", "threshold", "left", "right", "score"; decision_tree.cpp), root first.
struct TreeNode {
  int depth = 0;
  bool leaf = false;
  int feature = -1;          // 0: x1, 1: x2
  double threshold = 0.0;    // x_feature < threshold goes left
  double threshold_raw = 0.0;  // the same in the raw feature (rad/s² or m/s)
  int left = -1, right = -1;
  impact::ImpactClass label = impact::ImpactClass::Service;  // a leaf's class
};
// Throws std::invalid_argument for parameters that are not a tree's.
std::vector<TreeNode> treeNodes(const impact::ClassifierParameters& tree, const impact::Standardisation& s);

// Detected events against the simulator's truth: a special truth event (mild or severe) is
// found when a detected event's peak lies within its crossing span widened by
// `tolerance_s`; a detected event near no special truth event is a false alarm (`on_none`
// counts those on a crossing the truth judged none).
struct DetectionMatch {
  struct Found {
    std::size_t truth = 0;     // index into the truth events
    std::size_t detected = 0;  // index into the detected events
    bool same_class = false;
  };
  std::vector<Found> hits;
  std::vector<std::size_t> misses;        // truth events
  std::vector<std::size_t> false_alarms;  // detected events
  int on_none = 0;
  int special = 0;  // special truth events
};
DetectionMatch matchDetections(const std::vector<impact::ImpactEvent>& detected,
                               const std::vector<sim::TruthEvent>& truth, double tolerance_s = 0.5);

}  // namespace ridescope::validation
