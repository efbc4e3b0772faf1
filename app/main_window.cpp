#include "app/main_window.h"

#include "app/app_info.h"
#include "app/channel_map_controller.h"
#include "app/compare_rides_dialog.h"
#include "app/default_layout.h"
#include "app/fleet_window.h"
#include "app/gps_attach_controller.h"
#include "app/labelling_controller.h"
#include "widgets/labelling_markers.h"
#include "app/ride_controller.h"
#include "app/ride_report.h"
#include "app/settings.h"
#include "app/workspace_controller.h"
#include "importers/atomic_file.h"
#include "importers/can_ride_loader.h"
#include "importers/gps_reader.h"
#include "importers/profile_json.h"
#include "importers/resources.h"
#include "importers/ride_loader.h"
#include "importers/scenario_file.h"
#include "importers/scenario_writer.h"
#include "importers/tuning_file.h"
#include "importers/vehicle_file.h"
#include "widgets/bode_view.h"
#include "widgets/channel_browser.h"
#include "widgets/curve_map_view.h"
#include "widgets/figure_export.h"
#include "widgets/plot_area.h"
#include "widgets/estimator_views.h"
#include "widgets/hilliness_view.h"
#include "widgets/labelling_dock.h"
#include "widgets/plot_layout.h"
#include "widgets/rainflow_view.h"
#include "widgets/range_stats_panel.h"
#include "widgets/road_class_strip.h"
#include "widgets/road_psd_view.h"
#include "widgets/ride_collection.h"
#include "widgets/scenario_editor.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace ridescope {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      rides_(new RideCollection(this)),
      controller_(new RideController(rides_, this)),
      plots_(new PlotArea(rides_, this)) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("ridescope"));
  // The plots with the road-class strip of the estimated ride under them (section 3.5.4).
  road_strip_ = new RoadClassStrip(plots_, rides_, this);
  auto* central = new QWidget(this);
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  column->addWidget(plots_, 1);
  column->addWidget(road_strip_);
  setCentralWidget(central);
  setAcceptDrops(true);
  createDocks();
  workspace_ = new WorkspaceController({this, rides_, controller_, plots_, gps_, channel_maps_, labelling_,
                                        [this](const QString& path, const QString& dbc) {
                                          dbc.isEmpty() ? openFiles({path}) : openFiles({path}, dbc);
                                        }},
                                       this);
  connect(workspace_, &WorkspaceController::message, this, [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  createActions();
  createStatusBar();

  connect(controller_, &RideController::rideOpened, this, [this](int id, const QString&) { onRideOpened(id); });
  connect(controller_, &RideController::openFailed, this, &MainWindow::onOpenFailed);
  connect(browser_, &ChannelBrowser::traceActivated, this, [this](const TraceRef& trace) {
    plots_->addTrace(plots_->plotCount(), trace);
  });

  resize(1400, 900);
  restoreGeometry(Settings::window_geometry.value());
  restoreState(Settings::window_state.value());
}

MainWindow::~MainWindow() { controller_->cancelAll(); }

void MainWindow::createDocks() {
  browser_ = new ChannelBrowser(rides_, this);
  auto* browser_dock = new QDockWidget(tr("Channels"), this);
  browser_dock->setObjectName(QStringLiteral("ChannelsDock"));
  browser_dock->setWidget(browser_);
  addDockWidget(Qt::LeftDockWidgetArea, browser_dock);

  stats_ = new RangeStatsPanel(plots_, rides_, this);
  auto* stats_dock = new QDockWidget(tr("Statistics of the selected range"), this);
  stats_dock->setObjectName(QStringLiteral("StatisticsDock"));
  stats_dock->setWidget(stats_);
  addDockWidget(Qt::BottomDockWidgetArea, stats_dock);

  // The load views of chapter 2: rainflow beside the plots, slope and mass below them.
  rainflow_ = new RainflowView(plots_, rides_, this);
  auto* rainflow_dock = new QDockWidget(tr("Rainflow"), this);
  rainflow_dock->setObjectName(QStringLiteral("RainflowDock"));
  rainflow_dock->setWidget(rainflow_);
  addDockWidget(Qt::RightDockWidgetArea, rainflow_dock);
  // The road PSD and ISO 8608 classes of sections 3.5.4 and 4.4, tabbed with the rainflow view.
  road_psd_ = new RoadPsdView(plots_, rides_, this);
  auto* road_psd_dock = new QDockWidget(tr("Road PSD and ISO class"), this);
  road_psd_dock->setObjectName(QStringLiteral("RoadPsdDock"));
  road_psd_dock->setWidget(road_psd_);
  addDockWidget(Qt::RightDockWidgetArea, road_psd_dock);
  tabifyDockWidget(rainflow_dock, road_psd_dock);
  rainflow_dock->raise();
  // The curve map of section 3.3, tabbed with the rainflow view.
  curve_map_ = new CurveMapView(plots_, rides_, this);
  auto* curve_map_dock = new QDockWidget(tr("Curve map"), this);
  curve_map_dock->setObjectName(QStringLiteral("CurveMapDock"));
  curve_map_dock->setWidget(curve_map_);
  addDockWidget(Qt::RightDockWidgetArea, curve_map_dock);
  tabifyDockWidget(rainflow_dock, curve_map_dock);
  rainflow_dock->raise();
  slope_ = new SlopeView(plots_, rides_, this);
  auto* slope_dock = new QDockWidget(tr("Slope and elevation"), this);
  slope_dock->setObjectName(QStringLiteral("SlopeDock"));
  slope_dock->setWidget(slope_);
  addDockWidget(Qt::BottomDockWidgetArea, slope_dock);
  splitDockWidget(stats_dock, slope_dock, Qt::Horizontal);
  mass_ = new MassView(plots_, rides_, this);
  auto* mass_dock = new QDockWidget(tr("Mass convergence"), this);
  mass_dock->setObjectName(QStringLiteral("MassDock"));
  mass_dock->setWidget(mass_);
  addDockWidget(Qt::BottomDockWidgetArea, mass_dock);
  splitDockWidget(slope_dock, mass_dock, Qt::Horizontal);
  // Hilliness over distance (section 3.4), tabbed with the slope view (its tab in front).
  hilliness_ = new HillinessView(plots_, rides_, this);
  auto* hilliness_dock = new QDockWidget(tr("Hilliness"), this);
  hilliness_dock->setObjectName(QStringLiteral("HillinessDock"));
  hilliness_dock->setWidget(hilliness_);
  addDockWidget(Qt::BottomDockWidgetArea, hilliness_dock);
  tabifyDockWidget(slope_dock, hilliness_dock);
  slope_dock->raise();
  // The vehicle model's transfer functions (section 3.5.3), tabbed with the rainflow view:
  // the Bode plot's mode labels need the height of the right-hand area.
  bode_ = new BodeView(plots_, rides_, this);
  auto* bode_dock = new QDockWidget(tr("Transfer functions"), this);
  bode_dock->setObjectName(QStringLiteral("BodeDock"));
  bode_dock->setWidget(bode_);
  addDockWidget(Qt::RightDockWidgetArea, bode_dock);
  tabifyDockWidget(rainflow_dock, bode_dock);
  rainflow_dock->raise();
  // The labelling tool of section 4.5.3 (candidates, labels, review queue), tabbed with the
  // rainflow view; its controller owns the logic.
  auto* labels = new LabellingDock(this);
  auto* labels_dock = new QDockWidget(tr("Labels"), this);
  labels_dock->setObjectName(QStringLiteral("LabelsDock"));
  labels_dock->setWidget(labels);
  addDockWidget(Qt::RightDockWidgetArea, labels_dock);
  tabifyDockWidget(rainflow_dock, labels_dock);
  rainflow_dock->raise();
  labelling_ = new LabellingController(rides_, controller_, plots_, labels, this);
  // The selected candidate window is shaded on the curve map as on the plots.
  connect(labelling_->markers(), &LabellingMarkers::windowChanged, curve_map_, &CurveMapView::setWindow);
  // Ride → Attach GPS track…: the ride with the track takes the place of the ride, in the same plots.
  gps_ = new GpsAttachController(rides_, this);
  connect(gps_, &GpsAttachController::attached, this, [this](int old_id, int new_id) { onRideReplaced(old_id, new_id); });
  connect(gps_, &GpsAttachController::failed, this, [this](const QString& path, const QString& error) {
    // Not modal: the window goes on while the message shows.
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot attach GPS track"),
                                tr("%1: %2").arg(QFileInfo(path).fileName(), error), QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("GpsAttachFailedDialog"));
    box->open();
  });
  connect(gps_, &GpsAttachController::message, this, [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  // Ride → Map channels… and the saved maps rides open with: a mapped ride takes the place of the ride.
  channel_maps_ = new ChannelMapController(rides_, this);
  connect(channel_maps_, &ChannelMapController::mapped, this,
          [this](int old_id, int new_id, const QHash<QString, QString>& renamed) {
            onRideReplaced(old_id, new_id, renamed);
          });
  connect(channel_maps_, &ChannelMapController::failed, this,
          [this](const QString& error) { QMessageBox::warning(this, tr("Cannot map channels"), error); });
  connect(channel_maps_, &ChannelMapController::message, this, [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  connect(controller_, &RideController::openedWithChannelMap, channel_maps_, &ChannelMapController::onOpenedWithMap);
  connect(labelling_, &LabellingController::message, this, [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  resizeDocks({rainflow_dock}, {620}, Qt::Horizontal);
  resizeDocks({stats_dock, slope_dock, mass_dock}, {440, 480, 480}, Qt::Horizontal);
  resizeDocks({stats_dock}, {280}, Qt::Vertical);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open ride…"), this, &MainWindow::openDialog);
  open->setShortcut(QKeySequence::Open);
  QAction* virtual_ride = file->addAction(tr("&New virtual ride…"), this, &MainWindow::newVirtualRide);
  virtual_ride->setShortcut(QKeySequence::New);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  workspace_->fillFileMenu(file);
  file->addSeparator();
  file->addAction(tr("&Save layout…"), this, &MainWindow::saveLayoutDialog);
  file->addAction(tr("&Load layout…"), this, &MainWindow::loadLayoutDialog);
  file->addAction(tr("Export &report…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export report"), Settings::last_folder.value(),
                                                      tr("HTML report (*.html);;PDF report (*.pdf)"));
    if (path.isEmpty()) return;
    const QString error = exportReport(path);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Cannot export the report"), error);
  })->setToolTip(tr("The report of the active ride's analysis: profile, figures, vehicle, tuning and input hashes"));
  QMenu* figures_menu = file->addMenu(tr("Export &figure"));
  for (const Figure& figure : figures()) {
    QAction* a = figures_menu->addAction(figure.name, this, [this, figure] { exportFigureDialog(figure); });
    if (figure.widget == plots_) a->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_E);
  }
  file->addAction(tr("Open fl&eet…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open fleet"), Settings::last_folder.value(), tr("Fleet summary (*.json)"));
    if (path.isEmpty()) return;
    auto* fleet = new FleetWindow(this);
    fleet->setAttribute(Qt::WA_DeleteOnClose);
    const QString error = fleet->open(path);
    if (!error.isEmpty()) {
      delete fleet;
      QMessageBox::warning(this, tr("Cannot open the fleet"), error);
      return;
    }
    fleet->show();
  })->setToolTip(tr("The fleet window of a fleet.json written by ridescope fleet, with the vehicles of its store"));
  file->addAction(tr("Open fleet &database…"), this, [this] {
    auto* fleet = new FleetWindow(this);
    fleet->setAttribute(Qt::WA_DeleteOnClose);
    if (!fleet->askForDatabase()) {
      delete fleet;
      return;
    }
    fleet->show();
  })->setToolTip(tr("The fleet window of every profile of a fleet store, SQLite or PostgreSQL (the URL of ridescope fleet --db)"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto* axis = new QActionGroup(this);
  QAction* time = view->addAction(tr("X axis: &time"));
  QAction* distance = view->addAction(tr("X axis: &distance"));
  for (QAction* a : {time, distance}) {
    a->setCheckable(true);
    axis->addAction(a);
  }
  time->setChecked(true);
  connect(time, &QAction::triggered, this, [this] { plots_->setXAxisMode(XAxisMode::Time); });
  connect(distance, &QAction::triggered, this, [this] { plots_->setXAxisMode(XAxisMode::Distance); });
  QAction* fit = view->addAction(tr("&Fit all"), plots_, &PlotArea::fitAll);
  fit->setShortcut(Qt::Key_Home);
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
  view->addSeparator();
  QMenu* language = view->addMenu(tr("&Language"));
  auto* languages = new QActionGroup(this);
  const QString current = Settings::language.value();
  for (const auto& [code, label] : {std::pair{QStringLiteral(""), tr("System default")},
                                    std::pair{QStringLiteral("en"), QStringLiteral("English")},
                                    std::pair{QStringLiteral("de"), QStringLiteral("Deutsch")}}) {
    QAction* a = language->addAction(label);
    a->setCheckable(true);
    a->setChecked(code == current);
    languages->addAction(a);
    connect(a, &QAction::triggered, this, [this, code] { setLanguage(code); });
  }

  QMenu* ride = menuBar()->addMenu(tr("&Ride"));
  QAction* estimate = ride->addAction(tr("&Estimate customer loads"), this, [this] {
    if (!active_ride_) return;
    // The rainflow view recounts with the bins and residue the analysis counts with.
    try {
      rainflow_->setConfig(loadVehicleFile(workspace_->vehicleForAnalysis().toStdString()).tuning);
    } catch (const ImportError&) {
    }
    controller_->analyze(active_ride_, workspace_->vehicleForAnalysis());
  });
  estimate->setShortcut(Qt::CTRL | Qt::Key_E);
  estimate->setToolTip(tr("Road slope, mass and wheel forces of the active ride (chapter 2), opened as a ride "
                          "with its estimates"));
  ride->addAction(tr("Attach &GPS track…"), this, [this] {
    QStringList patterns;
    for (const std::string& p : readableGpsPatterns()) patterns << QString::fromStdString(p);
    const QString path = QFileDialog::getOpenFileName(this, tr("Attach GPS track"), Settings::last_folder.value(),
                                                      tr("GPS tracks (%1);;All files (*)").arg(patterns.join(QLatin1Char(' '))));
    if (!path.isEmpty()) attachGpsTrack(path);
  })->setToolTip(tr("Puts a GPX or NMEA track on the active ride's clock as its lat, lon and alt channels"));
  ride->addAction(tr("&Map channels…"), this, [this] {
    if (active_ride_) channel_maps_->mapChannels(active_ride_);
  })->setToolTip(tr("Renames and converts the logger's channels onto the canonical ones; the next file of the logger "
                    "opens mapped"));
  ride->addAction(tr("&Compare rides…"), this, &MainWindow::compareRides)
      ->setToolTip(tr("Draws each open ride shifted by a time or distance offset, to compare rides side by side"));
  workspace_->fillVehicleMenu(ride->addMenu(tr("&Vehicle")));

  labelling_->fillMenu(menuBar()->addMenu(tr("&Labels")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About ridescope"), this, [this] {
    QMessageBox::about(this, tr("About ridescope"),
                       tr("ridescope %1\nCustomer usage profiles of two-wheeled vehicles from ride logs.")
                           .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::createStatusBar() {
  cursor_label_ = new QLabel(this);
  statusBar()->addWidget(cursor_label_, 1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QToolButton::clicked, controller_, &RideController::cancelAll);
  connect(controller_, &RideController::loadStarted, this, [this](const QString& path) {
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  });
  connect(controller_, &RideController::progressChanged, this,
          [this](double f) { progress_->setValue(static_cast<int>(f * 100.0)); });
  connect(controller_, &RideController::idle, this, [this] {
    progress_->hide();
    cancel_->hide();
    statusBar()->clearMessage();
  });
  connect(controller_, &RideController::openCanceled, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Loading %1 canceled").arg(QFileInfo(path).fileName()), 5000);
  });
  connect(plots_, &PlotArea::cursorMoved, this, [this](double x) {
    const bool distance = plots_->xAxisMode() == XAxisMode::Distance;
    cursor_label_->setText(distance ? tr("Cursor at %1 m").arg(x, 0, 'f', 1) : tr("Cursor at %1 s").arg(x, 0, 'f', 2));
  });
}

void MainWindow::openFiles(const QStringList& paths) {
  QString dbc;  // asked once for all the CAN logs opened together
  for (const QString& p : paths) {
    if (QFileInfo(p).suffix().toLower() == QLatin1String("rsw")) {  // a workspace (dropped, or on the command line)
      QString error;
      if (!workspace_->open(p, &error)) QMessageBox::warning(this, tr("Cannot open the workspace"), error);
      continue;
    }
    if (!canLogFormat(QFile::encodeName(p).toStdString())) {
      controller_->open(p);
      continue;
    }
    if (dbc.isEmpty()) dbc = askCanDatabase(p);
    if (dbc.isEmpty()) {
      statusBar()->showMessage(tr("%1 not opened: a CAN log needs its DBC file").arg(QFileInfo(p).fileName()), 8000);
      continue;
    }
    openFiles({p}, dbc);
  }
}

void MainWindow::openFiles(const QStringList& paths, const QString& dbc_path) {
  for (const QString& p : paths) {
    const bool can_log = canLogFormat(QFile::encodeName(p).toStdString()).has_value();
    if (can_log) Settings::last_dbc.setValue(QFileInfo(dbc_path).absoluteFilePath());
    controller_->open(p, can_log ? dbc_path : QString());
  }
}

QString MainWindow::askCanDatabase(const QString& log_path) {
  const QString last = Settings::last_dbc.value();
  return QFileDialog::getOpenFileName(this, tr("CAN database for %1").arg(QFileInfo(log_path).fileName()),
                                      last.isEmpty() ? QFileInfo(log_path).absolutePath() : last,
                                      tr("CAN databases (*.dbc);;All files (*)"));
}

void MainWindow::onRideOpened(int id) {
  active_ride_ = id;
  const OpenRide* ride = rides_->find(id);
  if (!ride) return;
  // An empty plot area, or a ride that comes with estimates, gets its default plots.
  if (plots_->plotCount() == 0 || ride->ride->has("slope_est")) {
    plots_->applyLayout(defaultLayout(*ride->ride), id);
    plots_->fitAll();
  }
  curve_map_->setRide(id);  // the track of every ride, its curves once estimated
  if (ride->ride->has("slope_est")) {  // the analysis finished: the load views show it
    rainflow_->setRide(id);
    slope_->setRide(id);
    mass_->setRide(id);
    road_psd_->setRide(id);
    road_strip_->setRide(id);
    hilliness_->setRide(id);
    bode_->setRide(id);
  }
  setWindowTitle(tr("%1 — ridescope").arg(ride->name));
  rebuildRecentMenu();
}

void MainWindow::onRideReplaced(int old_id, int new_id, const QHash<QString, QString>& renamed) {
  onRideOpened(new_id);
  plots_->replaceRide(old_id, new_id, renamed);
}

void MainWindow::onOpenFailed(const QString& path, const QString& error) {
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Cannot open ride"),
                              tr("%1 could not be opened; nothing of it was loaded.").arg(QFileInfo(path).fileName()),
                              QMessageBox::Ok, this);
  box->setInformativeText(error);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("OpenFailedDialog"));
  box->open();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = Settings::recent_files.value();
  for (const QString& f : files) {
    recent_menu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFiles({f}); })->setToolTip(f);
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

void MainWindow::newVirtualRide() {
  QStringList presets;
  for (const std::string& p : vehiclePresets()) presets << QString::fromStdString(p);
  ScenarioEditor editor(presets, this);
  // A ride to start from: the bundled sample.
  try {
    editor.setScenario(loadScenario(sampleScenarioPath()));
  } catch (const ImportError&) {
  }
  if (editor.exec() != QDialog::Accepted) return;
  const sim::Scenario scenario = editor.scenario();
  // The scenario file the ride is simulated from, so that a workspace can simulate it again:
  // the file last loaded or saved in the editor (or the sample), when the editor holds what
  // it holds but for the vehicle and the seed, which the workspace keeps of its own.
  for (const QString& file : {editor.fileName(), QString::fromStdString(sampleScenarioPath())}) {
    if (file.isEmpty()) continue;
    try {
      sim::Scenario from_file = loadScenario(QFile::encodeName(file).toStdString());
      from_file.vehicle = scenario.vehicle;
      from_file.seed = scenario.seed;
      if (scenarioToJson(from_file) != scenarioToJson(scenario)) continue;
    } catch (const ImportError&) {
      continue;
    }
    controller_->simulate(scenario, QFileInfo(file).absolutePath(), QFileInfo(file).absoluteFilePath());
    return;
  }
  controller_->simulate(scenario, Settings::last_folder.value());
}

void MainWindow::openDialog() {
  QStringList patterns;
  for (const std::string& p : readableRidePatterns()) patterns << QString::fromStdString(p);
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open ride"), Settings::last_folder.value(),
      tr("Ride logs (%1);;All files (*)").arg(patterns.join(QLatin1Char(' '))));
  if (paths.isEmpty()) return;
  Settings::last_folder.setValue(QFileInfo(paths.first()).absolutePath());
  openFiles(paths);
}

CompareRidesDialog* MainWindow::compareRides() {
  if (!compare_) {
    compare_ = new CompareRidesDialog(rides_, plots_, this);
    compare_->setAttribute(Qt::WA_DeleteOnClose);
  }
  compare_->show();
  compare_->raise();
  return compare_;
}

void MainWindow::attachGpsTrack(const QString& path) {
  if (active_ride_) gps_->attach(active_ride_, path);
}

bool MainWindow::saveLayout(const QString& path, QString* error) const {
  return saveLayoutFile(path, plots_->layout(), error);
}

bool MainWindow::loadLayout(const QString& path, QString* error) {
  const std::optional<PlotLayout> layout = loadLayoutFile(path, error);
  if (!layout) return false;
  const QStringList missing = plots_->applyLayout(*layout, active_ride_);
  plots_->fitAll();
  if (!missing.isEmpty()) {
    statusBar()->showMessage(tr("This ride has no channel %1").arg(missing.join(QStringLiteral(", "))), 8000);
  }
  return true;
}

void MainWindow::saveLayoutDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save layout"), Settings::last_folder.value(),
                                                    tr("Layouts (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveLayout(path, &error)) QMessageBox::warning(this, tr("Cannot save layout"), error);
}

void MainWindow::loadLayoutDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load layout"), Settings::last_folder.value(),
                                                    tr("Layouts (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!loadLayout(path, &error)) QMessageBox::warning(this, tr("Cannot load layout"), error);
}

std::vector<MainWindow::Figure> MainWindow::figures() const {
  std::vector<Figure> out{{tr("Plots"), plots_}};
  for (QWidget* view : std::initializer_list<QWidget*>{rainflow_, road_psd_, curve_map_, slope_, mass_, hilliness_, bode_,
                                                       stats_}) {
    const auto* dock = qobject_cast<const QDockWidget*>(view->parentWidget());
    out.push_back({dock != nullptr ? dock->windowTitle() : view->windowTitle(), view});
  }
  return out;
}

QString MainWindow::exportReport(const QString& path) const {
  const OpenRide* open = rides_->find(active_ride_);
  if (open == nullptr || open->analysis == nullptr) {
    return tr("The active ride has no analysis yet: Ride → Estimate customer loads first.");
  }
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != QLatin1String("html") && suffix != QLatin1String("pdf")) {
    return tr("%1: a report is written as .html or .pdf").arg(path);
  }
  const AnalysisResult& result = open->analysis->result;
  const RideMetadata& meta = open->ride->metadata;
  ReportInput in;
  in.title = open->name;
  in.ride = open->ride;
  in.analysis = open->analysis;
  in.tuning = result.loads ? tuningToJson(open->analysis->config) : QJsonObject();
  in.profile = profileToJson(result, {softwareVersion(), QString::fromStdString(open->analysis->vehicle.name),
                                      QString::fromStdString(meta.source_sha256), in.tuning});
  in.notes = result.notes;
  in.inputs.push_back({tr("ride"), QString::fromStdString(meta.source_path), QString::fromStdString(meta.source_sha256)});
  in.inputs.push_back({tr("vehicle"), QString::fromStdString(open->analysis->vehicle.name), {}});
  const RideReport report(std::move(in));
  try {
    writeFileAtomically(path, suffix == QLatin1String("pdf") ? report.pdf() : report.html());
  } catch (const WriteError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

void MainWindow::exportFigureDialog(const Figure& figure) {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export %1").arg(figure.name), Settings::last_folder.value(),
                                                    figureFileFilter());
  if (path.isEmpty()) return;
  // A figure in a tab behind another has not been laid out at its size: its tab comes to
  // the front first, and the figure is written as the user now sees it.
  if (auto* dock = qobject_cast<QDockWidget*>(figure.widget->parentWidget())) {
    dock->show();
    dock->raise();
    QCoreApplication::processEvents();
  }
  const QString error = exportFigure(figure.widget, path, {}, figure.name);
  if (!error.isEmpty()) QMessageBox::warning(this, tr("Cannot export"), error);
}

void MainWindow::setLanguage(const QString& code) {
  Settings::language.setValue(code);
  statusBar()->showMessage(tr("The language changes when ridescope starts next."), 8000);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  Settings::window_geometry.setValue(saveGeometry());
  Settings::window_state.setValue(saveState());
  controller_->cancelAll();
  labelling_->saveNow();
  workspace_->close();
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile()) paths << url.toLocalFile();
  }
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openFiles(paths);
}

}  // namespace ridescope
