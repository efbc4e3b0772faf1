#pragma once
// The workspace of a window (importers/workspace_file.h): what it saves and how it comes
// back. It follows every ride opened from a file (its DBC, the channel map it carries, the
// GPS track attached to it and at which offset) through the rides that take its place, and
// builds the workspace from that, the plots, the window, the labels file, the vehicle and
// the impact model.
//
// - Opening a workspace closes the open rides and opens its rides through the window's own
//   open path, then applies each ride's saved channel map and attaches its GPS track at the
//   saved offset without a dialog, sets its comparison offsets and finally the plots. A ride
//   whose file is missing or changed (another sha256) is reported and not opened; its entry
//   stays in the workspace, so the next save keeps it.
// - A simulated ride is saved as its scenario file (with its sha256), vehicle and seed, and
//   simulated again in the worker thread on opening (RideController::simulateFile): the
//   simulator is deterministic, so the same ride comes back. A scenario file missing or
//   changed is reported as a ride file is. An estimated ride is saved as the ride it was
//   estimated from and the vehicle, and estimated again once that ride is restored. Rides
//   the workspace cannot rebuild (a ride simulated from a scenario in no file, the estimate
//   of such a ride) are listed in the file's not_saved and a message tells it.
// - Every change is autosaved about two seconds after the last one and on close: to the
//   workspace's file when it has one, else to autosavePath(). The autosave file is guarded by
//   a lock file; one left by a process that died means a crash, and the next start offers
//   the autosave for restore (offerCrashRestore).

#include "importers/workspace_file.h"

#include <QHash>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QLockFile;
class QMainWindow;
class QMenu;
class QTimer;

namespace ridescope {

class ChannelMapController;
class GpsAttachController;
class LabellingController;
class PlotArea;
class RideCollection;
class RideController;
struct SavedChannelMap;

class WorkspaceController : public QObject {
  Q_OBJECT
 public:
  struct Parts {
    QMainWindow* window = nullptr;
    RideCollection* rides = nullptr;
    RideController* ride_controller = nullptr;
    PlotArea* plots = nullptr;
    GpsAttachController* gps = nullptr;
    ChannelMapController* channel_maps = nullptr;
    LabellingController* labelling = nullptr;
    // Opens a ride file as File → Open does (`dbc`: the CAN log's DBC, empty for other files).
    std::function<void(const QString& path, const QString& dbc)> open_ride;
  };
  WorkspaceController(const Parts& parts, QObject* parent = nullptr);
  ~WorkspaceController() override;

  // The workspace as the window has it now.
  Workspace current() const;
  // The workspace's file; empty until it is saved to or opened from one.
  QString path() const { return path_; }
  // Saves to `path` and keeps saving there. False and `error` when it cannot be written.
  bool saveAs(const QString& path, QString* error = nullptr);
  // Saves now to path(), or to autosavePath() without one.
  bool saveNow(QString* error = nullptr);
  // Opens the workspace file: false and `error` when it cannot be read; else the rides load
  // and restored() follows with what could not be restored.
  bool open(const QString& path, QString* error = nullptr);
  bool restoring() const { return restoring_; }
  QStringList problems() const { return problems_; }
  void setAutosaveDelay(int ms);

  // The autosave of a workspace without a file (in QStandardPaths::AppDataLocation).
  static QString autosavePath();
  // True when the last process that autosaved died without closing its window.
  bool crashedBefore() const { return crashed_; }
  // After a crash: asks whether to restore the autosave and does. The autosave is not
  // overwritten before the question is answered.
  void offerCrashRestore();
  // The window closes: saves and releases the autosave lock.
  void close();

  // The vehicle the analysis runs with: a preset name or a vehicle file.
  QString vehicleForAnalysis() const;
  void setVehicle(const WorkspaceVehicle& vehicle);
  std::optional<WorkspaceVehicle> vehicle() const { return vehicle_; }

  // File menu: Save workspace, Save workspace as…, Open workspace…, Recent workspaces.
  void fillFileMenu(QMenu* menu);
  // Ride → Vehicle: the presets and a vehicle file.
  void fillVehicleMenu(QMenu* menu);

 Q_SIGNALS:
  void restored(const QStringList& problems);
  void saved(const QString& path);
  void message(const QString& text);

 private:
  // A ride of the workspace being opened, on its way through open → map → GPS → offsets.
  struct Pending {
    WorkspaceRide entry;
    int ride_id = 0;
    enum class Stage { Opening, Mapping, Attaching, Done } stage = Stage::Opening;
    std::size_t index = 0;  // in the workspace's rides
    bool started = false;   // an estimated ride: its analysis has been started
  };
  void follow();
  void onRideOpened(int id, const QString& path);
  void onRideSimulated(int id, const QString& scenario_file, const QString& vehicle, quint64 seed);
  void onSimulationFailed(const QString& scenario_file, const QString& vehicle, quint64 seed, const QString& error);
  // The pending simulated ride of that scenario file, vehicle and seed not yet simulated; -1: none.
  int pendingSimulation(const QString& scenario_file, const QString& vehicle, quint64 seed) const;
  void onRideEstimated(int id, int source, const QString& vehicle);
  void onEstimationFailed(int source, const QString& vehicle, const QString& error);
  // The pending estimated ride of ride `source` with `vehicle` whose analysis runs; -1: none.
  int pendingEstimate(int source, const QString& vehicle) const;
  // The estimated rides waiting for the workspace's ride `index`: started once it is
  // restored (startEstimatesOf), given up when it is not (failEstimatesOf).
  void startEstimatesOf(std::size_t index);
  void failEstimatesOf(std::size_t index);
  QString entryName(const WorkspaceRide& entry) const;
  QStringList notSaved(const QHash<int, int>& saved) const;
  void onOpenedWithMap(int id, const SavedChannelMap& saved);
  void onReplaced(int old_id, int new_id, Pending::Stage stage);
  void onFailed(Pending::Stage stage, const QString& path, const QString& error);
  void advance(std::size_t index);
  void finishRestore();
  void problem(const QString& text);
  void scheduleSave();
  int pendingOf(Pending::Stage stage, int ride_id, const QString& path) const;
  void rebuildRecentMenu(QMenu* menu);
  void saveAsDialog();
  void openDialog();

  Parts parts_;
  QString path_;
  QHash<int, WorkspaceRide> records_;  // by ride id: how each open ride came about
  QList<int> order_;                   // their ids in the order the files were opened
  QHash<int, int> estimated_from_;     // an estimated ride's id: the id of the ride estimated
  QHash<QString, QString> dbc_for_;    // requested opens: the DBC of each path
  std::vector<WorkspaceRide> unresolved_;  // entries of rides that did not open, kept
  std::optional<WorkspaceVehicle> vehicle_;
  bool restoring_ = false;
  Workspace opening_;
  std::vector<Pending> pending_;
  QStringList problems_;
  QStringList warned_not_saved_;  // what the last message about rides left out named
  QTimer* autosave_;
  bool dirty_ = false;
  bool hold_autosave_ = false;
  bool crashed_ = false;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace ridescope
