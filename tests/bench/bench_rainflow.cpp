// Rainflow counting (section 2.3.5) into a 100-bin from-to matrix (Figure 2.15): samples per
// second on one core, one sample at a time as an ECU would feed it and as one batch.
// Two signals of 4 M samples: a smooth random load (a first-order low-pass of white noise,
// a turning point every few samples) and white noise (nearly every sample a turning point,
// the worst case).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "ridescope/engine/loads/rainflow.h"

namespace {

using namespace ridescope::loads;

constexpr std::size_t kSamples = 4'000'000;

std::vector<double> signal(bool smooth) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(kSamples);
  double y = 0.0;
  for (double& v : x) {
    y = smooth ? 0.9 * y + noise(rng) : noise(rng);
    v = y;
  }
  return x;
}

RainflowConfig configFor(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return RainflowConfig{.bins = 100, .lower = *lo, .upper = *hi};
}

void BM_PushOneByOne(benchmark::State& state) {
  const std::vector<double> x = signal(state.range(0) != 0);
  const RainflowConfig config = configFor(x);
  for (auto _ : state) {
    RainflowCounter counter(config);
    std::size_t closed = 0;
    for (const double v : x) closed += counter.push(v).size();
    benchmark::DoNotOptimize(counter.finish().size());
    benchmark::DoNotOptimize(closed);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSamples));
  state.SetLabel(state.range(0) ? "smooth random load" : "white noise");
}
BENCHMARK(BM_PushOneByOne)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Batch(benchmark::State& state) {
  const std::vector<double> x = signal(state.range(0) != 0);
  const RainflowConfig config = configFor(x);
  for (auto _ : state) {
    const RainflowResult r = rainflow(x, config);
    benchmark::DoNotOptimize(r.matrix.total());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSamples));
  state.SetLabel(state.range(0) ? "smooth random load" : "white noise");
}
BENCHMARK(BM_Batch)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
