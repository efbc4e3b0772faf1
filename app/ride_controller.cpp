#include "app/ride_controller.h"

#include "app/analyze_task.h"
#include "app/load_ride_task.h"
#include "app/settings.h"
#include "app/simulate_task.h"
#include "importers/resources.h"
#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"

#include <QDir>

#include <QFile>
#include <QFileInfo>

namespace ridescope {

RideController::RideController(RideCollection* rides, QObject* parent) : QObject(parent), rides_(rides) {}

void RideController::open(const QString& path, const QString& dbc_path) {
  RideLoadOptions options{QFile::encodeName(dbc_path).toStdString()};
  options.require_speed = false;  // a logger's own names open too, to be mapped (Ride → Map channels…)
  auto* task = new LoadRideTask(path, options);
  task->setChannelMapFolder(Settings::channelMapFolder());
  Q_EMIT openRequested(path, dbc_path);
  run(task, path, [this, task] {
    const SavedChannelMap saved = task->channelMap();
    auto opened = [this, saved](int id) {
      if (saved.map) Q_EMIT openedWithChannelMap(id, saved);
    };
    return Output{task->ride(), nullptr, opened};
  });
}

void RideController::simulate(const sim::Scenario& scenario, const QString& scenario_dir, const QString& scenario_file) {
  auto* task = new SimulateTask(scenario, scenario_dir);
  // The vehicle as simulated: a file's path made absolute the way the task resolves it.
  QString vehicle = QString::fromStdString(scenario.vehicle);
  if (isVehicleFilePath(scenario.vehicle)) vehicle = QFileInfo(QDir(scenario_dir).filePath(vehicle)).absoluteFilePath();
  const quint64 seed = scenario.seed;
  run(
      task, QString::fromStdString(scenario.name),
      [this, task, scenario_file, vehicle, seed] {
        Output out{task->ride(), nullptr};
        out.announce = [this, scenario_file, vehicle, seed](int id) { Q_EMIT rideSimulated(id, scenario_file, vehicle, seed); };
        return out;
      },
      [this, scenario_file, vehicle, seed](const QString& error) {
        Q_EMIT simulationFailed(scenario_file, vehicle, seed, error);
      });
}

void RideController::simulateFile(const QString& scenario_file, const QString& vehicle, std::uint64_t seed) {
  sim::Scenario scenario;
  try {
    scenario = loadScenario(QFile::encodeName(scenario_file).toStdString());
  } catch (const ImportError& e) {
    const QString error = QString::fromStdString(e.what());
    Q_EMIT simulationFailed(scenario_file, vehicle, seed, error);
    Q_EMIT openFailed(scenario_file, error);
    return;
  }
  if (!vehicle.isEmpty()) scenario.vehicle = QFile::encodeName(vehicle).toStdString();
  scenario.seed = seed;
  simulate(scenario, QFileInfo(scenario_file).absolutePath(), scenario_file);
}

void RideController::openSampleRide() {
  const QString path = QString::fromStdString(sampleScenarioPath());
  try {
    simulate(loadScenario(path.toStdString()), QFileInfo(path).absolutePath(), path);
  } catch (const ImportError& e) {
    Q_EMIT openFailed(path, QString::fromStdString(e.what()));
  }
}

void RideController::analyze(int id, const QString& vehicle, std::shared_ptr<const impact::ImpactModel> impact_model) {
  const OpenRide* open = rides_->find(id);
  if (!open) return;
  auto* task = new AnalyzeTask(open->ride, open->name, vehicle, std::move(impact_model));
  run(
      task, tr("%1 (estimated)").arg(open->name),
      [this, task, id, vehicle] {
        Output out{task->ride(), task->analysis()};
        out.announce = [this, id, vehicle](int estimated) { Q_EMIT rideEstimated(estimated, id, vehicle); };
        return out;
      },
      [this, id, vehicle](const QString& error) { Q_EMIT estimationFailed(id, vehicle, error); });
}

void RideController::cancelAll() {
  for (const auto& task : tasks_) {
    if (task) task->cancel();
  }
}

void RideController::run(Task* task, const QString& path, std::function<Output()> take,
                         std::function<void(const QString& error)> failed) {
  tasks_.append(task);
  progress_.insert(task, 0.0);
  connect(task, &Task::progressChanged, this, [this, task](double f) {
    progress_[task] = f;
    updateProgress();
  });
  connect(task, &Task::finished, this, [this, task, path, take, failed](bool ok, const QString& error) {
    tasks_.removeAll(task);
    progress_.remove(task);
    std::function<void()> after;
    if (ok) {
      const bool file = QFileInfo::exists(path);
      Output out = take();
      const int id = rides_->add(std::move(out.ride), file ? QFileInfo(path).fileName() : path, std::move(out.analysis));
      if (file) Settings::addRecentFile(QFileInfo(path).absoluteFilePath());
      if (out.announce) out.announce(id);
      Q_EMIT rideOpened(id, path);
      if (out.opened) after = [opened = std::move(out.opened), id] { opened(id); };
    } else if (task->isCanceled()) {
      if (failed) failed({});
      Q_EMIT openCanceled(path);
    } else {
      if (failed) failed(error);
      Q_EMIT openFailed(path, error);
    }
    updateProgress();
    if (tasks_.isEmpty()) Q_EMIT idle();
    if (after) after();
  });
  Q_EMIT loadStarted(path);
  task->start();
}

void RideController::updateProgress() {
  if (progress_.isEmpty()) return;
  double sum = 0.0;
  for (double f : std::as_const(progress_)) sum += f;
  Q_EMIT progressChanged(sum / static_cast<double>(progress_.size()));
}

}  // namespace ridescope
