#include "app/labelling_controller.h"

#include "app/settings.h"
#include "app/training_dialog.h"
#include "app/ride_controller.h"
#include "importers/atomic_file.h"
#include "importers/bundled_impact_model.h"
#include "importers/impact_model_file.h"
#include "widgets/labelling_dock.h"
#include "widgets/labelling_markers.h"
#include "widgets/labelling_palette.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTime>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {

// One labelling action: the event at t_s of one ride goes from `before` to `after` (either
// may be none: a new label, a removal). Undo puts back `before` exactly; a ride entry the
// command made is taken out again.
class LabelCommand : public QUndoCommand {
 public:
  LabelCommand(LabellingController* c, std::string sha256, std::string path, double t_s,
               std::optional<ImpactLabel> before, std::optional<ImpactLabel> after, bool makes_ride, const QString& text)
      : QUndoCommand(text),
        c_(c),
        sha256_(std::move(sha256)),
        path_(std::move(path)),
        t_s_(t_s),
        before_(std::move(before)),
        after_(std::move(after)),
        makes_ride_(makes_ride) {}
  void redo() override { c_->apply(sha256_, path_, t_s_, after_, false); }
  void undo() override { c_->apply(sha256_, path_, t_s_, before_, makes_ride_); }

 private:
  LabellingController* c_;
  std::string sha256_, path_;
  double t_s_;
  std::optional<ImpactLabel> before_, after_;
  bool makes_ride_;
};

namespace {

std::string spath(const QString& s) { return QFile::encodeName(s).toStdString(); }

QString defaultLabelsPath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("labels.json"));
}

QString defaultAuthor() {
  QString user = qEnvironmentVariable("USER");
  if (user.isEmpty()) user = qEnvironmentVariable("USERNAME");
  return user;
}

bool canLabel(const OpenRide& open) { return open.ride && open.ride->has("omega_ft") && open.ride->has("s_ft"); }

}  // namespace

LabellingController::LabellingController(RideCollection* rides, RideController* ride_controller, PlotArea* plots,
                                         LabellingDock* dock, QObject* parent)
    : QObject(parent),
      rides_(rides),
      ride_controller_(ride_controller),
      plots_(plots),
      dock_(dock),
      markers_(new LabellingMarkers(plots, rides, this)),
      undo_(new QUndoStack(this)),
      autosave_(new QTimer(this)) {
  autosave_->setSingleShot(true);
  autosave_->setInterval(1000);
  connect(autosave_, &QTimer::timeout, this, [this] { saveNow(); });
  threshold_ = Settings::label_threshold_z.value();
  author_ = Settings::label_author.value();
  if (author_.isEmpty()) author_ = defaultAuthor();
  createActions();
  dock_->setThreshold(threshold_);
  dock_->setAuthor(author_);
  dock_->setActions({{action(Action::Service), action(Action::Mild), action(Action::Severe), action(Action::Remove)},
                     {action(Action::Previous), action(Action::Next), action(Action::Undo), action(Action::Redo),
                      action(Action::Train)}});

  connect(dock_, &LabellingDock::rideChosen, this, &LabellingController::setRide);
  connect(dock_, &LabellingDock::thresholdChanged, this, &LabellingController::setThreshold);
  connect(dock_, &LabellingDock::authorChanged, this, &LabellingController::setAuthor);
  connect(dock_, &LabellingDock::currentRowChanged, this, &LabellingController::onRowChanged);
  connect(dock_, &LabellingDock::newVersionRequested, this, [this] {
    const std::string sha = rideSha256();
    if (sha.empty()) return;
    anew_.insert(sha);
    refreshState();
    rebuildRows();
    refreshMarkers();
  });
  connect(rides_, &RideCollection::rideAdded, this, [this](int id) {
    refreshRides();
    const OpenRide* open = rides_->find(id);
    if (open && canLabel(*open)) setRide(id);  // the ride opened last, as the window shows it
  });
  connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
    if (id == ride_id_) {
      ride_id_ = 0;
      const QList<int> ids = rides_->ids();
      for (auto it = ids.rbegin(); it != ids.rend(); ++it) {
        if (const OpenRide* o = rides_->find(*it); o && canLabel(*o)) {
          setRide(*it);
          break;
        }
      }
      if (ride_id_ == 0) setRide(0);
    }
    refreshRides();
  });
  connect(undo_, &QUndoStack::cleanChanged, this, [this](bool) { refreshState(); });
  if (ride_controller_) {
    // A re-analysed ride takes the place of the one it was analysed as before.
    connect(ride_controller_, &RideController::rideOpened, this, [this](int id, const QString&) {
      const OpenRide* open = rides_->find(id);
      if (!open || !open->analysis || !open->ride) return;
      const auto key = std::pair{open->ride->metadata.source_path, open->ride->metadata.source_sha256};
      const auto it = replacing_.find(key);
      if (it == replacing_.end()) return;
      const int old_id = it->second;
      replacing_.erase(it);
      rides_->remove(old_id);
      Q_EMIT redetected(old_id, id);
    });
  }
  try {
    model_ = bundledImpactModel();
    model_name_ = tr("bundled model");
  } catch (const ImportError&) {
    // Without it the candidates come from the threshold alone.
  }

  QString path = Settings::labels_file.value();
  if (path.isEmpty()) path = defaultLabelsPath();
  QString error;
  if (!openLabels(path, &error)) {
    path_.clear();
    refreshState();
    dock_->setStatus(tr("Not read: %1").arg(error), true);
  }
  refreshRides();
}

LabellingController::~LabellingController() {
  // The window's other parts may be gone already: write, touch nothing else.
  autosave_->stop();
  if (!dirty_ || path_.isEmpty()) return;
  try {
    saveLabelsFile(spath(path_), set_);
  } catch (const WriteError&) {
    // Nowhere left to tell it; the file keeps its last complete version.
  }
}

// --- the labels file -------------------------------------------------------------------------

bool LabellingController::openLabels(const QString& path, QString* error) {
  saveNow();
  LabelSet loaded;
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (QFileInfo::exists(absolute)) {
    try {
      loaded = loadLabelsFile(spath(absolute));
    } catch (const ImportError& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  path_ = absolute;
  set_ = std::move(loaded);
  dirty_ = false;
  save_error_.clear();
  undo_->clear();
  anew_.clear();
  Settings::labels_file.setValue(path_);
  setRide(ride_id_);
  Q_EMIT labelsChanged();
  return true;
}

bool LabellingController::saveLabelsAs(const QString& path, QString* error) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  try {
    saveLabelsFile(spath(absolute), set_);
  } catch (const WriteError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  path_ = absolute;
  dirty_ = false;
  save_error_.clear();
  autosave_->stop();
  Settings::labels_file.setValue(path_);
  refreshState();
  Q_EMIT saved(path_);
  return true;
}

bool LabellingController::saveNow(QString* error) {
  autosave_->stop();
  if (!dirty_) return true;
  if (path_.isEmpty()) {
    save_error_ = tr("no labels file: choose one with Save labels as…");
    if (error) *error = save_error_;
    refreshState();
    return false;
  }
  try {
    saveLabelsFile(spath(path_), set_);
  } catch (const WriteError& e) {
    save_error_ = QString::fromStdString(e.what());
    if (error) *error = save_error_;
    refreshState();
    Q_EMIT saveFailed(save_error_);
    return false;
  }
  dirty_ = false;
  save_error_.clear();
  refreshState();
  Q_EMIT saved(path_);
  return true;
}

void LabellingController::setAutosaveDelay(int ms) { autosave_->setInterval(ms); }

void LabellingController::scheduleSave() {
  dirty_ = true;
  autosave_->start();  // restarted by every change: about a second after the last one
  refreshState();
}

// --- the shown ride --------------------------------------------------------------------------

std::string LabellingController::rideSha256() const {
  const OpenRide* open = rides_->find(ride_id_);
  return open && open->ride ? open->ride->metadata.source_sha256 : std::string();
}

std::string LabellingController::ridePath() const {
  const OpenRide* open = rides_->find(ride_id_);
  if (!open || !open->ride) return {};
  const QString path = QFile::decodeName(QByteArray::fromStdString(open->ride->metadata.source_path));
  return spath(QDir::cleanPath(QFileInfo(path).absoluteFilePath()));
}

int LabellingController::shownEntry() const {
  const std::string sha = rideSha256();
  if (sha.empty()) return -1;
  if (match_ == RideMatch::Changed && anew_.count(sha)) return set_.indexOf(sha);
  const RideLookup found = set_.lookup(ridePath(), sha);
  return found.match == RideMatch::None ? -1 : static_cast<int>(found.index);
}

bool LabellingController::editable() const {
  if (path_.isEmpty() || rideSha256().empty()) return false;
  return match_ != RideMatch::Changed || anew_.count(rideSha256()) > 0;
}

std::vector<ImpactLabel> LabellingController::rideLabels() const {
  const int entry = shownEntry();
  return entry < 0 ? std::vector<ImpactLabel>{} : set_.rides[static_cast<std::size_t>(entry)].events;
}

void LabellingController::setRide(int ride_id) {
  const OpenRide* open = rides_->find(ride_id);
  ride_id_ = open ? ride_id : 0;
  match_ = RideMatch::None;
  if (open && open->ride) match_ = set_.lookup(ridePath(), rideSha256()).match;
  markers_->setRide(ride_id_);
  recompute();
  refreshRides();
}

void LabellingController::refreshRides() {
  QList<QPair<int, QString>> list;
  for (int id : rides_->ids()) {
    if (const OpenRide* o = rides_->find(id); o && canLabel(*o)) list.append({id, o->name});
  }
  dock_->setRides(list, ride_id_);
}

// --- candidates ------------------------------------------------------------------------------

double LabellingController::tolerance_s() const {
  return 0.5 * (model_ ? model_->tuning.window_s : impact::ImpactTuning{}.window_s);
}

void LabellingController::setThreshold(double z) {
  if (z == threshold_) return;
  threshold_ = z;
  Settings::label_threshold_z.setValue(z);
  dock_->setThreshold(z);
  recompute();
}

void LabellingController::setAuthor(const QString& author) {
  author_ = author.trimmed();
  Settings::label_author.setValue(author_);
  if (dock_->author() != author) dock_->setAuthor(author_);
}

void LabellingController::setModel(std::shared_ptr<const impact::ImpactModel> model, const QString& name) {
  model_ = std::move(model);
  model_name_ = model_ ? name : QString();
  model_path_.clear();
  recompute();
  Q_EMIT modelChanged();
}

int LabellingController::redetectOpenRides(std::shared_ptr<const impact::ImpactModel> model) {
  if (!ride_controller_ || !model) return 0;
  int started = 0;
  const QList<int> ids = rides_->ids();
  for (int analysed : ids) {
    const OpenRide* open = rides_->find(analysed);
    if (!open || !open->analysis || !open->ride) continue;
    const RideMetadata& m = open->ride->metadata;
    // The ride as loaded that it was analysed from.
    for (int source : ids) {
      const OpenRide* s = rides_->find(source);
      if (!s || s->analysis || !s->ride || s->ride->metadata.source_path != m.source_path ||
          s->ride->metadata.source_sha256 != m.source_sha256)
        continue;
      replacing_[{m.source_path, m.source_sha256}] = analysed;
      ride_controller_->analyze(source, QStringLiteral("reference"), model);
      ++started;
      break;
    }
  }
  if (started == 0) Q_EMIT message(tr("No analysed ride is open to detect its special events again"));
  return started;
}

void LabellingController::recompute() {
  search_ = {};
  problem_.clear();
  const OpenRide* open = rides_->find(ride_id_);
  if (open && open->ride) {
    try {
      const impact::SampledSignals signals = impact::sampleImpactSignals(*open->ride);
      search_ = impact::findLabelCandidates(signals.view(), model_.get(), {threshold_},
                                            model_ ? model_->tuning : impact::ImpactTuning{});
      problem_ = QString::fromStdString(search_.problem);
    } catch (const std::invalid_argument& e) {
      problem_ = QString::fromStdString(e.what());
    }
  }
  rebuildRows();
  refreshMarkers();
  refreshState();
}

void LabellingController::rebuildRows() {
  std::vector<LabellingRow> rows;
  for (const impact::LabelCandidate& c : search_.candidates) {
    const impact::ReviewWindow& w = search_.windows[c.window];
    LabellingRow r;
    r.t_s = c.t_s;
    r.t_start_s = c.t_start_s;
    r.t_end_s = c.t_end_s;
    r.candidate = true;
    r.above_threshold = c.above_threshold;
    r.flagged = c.flagged;
    r.x = w.x;
    r.prediction = w.prediction;
    rows.push_back(r);
  }
  // Each label to the candidate whose peak lies within half a window, else a row of its own.
  const double tol = tolerance_s();
  for (const ImpactLabel& label : rideLabels()) {
    LabellingRow* best = nullptr;
    for (LabellingRow& r : rows) {
      if (!r.candidate || r.label) continue;
      if (std::abs(r.t_s - label.t_s) <= tol && (!best || std::abs(r.t_s - label.t_s) < std::abs(best->t_s - label.t_s)))
        best = &r;
    }
    if (best) {
      best->label = label;
      continue;
    }
    LabellingRow r;
    r.t_s = label.t_s;
    r.t_start_s = label.t_s - tol;
    r.t_end_s = label.t_s + tol;
    r.x = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (const impact::ReviewWindow* w = search_.nearestPeak(label.t_s, tol)) {
      r.x = w->x;
      r.prediction = w->prediction;
      r.t_start_s = w->window.t_start_s;
      r.t_end_s = w->window.t_end_s;
    }
    r.label = label;
    rows.push_back(r);
  }
  std::sort(rows.begin(), rows.end(), [](const LabellingRow& a, const LabellingRow& b) { return a.t_s < b.t_s; });
  dock_->candidates()->setRows(std::move(rows));
  dock_->candidates()->setReadOnly(!editable());
  markers_->setWindow(std::nullopt);
}

void LabellingController::refreshMarkers() { markers_->setLabels(rideLabels(), !editable()); }

void LabellingController::refreshState() {
  const OpenRide* open = rides_->find(ride_id_);
  // The file and its save state.
  dock_->setFileText(path_.isEmpty() ? tr("none") : QDir::toNativeSeparators(path_));
  if (!save_error_.isEmpty()) {
    dock_->setStatus(tr("Not saved: %1").arg(save_error_), true);
  } else if (dirty_) {
    dock_->setStatus(tr("Saving…"), false);
  } else if (!path_.isEmpty()) {
    dock_->setStatus(tr("Saved: %1 of %2").arg(tr("%n label(s)", "", static_cast<int>(set_.eventCount())),
                                                  tr("%n ride(s)", "", static_cast<int>(set_.rides.size()))),
                     false);
  } else {
    dock_->setStatus({}, false);
  }
  // Why the ride takes no labels.
  QString warning;
  bool offer = false;
  if (open && open->ride) {
    const std::string sha = rideSha256();
    if (sha.empty()) {
      warning = tr("%1 was not opened from a file: only a ride file can be labelled (its labels name the file and "
                   "its sha256).")
                    .arg(open->name);
    } else if (match_ == RideMatch::Changed && !anew_.count(sha)) {
      const RideLookup old = set_.lookup(ridePath(), sha);
      const LabelledRide& entry = set_.rides[old.index];
      warning = tr("%1 has changed since it was labelled (its sha256 is now %2…, the labels are of %3…). Its %n "
                   "label(s) are shown read-only and are not attached to the changed file.",
                   "", static_cast<int>(entry.events.size()))
                    .arg(open->name, QString::fromStdString(sha.substr(0, 12)),
                         QString::fromStdString(entry.sha256.substr(0, 12)));
      offer = true;
    } else if (!problem_.isEmpty()) {
      warning = tr("No candidates: %1").arg(problem_);
    }
  }
  dock_->setWarning(warning, offer);
  // The list's summary.
  const auto& rows = dock_->candidates()->rows();
  const auto labelled = std::count_if(rows.begin(), rows.end(), [](const LabellingRow& r) { return r.label.has_value(); });
  dock_->setSummary(open ? tr("%1 candidates, %2 labelled").arg(search_.candidates.size()).arg(labelled) : QString());
  const bool can = editable();
  for (Action a : {Action::Service, Action::Mild, Action::Severe, Action::Remove}) action(a)->setEnabled(can && open);
}

// --- labelling -------------------------------------------------------------------------------

void LabellingController::label(impact::ImpactClass c) {
  if (!rides_->find(ride_id_)) return;
  if (!editable()) {
    Q_EMIT message(tr("This ride's labels are read-only"));
    return;
  }
  LabellingCandidateModel* model = dock_->candidates();
  int row = dock_->currentRow();
  if (row < 0) {
    // No candidate selected: the strongest window holding the plots' cursor.
    const OpenRide* open = rides_->find(ride_id_);
    const double t = plots_ && open ? plots_->rideTime(ride_id_, plots_->cursorX()) : std::nan("");  // the ride's own time
    if (!std::isfinite(t)) {
      Q_EMIT message(tr("Select a candidate or place the cursor on the plots first"));
      return;
    }
    const impact::ReviewWindow* at = nullptr;
    for (const impact::ReviewWindow& w : search_.windows) {
      if (w.window.t_start_s > t) break;
      if (w.window.t_end_s >= t && (!at || w.x[0] + w.x[1] > at->x[0] + at->x[1])) at = &w;
    }
    const double peak = at ? at->window.t_peak_s : t;
    row = model->rowAt(peak, tolerance_s());
    if (row < 0) {
      LabellingRow r;
      r.t_s = peak;
      r.t_start_s = at ? at->window.t_start_s : t - tolerance_s();
      r.t_end_s = at ? at->window.t_end_s : t + tolerance_s();
      r.x = at ? at->x : impact::Features{std::nan(""), std::nan("")};
      if (at) r.prediction = at->prediction;
      row = model->addRow(r);
    }
    dock_->selectRow(row);
  }
  const LabellingRow& r = *model->row(row);
  if (r.label && r.label->label == c) {  // already so: nothing to undo, on to the next
    dock_->selectNext();
    return;
  }
  const double t = r.label ? r.label->t_s : r.t_s;
  const ImpactLabel after{t, c, author_.toStdString(), currentLabelTimestamp()};
  const std::string sha = rideSha256();
  const QString when = QLocale().toString(t, 'f', 2);
  const QString text = r.label ? tr("Relabel %1 s as %2").arg(when, ImpactClassNames::tag(c))
                               : tr("Label %1 s as %2").arg(when, ImpactClassNames::tag(c));
  undo_->push(new LabelCommand(this, sha, ridePath(), t, r.label, after, set_.indexOf(sha) < 0, text));
  dock_->selectNext();
}

void LabellingController::removeLabel() {
  if (!editable()) return;
  const int row = dock_->currentRow();
  const LabellingRow* r = dock_->candidates()->row(row);
  if (!r || !r->label) return;
  const QString text = tr("Remove the label at %1 s").arg(QLocale().toString(r->label->t_s, 'f', 2));
  undo_->push(new LabelCommand(this, rideSha256(), ridePath(), r->label->t_s, r->label, std::nullopt, false, text));
}

void LabellingController::apply(const std::string& sha256, const std::string& path, double t_s,
                                const std::optional<ImpactLabel>& label, bool drop_empty_ride) {
  if (label) {
    set_.put(path, sha256, *label);
  } else {
    set_.remove(sha256, t_s, drop_empty_ride);
  }
  if (!rideSha256().empty() && sha256 == rideSha256()) {
    if (match_ == RideMatch::None) match_ = RideMatch::Same;
    if (set_.indexOf(sha256) < 0 && match_ == RideMatch::Same) match_ = set_.lookup(ridePath(), sha256).match;
    LabellingCandidateModel* model = dock_->candidates();
    int row = model->rowAt(t_s, tolerance_s());
    if (row >= 0) {
      model->setLabel(row, label);
    } else if (label) {
      LabellingRow r;
      r.t_s = t_s;
      r.t_start_s = t_s - tolerance_s();
      r.t_end_s = t_s + tolerance_s();
      r.x = {std::nan(""), std::nan("")};
      if (const impact::ReviewWindow* w = search_.nearestPeak(t_s, tolerance_s())) {
        r.x = w->x;
        r.prediction = w->prediction;
        r.t_start_s = w->window.t_start_s;
        r.t_end_s = w->window.t_end_s;
      }
      r.label = label;
      model->addRow(r);
    }
    refreshMarkers();
  } else {
    Q_EMIT message(tr("Changed a label of %1").arg(QFileInfo(QFile::decodeName(QByteArray::fromStdString(path))).fileName()));
  }
  scheduleSave();
  Q_EMIT labelsChanged();
}

void LabellingController::next() { dock_->selectNext(); }
void LabellingController::previous() { dock_->selectPrevious(); }

void LabellingController::onRowChanged(int row) {
  const LabellingRow* r = dock_->candidates()->row(row);
  if (!r) {
    markers_->setWindow(std::nullopt);
    return;
  }
  markers_->setWindow(std::pair{r->t_start_s, r->t_end_s});
  focusTime(r->label ? r->label->t_s : r->t_s);
}

void LabellingController::focusTime(double t_s) {
  const OpenRide* open = rides_->find(ride_id_);
  if (!open || !plots_) return;
  // Keep the span of time the plots show when it suits a window (2 … 30 s), else show 8 s.
  const auto [lo, hi] = plots_->xRange();
  double span_s = plots_->rideTime(ride_id_, hi) - plots_->rideTime(ride_id_, lo);
  if (!std::isfinite(span_s) || span_s < 2.0 || span_s > 30.0) span_s = 8.0;
  plots_->setXRange(plots_->plotX(ride_id_, t_s - 0.5 * span_s), plots_->plotX(ride_id_, t_s + 0.5 * span_s));
  plots_->setCursorX(plots_->plotX(ride_id_, t_s));
}

// --- actions ---------------------------------------------------------------------------------

QAction* LabellingController::action(Action a) const {
  const auto it = actions_.find(a);
  return it == actions_.end() ? nullptr : it->second;
}

void LabellingController::createActions() {
  const auto add = [this](Action a, const QString& text, const QKeySequence& key, auto slot) {
    auto* act = new QAction(text, this);
    if (!key.isEmpty()) act->setShortcut(key);
    connect(act, &QAction::triggered, this, slot);
    actions_[a] = act;
    return act;
  };
  add(Action::Service, tr("Service load"), QKeySequence(Qt::Key_0), [this] { label(impact::ImpactClass::Service); })
      ->setToolTip(tr("Label the selected window a service load (0)"));
  add(Action::Mild, tr("Mild"), QKeySequence(Qt::Key_1), [this] { label(impact::ImpactClass::Mild); })
      ->setToolTip(tr("Label the selected window a mild special event (1)"));
  add(Action::Severe, tr("Severe"), QKeySequence(Qt::Key_2), [this] { label(impact::ImpactClass::Severe); })
      ->setToolTip(tr("Label the selected window a severe special event (2)"));
  add(Action::Remove, tr("Remove label"), QKeySequence::Delete, [this] { removeLabel(); })
      ->setToolTip(tr("Remove the label of the selected window (Delete)"));
  add(Action::Next, tr("Next"), QKeySequence(Qt::Key_N), [this] { next(); })->setToolTip(tr("The next candidate (N)"));
  add(Action::Previous, tr("Previous"), QKeySequence(Qt::Key_P), [this] { previous(); })
      ->setToolTip(tr("The previous candidate (P)"));
  // Undo and redo keep their names; what they would undo or redo is in their tooltips.
  QAction* undo = add(Action::Undo, tr("Undo"), QKeySequence(Qt::CTRL | Qt::Key_Z), [this] { undo_->undo(); });
  QAction* redo = add(Action::Redo, tr("Redo"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), [this] { undo_->redo(); });
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  const auto tips = [this, undo, redo] {
    undo->setEnabled(undo_->canUndo());
    redo->setEnabled(undo_->canRedo());
    undo->setToolTip(undo_->canUndo() ? tr("Undo: %1 (Ctrl+Z)").arg(undo_->undoText()) : tr("Nothing to undo"));
    redo->setToolTip(undo_->canRedo() ? tr("Redo: %1 (Ctrl+Shift+Z)").arg(undo_->redoText()) : tr("Nothing to redo"));
  };
  connect(undo_, &QUndoStack::indexChanged, this, tips);
  connect(undo_, &QUndoStack::cleanChanged, this, tips);
  tips();
  add(Action::OpenLabels, tr("&Open labels…"), {}, [this] { openLabelsDialog(); });
  add(Action::SaveLabelsAs, tr("Save labels &as…"), {}, [this] { saveLabelsAsDialog(); });
  add(Action::LoadModel, tr("Use impact &model…"), {}, [this] { loadModelDialog(); })
      ->setToolTip(tr("Classify the candidates with a saved impact model"));
  add(Action::Train, tr("&Train classifier…"), QKeySequence(Qt::CTRL | Qt::Key_T), [this] {
    TrainingDialog* d = trainingDialog();
    d->show();
    d->raise();
    d->activateWindow();
  })->setToolTip(tr("Cross-validate and train an impact classifier on the labels (Ctrl+T)"));
  for (auto& [a, act] : actions_) {
    (void)a;
    act->setShortcutContext(Qt::WindowShortcut);
  }
}

void LabellingController::fillMenu(QMenu* menu) {
  for (Action a : {Action::Service, Action::Mild, Action::Severe, Action::Remove}) menu->addAction(action(a));
  menu->addSeparator();
  menu->addAction(action(Action::Next));
  menu->addAction(action(Action::Previous));
  menu->addSeparator();
  menu->addAction(action(Action::Undo));
  menu->addAction(action(Action::Redo));
  menu->addSeparator();
  menu->addAction(action(Action::OpenLabels));
  menu->addAction(action(Action::SaveLabelsAs));
  menu->addAction(action(Action::LoadModel));
  menu->addAction(action(Action::Train));
}

TrainingDialog* LabellingController::trainingDialog() {
  if (!training_) training_ = new TrainingDialog(this, dock_->window());
  return training_;
}

void LabellingController::openLabelsDialog() {
  const QString path = QFileDialog::getOpenFileName(dock_->window(), tr("Open labels"), QFileInfo(path_).absolutePath(),
                                                    tr("Labels (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openLabels(path, &error)) QMessageBox::warning(dock_->window(), tr("Cannot open labels"), error);
}

void LabellingController::saveLabelsAsDialog() {
  const QString path = QFileDialog::getSaveFileName(dock_->window(), tr("Save labels as"), path_,
                                                    tr("Labels (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveLabelsAs(path, &error)) QMessageBox::warning(dock_->window(), tr("Cannot save labels"), error);
}

void LabellingController::loadModelDialog() {
  const QString path = QFileDialog::getOpenFileName(dock_->window(), tr("Use impact model"), Settings::last_folder.value(),
                                                    tr("Impact models (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!useModelFile(path, &error)) QMessageBox::warning(dock_->window(), tr("Cannot use the model"), error);
}

bool LabellingController::useModelFile(const QString& path, QString* error) {
  try {
    auto model = std::make_shared<const impact::ImpactModel>(loadImpactModel(spath(path)));
    model_path_ = QFileInfo(path).absoluteFilePath();
    model_ = std::move(model);
    model_name_ = QFileInfo(path).fileName();
    recompute();
    Q_EMIT modelChanged();
    return true;
  } catch (const ImportError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace ridescope
