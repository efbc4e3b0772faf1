// The wheel force chain of Figure 2.8 per sample: the preprocessor (six FIR filters of
// 110–111 taps at 100 Hz: a_x, ω_x at f_c = 6 Hz, a_z and ω_y at 30 Hz, the travels' band
// 1–35 Hz; differentiators, the signal buffer) and the wheel force model of eq. 2.38–2.55,
// on a synthetic ride signal.

#include "importers/vehicle_file.h"
#include "ridescope/engine/loads/wheel_forces.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

ridescope::VehicleParameters benchVehicle() { return ridescope::loadVehicle("reference"); }

std::vector<ridescope::loads::OnboardSample> syntheticRide(std::size_t n) {
  std::vector<ridescope::loads::OnboardSample> ride(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / 100.0;
    auto& s = ride[k];
    s.v_mps = 20 + 5 * std::sin(0.05 * t);
    s.ax_mps2 = 0.25 * std::cos(0.05 * t) + 0.3 * std::sin(7.0 * t);
    s.az_mps2 = 9.81 + 0.8 * std::sin(9.0 * t) + 0.5 * std::sin(80.0 * t);
    s.roll_rad = 0.5 * std::sin(0.2 * t);
    s.roll_rate_radps = 0.1 * std::cos(0.2 * t);
    s.s_ft_m = 0.05 + 0.005 * std::sin(80.0 * t);
    s.s_rr_m = 0.04 + 0.004 * std::sin(75.0 * t);
    s.p_ft_Pa = k % 3000 < 300 ? 20e5 : 0.0;
    s.Te_Nm = 60;
    s.gear = 3;
    s.omega_ft_radps = s.v_mps / 0.32;
    s.omega_rr_radps = s.v_mps / 0.31;
    s.slope_rad = 0.02;
    s.mass_kg = 330;
  }
  return ride;
}

void BM_WheelForcesPerSample(benchmark::State& state) {
  const auto ride = syntheticRide(100000);
  ridescope::loads::WheelForceEstimator chain(benchVehicle(), 100.0);
  std::size_t k = 0;
  for (auto _ : state) {
    const ridescope::loads::WheelForces f = chain.push(ride[k]);
    benchmark::DoNotOptimize(f);
    if (++k == ride.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WheelForcesPerSample);

void BM_PreprocessorPerSample(benchmark::State& state) {
  const auto ride = syntheticRide(100000);
  ridescope::loads::Preprocessor pre(benchVehicle(), 100.0);
  std::size_t k = 0;
  for (auto _ : state) {
    const ridescope::loads::PreprocessedSample p = pre.push(ride[k]);
    benchmark::DoNotOptimize(p);
    if (++k == ride.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PreprocessorPerSample);

}  // namespace

BENCHMARK_MAIN();
