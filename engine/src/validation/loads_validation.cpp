#include "ridescope/engine/validation/loads_validation.h"

#include "parallel_rides.h"

#include "ridescope/engine/loads/damage.h"
#include "ridescope/engine/loads/rainflow.h"
#include "ridescope/engine/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ridescope::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

AnalysisResult analyse(const Ride& ride, const VehicleParameters& vehicle, const loads::LoadsConfig& tuning) {
  AnalysisOptions options;
  options.vehicle = vehicle;
  options.loads = tuning;
  AnalysisResult result = analyzeRide(ride, options);
  if (!result.loads) {
    throw std::runtime_error("the load estimation did not run" +
                             (result.notes.empty() ? std::string() : ": " + result.notes.front()));
  }
  return result;
}

const std::vector<double>& column(const AnalysisResult& r, const char* name) {
  const std::vector<double>* c = r.series.column(name);
  if (!c) throw std::runtime_error(std::string("the ride has no truth channel '") + name + "'");
  return *c;
}

const std::vector<double>& estimate(const AnalysisResult& r, const char* name) {
  const EstimatedSeries* e = r.estimate(name);
  if (!e) throw std::runtime_error(std::string("the analysis gave no estimate '") + name + "'");
  return e->values;
}

double percent(double value, double truth) { return 100.0 * (value - truth) / truth; }

// The first time from which on the estimate stays within ±kMassBand of the truth up to
// `until_s`; negative when it never does.
double timeIntoBand(const std::vector<double>& t, const std::vector<double>& est, const std::vector<double>& truth,
                    double from_s, double until_s) {
  double entered = -1.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from_s || t[k] > until_s) continue;
    const bool in = std::isfinite(est[k]) && std::abs(est[k] - truth[k]) <= kMassBand * truth[k];
    if (!in) {
      entered = -1.0;
    } else if (entered < 0.0) {
      entered = t[k];
    }
  }
  return entered;
}

// d of eq. 2.56 for a series counted as the chain counts (LoadsChain: hysteresis one bin).
double pseudoDamageLikeTheChain(const std::vector<double>& x, double lower, double upper,
                                const loads::LoadsConfig& c) {
  loads::RainflowConfig config;
  config.bins = c.bins;
  config.lower = lower;
  config.upper = upper;
  config.residue = c.residue;
  return loads::pseudoDamage(loads::rainflow(x, config).matrix, c.damage_exponent);
}

}  // namespace

std::vector<PlateauRow> validatePlateaus(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                                         const loads::LoadsConfig& tuning) {
  const AnalysisResult r = analyse(ride, vehicle, tuning);
  const std::vector<double>& truth = column(r, "true_slope");
  const std::vector<double>& slope = estimate(r, "slope_est");
  const std::vector<double>& v = *r.series.column("v");
  const std::vector<double>& s = r.distance_m;
  std::vector<PlateauRow> rows;
  std::size_t k = 0;
  while (k < truth.size()) {
    std::size_t end = k;
    while (end + 1 < truth.size() && std::abs(truth[end + 1] - truth[k]) < 1e-9) ++end;
    const double length = s[end] - s[k];
    if (std::abs(truth[k]) > 1e-6 && length > 2.0 * kPlateauMargin_m + 30.0) {
      PlateauRow row;
      row.ride = name;
      row.grade_pct = 100.0 * std::tan(truth[k]);
      row.length_m = length;
      double sum = 0.0, speed = 0.0;
      int n = 0;
      for (std::size_t j = k; j <= end; ++j) {
        if (s[j] < s[k] + kPlateauMargin_m || s[j] > s[end] - kPlateauMargin_m || !std::isfinite(slope[j])) continue;
        const double pct = 100.0 * std::tan(slope[j]);
        sum += pct;
        speed += v[j];
        row.worst_pp = std::max(row.worst_pp, std::abs(pct - row.grade_pct));
        ++n;
      }
      row.estimate_pct = n ? sum / n : kNaN;
      row.speed_kmh = n ? 3.6 * speed / n : kNaN;
      row.error_pp = row.estimate_pct - row.grade_pct;
      row.pass = std::abs(row.error_pp) <= kPlateauTolerance_pp;
      rows.push_back(row);
    }
    k = end + 1;
  }
  return rows;
}

ElevationRow validateElevation(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                               const loads::LoadsConfig& tuning) {
  const AnalysisResult r = analyse(ride, vehicle, tuning);
  const std::vector<double>& truth = column(r, "true_slope");
  const std::vector<double>& slope = estimate(r, "slope_est");
  const std::vector<double>& s = r.distance_m;
  ElevationRow row;
  row.ride = name;
  row.distance_km = s.empty() ? 0.0 : s.back() / 1000.0;
  // Elevation integrated over the travelled distance, from the estimate and from the truth.
  double h_est = 0.0, h_true = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double ds = s[k] - s[k - 1];
    if (std::isfinite(slope[k])) h_est += std::sin(slope[k]) * ds;
    h_true += std::sin(truth[k]) * ds;
    row.gain_estimated_m = std::max(row.gain_estimated_m, h_est);
    row.gain_true_m = std::max(row.gain_true_m, h_true);
  }
  row.descent_estimated_m = row.gain_estimated_m - h_est;
  row.descent_true_m = row.gain_true_m - h_true;
  row.gain_error_pct = percent(row.gain_estimated_m, row.gain_true_m);
  row.descent_error_pct = percent(row.descent_estimated_m, row.descent_true_m);
  row.gain_gps_m = kNaN;
  if (const Channel* alt = ride.find("alt"); alt && alt->size() > 0) {
    const auto values = alt->values();
    double first = kNaN, top = -std::numeric_limits<double>::infinity();
    for (const double a : values) {
      if (!std::isfinite(a)) continue;
      if (!std::isfinite(first)) first = a;
      top = std::max(top, a);
    }
    if (std::isfinite(first)) row.gain_gps_m = top - first;
  }
  row.pass = std::abs(row.gain_error_pct) <= 100.0 * kElevationTolerance &&
             std::abs(row.descent_error_pct) <= 100.0 * kElevationTolerance;
  return row;
}

MassRow validateMass(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                     const loads::LoadsConfig& tuning) {
  const AnalysisResult r = analyse(ride, vehicle, tuning);
  const std::vector<double>& truth = column(r, "true_mass");
  const std::vector<double>& mass = estimate(r, "mass_est");
  const std::vector<double>& t = r.series.t_s;
  const std::vector<double>& v = *r.series.column("v");
  if (t.empty()) throw std::runtime_error("the mass ride is empty");
  MassRow row;
  row.ride = name;
  row.start_kg = vehicle.initial_mass_kg;
  row.duration_min = (t.back() - t.front()) / 60.0;
  row.valid_event_time_s = r.mass ? r.mass->valid_event_time_s : 0.0;
  std::size_t change = 0;
  while (change < truth.size() && std::abs(truth[change] - truth.front()) <= 10.0) ++change;
  const bool passenger = change < truth.size();
  std::size_t resume = change;
  while (resume < t.size() && v[resume] < 0.5) ++resume;
  resume = std::min(resume, t.size() - 1);
  const double t_change = passenger ? t[change] : t.back();
  const double t_resume = passenger ? t[resume] : t.back();
  row.passenger_at_min = passenger ? t_change / 60.0 : kNaN;
  row.resumed_at_min = passenger ? t_resume / 60.0 : kNaN;
  row.solo_true_kg = truth.front();
  row.two_up_true_kg = truth.back();
  std::size_t before = change == 0 ? 0 : change - 1;
  while (before > 0 && t[before] > t_change - 65.0) --before;  // before the stop's braking
  row.solo_estimate_kg = mass[before];

  // Solo: up to the last sample before the true mass changed (not the change itself, where
  // the truth already has the passenger and the estimate cannot).
  const double solo_until = change > 0 ? t[change - 1] : t.front();
  const double solo_in = timeIntoBand(t, mass, truth, t.front(), solo_until);
  row.solo_in_band_min = solo_in < 0.0 ? -1.0 : solo_in / 60.0;
  row.solo_pass = solo_in >= 0.0 && solo_in <= kSoloWithin_s;
  if (passenger) {
    const double two_up_in = timeIntoBand(t, mass, truth, t_resume, t.back());
    row.two_up_in_band_after_min = two_up_in < 0.0 ? -1.0 : (two_up_in - t_resume) / 60.0;
    row.two_up_pass = two_up_in >= 0.0 && two_up_in - t_resume <= kTwoUpWithin_s;
  } else {
    row.two_up_pass = true;
  }
  row.final_estimate_kg = mass.back();
  row.final_error_pct = percent(row.final_estimate_kg, truth.back());

  // Checkpoints: the solo convergence, then after riding on with the passenger.
  auto checkpoint = [&](double at_s) {
    const auto it = std::lower_bound(t.begin(), t.end(), at_s);
    if (it == t.end()) return;
    const auto k = static_cast<std::size_t>(it - t.begin());
    row.checkpoints.push_back({t[k] / 60.0, truth[k], mass[k], percent(mass[k], truth[k])});
  };
  for (const double m : {1.0, 2.0, 4.0, 6.0, 8.0, 12.0, 16.0, 20.0}) {
    if (m * 60.0 < t_change) checkpoint(m * 60.0);
  }
  if (passenger) {
    for (const double m : {1.0, 2.0, 3.0, 5.0, 8.0, 12.0}) {
      if (t_resume + m * 60.0 < t.back()) checkpoint(t_resume + m * 60.0);
    }
  }
  checkpoint(t.back());
  return row;
}

std::vector<DamageRow> validateDamage(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                                      const loads::LoadsConfig& tuning) {
  const AnalysisResult r = analyse(ride, vehicle, tuning);
  const std::vector<double>& fx_ft = column(r, "true_Fx_ft");
  const std::vector<double>& fx_rr = column(r, "true_Fx_rr");
  const std::vector<double>& fy_ft = column(r, "true_Fy_ft");
  const std::vector<double>& fy_rr = column(r, "true_Fy_rr");
  const std::vector<double>& fz_ft = column(r, "true_Fz_ft");
  const std::vector<double>& fz_rr = column(r, "true_Fz_rr");
  std::vector<double> fyz_ft(fy_ft.size()), fyz_rr(fy_rr.size());
  for (std::size_t k = 0; k < fyz_ft.size(); ++k) fyz_ft[k] = std::hypot(fy_ft[k], fz_ft[k]);
  for (std::size_t k = 0; k < fyz_rr.size(); ++k) fyz_rr[k] = std::hypot(fy_rr[k], fz_rr[k]);

  struct Truth {
    loads::LoadComponent component;
    const std::vector<double>* series;
    double lower, upper;
  };
  const Truth order[] = {{loads::kFyzFt, &fyz_ft, tuning.fyz_lower_N, tuning.fyz_upper_N},
                         {loads::kFyzRr, &fyz_rr, tuning.fyz_lower_N, tuning.fyz_upper_N},
                         {loads::kFxFt, &fx_ft, tuning.fx_lower_N, tuning.fx_upper_N},
                         {loads::kFxRr, &fx_rr, tuning.fx_lower_N, tuning.fx_upper_N}};
  std::vector<DamageRow> rows;
  for (const Truth& c : order) {
    DamageRow row;
    row.ride = name;
    row.component = std::string(loads::kLoadComponentNames[c.component]);
    row.d_truth = pseudoDamageLikeTheChain(*c.series, c.lower, c.upper, tuning);
    row.d_estimate = r.loads->pseudo_damage[c.component];
    row.ratio = loads::damageRatio(row.d_truth, row.d_estimate);
    row.pass = row.ratio >= kRatioLower && row.ratio <= kRatioUpper;
    row.goal = std::abs(row.ratio - 1.0) <= kRatioGoal;
    rows.push_back(row);
  }
  return rows;
}

bool LoadsValidation::passed() const {
  bool ok = true;
  for (const PlateauRow& r : plateaus) ok = ok && r.pass;
  for (const ElevationRow& r : elevation) ok = ok && r.pass;
  for (const MassRow& r : mass) ok = ok && r.pass();
  for (const DamageRow& r : damage) ok = ok && r.pass;
  return ok;
}

LoadsValidation validateLoads(const std::vector<LoadsScenario>& scenarios, const VehicleParameters& vehicle,
                              const loads::LoadsConfig& tuning, const RidePreparation& prepare, unsigned threads,
                              const std::function<bool(double)>& progress) {
  struct Outcome {
    std::vector<PlateauRow> plateaus;
    std::optional<ElevationRow> elevation;
    std::optional<MassRow> mass;
    std::vector<DamageRow> damage;
    double duration_s = 0.0;
  };
  std::vector<Outcome> outcomes(scenarios.size());
  detail::runRidesInParallel(scenarios.size(), threads, progress,
                             [&](std::size_t i, const std::function<bool()>& keep_going) {
    Outcome& o = outcomes[i];
    const LoadsScenario& s = scenarios[i];
    sim::SimulationResult sim = sim::simulate(s.scenario, vehicle, [&keep_going](double) { return keep_going(); });
    if (prepare) prepare(sim, s.scenario);
    const Ride& ride = sim.ride;
    if (const Channel* v = ride.find("v"); v && v->size() > 1) {
      o.duration_s = v->time_s()[v->size() - 1] - v->time_s()[0];
    }
    const std::string& name = s.scenario.name;
    switch (s.check) {
      case LoadsCheck::kPlateaus: o.plateaus = validatePlateaus(name, ride, vehicle, tuning); break;
      case LoadsCheck::kElevation: o.elevation = validateElevation(name, ride, vehicle, tuning); break;
      case LoadsCheck::kMass: o.mass = validateMass(name, ride, vehicle, tuning); break;
      case LoadsCheck::kDamage: o.damage = validateDamage(name, ride, vehicle, tuning); break;
    }
  });
  LoadsValidation result;
  for (Outcome& o : outcomes) {
    result.plateaus.insert(result.plateaus.end(), o.plateaus.begin(), o.plateaus.end());
    if (o.elevation) result.elevation.push_back(*o.elevation);
    if (o.mass) result.mass.push_back(*o.mass);
    result.damage.insert(result.damage.end(), o.damage.begin(), o.damage.end());
    result.simulated_s += o.duration_s;
  }
  return result;
}

}  // namespace ridescope::validation
