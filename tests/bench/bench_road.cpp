// The road-surface engine: generating a class profile of 1 km at dx = 0.01 m (eq. 3.13,
// 2000 sinusoids), streaming it sample by sample as a ride simulator would, estimating
// the octave PSD and class of one 1 s window (100 samples at 100 Hz, zero-padded to a
// 256-point FFT, section 4.4.2), and the IRI of 1 km.

#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <vector>

#include "ridescope/engine/road/iri.h"
#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/road_psd.h"
#include "ridescope/engine/road/roughness_estimator.h"
#include "ridescope/engine/road/curve_estimator.h"
#include "ridescope/engine/road/hilliness.h"
#include "../engine/model/test_vehicle.h"

namespace {

using namespace ridescope::road;

void BM_GenerateProfile1km(benchmark::State& state) {
  for (auto _ : state) {
    auto z = generateProfile(RoadClass::C, 1000.0, 0.01, 42);
    benchmark::DoNotOptimize(z.data());
  }
  state.SetItemsProcessed(state.iterations() * 100'001);
}
BENCHMARK(BM_GenerateProfile1km)->Unit(benchmark::kMillisecond);

void BM_StreamElevation(benchmark::State& state) {
  const ProfileGenerator gen(RoadClass::C, 42);
  ProfileStream stream(gen);
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stream.elevation(x));
    x += 0.2;  // 20 m/s at 100 Hz
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StreamElevation)->Unit(benchmark::kMicrosecond);

void BM_ElevationDirect(benchmark::State& state) {
  const ProfileGenerator gen(RoadClass::C, 42);
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gen.elevation(x));
    x += 0.2;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ElevationDirect)->Unit(benchmark::kMicrosecond);

void BM_ClassifyOneSecondWindow(benchmark::State& state) {
  // 1 s at 100 Hz and 20 m/s: dx = 0.2 m
  const auto z = generateProfile(RoadClass::C, 19.8, 0.2, 7);
  const PsdOptions opt{.fft_size = 256};
  for (auto _ : state) {
    const OctavePsd oct = estimatePsd(z, 0.2, opt);
    benchmark::DoNotOptimize(oct.class_by_octaves);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClassifyOneSecondWindow)->Unit(benchmark::kMicrosecond);

// The online estimator of Figure 3.7: 100 samples of both wheels' travel in, one window
// classified (issue target: ≤ 20 µs per window on one core). The vehicle is Table 3.2's.
void BM_RoughnessWindowBothWheels(benchmark::State& state) {
  RoughnessEstimator estimator(ridescope::testing::table32Vehicle(), 100.0);
  const auto z = generateProfile(RoadClass::C, 20.0, 0.2, 7);
  std::size_t k = 0;
  for (auto _ : state) {
    std::optional<RoughnessWindow> w;
    for (std::size_t i = 0; i < 100; ++i, ++k) {
      w = estimator.step({0.01, 20.0, 0.5 * z[k % z.size()], 0.4 * z[(k + 37) % z.size()], 0.0});
    }
    benchmark::DoNotOptimize(w);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RoughnessWindowBothWheels)->Unit(benchmark::kMicrosecond);

// Curves and hilliness per sample, beside it.
void BM_CurvesAndHillinessPerSample(benchmark::State& state) {
  CurveEstimator curves;
  HillinessCounter hills;
  std::size_t k = 0;
  for (auto _ : state) {
    const double roll = 0.4 * std::sin(0.001 * static_cast<double>(k++));
    benchmark::DoNotOptimize(curves.step({0.01, 15.0, roll}));
    hills.step(0.15, 0.05 * roll);
  }
  benchmark::DoNotOptimize(hills.hp_m());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurvesAndHillinessPerSample);

void BM_ClassifyProfile1km(benchmark::State& state) {
  const auto z = generateProfile(RoadClass::C, 1000.0, 0.01, 42);
  for (auto _ : state) {
    const OctavePsd oct = estimatePsd(z, 0.01);
    benchmark::DoNotOptimize(oct.class_by_octaves);
  }
}
BENCHMARK(BM_ClassifyProfile1km)->Unit(benchmark::kMillisecond);

void BM_Iri1km(benchmark::State& state) {
  const auto z = generateProfile(RoadClass::C, 1000.0, 0.01, 42);
  for (auto _ : state) benchmark::DoNotOptimize(iri_m_per_km(z, 0.01));
}
BENCHMARK(BM_Iri1km)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
