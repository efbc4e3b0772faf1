#include "app/simulate_task.h"

#include "importers/import_error.h"
#include "importers/scenario_writer.h"
#include "importers/simulation_files.h"
#include "importers/vehicle_file.h"

#include <QCryptographicHash>
#include <QDir>

namespace ridescope {

SimulateTask::SimulateTask(sim::Scenario scenario, QString scenario_dir, QObject* parent)
    : Task(tr("Simulating %1").arg(QString::fromStdString(scenario.name)), parent),
      scenario_(std::move(scenario)),
      scenario_dir_(std::move(scenario_dir)) {}

bool SimulateTask::run(QString& error) {
  try {
    std::string vehicle_ref = scenario_.vehicle;
    if (isVehicleFilePath(vehicle_ref) && !scenario_dir_.isEmpty()) {
      vehicle_ref = QDir(scenario_dir_).filePath(QString::fromStdString(vehicle_ref)).toStdString();
    }
    const VehicleParameters vehicle = loadVehicle(vehicle_ref);
    sim::SimulationResult result =
        sim::simulate(scenario_, vehicle, [this](double fraction) { return setProgress(fraction); });
    addGpsChannels(result, scenario_);
    result.ride.metadata.source_path = scenario_.name;
    result.ride.metadata.source_sha256 =
        QCryptographicHash::hash(scenarioToJson(scenario_), QCryptographicHash::Sha256).toHex().toStdString();
    events_ = std::move(result.events);
    ride_ = std::make_shared<const Ride>(std::move(result.ride));
    return true;
  } catch (const sim::SimulationCanceled&) {
    return false;
  } catch (const sim::ScenarioError& e) {
    error = tr("key '%1': %2").arg(QString::fromStdString(e.fault().key), QString::fromStdString(e.fault().problem));
    return false;
  } catch (const ImportError& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace ridescope
