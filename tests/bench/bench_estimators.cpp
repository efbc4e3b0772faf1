// The load estimators of chapter 2 run sample by sample, as an ECU would: driveline
// (eq. 2.9–2.14), road slope KF (eq. 2.2–2.8) and mass EKF (eq. 2.18–2.34) on one sample.

#include "ridescope/engine/loads/driveline.h"
#include "ridescope/engine/loads/mass_estimator.h"
#include "ridescope/engine/loads/slope_estimator.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace ridescope;

VehicleParameters benchVehicle() {
  VehicleParameters v;
  v.wheel_radius_rear_m = 0.31;
  v.wheel_inertia_rear_kgm2 = 0.8;
  v.gear_ratios = {4.235, 2.977, 2.251, 1.839, 1.638, 1.473};
  v.final_drive_ratio = 2.91;
  v.engine_inertia_kgm2 = 0.05;
  v.transmission_inertia_kgm2 = 0.01;
  v.final_drive_inertia_kgm2 = 0.02;
  v.driveline_efficiency = 0.92;
  v.drag_coefficient_kg_per_m = 0.35;
  v.rolling_resistance = 0.015;
  v.initial_mass_kg = 100.0;
  return v;
}

// One minute at 100 Hz of accelerating and coasting on a rolling grade.
struct Signals {
  std::vector<double> v, ax, yaw, te, omega, alt;
  std::vector<int> gear;
};

Signals makeSignals() {
  Signals s;
  const int n = 6000;
  double v = 10.0, h = 500.0;
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * k;
    const double a = std::sin(0.3 * t);
    const double alpha = 0.05 * std::sin(0.05 * t);
    v += a * 0.01;
    s.v.push_back(v);
    s.ax.push_back(a + 9.81 * std::sin(alpha));
    s.yaw.push_back(0.05 * std::sin(0.2 * t));
    s.te.push_back(std::max(0.0, 40.0 + 30.0 * a));
    s.omega.push_back(v / 0.31);
    s.gear.push_back(3);
    h += v * std::sin(alpha) * 0.01;
    s.alt.push_back(k % 10 == 0 ? h : std::nan(""));  // a 10 Hz GPS, empty between fixes
  }
  return s;
}

void BM_AllThreeEstimatorsPerSample(benchmark::State& state) {
  const VehicleParameters vehicle = benchVehicle();
  const Signals s = makeSignals();
  loads::SlopeEstimator slope;
  loads::Driveline driveline(vehicle);
  loads::MassEstimator mass(vehicle);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto d = driveline.step({0.01, s.te[k], s.gear[k], s.omega[k], -1.0});
    const auto a = slope.step({0.01, s.ax[k], s.v[k], s.yaw[k]});
    const double m = mass.step({0.01, d.traction_force_N, d.engaged, s.v[k], driveline.vehicle_acceleration_mps2(),
                                a.slope_rad, s.yaw[k]});
    benchmark::DoNotOptimize(m);
    if (++k == s.v.size()) k = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AllThreeEstimatorsPerSample);

// The same with the GPS altitude: the slope estimator's a_x offset filter runs too.
void BM_AllThreeEstimatorsPerSampleWithAltitude(benchmark::State& state) {
  const VehicleParameters vehicle = benchVehicle();
  const Signals s = makeSignals();
  loads::SlopeEstimator slope;
  loads::Driveline driveline(vehicle);
  loads::MassEstimator mass(vehicle);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto d = driveline.step({0.01, s.te[k], s.gear[k], s.omega[k], -1.0});
    const auto a = slope.step({0.01, s.ax[k], s.v[k], s.yaw[k], s.alt[k]});
    const double m = mass.step({0.01, d.traction_force_N, d.engaged, s.v[k], driveline.vehicle_acceleration_mps2(),
                                a.slope_rad, s.yaw[k]});
    benchmark::DoNotOptimize(m);
    if (++k == s.v.size()) k = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_AllThreeEstimatorsPerSampleWithAltitude);

}  // namespace

BENCHMARK_MAIN();
