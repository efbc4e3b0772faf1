#include "ridescope/engine/validation/road_validation.h"

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/model/linear_ride.h"
#include "ridescope/engine/road/hilliness.h"
#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/roughness_estimator.h"
#include "ridescope/engine/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ridescope::validation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double percent(double value, double truth) { return 100.0 * (value - truth) / truth; }

}  // namespace

RoadTrackRun rideLinearRoadTrack(const VehicleParameters& vehicle, std::uint64_t seed) {
  constexpr double kRate = 100.0, kDx = 0.02;
  std::vector<double> speed, z;
  std::vector<road::RoadClass> class_of_sample;
  double x0 = 0.0;
  for (const road::RoadClass c : road::kAllRoadClasses) {
    const double v_max = road::info(c).v_max_m_per_s;
    const auto n = static_cast<std::size_t>(kTrackSecondsPerClass * kRate);
    for (std::size_t k = 0; k < n; ++k) {
      speed.push_back(kTrackStartSpeed_mps +
                      (v_max - kTrackStartSpeed_mps) * static_cast<double>(k) / static_cast<double>(n));
      class_of_sample.push_back(c);
    }
    // Constant acceleration: the class' length is the mean speed times its time.
    const double length = (kTrackStartSpeed_mps + v_max) / 2.0 * kTrackSecondsPerClass;
    const road::ProfileGenerator profile(c, seed + road::index(c), road::classifiedBandsOptions());
    std::vector<double> piece(static_cast<std::size_t>(length / kDx));
    profile.sample(x0, kDx, piece);
    z.insert(z.end(), piece.begin(), piece.end());
    x0 += static_cast<double>(piece.size()) * kDx;
  }
  z.resize(z.size() + 1000, z.back());
  // The model starts at rest in its equilibrium on z = 0: the road is shifted to start
  // there, so the first window holds no step response (a constant leaves the PSD alone).
  const double z0 = z.front();
  for (double& e : z) e -= z0;
  const model::LinearInPlaneModel model(vehicle, vehicle.sprung_mass_kg);
  const model::LinearRide ride = model::rideLinearModel(model, speed, z, kDx);

  road::RoughnessEstimator estimator(vehicle, kRate);
  RoadTrackRun run;
  for (std::size_t k = 0; k < ride.t_s.size(); ++k) {
    if (auto w = estimator.step({1.0 / kRate, ride.v_mps[k], ride.s_ft_m[k], ride.s_rr_m[k], 0.0})) {
      run.predicted.push_back(w->road_class);
      run.actual.push_back(class_of_sample[w->first_sample]);
    }
  }
  return run;
}

ClassConfusion confusionOf(const RoadTrackRun& run) {
  ClassConfusion m;
  for (std::size_t i = 0; i < run.predicted.size() && i < run.actual.size(); ++i) {
    const std::size_t a = road::index(run.actual[i]);
    const std::size_t p = run.predicted[i] ? road::index(*run.predicted[i]) : road::kRoadClassCount;
    ++m.counts[a][p];
    ++m.windows;
    if (p == a) ++m.correct;
    if (p == road::kRoadClassCount || std::abs(static_cast<int>(p) - static_cast<int>(a)) > 1) ++m.far_off;
  }
  return m;
}

CurveRun rideCurves(const sim::Scenario& scenario, const VehicleParameters& vehicle) {
  const sim::SimulationResult r = sim::simulate(scenario, vehicle);
  const Channel* v = r.ride.find("v");
  const Channel* roll = r.ride.find("roll");
  const Channel* id = r.ride.find("true_curve_id");
  if (!v || !roll || !id) throw std::runtime_error("the simulated ride lacks v, roll or true_curve_id");
  const auto t = v->time_s();
  const auto rv = roll->values();
  const auto iv = id->values();
  return CurveRun{sim::Route::build(scenario),
                  road::estimateCurves({t.begin(), t.end()}, {v->values().begin(), v->values().end()},
                                       {rv.begin(), rv.end()}),
                  {iv.begin(), iv.end()}};
}

int trueCurveOf(const road::CurveEvent& e, const std::vector<double>& true_id) {
  std::vector<int> votes;
  for (std::size_t k = e.first_sample; k <= e.last_sample && k < true_id.size(); ++k) {
    if (!std::isfinite(true_id[k]) || true_id[k] < 1.0) continue;
    const auto id = static_cast<std::size_t>(true_id[k]);
    if (id >= votes.size()) votes.resize(id + 1, 0);
    ++votes[id];
  }
  if (votes.empty()) return 0;
  const auto best = std::max_element(votes.begin(), votes.end());
  return *best > 0 ? static_cast<int>(best - votes.begin()) : 0;
}

bool CurveValidation::passed() const {
  return spurious == 0 && !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const CurveRow& r) { return r.pass; });
}

CurveValidation validateCurves(const std::string& name, const CurveRun& run) {
  CurveValidation out;
  out.ride = name;
  const std::vector<sim::CurveTruth>& truth = run.route.curves();
  for (const sim::CurveTruth& c : truth) {
    CurveRow row;
    row.id = c.id;
    row.radius_m = c.radius_m;
    row.radius_mean_m = (c.end_s_m - c.start_s_m) / c.angle_rad;
    row.angle_deg = c.angle_rad / kDeg;
    row.radius_estimated_m = row.angle_estimated_deg = row.curviness_estimated_rad = std::nan("");
    row.radius_error_pct = row.angle_error_pct = std::nan("");
    out.rows.push_back(row);
  }
  for (const road::CurveEvent& e : run.estimated.curves) {
    const int id = trueCurveOf(e, run.true_curve_id);
    const auto it = std::find_if(out.rows.begin(), out.rows.end(), [id](const CurveRow& r) { return r.id == id; });
    if (id <= 0 || it == out.rows.end()) {
      ++out.spurious;
      continue;
    }
    if (it->found++ > 0) continue;
    it->radius_estimated_m = e.mean_radius_m;
    it->angle_estimated_deg = e.mean_angle_rad / kDeg;
    it->curviness_estimated_rad = e.curviness_rad;
    it->radius_error_pct = percent(it->radius_estimated_m, it->radius_mean_m);
    it->angle_error_pct = percent(it->angle_estimated_deg, it->angle_deg);
  }
  for (CurveRow& r : out.rows) {
    r.pass = r.found == 1 && std::abs(r.radius_error_pct) <= 100.0 * kCurveTolerance &&
             std::abs(r.angle_error_pct) <= 100.0 * kCurveTolerance;
  }
  return out;
}

HillinessRow validateHilliness(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                               const loads::LoadsConfig& tuning) {
  AnalysisOptions options;
  options.vehicle = vehicle;
  options.loads = tuning;
  const AnalysisResult r = analyzeRide(ride, options);
  if (!r.hilliness) {
    throw std::runtime_error("the analysis gave no hilliness" +
                             (r.notes.empty() ? std::string() : ": " + r.notes.front()));
  }
  const std::vector<double>* truth = r.series.column("true_slope");
  if (!truth) throw std::runtime_error("the ride has no truth channel 'true_slope'");
  const std::vector<double>& s = r.distance_m;
  // The truth: eq. 3.9 over the same distance steps with the true slope.
  road::HillinessCounter exact;
  for (std::size_t k = 1; k < s.size(); ++k) exact.step(s[k] - s[k - 1], (*truth)[k]);
  exact.finish();
  HillinessRow row;
  row.ride = name;
  row.distance_km = s.empty() ? 0.0 : s.back() / 1000.0;
  row.hp_true_m = exact.hp_m();
  row.hn_true_m = exact.hn_m();
  row.hp_estimated_m = r.hilliness->hp_m;
  row.hn_estimated_m = r.hilliness->hn_m;
  row.hp_error_pct = percent(row.hp_estimated_m, row.hp_true_m);
  row.hn_error_pct = percent(row.hn_estimated_m, row.hn_true_m);
  row.pass = std::abs(row.hp_error_pct) <= 100.0 * kHillinessTolerance &&
             std::abs(row.hn_error_pct) <= 100.0 * kHillinessTolerance;
  return row;
}

}  // namespace ridescope::validation
