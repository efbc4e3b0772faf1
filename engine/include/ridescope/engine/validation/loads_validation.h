#pragma once
// The validations of the customer load estimation (thesis section 2.4) on simulated rides:
// the proving ground of Figure 2.9, the mountain ride of Figure 2.10, the mass ride of
// Figure 2.11 and the pseudo-damage ratios of Table 2.2. Each check runs the product's own
// path, analyzeRide() with the vehicle and its tuning, over the simulated onboard channels,
// and compares what it estimated with the simulator's truth channels (true_slope,
// true_mass, true_F*), which no estimator reads. `ridescope validate loads` and the
// validation tests run the same functions on the same shipped scenarios.
//
// The acceptance of each table (issue: customer loads):
//   * slope: the mean estimate on each plateau within kPlateauTolerance_pp of its grade;
//   * elevation: the integrated gain within kElevationTolerance of the true gain;
//   * mass: within ±kMassBand of the truth after at most kSoloWithin_s of riding, and again
//     at most kTwoUpWithin_s after the passenger got on;
//   * pseudo-damage ratios d_truth / d_estimated within [kRatioLower, kRatioUpper]; the
//     thesis reached ±kRatioGoal against transducers, reported as the goal.

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/loads/loads_chain.h"
#include "ridescope/engine/ride.h"
#include "ridescope/engine/sim/scenario.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/vehicle.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ridescope::validation {

inline constexpr double kPlateauTolerance_pp = 1.0;
inline constexpr double kPlateauMargin_m = 20.0;  // left out at either end of a plateau
inline constexpr double kElevationTolerance = 0.05;
inline constexpr double kMassBand = 0.05;
inline constexpr double kSoloWithin_s = 8.0 * 60.0;
inline constexpr double kTwoUpWithin_s = 5.0 * 60.0;
inline constexpr double kRatioLower = 0.90;
inline constexpr double kRatioUpper = 1.10;
inline constexpr double kRatioGoal = 0.05;

// Figure 2.9: one plateau of constant grade.
struct PlateauRow {
  std::string ride;
  double speed_kmh = 0.0;        // mean speed on the plateau
  double grade_pct = 0.0;        // the truth
  double estimate_pct = 0.0;     // mean of the estimate
  double error_pp = 0.0;         // estimate − truth, percentage points
  double worst_pp = 0.0;         // largest |error| of one sample
  double length_m = 0.0;         // of the plateau (the part compared is 2·margin shorter)
  bool pass = false;
};

// Figure 2.10: elevation gain from the start to the top and the descent back.
struct ElevationRow {
  std::string ride;
  double distance_km = 0.0;
  double gain_true_m = 0.0;
  double gain_estimated_m = 0.0;  // ∫ sin α̂ ds, the estimated slope integrated
  double gain_gps_m = 0.0;        // highest GPS altitude above the first (NaN without `alt`)
  double gain_error_pct = 0.0;
  double descent_true_m = 0.0;
  double descent_estimated_m = 0.0;
  double descent_error_pct = 0.0;
  bool pass = false;
};

// Figure 2.11: the mass over time.
struct MassCheckpoint {
  double t_min = 0.0;
  double true_kg = 0.0;
  double estimate_kg = 0.0;
  double error_pct = 0.0;
};

struct MassRow {
  std::string ride;
  double duration_min = 0.0;
  double start_kg = 0.0;              // the estimator's start value m_0
  double passenger_at_min = 0.0;      // when the true mass changed
  double resumed_at_min = 0.0;        // when the motorcycle moved again
  double solo_true_kg = 0.0, two_up_true_kg = 0.0;
  double solo_estimate_kg = 0.0;      // just before the stop
  // Time from which on the estimate stays within ±kMassBand up to the stop (solo, from the
  // start) or the end (two-up, from riding on); negative: never.
  double solo_in_band_min = -1.0;
  double two_up_in_band_after_min = -1.0;
  double final_estimate_kg = 0.0;
  double final_error_pct = 0.0;
  double valid_event_time_s = 0.0;
  std::vector<MassCheckpoint> checkpoints;
  bool solo_pass = false, two_up_pass = false;
  bool pass() const { return solo_pass && two_up_pass; }
};

// Table 2.2: pseudo-damage of one force component, truth against estimate.
struct DamageRow {
  std::string ride;
  std::string component;   // FYZ_ft, FYZ_rr, FX_ft, FX_rr
  double d_truth = 0.0;
  double d_estimate = 0.0;
  double ratio = 0.0;      // d_truth / d_estimate
  bool pass = false;       // in [kRatioLower, kRatioUpper]
  bool goal = false;       // within ±kRatioGoal
};

// Each analyses `ride` (a simulated ride with its truth channels) with `vehicle` and
// `tuning`, as `ridescope analyze` does. Throws std::runtime_error naming a missing truth
// channel, MissingChannels for a missing onboard one.

// Plateaus: the runs of constant, non-zero true grade longer than 2·kPlateauMargin_m + 30 m.
std::vector<PlateauRow> validatePlateaus(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                                         const loads::LoadsConfig& tuning);
ElevationRow validateElevation(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                               const loads::LoadsConfig& tuning);
// The passenger: the first change of true_mass by more than 10 kg.
MassRow validateMass(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                     const loads::LoadsConfig& tuning);
// The truth counted with the same rainflow counter as the chain (bins, ranges, hysteresis
// of one bin, residue) and eq. 2.56 with the same β.
std::vector<DamageRow> validateDamage(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                                      const loads::LoadsConfig& tuning);

// What a validation ride is for.
enum class LoadsCheck { kPlateaus, kElevation, kMass, kDamage };

struct LoadsScenario {
  LoadsCheck check = LoadsCheck::kPlateaus;
  sim::Scenario scenario;
};

struct LoadsValidation {
  std::vector<PlateauRow> plateaus;
  std::vector<ElevationRow> elevation;
  std::vector<MassRow> mass;
  std::vector<DamageRow> damage;
  double simulated_s = 0.0;  // riding time of all rides
  bool passed() const;       // every acceptance met
};

// What happens to a simulated ride before it is analysed: the GPS channels lat, lon, alt
// of its fixes are added there (importers' addGpsChannels, which needs a geodesy library),
// so that the analysis sees the ride as `ridescope simulate` writes it.
using RidePreparation = std::function<void(sim::SimulationResult&, const sim::Scenario&)>;

// Simulates every scenario with `vehicle`, prepares the ride and runs its check, on up to
// `threads` threads at once (0: the hardware's). `progress` gets the fraction of rides
// done and may return false to stop (sim::SimulationCanceled is thrown then).
LoadsValidation validateLoads(const std::vector<LoadsScenario>& scenarios, const VehicleParameters& vehicle,
                              const loads::LoadsConfig& tuning, const RidePreparation& prepare = {},
                              unsigned threads = 0, const std::function<bool(double)>& progress = {});

}  // namespace ridescope::validation
