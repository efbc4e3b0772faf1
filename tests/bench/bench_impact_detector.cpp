// The online impact detection of section 4.5 on one core, on simulated rides with the
// bundled model (resources/models/impact_default.json): the feature extractor alone per
// sample, the detector (features of eq. 4.7–4.8, the tree of Figure 4.14's kind, merging)
// per sample and per classified window (issue target: ≤ 2 µs a window), and one prediction
// of the bundled tree.

#include "importers/bundled_impact_model.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/impact/impact_detector.h"
#include "ridescope/engine/validation/impact_validation.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace ridescope;

// The Table 4.2 kerb ride and the class C service ride at 70 km/h of the validation set:
// impacts and rough road, about three minutes at 100 Hz.
const std::vector<validation::ImpactRide>& rides() {
  static const std::vector<validation::ImpactRide> r = [] {
    std::vector<validation::ImpactScenario> chosen;
    for (const validation::ImpactScenario& s : validation::impactScenarios()) {
      if (s.table_row == 6 || s.scenario.name == "Service, class C at 70 km/h") chosen.push_back(s);
    }
    return validation::simulateImpactSet(chosen, loadVehicle("reference"), {}, 1).rides;
  }();
  return r;
}

std::size_t totalSamples() {
  std::size_t n = 0;
  for (const auto& r : rides()) n += r.t_s.size();
  return n;
}

void BM_FeaturesPerSample(benchmark::State& state) {
  const impact::ImpactTuning tuning = bundledImpactModel()->tuning;
  rides();  // simulated before the clock runs
  std::size_t windows = 0;
  for (auto _ : state) {
    for (const auto& r : rides()) {
      impact::ImpactFeatureExtractor x(r.sample_rate_hz, tuning);
      for (std::size_t k = 0; k < r.t_s.size(); ++k) windows += x.step(r.t_s[k], r.omega_ft_radps[k], r.s_ft_m[k]);
    }
  }
  benchmark::DoNotOptimize(windows);
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(state.iterations() * totalSamples()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FeaturesPerSample)->Unit(benchmark::kMillisecond);

void BM_DetectorPerWindowAndSample(benchmark::State& state) {
  const impact::ImpactModel& model = *bundledImpactModel();
  rides();
  std::size_t windows = 0, events = 0;
  for (auto _ : state) {
    for (const auto& r : rides()) {
      impact::ImpactDetector d(model, r.sample_rate_hz);
      for (std::size_t k = 0; k < r.t_s.size(); ++k) windows += d.step(r.t_s[k], r.omega_ft_radps[k], r.s_ft_m[k]).has_value();
      d.finish();
      events += d.events().size();
    }
  }
  benchmark::DoNotOptimize(events);
  // Everything the detector does, shared out over the windows it classified and the samples.
  state.counters["per_window"] =
      benchmark::Counter(static_cast<double>(windows), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(state.iterations() * totalSamples()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["events"] = static_cast<double>(events) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DetectorPerWindowAndSample)->Unit(benchmark::kMillisecond);

void BM_BundledTreePredict(benchmark::State& state) {
  const impact::ImpactModel& model = *bundledImpactModel();
  std::vector<impact::Features> x;
  for (const auto& r : rides()) {
    for (const impact::FeatureWindow& w : impact::featureWindows(r.rideSignals(), model.tuning)) {
      x.push_back(model.standardisation.apply(w.raw));
    }
  }
  for (auto _ : state) {
    for (const impact::Features& f : x) benchmark::DoNotOptimize(model.classifier->predict(f));
  }
  state.counters["per_prediction"] = benchmark::Counter(static_cast<double>(state.iterations() * x.size()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BundledTreePredict)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
