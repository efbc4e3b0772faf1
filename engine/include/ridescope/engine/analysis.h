#pragma once
// The analysis of one ride: what the GUI's worker thread and `ridescope analyze` both run.
// It carries the ride onto the analysis time base and summarises it; the estimators of the
// later chapters add their results here, each computed sample by sample.

#include "ridescope/engine/loads/loads_chain.h"
#include "ridescope/engine/resample.h"
#include "ridescope/engine/ride.h"
#include "ridescope/engine/vehicle.h"

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

struct AnalysisOptions {
  ResampleOptions resample;
  // The vehicle the estimators of chapter 2 need; without one only the ride is summarised.
  std::optional<VehicleParameters> vehicle;
  loads::LoadsConfig loads;
  // Also fill AnalysisResult::details (the views' estimator internals and force parts).
  bool details = false;
};

// The onboard channels the customer load estimation reads (Table 2.1, channels.md).
inline constexpr std::array<std::string_view, 14> kLoadsChannels{
    "v", "ax", "az", "roll", "roll_rate", "yaw_rate", "s_ft", "s_rr", "p_ft", "p_rr", "Te", "gear",
    "omega_ft", "omega_rr"};

// The `mass` section of the usage profile (section 2.3.3).
struct MassSummary {
  double estimate_kg = 0.0;
  bool converged = false;
  double valid_event_time_s = 0.0;
};

// The `loads` section: pseudo-damage (eq. 2.56) and from-to matrices of the wheel forces.
struct LoadsSummary {
  double damage_exponent = 0.0;
  std::vector<std::string> components;     // loads::kLoadComponentNames
  std::vector<double> pseudo_damage;       // per component
  std::vector<loads::FromToMatrix> matrices;
};

// An estimated series on the analysis time base (profile.md's series.csv columns).
struct EstimatedSeries {
  std::string name;
  std::string unit;
  std::vector<double> values;
};

// The `ride` section of the usage profile (profile.md).
struct RideSummary {
  double duration_s = 0.0;
  double distance_m = 0.0;
  std::size_t samples = 0;
  double sample_rate_hz = 0.0;
};

struct AnalysisResult {
  SampledRide series;             // the input channels on the analysis time base
  std::vector<double> distance_m; // distance travelled at each analysis sample
  RideSummary summary;
  // Chapter 2, when a vehicle was given and the ride has kLoadsChannels.
  std::optional<MassSummary> mass;
  std::optional<LoadsSummary> loads;
  std::vector<EstimatedSeries> estimates;  // slope_est, mass_est, FX_ft … FYZ_rr
  const EstimatedSeries* estimate(std::string_view name) const;
  // With AnalysisOptions::details, on the same time base: slope_est_sigma (rad, √ of the
  // slope KF's variance), mass_est_sigma (kg), mass_active (1 while the mass EKF updates,
  // 0 while paused), mass_converged (1 while the EKF reports convergence), and every part
  // of the wheel forces (wheel_forces.h) as <component>_<part>, e.g. FZ_ft_normal; each
  // component's parts add up to it. series.csv does not carry them.
  std::vector<EstimatedSeries> details;
  // What the analysis could not do, for the user (e.g. the channels a method lacks).
  std::vector<std::string> notes;
};

// A ride lacking a channel the analysis needs; names every missing channel.
class MissingChannels : public std::runtime_error {
 public:
  explicit MissingChannels(std::vector<std::string> names);
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

class AnalysisCanceled : public std::runtime_error {
 public:
  AnalysisCanceled() : std::runtime_error("analysis canceled") {}
};

// Called with the fraction done (0…1); returning false cancels (AnalysisCanceled).
using AnalysisProgress = std::function<bool(double fraction)>;

// Throws MissingChannels when the ride has no `t`/`v` data to analyse.
AnalysisResult analyzeRide(const Ride& ride, const AnalysisOptions& options = {},
                           const AnalysisProgress& progress = {});

}  // namespace ridescope
