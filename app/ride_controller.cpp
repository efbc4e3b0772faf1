#include "app/ride_controller.h"

#include "app/load_ride_task.h"
#include "app/settings.h"

#include <QFileInfo>

namespace ridescope {

RideController::RideController(RideCollection* rides, QObject* parent) : QObject(parent), rides_(rides) {}

void RideController::open(const QString& path) {
  auto* task = new LoadRideTask(path);
  tasks_.append(task);
  progress_.insert(task, 0.0);
  connect(task, &Task::progressChanged, this, [this, task](double f) {
    progress_[task] = f;
    updateProgress();
  });
  connect(task, &Task::finished, this, [this, task](bool ok, const QString& error) { finish(task, ok, error); });
  Q_EMIT loadStarted(path);
  task->start();
}

void RideController::cancelAll() {
  for (const auto& task : tasks_) {
    if (task) task->cancel();
  }
}

void RideController::finish(LoadRideTask* task, bool ok, const QString& error) {
  tasks_.removeAll(task);
  progress_.remove(task);
  const QString path = task->path();
  if (ok) {
    const int id = rides_->add(task->ride(), QFileInfo(path).fileName());
    Settings::addRecentFile(QFileInfo(path).absoluteFilePath());
    Q_EMIT rideOpened(id, path);
  } else if (task->isCanceled()) {
    Q_EMIT openCanceled(path);
  } else {
    Q_EMIT openFailed(path, error);
  }
  updateProgress();
  if (tasks_.isEmpty()) Q_EMIT idle();
}

void RideController::updateProgress() {
  if (progress_.isEmpty()) return;
  double sum = 0.0;
  for (double f : std::as_const(progress_)) sum += f;
  Q_EMIT progressChanged(sum / static_cast<double>(progress_.size()));
}

}  // namespace ridescope
