// The whole analysis as `analyze` and the window run it, on the bundled 25-minute sample
// ride (simulated once): resampling, the load chain of Figure 2.8 (slope, mass, wheel
// forces, rainflow) and the road estimators, sample by sample. Issue target: the chain at
// ≥ 5000× real time, i.e. one hour of 100 Hz data in ≤ 0.72 s; the counter
// `s_per_hour` scales the measured time to one hour of riding.

#include "importers/resources.h"
#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/analysis.h"
#include "ridescope/engine/sim/simulation.h"

#include <benchmark/benchmark.h>

namespace {

using namespace ridescope;

const sim::SimulationResult& sampleRide() {
  static const sim::SimulationResult r =
      sim::simulate(loadScenario(sampleScenarioPath()), loadVehicle("reference"));
  return r;
}

void BM_AnalyzeSampleRide(benchmark::State& state) {
  const sim::SimulationResult& r = sampleRide();
  AnalysisOptions options;
  options.vehicle = loadVehicle("reference");
  double duration_s = 0.0;
  std::size_t samples = 0;
  for (auto _ : state) {
    const AnalysisResult a = analyzeRide(r.ride, options);
    duration_s = a.summary.duration_s;
    samples = a.summary.samples;
    benchmark::DoNotOptimize(a.loads);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * samples));
  // Seconds of computing per hour of riding.
  state.counters["s_per_hour"] = benchmark::Counter(
      duration_s / 3600.0 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AnalyzeSampleRide)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
