// The impact classifiers of Table 4.4: time of one predict() of each, trained on a set
// shaped like Figure 4.10 (1200 service loads near the origin, 120 mild and 25 severe
// special events further out), queried at 4096 points across the plane. Table 4.4's
// prediction-speed column is each method's time over the fastest's. (The online detector,
// feature extraction and tree per window, is bench_impact_detector's.)

#include <benchmark/benchmark.h>

#include "ridescope/engine/impact/classifier.h"

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace ridescope::impact;

TrainingSet figure410Set() {
  std::mt19937_64 rng(4510);
  std::normal_distribution<double> n(0.0, 1.0);
  TrainingSet set;
  const auto draw = [&](int count, double m1, double m2, double s1, double s2, double rho, ImpactClass c) {
    for (int i = 0; i < count; ++i) {
      const double a = n(rng), b = n(rng);
      set.x.push_back({m1 + s1 * a, m2 + s2 * (rho * a + std::sqrt(1 - rho * rho) * b)});
      set.y.push_back(c);
    }
  };
  draw(1080, -0.3, -0.3, 0.5, 0.5, 0.6, ImpactClass::Service);
  draw(120, 1.5, 0.8, 0.77, 0.63, 0.4, ImpactClass::Service);
  draw(120, 4.5, 4.0, 1.41, 1.34, 0.63, ImpactClass::Mild);
  draw(25, 11.5, 7.5, 1.41, 1.22, 0.46, ImpactClass::Severe);
  return set;
}

std::vector<Features> queries() {
  std::vector<Features> q;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) q.push_back({-2.0 + 17.0 * i / 63.0, -2.0 + 13.0 * j / 63.0});
  }
  return q;
}

void BM_Predict(benchmark::State& state) {
  const auto kind = kAllClassifierKinds[static_cast<std::size_t>(state.range(0))];
  auto classifier = makeClassifier(kind);
  classifier->fit(figure410Set());
  const std::vector<Features> q = queries();
  for (auto _ : state) {
    for (const Features& x : q) benchmark::DoNotOptimize(classifier->predict(x));
  }
  const auto predictions = static_cast<double>(state.iterations()) * static_cast<double>(q.size());
  state.counters["per_prediction"] = benchmark::Counter(predictions, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(name(kind)));
}
BENCHMARK(BM_Predict)->DenseRange(0, 8)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
