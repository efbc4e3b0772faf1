#pragma once
// Opening rides: each file is loaded by a task in a worker thread with progress and cancel;
// a loaded ride goes into the collection whole, a bad file is reported and nothing of it
// stays open.

#include "app/saved_channel_map.h"
#include "ridescope/engine/sim/scenario.h"
#include "widgets/ride_collection.h"

#include <QHash>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>

namespace ridescope {

class LoadRideTask;
class Task;

class RideController : public QObject {
  Q_OBJECT
 public:
  explicit RideController(RideCollection* rides, QObject* parent = nullptr);

  // A CAN log (.asc, .blf, .log) is decoded with the DBC file `dbc_path`.
  void open(const QString& path, const QString& dbc_path = {});
  // Simulates a virtual ride in a worker thread and opens it (as `name`). `scenario_file`:
  // the scenario file the scenario is (its vehicle and seed aside), empty for one that is in
  // no file; rideSimulated() tells it with the ride.
  void simulate(const sim::Scenario& scenario, const QString& scenario_dir, const QString& scenario_file = {});
  // Reads the scenario file and simulates it with `vehicle` (a preset name or a vehicle
  // file's path; empty: the scenario's) and `seed` instead of the file's, as simulate()
  // does. A file that cannot be read fails as a simulation does (simulationFailed, openFailed).
  void simulateFile(const QString& scenario_file, const QString& vehicle, std::uint64_t seed);
  // The bundled sample ride (importers/resources.h), simulated from its scenario.
  void openSampleRide();
  // Estimates the customer loads of open ride `id` (chapter 2) with `vehicle` in a worker
  // thread and opens the ride with its estimates as a ride of its own. Special events are
  // detected with `impact_model` (the bundled model when null).
  void analyze(int id, const QString& vehicle = QStringLiteral("reference"),
               std::shared_ptr<const impact::ImpactModel> impact_model = nullptr);
  void cancelAll();
  int running() const { return static_cast<int>(tasks_.size()); }
  RideCollection* rides() const { return rides_; }

 Q_SIGNALS:
  void loadStarted(const QString& path);
  // open() was called: `path` is to be decoded with `dbc_path` (empty: not a CAN log).
  void openRequested(const QString& path, const QString& dbc_path);
  void progressChanged(double fraction);  // of all loads running
  // Ride `id`, about to be announced by rideOpened, was simulated from `scenario_file` (empty:
  // from no file) with `vehicle` (a preset name or a vehicle file's absolute path) and `seed`.
  void rideSimulated(int id, const QString& scenario_file, const QString& vehicle, quint64 seed);
  // A simulation of `scenario_file` (empty: of no file) with `vehicle` and `seed` failed, or
  // was canceled (`error` empty).
  void simulationFailed(const QString& scenario_file, const QString& vehicle, quint64 seed, const QString& error);
  // Ride `id`, about to be announced by rideOpened, is the analysis of ride `source` with
  // `vehicle`; estimationFailed: that analysis failed, or was canceled (`error` empty).
  void rideEstimated(int id, int source, const QString& vehicle);
  void estimationFailed(int source, const QString& vehicle, const QString& error);
  void rideOpened(int id, const QString& path);
  void openFailed(const QString& path, const QString& error);  // error: "FILE:LINE: what"
  void openCanceled(const QString& path);
  // Ride `id` was opened with the saved channel map of its logger, or a map matched and could
  // not be applied (saved_channel_map.h); after idle(), so that its message stays.
  void openedWithChannelMap(int id, const SavedChannelMap& saved);
  void idle();  // no load running any more

 private:
  // What a task hands over when it finishes well: the ride (nullptr: none) and, from the
  // analysis, what it found; `opened` is called with the ride's id once the loads are idle.
  struct Output {
    std::shared_ptr<const Ride> ride;
    std::shared_ptr<const RideAnalysis> analysis;
    std::function<void(int)> opened = {};
    std::function<void(int)> announce = {};  // called with the id before rideOpened
  };
  void run(Task* task, const QString& path, std::function<Output()> take,
           std::function<void(const QString& error)> failed = {});
  void updateProgress();

  RideCollection* rides_;
  QList<QPointer<Task>> tasks_;
  QHash<const Task*, double> progress_;
};

}  // namespace ridescope
