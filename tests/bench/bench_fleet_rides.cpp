// Ride logs analysed in parallel for `ridescope fleet` (issue target: 100 one-hour ride logs
// at least 1.8× the single-core rate on two cores): the bundled 25-minute sample ride,
// simulated once and written as a CSV log, analysed 4 times from the file by profileRides
// on 1 and on 2 workers; and a simulated ride of about an hour analysed 100 times
// (BM_FleetHourRidesInParallel, minutes a run: select it with --benchmark_filter).
// `rides_per_s` compares the workers; `hours_per_s` is hours of riding a second.

#include "app/fleet_rides.h"
#include "importers/resources.h"
#include "importers/scenario_file.h"
#include "importers/simulation_files.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"

#include <benchmark/benchmark.h>

#include <QTemporaryDir>

#include <string>

namespace {

using namespace ridescope;

struct SampleLog {
  QTemporaryDir dir;
  QString path;
  double hours = 0.0;
};

// About an hour at 50–90 km/h over 60 km: roads of classes A–C, grades up and down, and
// curves both ways.
std::string hourScenario() {
  std::string segments;
  const char* classes[] = {"A", "B", "C"};
  const int speeds[] = {50, 70, 90, 60};
  for (int i = 0; i < 20; ++i) {
    if (i) segments += ",";
    segments += "{\"length_m\": 3000, \"road_class\": \"" + std::string(classes[i % 3]) +
                "\", \"speed_kmh\": " + std::to_string(speeds[i % 4]) +
                ", \"slope_pct\": " + std::to_string(i % 2 ? 3 : -3) +
                ", \"curves\": [{\"at_m\": 1000, \"radius_m\": 150, \"angle_deg\": 90, \"direction\": \"" +
                (i % 2 ? "left" : "right") + "\", \"clothoid_m\": 30}]}";
  }
  return R"({"name": "an hour", "seed": 3, "segments": [)" + segments + "]}";
}

SampleLog* logOf(const sim::Scenario& scenario) {
  auto* l = new SampleLog;
  sim::SimulationResult r = sim::simulate(scenario, loadVehicle("reference"));
  l->hours = r.ride.find("v")->time_s().back() / 3600.0;
  l->path = writeSimulationFiles(l->dir.path(), r, scenario).ride_csv;
  return l;
}

const SampleLog& hourLog() {
  static const SampleLog* log = logOf(parseScenarioJson(hourScenario(), "hour.json"));
  return *log;
}

const SampleLog& sampleLog() {
  static const SampleLog* log = logOf(loadScenario(sampleScenarioPath()));
  return *log;
}

void profileInParallel(benchmark::State& state, const SampleLog& log, int copies) {
  const QStringList paths(copies, log.path);
  const auto workers = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const std::vector<ProfiledRide> out = profileRides(paths, workers);
    if (out.back().profile_json.isEmpty()) state.SkipWithError(out.back().error.toStdString().c_str());
    benchmark::DoNotOptimize(out);
  }
  state.counters["rides_per_s"] = benchmark::Counter(static_cast<double>(paths.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["hours_per_s"] = benchmark::Counter(static_cast<double>(paths.size()) * log.hours,
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FleetRidesInParallel(benchmark::State& state) { profileInParallel(state, sampleLog(), 4); }
BENCHMARK(BM_FleetRidesInParallel)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

void BM_FleetHourRidesInParallel(benchmark::State& state) { profileInParallel(state, hourLog(), 100); }
BENCHMARK(BM_FleetHourRidesInParallel)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
