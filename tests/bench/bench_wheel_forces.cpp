// The wheel force chain of Figure 2.8 per sample: the preprocessor (five 111-tap FIR
// filters at f_c = 6 Hz, 100 Hz, differentiators, the signal buffer) and the wheel force
// model of eq. 2.38–2.55, on a synthetic ride signal.

#include "ridescope/engine/loads/wheel_forces.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

ridescope::VehicleParameters benchVehicle() {
  ridescope::VehicleParameters v;
  v.sprung_mass_kg = 283;
  v.unladen_sprung_mass_kg = 187;
  v.unsprung_mass_front_kg = 26;
  v.unsprung_mass_rear_kg = 32;
  v.roll_inertia_kgm2 = 40;
  v.wheelbase_m = 1.5;
  v.cog_to_rear_axle_m = 0.7;
  v.cog_height_m = 0.6;
  v.velocity_ratio_front = 0.55;
  v.velocity_ratio_rear = 0.45;
  v.wheel_radius_front_m = 0.32;
  v.wheel_radius_rear_m = 0.31;
  v.wheel_inertia_front_kgm2 = 0.6;
  v.wheel_inertia_rear_kgm2 = 0.8;
  v.gear_ratios = {4.235, 2.977, 2.251, 1.839, 1.638, 1.473};
  v.final_drive_ratio = 2.91;
  v.engine_inertia_kgm2 = 0.05;
  v.transmission_inertia_kgm2 = 0.01;
  v.final_drive_inertia_kgm2 = 0.02;
  v.driveline_efficiency = 0.92;
  v.drag_coefficient_kg_per_m = 0.35;
  v.rolling_resistance = 0.015;
  v.brake_coefficient_front_Nm_per_Pa = 4.2e-4;
  v.brake_coefficient_rear_Nm_per_Pa = 1.1e-4;
  v.crossover_frequency_hz = 6.0;
  return v;
}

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
