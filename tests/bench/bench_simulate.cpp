// The virtual test rider: how long one hour of riding takes to simulate on one core
// (issue target: ≤ 10 s), from the scenario to the recorded ride with its truth.

#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/road_surface.h"
#include "ridescope/engine/sim/simulation.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

namespace {

// About an hour: 16 laps of a 4 km loop of town, country road and gravel at 40–90 km/h.
std::string hourScenario() {
  std::string segments;
  for (int lap = 0; lap < 16; ++lap) {
    if (lap) segments += ",";
    segments += R"({"length_m": 1500, "road_class": "B", "speed_kmh": 80, "slope_pct": 4,
                    "curves": [{"at_m": 300, "radius_m": 90, "angle_deg": 90, "direction": "left", "clothoid_m": 25}]},
                   {"length_m": 1500, "road_class": "C", "speed_kmh": 70, "slope_pct": -4,
                    "curves": [{"at_m": 500, "radius_m": 60, "angle_deg": 120, "direction": "right", "clothoid_m": 20}]},
                   {"length_m": 1000, "road_class": "D", "speed_kmh": 45, "slope_pct": 0})";
  }
  return R"({"name": "one hour", "seed": 3, "segments": [)" + segments + "]}";
}

void BM_SimulateOneHour(benchmark::State& state) {
  const ridescope::sim::Scenario scenario = ridescope::parseScenarioJson(hourScenario(), "hour.json");
  const ridescope::VehicleParameters vehicle = ridescope::loadVehicle("reference");
  double ridden_s = 0.0;
  double computed_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const ridescope::sim::SimulationResult r = ridescope::sim::simulate(scenario, vehicle);
    computed_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ridden_s = r.ride.find("v")->time_s().back();
    benchmark::DoNotOptimize(ridden_s);
  }
  state.counters["ridden_s"] = ridden_s;
  // Seconds of computing per hour of riding.
  state.counters["s_per_hour"] = computed_s / static_cast<double>(state.iterations()) * 3600.0 / ridden_s;
}
BENCHMARK(BM_SimulateOneHour)->Unit(benchmark::kSecond)->Iterations(2);

// The road under it: 10 km of class C profile on the 5 cm grid.
void BM_RoadSurfaceTenKilometres(benchmark::State& state) {
  using namespace ridescope::sim;
  Scenario scenario;
  for (int i = 0; i < 10; ++i) {
    SegmentSpec segment;
    segment.length_m = 1000.0;
    segment.road_class = ridescope::road::RoadClass::C;
    segment.speed_start_mps = segment.speed_end_mps = 20.0;
    scenario.segments.push_back(segment);
  }
  const Route route = Route::build(scenario);
  for (auto _ : state) benchmark::DoNotOptimize(RoadSurface::build(scenario, route).grid().size());
}
BENCHMARK(BM_RoadSurfaceTenKilometres)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
