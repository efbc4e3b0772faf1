#include "ridescope/engine/validation/impact_validation.h"

#include "parallel_rides.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridescope::validation {

using impact::ImpactClass;
using sim::ObstacleType;

// Table 4.2 (section 4.3.3, Figure 4.5). Heights, depths and lengths of the text; the rail
// heights and the pavement's width are ours (see the header).
const std::array<ObstacleRow, 6> kTable42{{
    {1, "Railway crossing lateral", ObstacleType::RailCrossing, 0.03, 1.575, 6, 13.9, 16.6, 6, 0},
    {2, "Railway crossing angular", ObstacleType::RailCrossing, 0.03, 1.575, 6, 13.9, 16.6, 6, 0},
    {3, "Speed table", ObstacleType::SpeedTable, 0.20, 3.0, 6, 3.1, 7.2, 6, 0},
    {4, "Pothole small", ObstacleType::Pothole, 0.05, 0.30, 15, 5.5, 8.3, 15, 0},
    {5, "Pothole large", ObstacleType::Pothole, 0.05, 1.0, 12, 4.7, 17.5, 12, 0},
    {6, "Kerb", ObstacleType::Kerb, 0.14, 3.0, 7, 3.3, 7.2, 1, 6},
}};

namespace {

constexpr double kKmh = 1.0 / 3.6;

sim::SegmentSpec segment(double length_m, road::RoadClass c, double v0_mps, double v1_mps) {
  sim::SegmentSpec s;
  s.length_m = length_m;
  s.road_class = c;
  s.speed_start_mps = v0_mps;
  s.speed_end_mps = v1_mps;
  return s;
}

sim::CurveSpec curve(double at_m, double radius_m, double angle_deg, sim::Turn turn, double clothoid_m) {
  return {at_m, radius_m, angle_deg, turn, clothoid_m};
}

// One Table 4.2 row: `runs` crossings at speeds spread evenly over its range, slowest
// first, each in the middle of its own 6 s (at least 60 m) of road at its speed.
ImpactScenario obstacleRide(const ObstacleRow& row, int runs, std::uint64_t seed) {
  ImpactScenario out;
  out.kind = ImpactRideKind::kObstacles;
  out.table_row = row.number;
  sim::Scenario& s = out.scenario;
  s.name = std::string("Table 4.2 #") + std::to_string(row.number) + " " + row.description;
  s.seed = seed + static_cast<std::uint64_t>(row.number);
  const double accel = s.rider.accel_mps2;
  const double brake = s.rider.brake_mps2;
  auto speed = [&](int i) {
    return runs == 1 ? 0.5 * (row.v_min_mps + row.v_max_mps)
                     : row.v_min_mps + (row.v_max_mps - row.v_min_mps) * i / (runs - 1);
  };
  const double v_first = speed(0);
  double at = v_first * v_first / (2.0 * accel) + 40.0;
  s.segments.push_back(segment(at, road::RoadClass::A, v_first, v_first));
  for (int i = 0; i < runs; ++i) {
    const double v = speed(i);
    const double length = std::max(60.0, 6.0 * v);
    s.segments.push_back(segment(length, i % 2 ? road::RoadClass::B : road::RoadClass::A, v, v));
    sim::ObstacleSpec o;
    o.at_m = at + 0.5 * length;
    o.type = row.type;
    o.height_m = row.height_m;
    o.length_m = row.length_m;
    o.speed_mps = v;
    s.obstacles.push_back(o);
    at += length;
  }
  const double v_last = speed(runs - 1);
  s.segments.push_back(segment(v_last * v_last / (2.0 * brake) + 30.0, road::RoadClass::A, v_last, v_last));
  return out;
}

ImpactScenario serviceRide(const std::string& name, std::uint64_t seed, std::vector<sim::SegmentSpec> segments,
                           ImpactRideKind kind = ImpactRideKind::kService) {
  ImpactScenario out;
  out.kind = kind;
  out.scenario.name = name;
  out.scenario.seed = seed;
  out.scenario.segments = std::move(segments);
  return out;
}

}  // namespace

std::vector<ImpactScenario> impactScenarios(const ImpactSetOptions& options) {
  using road::RoadClass;
  std::vector<ImpactScenario> out;
  for (const ObstacleRow& row : kTable42) {
    out.push_back(obstacleRide(row, row.runs * std::max(1, options.runs_factor), options.seed));
  }
  const std::uint64_t seed = options.seed + 100;
  // Service loads (section 4.5.3: the test tracks' rides): classes A–C at 30–90 km/h, each
  // ridden for `seconds` at its speed with a curve each way, about as many windows in all
  // as the thesis' 2459.
  struct Service {
    RoadClass road_class;
    double kmh, seconds;
  };
  constexpr Service kService[] = {{RoadClass::A, 90, 300}, {RoadClass::A, 50, 200}, {RoadClass::B, 90, 200},
                                  {RoadClass::B, 70, 300}, {RoadClass::B, 40, 200}, {RoadClass::C, 70, 250},
                                  {RoadClass::C, 50, 250}, {RoadClass::C, 30, 150}};
  std::uint64_t n = 0;
  for (const Service& sv : kService) {
    const double v = sv.kmh * kKmh;
    const double length = v * sv.seconds;
    auto road = segment(length, sv.road_class, v, v);
    // Curves at a steady roll of about 20°: R = v² / (g tan 20°).
    const double radius = std::max(30.0, v * v / (9.81 * 0.364));
    road.curves.push_back(curve(0.3 * length, radius, 60.0, sim::Turn::Left, 0.2 * radius));
    road.curves.push_back(curve(0.65 * length, radius, 60.0, sim::Turn::Right, 0.2 * radius));
    const std::string name = std::string("Service, class ") + road::letter(sv.road_class) + " at " +
                             std::to_string(static_cast<int>(sv.kmh)) + " km/h";
    out.push_back(serviceRide(name, seed + ++n, {road}));
  }
  // Dynamic manoeuvres (section 4.5.3): hard acceleration and braking, which compress and
  // extend the suspension and swing ω_ft without an impact.
  {
    std::vector<sim::SegmentSpec> s;
    for (int lap = 0; lap < 3; ++lap) {
      const RoadClass c = lap == 1 ? RoadClass::B : RoadClass::A;
      s.push_back(segment(100.0, c, 30 * kKmh, 30 * kKmh));
      s.push_back(segment(120.0, c, 30 * kKmh, 100 * kKmh));  // 3.1 m/s²
      s.push_back(segment(150.0, c, 100 * kKmh, 100 * kKmh));
      s.push_back(segment(60.0, c, 100 * kKmh, 30 * kKmh));   // −6.2 m/s²
    }
    s.push_back(segment(100.0, RoadClass::A, 30 * kKmh, 30 * kKmh));
    ImpactScenario m = serviceRide("Manoeuvres, hard acceleration and braking", seed + 20, std::move(s),
                                   ImpactRideKind::kManoeuvres);
    m.scenario.rider.accel_mps2 = 3.5;
    m.scenario.rider.brake_mps2 = 7.0;
    out.push_back(std::move(m));
  }
  {
    ImpactScenario m = serviceRide("Manoeuvres, stops with hard braking", seed + 21,
                                   {segment(900.0, RoadClass::B, 60 * kKmh, 60 * kKmh)}, ImpactRideKind::kManoeuvres);
    m.scenario.rider.accel_mps2 = 3.5;
    m.scenario.rider.brake_mps2 = 7.0;
    for (const double at : {200.0, 450.0, 700.0}) m.scenario.stops.push_back({at, 2.0, std::nullopt});
    out.push_back(std::move(m));
  }
  return out;
}

ImpactRide reduceRide(const ImpactScenario& scenario, const sim::SimulationResult& simulated) {
  ImpactRide r;
  r.name = scenario.scenario.name;
  r.kind = scenario.kind;
  r.table_row = scenario.table_row;
  r.sample_rate_hz = scenario.scenario.sample_rate_hz;
  const Channel* omega = simulated.ride.find("omega_ft");
  const Channel* s = simulated.ride.find("s_ft");
  const Channel* v = simulated.ride.find("v");
  if (!omega || !s || !v) throw std::runtime_error("the simulated ride lacks omega_ft, s_ft or v");
  const auto t = omega->time_s();
  r.t_s.assign(t.begin(), t.end());
  r.omega_ft_radps.assign(omega->values().begin(), omega->values().end());
  r.s_ft_m.assign(s->values().begin(), s->values().end());
  r.v_mps.assign(v->values().begin(), v->values().end());
  r.events = simulated.events;
  for (const sim::TruthEvent& e : r.events) {
    const auto k = static_cast<std::size_t>(std::lower_bound(r.t_s.begin(), r.t_s.end(), e.t_peak_s) - r.t_s.begin());
    r.crossing_speed_mps.push_back(r.v_mps.empty() ? 0.0 : r.v_mps[std::min(k, r.v_mps.size() - 1)]);
  }
  return r;
}

std::vector<impact::LabelledWindow> truthWindows(const ImpactRide& ride, const impact::ImpactTuning& tuning) {
  std::vector<impact::LabelledTime> marks;
  impact::TrainingWindowOptions options;
  for (const sim::TruthEvent& e : ride.events) {
    const auto label = impact::parseImpactClass(e.label == "none" ? "service" : e.label);
    if (!label) throw std::runtime_error("truth event labelled '" + e.label + "'");
    marks.push_back({e.t_peak_s, *label});
    options.exclude.emplace_back(e.t_start_s - kImpactEventMargin_s, e.t_end_s + kImpactEventMargin_s);
  }
  return impact::trainingWindows(ride.rideSignals(), marks, options, tuning);
}

ImpactSet simulateImpactSet(const std::vector<ImpactScenario>& scenarios, const VehicleParameters& vehicle,
                            const impact::ImpactTuning& tuning, unsigned threads,
                            const std::function<bool(double)>& progress) {
  struct Outcome {
    ImpactRide ride;
    std::vector<impact::LabelledWindow> windows;
  };
  std::vector<Outcome> outcomes(scenarios.size());
  detail::runRidesInParallel(scenarios.size(), threads, progress,
                             [&](std::size_t i, const std::function<bool()>& keep_going) {
    Outcome& o = outcomes[i];
    const sim::SimulationResult r =
        sim::simulate(scenarios[i].scenario, vehicle, [&keep_going](double) { return keep_going(); });
    o.ride = reduceRide(scenarios[i], r);
    o.windows = truthWindows(o.ride, tuning);
  });

  ImpactSet set;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    Outcome& o = outcomes[i];
    for (const impact::LabelledWindow& w : o.windows) {
      ImpactObservation obs;
      obs.ride = i;
      obs.table_row = o.ride.table_row;
      obs.event = w.source;
      if (w.source != impact::kServiceWindow) obs.speed_mps = o.ride.crossing_speed_mps[w.source];
      set.observations.push_back(obs);
      set.windows.push_back(w);
    }
    set.simulated_s += o.ride.duration_s();
    set.rides.push_back(std::move(o.ride));
  }
  return set;
}

bool ImpactValidation::passed() const {
  const double severe = tree.confusion.tpr(ImpactClass::Severe);
  return tree.confusion.accuracy() >= kImpactAccuracy && std::isfinite(severe) && severe >= 1.0;
}

ImpactValidation validateImpacts(const ImpactSet& set, const impact::ImpactTuning& tuning,
                                 const std::function<bool(double)>& progress) {
  ImpactValidation out;
  out.rides = static_cast<int>(set.rides.size());
  out.simulated_s = set.simulated_s;
  for (const ObstacleRow& row : kTable42) {
    ObstacleOutcome o;
    o.row = row;
    o.v_min_mps = INFINITY;
    o.v_max_mps = -INFINITY;
    for (const ImpactRide& r : set.rides) {
      if (r.table_row != row.number) continue;
      for (std::size_t e = 0; e < r.events.size(); ++e) {
        ++o.crossings;
        o.v_min_mps = std::min(o.v_min_mps, r.crossing_speed_mps[e]);
        o.v_max_mps = std::max(o.v_max_mps, r.crossing_speed_mps[e]);
        const auto c = impact::parseImpactClass(r.events[e].label == "none" ? "service" : r.events[e].label);
        if (c) ++o.labels[static_cast<std::size_t>(*c)];
      }
    }
    out.obstacles.push_back(o);
  }
  const impact::StandardisedSet s = set.standardised();
  out.standardisation = s.standardisation;
  out.counts = s.set.classCounts();

  const std::size_t kinds = impact::kAllClassifierKinds.size();
  for (std::size_t i = 0; i < kinds; ++i) {
    const impact::ClassifierKind kind = impact::kAllClassifierKinds[i];
    ClassifierAccuracy a;
    a.kind = kind;
    a.thesis_accuracy = kTable44Accuracy_pct[i] / 100.0;
    auto part = [&progress, i, kinds](double f) {
      return !progress || progress((static_cast<double>(i) + f) / static_cast<double>(kinds));
    };
    try {
      impact::CrossValidationResult cv =
          impact::crossValidate(kind, {}, s.set, kImpactFolds, kImpactFoldSeed, part);
      a.available = true;
      a.accuracy = cv.confusion.accuracy();
      a.predict_ns = cv.predict_ns_per_observation;
      if (kind == impact::ClassifierKind::DecisionTree) out.tree = std::move(cv);
    } catch (const std::invalid_argument& e) {
      a.note = e.what();
    }
    out.classifiers.push_back(a);
  }
  out.model = impact::trainModel(set.windows, impact::ClassifierKind::DecisionTree, {}, tuning);
  return out;
}

std::vector<TreeNode> treeNodes(const impact::ClassifierParameters& tree, const impact::Standardisation& s) {
  if (tree.kind != impact::ClassifierKind::DecisionTree) throw std::invalid_argument("not a decision tree");
  auto array = [&tree](const char* key) -> const std::vector<double>& {
    const auto it = tree.values.find(key);
    if (it == tree.values.end()) throw std::invalid_argument(std::string("tree parameters: '") + key + "' is missing");
    return it->second;
  };
  const auto& feature = array("feature");
  const auto& threshold = array("threshold");
  const auto& left = array("left");
  const auto& right = array("right");
  const auto& score = array("score");
  const std::size_t n = feature.size();
  if (threshold.size() != n || left.size() != n || right.size() != n || score.size() != n * impact::kImpactClassCount) {
    throw std::invalid_argument("tree parameters: arrays of different lengths");
  }
  std::vector<TreeNode> nodes(n);
  for (std::size_t i = 0; i < n; ++i) {
    TreeNode& t = nodes[i];
    t.feature = static_cast<int>(feature[i]);
    t.leaf = t.feature < 0;
    t.threshold = threshold[i];
    t.left = static_cast<int>(left[i]);
    t.right = static_cast<int>(right[i]);
    if (!t.leaf) {
      if (t.feature > 1 || t.left < 0 || t.right < 0 || static_cast<std::size_t>(t.left) >= n ||
          static_cast<std::size_t>(t.right) >= n) {
        throw std::invalid_argument("tree parameters: node " + std::to_string(i) + " is malformed");
      }
      const auto f = static_cast<std::size_t>(t.feature);
      t.threshold_raw = s.mean[f] + t.threshold * s.stddev[f];
    }
    std::size_t best = 0;
    for (std::size_t c = 1; c < impact::kImpactClassCount; ++c) {
      if (score[i * impact::kImpactClassCount + c] > score[i * impact::kImpactClassCount + best]) best = c;
    }
    t.label = static_cast<ImpactClass>(best);
  }
  // Depths: children come after their parents.
  for (std::size_t i = 0; i < n; ++i) {
    if (nodes[i].leaf) continue;
    nodes[static_cast<std::size_t>(nodes[i].left)].depth = nodes[i].depth + 1;
    nodes[static_cast<std::size_t>(nodes[i].right)].depth = nodes[i].depth + 1;
  }
  return nodes;
}

DetectionMatch matchDetections(const std::vector<impact::ImpactEvent>& detected,
                               const std::vector<sim::TruthEvent>& truth, double tolerance_s) {
  DetectionMatch m;
  std::vector<bool> used(detected.size(), false);
  auto near = [tolerance_s](const impact::ImpactEvent& d, const sim::TruthEvent& t) {
    return d.t_s >= t.t_start_s - tolerance_s && d.t_s <= t.t_end_s + tolerance_s;
  };
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const sim::TruthEvent& t = truth[i];
    if (t.label == "none") continue;
    ++m.special;
    bool found = false;
    for (std::size_t j = 0; j < detected.size(); ++j) {
      if (!near(detected[j], t)) continue;
      if (!found) m.hits.push_back({i, j, impact::label(detected[j].label) == t.label});
      found = true;
      used[j] = true;  // further events on the same crossing are not false alarms either
    }
    if (!found) m.misses.push_back(i);
  }
  for (std::size_t j = 0; j < detected.size(); ++j) {
    if (used[j]) continue;
    m.false_alarms.push_back(j);
    for (const sim::TruthEvent& t : truth) {
      if (t.label == "none" && near(detected[j], t)) {
        ++m.on_none;
        break;
      }
    }
  }
  return m;
}

}  // namespace ridescope::validation
