// `ridescope simulate` (cli.md, scenario.md): a virtual test ride with its ground truth.

#include "app/cli/command.h"
#include "importers/atomic_file.h"
#include "importers/scenario_file.h"
#include "importers/simulation_files.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"

#include <QDir>
#include <QFileInfo>

namespace ridescope::cli {

int simulateCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() != 1) return ctx.fail(kExitUsage, QStringLiteral("simulate: give exactly one SCENARIO.json"));
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("simulate: --out DIR is required"));
  const QString path = a.positionals.first();
  if (!QFileInfo::exists(path)) return ctx.fail(kExitBadInput, QStringLiteral("%1: no such file").arg(path));

  sim::Scenario scenario;
  VehicleParameters vehicle;
  try {
    scenario = loadScenario(path.toStdString());
    // A vehicle path in the scenario is relative to the scenario's folder.
    std::string vehicle_ref = scenario.vehicle;
    if (vehicle_ref.find('/') != std::string::npos || vehicle_ref.ends_with(".json")) {
      vehicle_ref = QFileInfo(path).dir().filePath(QString::fromStdString(vehicle_ref)).toStdString();
    }
    vehicle = loadVehicle(vehicle_ref);
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }

  sim::SimulationResult result;
  try {
    result = sim::simulate(scenario, vehicle, ctx.progress(QStringLiteral("simulating")));
  } catch (const sim::ScenarioError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: key '%2': %3")
                                       .arg(path, QString::fromStdString(e.fault().key),
                                            QString::fromStdString(e.fault().problem)));
  } catch (const sim::SimulationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  }

  SimulationFiles files;
  try {
    files = writeSimulationFiles(a.value(QStringLiteral("--out")), result, scenario);
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }
  const Channel* v = result.ride.find("v");
  const double duration = v && v->size() ? v->time_s().back() - v->time_s().front() : 0.0;
  ctx.result(QJsonObject{{QStringLiteral("scenario"), path},
                         {QStringLiteral("ride_csv"), files.ride_csv},
                         {QStringLiteral("truth_csv"), files.truth_csv},
                         {QStringLiteral("ride_gpx"), files.ride_gpx},
                         {QStringLiteral("duration_s"), duration},
                         {QStringLiteral("events"), static_cast<int>(result.events.size())}},
             QStringLiteral("wrote %1, %2, %3 (%4 s of riding)")
                 .arg(files.ride_csv, files.truth_csv, files.ride_gpx)
                 .arg(duration, 0, 'f', 1));
  return kExitOk;
}

}  // namespace ridescope::cli
