#pragma once
// The customer load estimation of Figure 2.8 as one online chain: one 100 Hz sample of the
// onboard signals in, and out the road slope (section 2.3.1), the mass (2.3.3) and — once
// the preprocessor's buffer has filled — the wheel forces (2.3.4) of the sample
// delay_samples() earlier, counted by rainflow (2.3.5) as they come. An ECU would run it as
// it stands; the batch analysis (analysis.cpp) runs the same object over a recorded ride.

#include "ridescope/engine/loads/damage.h"
#include "ridescope/engine/loads/driveline.h"
#include "ridescope/engine/loads/mass_estimator.h"
#include "ridescope/engine/loads/preprocessor.h"
#include "ridescope/engine/loads/rainflow.h"
#include "ridescope/engine/loads/slope_estimator.h"
#include "ridescope/engine/loads/wheel_forces.h"
#include "ridescope/engine/road/curve_estimator.h"
#include "ridescope/engine/road/hilliness.h"
#include "ridescope/engine/road/roughness_estimator.h"
#include "ridescope/engine/vehicle.h"

#include <array>
#include <limits>
#include <optional>
#include <string_view>

namespace ridescope::loads {

// The rainflow-counted force components of profile.md (loads.rainflow, pseudo_damage).
enum LoadComponent : std::size_t { kFxFt, kFxRr, kFyzFt, kFyzRr, kLoadComponents };
inline constexpr std::array<std::string_view, kLoadComponents> kLoadComponentNames{"FX_ft", "FX_rr", "FYZ_ft",
                                                                                  "FYZ_rr"};

struct LoadsConfig {
  SlopeEstimatorTuning slope;
  MassEstimatorTuning mass;
  DrivelineTuning driveline;
  PreprocessorSettings preprocessing;
  WheelForceSettings forces;
  // Rainflow bins, fixed in advance so that the matrices of many rides add up (fleet.md):
  // n = 100 (Figure 2.15) over ranges that hold a motorcycle's wheel forces.
  std::size_t bins = kDefaultBins;
  double fx_lower_N = -12000.0, fx_upper_N = 12000.0;
  double fyz_lower_N = 0.0, fyz_upper_N = 24000.0;
  double damage_exponent = kDefaultDamageExponent;
  ResidueMethod residue = kDefaultResidueMethod;
  // The road estimators of chapter 3 that the analysis runs beside the chain (analysis.cpp;
  // the chain itself does not read them): one configuration, read from the vehicle file's
  // `tuning` (tuning_file.h), for everything the analysis estimates.
  road::CurveEstimatorTuning curves;
  road::HillinessTuning hilliness;
  road::RoughnessTuning roughness;
};

// One sample of the onboard signals (channels.md), SI units.
struct LoadsInput {
  double dt_s = 0.01;
  OnboardSample onboard;  // its slope_rad and mass_kg are filled by the chain
  double yaw_rate_radps = 0.0;
  double engine_speed_rpm = -1.0;  // negative: not logged
  // GPS altitude (channels.md `alt`), NaN between fixes or not logged: with it the slope
  // estimator learns the IMU's a_x offset (SlopeEstimator, header comment).
  double altitude_m = std::numeric_limits<double>::quiet_NaN();
};

struct LoadsOutput {
  SlopeEstimate slope;
  double mass_kg = 0.0;
  double mass_variance_kg2 = 0.0;
  bool mass_active = false;
  std::optional<WheelForces> forces;  // of input sample forces->index
};

class LoadsChain {
 public:
  LoadsChain(const VehicleParameters& vehicle, double sample_rate_hz, const LoadsConfig& config = {});

  LoadsOutput push(const LoadsInput& in);
  // The wheel forces of the last delay_samples() inputs: the chain is fed the last input
  // again until they are out (held at the end, as estimateWheelForces does). Then the
  // rainflow residues are closed.
  std::vector<WheelForces> finish();

  int delay_samples() const { return forces_.total_delay_samples(); }
  const SlopeEstimator& slope() const { return slope_; }
  const MassEstimator& mass() const { return mass_; }
  const RainflowCounter& counter(LoadComponent c) const { return counters_[c]; }
  // The from-to matrix of component c: closed loops plus the residue by config.residue.
  FromToMatrix matrix(LoadComponent c) const;
  double pseudoDamage(LoadComponent c) const;
  const LoadsConfig& config() const { return config_; }

 private:
  void count(const WheelForces& f);

  LoadsConfig config_;
  SlopeEstimator slope_;
  Driveline driveline_;
  MassEstimator mass_;
  WheelForceEstimator forces_;
  std::array<RainflowCounter, kLoadComponents> counters_;
  LoadsInput last_{};
  bool any_ = false;
};

}  // namespace ridescope::loads
