#include "app/workspace_controller.h"

#include "app/channel_map_controller.h"
#include "app/gps_attach_controller.h"
#include "app/labelling_controller.h"
#include "app/ride_controller.h"
#include "app/settings.h"
#include "importers/atomic_file.h"
#include "importers/import_error.h"
#include "importers/vehicle_file.h"
#include "widgets/plot_area.h"
#include "widgets/plot_layout.h"
#include "widgets/ride_collection.h"

#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLockFile>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTimer>

namespace ridescope {
namespace {

const SettingEntry<QStringList> kRecentWorkspaces{"files/recent_workspaces", {}};

QString cleanPath(const QString& path) { return QDir::cleanPath(QFileInfo(path).absoluteFilePath()); }
QString nameOf(const QString& path) { return QFileInfo(path).fileName(); }

// A vehicle as the analysis and the simulation name it: a preset name or a file's path.
WorkspaceVehicle vehicleOf(const QString& name) {
  if (isVehicleFilePath(QFile::encodeName(name).toStdString())) return {WorkspaceVehicle::Kind::File, cleanPath(name)};
  return {WorkspaceVehicle::Kind::Preset, name};
}

void addRecentWorkspace(const QString& path) {
  QStringList files = kRecentWorkspaces.value();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > Settings::kMaxRecentFiles) files.removeLast();
  kRecentWorkspaces.setValue(files);
}

}  // namespace

WorkspaceController::WorkspaceController(const Parts& parts, QObject* parent)
    : QObject(parent), parts_(parts), autosave_(new QTimer(this)) {
  autosave_->setSingleShot(true);
  autosave_->setInterval(2000);
  connect(autosave_, &QTimer::timeout, this, [this] { saveNow(); });
  // The autosave is this window's while it holds the lock; a lock left by a dead process is a crash.
  const QString lock_path = autosavePath() + QStringLiteral(".lock");
  QDir().mkpath(QFileInfo(lock_path).absolutePath());
  const bool left_behind = QFileInfo::exists(lock_path);
  lock_ = std::make_unique<QLockFile>(lock_path);
  lock_->setStaleLockTime(0);  // stale only when its process is gone
  crashed_ = lock_->tryLock(0) && left_behind && QFileInfo::exists(autosavePath());
  hold_autosave_ = crashed_;
  follow();
}

WorkspaceController::~WorkspaceController() = default;

void WorkspaceController::follow() {
  RideController* rc = parts_.ride_controller;
  connect(rc, &RideController::openRequested, this,
          [this](const QString& path, const QString& dbc) { dbc_for_.insert(cleanPath(path), dbc); });
  connect(rc, &RideController::rideSimulated, this, &WorkspaceController::onRideSimulated);
  connect(rc, &RideController::simulationFailed, this, &WorkspaceController::onSimulationFailed);
  connect(rc, &RideController::rideEstimated, this, &WorkspaceController::onRideEstimated);
  connect(rc, &RideController::estimationFailed, this, &WorkspaceController::onEstimationFailed);
  connect(rc, &RideController::rideOpened, this, &WorkspaceController::onRideOpened);
  connect(rc, &RideController::openedWithChannelMap, this, &WorkspaceController::onOpenedWithMap);
  connect(rc, &RideController::openFailed, this,
          [this](const QString& path, const QString& error) { onFailed(Pending::Stage::Opening, path, error); });
  connect(parts_.channel_maps, &ChannelMapController::mapped, this,
          [this](int old_id, int new_id) { onReplaced(old_id, new_id, Pending::Stage::Mapping); });
  connect(parts_.channel_maps, &ChannelMapController::failed, this,
          [this](const QString& error) { onFailed(Pending::Stage::Mapping, {}, error); });
  connect(parts_.gps, &GpsAttachController::trackAttached, this,
          [this](int old_id, int new_id, const QString& path, double offset_s, bool absolute) {
            if (records_.contains(old_id)) {
              records_[old_id].gps = WorkspaceGps{cleanPath(path), absolute ? std::nullopt : std::optional(offset_s)};
            }
            onReplaced(old_id, new_id, Pending::Stage::Attaching);
          });
  connect(parts_.gps, &GpsAttachController::failed, this,
          [this](const QString& path, const QString& error) { onFailed(Pending::Stage::Attaching, path, error); });
  connect(parts_.rides, &RideCollection::rideRemoved, this, [this](int id) {
    records_.remove(id);
    estimated_from_.remove(id);
    order_.removeAll(id);
    scheduleSave();
  });
  connect(parts_.rides, &RideCollection::rideAdded, this, &WorkspaceController::scheduleSave);
  connect(parts_.plots, &PlotArea::tracesChanged, this, &WorkspaceController::scheduleSave);
  connect(parts_.plots, &PlotArea::xAxisModeChanged, this, &WorkspaceController::scheduleSave);
  connect(parts_.plots, &PlotArea::rideOffsetChanged, this, &WorkspaceController::scheduleSave);
  connect(parts_.labelling, &LabellingController::modelChanged, this, &WorkspaceController::scheduleSave);
  for (QDockWidget* dock : parts_.window->findChildren<QDockWidget*>())
    connect(dock->toggleViewAction(), &QAction::triggered, this, &WorkspaceController::scheduleSave);
}

// --- following the rides ---------------------------------------------------------------------

void WorkspaceController::onRideOpened(int id, const QString& path) {
  const OpenRide* open = parts_.rides->find(id);
  // A simulated ride is recorded by onRideSimulated; an estimated one has no file of its own.
  if (!open || records_.contains(id) || !QFileInfo(path).isFile()) return;
  const QString clean = cleanPath(path);
  WorkspaceRide record;
  record.path = clean;
  record.sha256 = QString::fromStdString(open->ride->metadata.source_sha256);
  record.dbc = dbc_for_.take(clean);
  if (!record.dbc.isEmpty()) record.dbc = cleanPath(record.dbc);
  records_.insert(id, record);
  order_.append(id);
  const int index = pendingOf(Pending::Stage::Opening, 0, clean);
  if (index < 0) return;
  pending_[static_cast<std::size_t>(index)].ride_id = id;
  // The saved channel map is announced right after the ride (openedWithChannelMap).
  QTimer::singleShot(0, this, [this, index] { advance(static_cast<std::size_t>(index)); });
}

void WorkspaceController::onRideSimulated(int id, const QString& scenario_file, const QString& vehicle, quint64 seed) {
  if (scenario_file.isEmpty() || !parts_.rides->find(id)) return;  // in no file: listed in not_saved
  const QString clean = cleanPath(scenario_file);
  WorkspaceRide record;
  record.path = clean;
  record.sha256 = fileSha256(clean);
  record.simulation = WorkspaceSimulation{vehicleOf(vehicle), seed};
  const int index = pendingSimulation(clean, record.simulation->vehicle.name, seed);
  records_.insert(id, record);
  order_.append(id);
  if (index < 0) return;
  pending_[static_cast<std::size_t>(index)].ride_id = id;
  QTimer::singleShot(0, this, [this, index] { advance(static_cast<std::size_t>(index)); });
}

void WorkspaceController::onSimulationFailed(const QString& scenario_file, const QString& vehicle, quint64 seed,
                                             const QString& error) {
  if (scenario_file.isEmpty()) return;
  const int index = pendingSimulation(cleanPath(scenario_file), vehicleOf(vehicle).name, seed);
  if (index < 0) return;
  Pending& p = pending_[static_cast<std::size_t>(index)];
  problem(error.isEmpty() ? tr("%1: the simulation was canceled; the simulated ride was not opened").arg(nameOf(p.entry.path))
                          : tr("%1: %2").arg(nameOf(p.entry.path), error));
  unresolved_.push_back(p.entry);
  p.stage = Pending::Stage::Done;
  failEstimatesOf(p.index);
  finishRestore();
}

void WorkspaceController::onRideEstimated(int id, int source, const QString& vehicle) {
  if (!parts_.rides->find(id)) return;
  WorkspaceRide record;
  record.estimate = WorkspaceEstimate{0, vehicleOf(vehicle)};  // `from` is found when saving
  const int index = pendingEstimate(source, record.estimate->vehicle.name);
  records_.insert(id, record);
  estimated_from_.insert(id, source);
  order_.append(id);
  if (index < 0) return;
  pending_[static_cast<std::size_t>(index)].ride_id = id;
  QTimer::singleShot(0, this, [this, index] { advance(static_cast<std::size_t>(index)); });
}

void WorkspaceController::onEstimationFailed(int source, const QString& vehicle, const QString& error) {
  const int index = pendingEstimate(source, vehicleOf(vehicle).name);
  if (index < 0) return;
  Pending& p = pending_[static_cast<std::size_t>(index)];
  problem(error.isEmpty() ? tr("%1: the estimate was canceled; it was not made again").arg(entryName(p.entry))
                          : tr("%1: the estimate could not be made again: %2").arg(entryName(p.entry), error));
  p.stage = Pending::Stage::Done;
  failEstimatesOf(p.index);
  finishRestore();
}

int WorkspaceController::pendingEstimate(int source, const QString& vehicle) const {
  if (!restoring_) return -1;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& p = pending_[i];
    if (p.stage != Pending::Stage::Opening || !p.started || p.ride_id != 0 || !p.entry.estimate ||
        p.entry.estimate->vehicle.name != vehicle)
      continue;
    for (const Pending& from : pending_) {
      if (from.index == static_cast<std::size_t>(p.entry.estimate->from) && from.ride_id == source) return static_cast<int>(i);
    }
  }
  return -1;
}

void WorkspaceController::startEstimatesOf(std::size_t index) {
  int source = 0;
  for (const Pending& p : pending_)
    if (p.index == index) source = p.ride_id;
  for (Pending& p : pending_) {
    if (!p.entry.estimate || p.started || p.stage != Pending::Stage::Opening ||
        static_cast<std::size_t>(p.entry.estimate->from) != index)
      continue;
    p.started = true;
    parts_.ride_controller->analyze(source, p.entry.estimate->vehicle.name);  // as Ride → Estimate customer loads
  }
}

void WorkspaceController::failEstimatesOf(std::size_t index) {
  for (Pending& p : pending_) {
    if (!p.entry.estimate || p.stage != Pending::Stage::Opening || static_cast<std::size_t>(p.entry.estimate->from) != index)
      continue;
    problem(tr("%1: not estimated again, as its ride was not restored").arg(entryName(p.entry)));
    p.stage = Pending::Stage::Done;
    failEstimatesOf(p.index);
  }
}

QString WorkspaceController::entryName(const WorkspaceRide& entry) const {
  if (!entry.estimate) return nameOf(entry.path);
  const std::size_t from = static_cast<std::size_t>(entry.estimate->from);
  return tr("%1 (estimated)").arg(from < opening_.rides.size() ? entryName(opening_.rides[from]) : QString());
}

int WorkspaceController::pendingSimulation(const QString& scenario_file, const QString& vehicle, quint64 seed) const {
  if (!restoring_) return -1;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& p = pending_[i];
    if (p.stage == Pending::Stage::Opening && p.ride_id == 0 && p.entry.simulation && p.entry.path == scenario_file &&
        p.entry.simulation->vehicle.name == vehicle && p.entry.simulation->seed == seed) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void WorkspaceController::onOpenedWithMap(int id, const SavedChannelMap& saved) {
  if (saved.applied() && records_.contains(id)) records_[id].channel_map = QString::fromStdString(saved.map->logger);
}

void WorkspaceController::onReplaced(int old_id, int new_id, Pending::Stage stage) {
  if (records_.contains(old_id)) {
    WorkspaceRide record = records_.value(old_id);
    if (stage == Pending::Stage::Mapping) record.channel_map = parts_.channel_maps->appliedLogger(new_id);
    records_.insert(new_id, record);
    order_.replace(order_.indexOf(old_id), new_id);  // in the place of the ride it replaces
  }
  if (estimated_from_.contains(old_id)) estimated_from_.insert(new_id, estimated_from_.value(old_id));
  for (auto it = estimated_from_.begin(); it != estimated_from_.end(); ++it)
    if (it.value() == old_id) it.value() = new_id;  // an estimate of the ride replaced is one of the new ride
  parts_.plots->setRideOffset(new_id, parts_.plots->rideOffset(old_id));
  const int index = pendingOf(stage, old_id, {});
  if (index < 0) return;
  pending_[static_cast<std::size_t>(index)].ride_id = new_id;
  advance(static_cast<std::size_t>(index));
}

void WorkspaceController::onFailed(Pending::Stage stage, const QString& path, const QString& error) {
  const int index = pendingOf(stage, -1, stage == Pending::Stage::Mapping ? QString() : cleanPath(path));
  if (index < 0) return;
  Pending& p = pending_[static_cast<std::size_t>(index)];
  problem(tr("%1: %2").arg(nameOf(p.entry.path), error));
  if (stage == Pending::Stage::Opening) {
    unresolved_.push_back(p.entry);
    p.stage = Pending::Stage::Done;
    failEstimatesOf(p.index);
    finishRestore();
    return;
  }
  if (records_.contains(p.ride_id)) {  // kept as the workspace had it, to be tried again when it opens next
    if (stage == Pending::Stage::Mapping) records_[p.ride_id].channel_map = p.entry.channel_map;
    if (stage == Pending::Stage::Attaching) records_[p.ride_id].gps = p.entry.gps;
  }
  advance(static_cast<std::size_t>(index));
}

// The pending ride at `stage` with that ride id (-1: any) or that path (empty: any).
int WorkspaceController::pendingOf(Pending::Stage stage, int ride_id, const QString& path) const {
  if (!restoring_) return -1;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& p = pending_[i];
    if (p.stage != stage || (ride_id >= 0 && p.ride_id != ride_id)) continue;
    if (stage == Pending::Stage::Opening && (p.entry.simulation || p.entry.estimate)) continue;  // matched elsewhere
    const QString own = stage == Pending::Stage::Attaching && p.entry.gps ? p.entry.gps->path : p.entry.path;
    if (path.isEmpty() || own == path) return static_cast<int>(i);
  }
  return -1;
}

// --- opening -----------------------------------------------------------------------------------

bool WorkspaceController::open(const QString& path, QString* error) {
  Workspace w;
  try {
    w = loadWorkspaceFile(path);
  } catch (const ImportError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  saveNow();  // the workspace so far, before it is replaced
  autosave_->stop();
  hold_autosave_ = false;
  restoring_ = true;
  path_ = cleanPath(path) == cleanPath(autosavePath()) ? QString() : cleanPath(path);
  if (!path_.isEmpty()) addRecentWorkspace(path_);
  opening_ = w;
  pending_.clear();
  problems_.clear();
  unresolved_.clear();
  for (int id : parts_.rides->ids()) parts_.rides->remove(id);
  if (!w.window_geometry.isEmpty()) parts_.window->restoreGeometry(w.window_geometry);
  if (!w.window_state.isEmpty()) parts_.window->restoreState(w.window_state);
  QString step_error;
  if (!w.labels.isEmpty() && !parts_.labelling->openLabels(w.labels, &step_error)) problem(step_error);
  if (!w.impact_model.isEmpty() && !parts_.labelling->useModelFile(w.impact_model, &step_error)) problem(step_error);
  vehicle_ = w.vehicle;
  std::vector<bool> restoring(w.rides.size(), false);
  for (std::size_t i = 0; i < w.rides.size(); ++i) {
    const WorkspaceRide& entry = w.rides[i];
    if (entry.estimate) {  // estimated again once its ride is restored (startEstimatesOf)
      if (restoring[static_cast<std::size_t>(entry.estimate->from)]) {
        pending_.push_back(Pending{entry, 0, Pending::Stage::Opening, i});
        restoring[i] = true;
      } else {
        problem(tr("%1: not estimated again, as its ride was not restored").arg(entryName(entry)));
      }
      continue;
    }
    if (!QFileInfo(entry.path).isFile()) {
      problem(entry.simulation ? tr("%1: the scenario file is missing; the simulated ride was not opened").arg(entry.path)
                               : tr("%1: the ride's file is missing; it was not opened").arg(entry.path));
    } else if (fileSha256(entry.path) != entry.sha256) {
      problem(entry.simulation
                  ? tr("%1: the scenario file changed since the workspace was saved (sha256 %2 then); the simulated "
                       "ride was not opened")
                        .arg(entry.path, entry.sha256.left(12))
                  : tr("%1: the file changed since the workspace was saved (sha256 %2 then); it was not opened")
                        .arg(entry.path, entry.sha256.left(12)));
    } else {
      pending_.push_back(Pending{entry, 0, Pending::Stage::Opening, i});
      restoring[i] = true;
      continue;
    }
    unresolved_.push_back(entry);
  }
  // Opened one after another, so that each ride's file is told apart by its path; a simulated
  // ride is simulated again from its scenario file, vehicle and seed, in the worker thread.
  std::vector<WorkspaceRide> opens;
  for (const Pending& p : pending_) opens.push_back(p.entry);
  for (const WorkspaceRide& ride : opens) {
    if (ride.estimate) continue;
    if (ride.simulation) {
      parts_.ride_controller->simulateFile(ride.path, ride.simulation->vehicle.name, ride.simulation->seed);
    } else {
      parts_.open_ride(ride.path, ride.dbc);
    }
  }
  if (pending_.empty()) QTimer::singleShot(0, this, &WorkspaceController::finishRestore);
  return true;
}

void WorkspaceController::advance(std::size_t index) {
  Pending& p = pending_[index];
  if (p.stage == Pending::Stage::Opening) {
    p.stage = Pending::Stage::Mapping;
    const QString applied = records_.value(p.ride_id).channel_map;
    if (p.entry.channel_map != applied) {
      if (p.entry.channel_map.isEmpty()) {
        problem(tr("%1 opened with the channel map of logger %2, which the workspace did not use")
                    .arg(nameOf(p.entry.path), applied));
      } else {
        for (const ChannelMap& map : ChannelMapController::store().all()) {
          if (QString::fromStdString(map.logger) != p.entry.channel_map) continue;
          parts_.channel_maps->apply(p.ride_id, map);
          return;  // on in onReplaced or onFailed
        }
        problem(tr("%1: the channel map of logger %2 is no longer saved")
                    .arg(nameOf(p.entry.path), p.entry.channel_map));
        if (records_.contains(p.ride_id)) records_[p.ride_id].channel_map = p.entry.channel_map;
      }
    }
  }
  if (p.stage == Pending::Stage::Mapping) {
    p.stage = Pending::Stage::Attaching;
    if (p.entry.gps) {
      parts_.gps->attachAt(p.ride_id, p.entry.gps->path, p.entry.gps->offset_s);
      return;
    }
  }
  if (p.stage == Pending::Stage::Attaching) {
    p.stage = Pending::Stage::Done;
    parts_.plots->setRideOffset(p.ride_id, {p.entry.time_offset_s, p.entry.distance_offset_m});
    startEstimatesOf(p.index);
  }
  finishRestore();
}

void WorkspaceController::finishRestore() {
  if (!restoring_) return;
  for (const Pending& p : pending_)
    if (p.stage != Pending::Stage::Done) return;
  // The plots, each trace of the ride its index names.
  std::vector<int> ids(opening_.rides.size(), 0);
  for (const Pending& p : pending_)
    if (records_.contains(p.ride_id)) ids[p.index] = p.ride_id;
  // In the workspace's order, whichever file finished loading first.
  QList<int> order;
  for (int id : ids)
    if (id != 0) order.append(id);
  for (int id : std::as_const(order_))
    if (!order.contains(id)) order.append(id);
  order_ = order;
  if (!opening_.layout.isEmpty()) {
    QString error;
    const PlotLayout layout = layoutFromJson(opening_.layout, &error);
    if (!error.isEmpty()) problem(tr("%1: layout: %2").arg(nameOf(path_), error));
    parts_.plots->clear();
    parts_.plots->setXAxisMode(layout.x_axis);
    for (qsizetype i = 0; i < layout.plots.size(); ++i) {
      const int plot = parts_.plots->addPlot();
      const std::vector<int>& rides = opening_.layout_rides[static_cast<std::size_t>(i)];
      for (qsizetype j = 0; j < layout.plots[i].size(); ++j) {
        const int id = ids[static_cast<std::size_t>(rides[static_cast<std::size_t>(j)])];
        if (id != 0 && !parts_.plots->addTrace(plot, TraceRef{id, layout.plots[i][j]})) {
          problem(tr("%1 has no channel %2").arg(parts_.rides->find(id)->name, layout.plots[i][j]));
        }
      }
    }
    parts_.plots->fitAll();
  }
  if (!opening_.window_state.isEmpty()) parts_.window->restoreState(opening_.window_state);
  restoring_ = false;
  dirty_ = false;
  pending_.clear();
  Q_EMIT restored(problems_);
  if (problems_.isEmpty()) return;
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Workspace not fully restored"),
                              tr("Not everything of the workspace could be restored."), QMessageBox::Ok, parts_.window);
  box->setInformativeText(problems_.join(QLatin1Char('\n')));
  box->setObjectName(QStringLiteral("WorkspaceProblemsDialog"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void WorkspaceController::problem(const QString& text) { problems_.append(text); }

// --- saving ------------------------------------------------------------------------------------

Workspace WorkspaceController::current() const {
  Workspace w;
  QHash<int, int> index_of;
  for (int id : order_) {
    if (!parts_.rides->find(id)) continue;
    WorkspaceRide ride = records_.value(id);
    if (ride.estimate) {
      const int source = estimated_from_.value(id);
      if (!index_of.contains(source)) continue;  // its ride is not saved: in not_saved
      ride.estimate->from = index_of.value(source);
    }
    const PlotArea::RideOffset offset = parts_.plots->rideOffset(id);
    ride.time_offset_s = offset.time_s;
    ride.distance_offset_m = offset.distance_m;
    index_of.insert(id, static_cast<int>(w.rides.size()));
    w.rides.push_back(ride);
  }
  w.rides.insert(w.rides.end(), unresolved_.begin(), unresolved_.end());
  PlotLayout layout;
  layout.x_axis = parts_.plots->xAxisMode();
  for (int p = 0; p < parts_.plots->plotCount(); ++p) {
    QStringList channels;
    std::vector<int> rides;
    for (const TraceRef& t : parts_.plots->traces(p)) {
      if (!index_of.contains(t.ride_id)) continue;  // of a ride without a file
      channels.append(t.channel);
      rides.push_back(index_of.value(t.ride_id));
    }
    layout.plots.append(channels);
    w.layout_rides.push_back(rides);
  }
  w.layout = layoutToJson(layout);
  w.window_state = parts_.window->saveState();
  w.window_geometry = parts_.window->saveGeometry();
  w.labels = parts_.labelling->labelsPath();
  w.vehicle = vehicle_;
  w.impact_model = parts_.labelling->modelPath();
  w.not_saved = notSaved(index_of);
  return w;
}

QStringList WorkspaceController::notSaved(const QHash<int, int>& saved) const {
  QStringList out;
  for (int id : parts_.rides->ids()) {
    const OpenRide* open = parts_.rides->find(id);
    if (!open || saved.contains(id)) continue;
    out.append(open->analysis
                   ? tr("%1: estimated from a ride the workspace does not hold; it is not saved").arg(open->name)
                   : tr("%1: simulated from a scenario that is in no file; save the scenario and simulate it from "
                        "its file to keep the ride")
                         .arg(open->name));
  }
  return out;
}

bool WorkspaceController::saveAs(const QString& path, QString* error) {
  const QString previous = path_;
  path_ = cleanPath(path);
  warned_not_saved_.clear();  // saved by hand: told again what is left out
  if (!saveNow(error)) {
    path_ = previous;
    return false;
  }
  addRecentWorkspace(path_);
  return true;
}

bool WorkspaceController::saveNow(QString* error) {
  autosave_->stop();
  if (restoring_) return true;  // the file holds the workspace being restored
  const QString target = path_.isEmpty() ? autosavePath() : path_;
  // Without a file: not over a crash's autosave before it is restored, not over another window's.
  if (path_.isEmpty() && (hold_autosave_ || !lock_->isLocked())) return true;
  const Workspace w = current();
  try {
    saveWorkspaceFile(target, w);
  } catch (const WriteError& e) {
    const QString text = tr("The workspace could not be saved: %1").arg(QString::fromStdString(e.what()));
    if (error) *error = text;
    Q_EMIT message(text);
    return false;
  }
  dirty_ = false;
  if (w.not_saved != warned_not_saved_) {  // told once, not at every autosave
    warned_not_saved_ = w.not_saved;
    if (!w.not_saved.isEmpty()) {
      Q_EMIT message(tr("Not saved in the workspace: %1").arg(w.not_saved.join(QStringLiteral("; "))));
    }
  }
  Q_EMIT saved(target);
  return true;
}

void WorkspaceController::scheduleSave() {
  if (restoring_) return;
  dirty_ = true;
  autosave_->start();  // restarted by every change: about two seconds after the last one
}

void WorkspaceController::setAutosaveDelay(int ms) { autosave_->setInterval(ms); }

QString WorkspaceController::autosavePath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave.rsw");
}

void WorkspaceController::offerCrashRestore() {
  if (!crashed_) return;
  crashed_ = false;
  const auto answer = QMessageBox::question(
      parts_.window, tr("Restore the workspace?"),
      tr("ridescope did not close properly last time. Restore the workspace it saved automatically?"));
  hold_autosave_ = false;
  QString error;
  if (answer == QMessageBox::Yes && !open(autosavePath(), &error)) {
    QMessageBox::warning(parts_.window, tr("Cannot restore the workspace"), error);
  }
}

void WorkspaceController::close() {
  saveNow();
  lock_->unlock();
}

// --- vehicle and menus -------------------------------------------------------------------------

QString WorkspaceController::vehicleForAnalysis() const {
  return vehicle_ ? vehicle_->name : QStringLiteral("reference");
}

void WorkspaceController::setVehicle(const WorkspaceVehicle& vehicle) {
  vehicle_ = vehicle;
  scheduleSave();
}

void WorkspaceController::fillFileMenu(QMenu* menu) {
  menu->addAction(tr("Save &workspace"), this, [this] {
    if (path_.isEmpty()) {
      saveAsDialog();
      return;
    }
    QString error;
    if (!saveNow(&error)) QMessageBox::warning(parts_.window, tr("Cannot save the workspace"), error);
  })->setShortcut(QKeySequence::Save);
  menu->addAction(tr("Save workspace &as…"), this, &WorkspaceController::saveAsDialog);
  menu->addAction(tr("Open wor&kspace…"), this, &WorkspaceController::openDialog);
  QMenu* recent = menu->addMenu(tr("Recent workspa&ces"));
  connect(menu, &QMenu::aboutToShow, this, [this, recent] { rebuildRecentMenu(recent); });
  rebuildRecentMenu(recent);
}

void WorkspaceController::rebuildRecentMenu(QMenu* menu) {
  menu->clear();
  const QStringList files = kRecentWorkspaces.value();
  for (const QString& f : files) {
    menu->addAction(nameOf(f), this, [this, f] {
      QString error;
      if (!open(f, &error)) QMessageBox::warning(parts_.window, tr("Cannot open the workspace"), error);
    })->setToolTip(f);
  }
  menu->setEnabled(!files.isEmpty());
}

void WorkspaceController::saveAsDialog() {
  QString path = QFileDialog::getSaveFileName(parts_.window, tr("Save workspace"), Settings::last_folder.value(),
                                              tr("Workspaces (*.rsw)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".rsw");
  QString error;
  if (!saveAs(path, &error)) QMessageBox::warning(parts_.window, tr("Cannot save the workspace"), error);
}

void WorkspaceController::openDialog() {
  const QString path = QFileDialog::getOpenFileName(parts_.window, tr("Open workspace"), Settings::last_folder.value(),
                                                    tr("Workspaces (*.rsw);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!open(path, &error)) QMessageBox::warning(parts_.window, tr("Cannot open the workspace"), error);
}

void WorkspaceController::fillVehicleMenu(QMenu* menu) {
  auto* group = new QActionGroup(menu);
  auto check = [this, group] {
    for (QAction* a : group->actions()) a->setChecked(a->data().toString() == vehicleForAnalysis());
  };
  for (const std::string& preset : vehiclePresets()) {
    const QString name = QString::fromStdString(preset);
    QAction* a = menu->addAction(name, this, [this, name] { setVehicle({WorkspaceVehicle::Kind::Preset, name}); });
    a->setCheckable(true);
    a->setData(name);
    group->addAction(a);
  }
  menu->addSeparator();
  menu->addAction(tr("Vehicle &file…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(parts_.window, tr("Vehicle file"), Settings::last_folder.value(),
                                                      tr("Vehicles (*.json);;All files (*)"));
    if (!path.isEmpty()) setVehicle({WorkspaceVehicle::Kind::File, cleanPath(path)});
  });
  connect(menu, &QMenu::aboutToShow, this, check);
  check();
}

}  // namespace ridescope
