#pragma once
// The analysis of one ride: what the GUI's worker thread and `ridescope analyze` both run.
// It carries the ride onto the analysis time base and summarises it; the estimators of the
// later chapters add their results here, each computed sample by sample.

#include "ridescope/engine/resample.h"
#include "ridescope/engine/ride.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope {

struct AnalysisOptions {
  ResampleOptions resample;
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
