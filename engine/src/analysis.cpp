#include "ridescope/engine/analysis.h"

#include <array>
#include <string_view>

namespace ridescope {
namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}
}  // namespace

MissingChannels::MissingChannels(std::vector<std::string> names)
    : std::runtime_error("missing channel(s) " + joined(names)), names_(std::move(names)) {}

AnalysisResult analyzeRide(const Ride& ride, const AnalysisOptions& options, const AnalysisProgress& progress) {
  constexpr std::array<std::string_view, 1> kNeeded{"v"};
  if (auto missing = ride.missing(kNeeded); !missing.empty()) throw MissingChannels(std::move(missing));
  if (progress && !progress(0.0)) throw AnalysisCanceled();

  AnalysisResult result;
  result.series = resampleRide(ride, options.resample);
  if (progress && !progress(0.5)) throw AnalysisCanceled();
  result.distance_m = distanceTravelled_m(result.series.t_s, *result.series.column("v"));

  RideSummary& s = result.summary;
  s.samples = result.series.size();
  s.sample_rate_hz = result.series.rate_hz;
  s.duration_s = s.samples > 1 ? result.series.t_s.back() - result.series.t_s.front() : 0.0;
  s.distance_m = result.distance_m.empty() ? 0.0 : result.distance_m.back();
  if (progress && !progress(1.0)) throw AnalysisCanceled();
  return result;
}

}  // namespace ridescope
