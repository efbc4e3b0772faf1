// One step of the simulator's motorcycle (RK4 at 1 ms): 3.6 M of them make an hour.

#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/motorcycle.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

void BM_MotorcycleStep(benchmark::State& state) {
  using ridescope::sim::Motorcycle;
  Motorcycle bike(ridescope::loadVehicle("reference"), 85.0);
  bike.setSpeed(20.0);
  Motorcycle::Inputs in;
  in.gear = 4;
  in.engine_torque_Nm = 20.0;
  bike.settle(in);
  for (auto _ : state) {
    const double s = bike.state().s_m;
    in.road_ft_m = 0.005 * std::sin(3.0 * s) + 0.002 * std::sin(17.0 * s);
    in.road_rr_m = 0.005 * std::sin(3.0 * (s - 1.5)) + 0.002 * std::sin(17.0 * (s - 1.5));
    bike.step(1e-3, in);
    benchmark::DoNotOptimize(bike.state().zs_m);
  }
}
BENCHMARK(BM_MotorcycleStep);

}  // namespace

BENCHMARK_MAIN();
