#pragma once
// Opening rides: each file is loaded by a task in a worker thread with progress and cancel;
// a loaded ride goes into the collection whole, a bad file is reported and nothing of it
// stays open.

#include "widgets/ride_collection.h"

#include <QHash>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QStringList>

namespace ridescope {

class LoadRideTask;

class RideController : public QObject {
  Q_OBJECT
 public:
  explicit RideController(RideCollection* rides, QObject* parent = nullptr);

  void open(const QString& path);
  void cancelAll();
  int running() const { return static_cast<int>(tasks_.size()); }
  RideCollection* rides() const { return rides_; }

 Q_SIGNALS:
  void loadStarted(const QString& path);
  void progressChanged(double fraction);  // of all loads running
  void rideOpened(int id, const QString& path);
  void openFailed(const QString& path, const QString& error);  // error: "FILE:LINE: what"
  void openCanceled(const QString& path);
  void idle();  // no load running any more

 private:
  void finish(LoadRideTask* task, bool ok, const QString& error);
  void updateProgress();

  RideCollection* rides_;
  QList<QPointer<LoadRideTask>> tasks_;
  QHash<const LoadRideTask*, double> progress_;
};

}  // namespace ridescope
