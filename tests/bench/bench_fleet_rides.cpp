// Ride logs analysed in parallel for `ridescope fleet` (issue target: 100 one-hour ride logs
// at least 1.8× the single-core rate on two cores): the bundled 25-minute sample ride,
// simulated once and written as a CSV log, analysed 4 times from the file by profileRides
// on 1 and on 2 workers; and a simulated ride of about an hour analysed 100 times
// (BM_FleetHourRidesInParallel, minutes a run: select it with --benchmark_filter).
// `rides_per_s` compares the workers; `hours_per_s` is hours of riding a second.
// BM_FleetCommandFromProfiles times the whole command on profile.json files (issue target:
// 10 000 profiles ingested and summarised in at most 10 s with SQLite): the sample ride's
// profile written 10 000 times, each with an input_sha256 of its own, read, ingested and
// summarised into fleet.json by the `ridescope` executable — every file its own vehicle
// (no --meta), or ten files a vehicle (--meta).

#include "app/fleet_rides.h"
#include "importers/fleet_profile.h"
#include "importers/resources.h"
#include "importers/scenario_file.h"
#include "importers/simulation_files.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <chrono>
#include <memory>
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

// `count` copies of the sample ride's profile.json in a folder, and a --meta file that puts
// `per_vehicle` of them on a vehicle.
struct ProfileFiles {
  QTemporaryDir dir;
  QStringList paths;
  QString meta;
};

ProfileFiles* profileFiles(int count, int per_vehicle) {
  auto* f = new ProfileFiles;
  const std::vector<ProfiledRide> one = profileRides({sampleLog().path}, 1);
  const QByteArray profile = one.front().profile_json;
  const QByteArray sha = QByteArray::fromStdString(parseFleetProfile(std::string_view(profile.constData(), static_cast<std::size_t>(profile.size())), "sample").input_sha256);
  QByteArray meta = "file,vehicle_id,region\n";
  for (int i = 0; i < count; ++i) {
    const QString path = f->dir.filePath(QStringLiteral("p%1.json").arg(i, 5, 10, QLatin1Char('0')));
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) return f;
    QByteArray own = profile;
    out.write(own.replace(sha, QByteArray::number(i + 1, 16).rightJustified(64, '0')));
    f->paths << path;
    meta += path.toUtf8() + ",veh-" + QByteArray::number(i / per_vehicle) + (i / per_vehicle % 3 ? ",EU\n" : ",US\n");
  }
  f->meta = f->dir.filePath(QStringLiteral("meta.csv"));
  QFile m(f->meta);
  if (m.open(QIODevice::WriteOnly)) m.write(meta);
  return f;
}

void BM_FleetCommandFromProfiles(benchmark::State& state) {
  if (!QCoreApplication::instance()) {
    static int argc = 1;
    static char name[] = "bench_fleet_rides";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
  }
  const int count = static_cast<int>(state.range(0));
  const int per_vehicle = static_cast<int>(state.range(1));
  const std::unique_ptr<ProfileFiles> files(profileFiles(count, per_vehicle));
  if (files->paths.size() != count) state.SkipWithError("cannot write the profiles");
  for (auto _ : state) {
    QTemporaryDir out;
    QStringList args = QStringList{QStringLiteral("fleet")} + files->paths;
    args << QStringLiteral("--format") << QStringLiteral("json") << QStringLiteral("--out") << out.path();
    if (per_vehicle > 1) args << QStringLiteral("--meta") << files->meta;
    QProcess p;
    const auto start = std::chrono::steady_clock::now();
    p.start(QStringLiteral(RIDESCOPE_EXECUTABLE), args);
    if (!p.waitForFinished(600'000) || p.exitCode() != 0) {
      state.SkipWithError(p.readAllStandardError().toStdString().c_str());
      break;
    }
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["profiles_per_s"] = benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FleetCommandFromProfiles)
    ->Args({10000, 1})
    ->Args({10000, 10})
    ->ArgNames({"profiles", "per_vehicle"})
    ->Unit(benchmark::kSecond)
    ->UseManualTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
