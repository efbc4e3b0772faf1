#include "app/task.h"

#include <QThreadPool>

#include <exception>

namespace ridescope {

Task::Task(QString description, QObject* parent) : QObject(parent), description_(std::move(description)) {}

void Task::start() {
  connect(this, &Task::finished, this, &QObject::deleteLater, Qt::QueuedConnection);
  QThreadPool::globalInstance()->start([this] { execute(); });
}

bool Task::setProgress(double fraction) {
  const int percent = static_cast<int>(fraction * 100.0);
  if (last_percent_.exchange(percent) != percent) Q_EMIT progressChanged(fraction);
  return !isCanceled();
}

void Task::execute() {
  QString error;
  bool ok = false;
  try {
    ok = run(error) && !isCanceled();
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
  }
  if (isCanceled()) error.clear();
  Q_EMIT finished(ok, error);
}

}  // namespace ridescope
