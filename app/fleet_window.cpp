#include "app/fleet_window.h"

#include "importers/fleet_store.h"
#include "widgets/figure_export.h"
#include "widgets/fleet_views.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QUrl>
#include <QVBoxLayout>

#include <set>

namespace ridescope {
namespace {

// A tab of one view under a row of labelled choices.
QWidget* viewTab(QWidget* view, const std::vector<std::pair<QString, QComboBox*>>& choices) {
  auto* tab = new QWidget;
  auto* layout = new QVBoxLayout(tab);
  auto* row = new QHBoxLayout;
  for (const auto& [label, box] : choices) {
    row->addWidget(new QLabel(label));
    row->addWidget(box);
  }
  row->addStretch();
  layout->addLayout(row);
  layout->addWidget(view, 1);
  return tab;
}

}  // namespace

FleetDatabaseDialog::FleetDatabaseDialog(QWidget* parent)
    : QDialog(parent), url_(new QLineEdit), password_(new QLineEdit) {
  setWindowTitle(tr("Open fleet database"));
  url_->setPlaceholderText(tr("postgresql://USER@HOST:PORT/DBNAME or sqlite:PATH"));
  url_->setMinimumWidth(420);
  password_->setEchoMode(QLineEdit::Password);
  password_->setPlaceholderText(tr("none"));
  auto* form = new QFormLayout(this);
  form->addRow(tr("Store URL:"), url_);
  form->addRow(tr("Password:"), password_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

QString FleetDatabaseDialog::url() const {
  const QString url = url_->text().trimmed();
  if (password_->text().isEmpty() || url.startsWith(QLatin1String("sqlite:"))) return url;
  QUrl u(url);
  u.setPassword(password_->text());
  return u.toString(QUrl::FullyEncoded);
}

FleetWindow::FleetWindow(QWidget* parent)
    : QMainWindow(parent),
      table_(new QTableWidget),
      filter_(new QLineEdit),
      feature_(new QComboBox),
      field_(new QComboBox),
      box_feature_(new QComboBox),
      persona_x_(new QComboBox),
      persona_y_(new QComboBox),
      histogram_(new FeatureHistogramView),
      boxes_(new GroupBoxView),
      personas_(new PersonaScatterView) {
  setWindowTitle(tr("Fleet"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSortingEnabled(true);
  auto* tabs = new QTabWidget;
  tabs->addTab(viewTab(histogram_, {{tr("Feature:"), feature_}}), tr("Quantiles"));
  tabs->addTab(viewTab(boxes_, {{tr("Feature:"), box_feature_}, {tr("Grouped by:"), field_}}), tr("Groups"));
  tabs->addTab(viewTab(personas_, {{tr("x:"), persona_x_}, {tr("y:"), persona_y_}}), tr("Personas"));
  filter_->setPlaceholderText(tr("Filter the vehicles (id or any value)"));
  filter_->setClearButtonEnabled(true);
  connect(filter_, &QLineEdit::textChanged, this, &FleetWindow::setTableFilter);
  auto* vehicles = new QWidget;
  auto* vehicles_layout = new QVBoxLayout(vehicles);
  vehicles_layout->setContentsMargins(0, 0, 0, 0);
  vehicles_layout->addWidget(filter_);
  vehicles_layout->addWidget(table_);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(vehicles);
  split->addWidget(tabs);
  split->setStretchFactor(1, 2);
  setCentralWidget(split);
  resize(1000, 800);
  connect(feature_, &QComboBox::currentTextChanged, this,
          [this](const QString& f) { histogram_->setFeature(fleet_, vehicles_, f); });
  const auto box = [this] { boxes_->setGroups(fleet_, field_->currentText(), box_feature_->currentText()); };
  connect(field_, &QComboBox::currentTextChanged, this, box);
  connect(box_feature_, &QComboBox::currentTextChanged, this, box);
  const auto scatter = [this] { personas_->setFeatures(fleet_, vehicles_, persona_x_->currentText(), persona_y_->currentText()); };
  connect(persona_x_, &QComboBox::currentTextChanged, this, scatter);
  connect(persona_y_, &QComboBox::currentTextChanged, this, scatter);

  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open_database = file->addAction(tr("Open fleet &database…"), this, [this] { askForDatabase(); });
  open_database->setObjectName(QStringLiteral("openFleetDatabase"));
  open_database->setToolTip(tr("The vehicles of every profile of a fleet store, SQLite or PostgreSQL, read without writing to it"));
  QMenu* exports = file->addMenu(tr("Export &figure"));
  for (const auto& [key, name] : {std::pair{QStringLiteral("quantiles"), tr("Quantiles")},
                                  std::pair{QStringLiteral("groups"), tr("Groups")},
                                  std::pair{QStringLiteral("personas"), tr("Personas")}}) {
    exports->addAction(name, this, [this, key = key, name = name] {
      const QString path = QFileDialog::getSaveFileName(this, tr("Export %1").arg(name), {}, figureFileFilter());
      if (path.isEmpty()) return;
      const QString error = exportView(key, path);
      if (!error.isEmpty()) QMessageBox::warning(this, tr("Cannot export"), error);
    });
  }
}

void FleetWindow::setTableFilter(const QString& text) {
  if (filter_->text() != text) filter_->setText(text);
  for (int r = 0; r < table_->rowCount(); ++r) {
    bool shown = text.isEmpty();
    for (int c = 0; c < table_->columnCount() && !shown; ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      shown = item && item->text().contains(text, Qt::CaseInsensitive);
    }
    table_->setRowHidden(r, !shown);
  }
}

QString FleetWindow::exportView(const QString& view, const QString& path) {
  QWidget* figure = view == QLatin1String("quantiles") ? static_cast<QWidget*>(histogram_)
                    : view == QLatin1String("groups")  ? static_cast<QWidget*>(boxes_)
                    : view == QLatin1String("personas") ? static_cast<QWidget*>(personas_)
                                                        : nullptr;
  if (!figure) return tr("%1: no such figure (quantiles, groups, personas)").arg(view);
  return exportFigure(figure, path, QSize(900, 600), windowTitle());
}

QString FleetWindow::open(const QString& fleet_json) {
  QFile f(fleet_json);
  if (!f.open(QIODevice::ReadOnly)) return tr("%1: cannot open: %2").arg(fleet_json, f.errorString());
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
  if (!doc.isObject()) return tr("%1: not JSON: %2").arg(fleet_json, error.errorString());
  const QJsonObject fleet = doc.object();
  if (fleet.value(QStringLiteral("schema")).toString() != QLatin1String(kFleetSchema)) {
    return tr("%1: schema: expected %2").arg(fleet_json, QLatin1String(kFleetSchema));
  }
  const QString store = fleet.value(QStringLiteral("store")).toString();
  if (!store.startsWith(QLatin1String("sqlite:"))) {
    return tr("%1: store: only a SQLite store can be opened here, not '%2'").arg(fleet_json, store);
  }
  QString db = store.mid(7);
  if (!QFileInfo::exists(db)) db = QFileInfo(fleet_json).absoluteDir().filePath(QStringLiteral("fleet.sqlite"));
  if (!QFileInfo::exists(db)) return tr("%1: store: %2 does not exist").arg(fleet_json, store.mid(7));
  try {
    // Read only: a run's groups are whole since its own run (docs/fleet.md), so nothing is
    // split; a store that would need a split says so, naming the file.
    const FleetStore s(QStringLiteral("sqlite:") + db, FleetStoreMode::ReadOnly);
    // The run's own profiles when fleet.json names them, else the whole store's.
    std::optional<std::vector<std::string>> only;
    if (fleet.value(QStringLiteral("scope")).toString() == QLatin1String("run")) {
      only.emplace();
      for (const QJsonValue& sha : fleet.value(QStringLiteral("inputs_sha256")).toArray()) only->push_back(sha.toString().toStdString());
    }
    vehicles_ = vehicleFeatures(s.vehicles(only));
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  fleet_ = fleet;
  setWindowTitle(tr("Fleet: %1").arg(QFileInfo(fleet_json).absoluteFilePath()));
  fill();
  setTableFilter(filter_->text());
  return {};
}

QString FleetWindow::openDatabase(const QString& url) {
  const QString shown = fleetUrlWithoutPassword(url);
  QJsonObject fleet;
  try {
    const FleetStore s(url, FleetStoreMode::ReadOnly);
    const std::vector<VehicleAggregate> vehicles = s.vehicles(std::nullopt);
    fleet = fleetJson(vehicles, s.layout(), FleetSummaryOptions{});
    vehicles_ = vehicleFeatures(vehicles);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  fleet.insert(QStringLiteral("scope"), QStringLiteral("store"));
  fleet.insert(QStringLiteral("store"), shown);
  fleet_ = fleet;
  setWindowTitle(tr("Fleet: %1").arg(shown));
  fill();
  setTableFilter(filter_->text());
  return {};
}

bool FleetWindow::askForDatabase() {
  FleetDatabaseDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return false;
  const QString error = openDatabase(dialog.url());
  if (error.isEmpty()) return true;
  QMessageBox::warning(this, tr("Cannot open the fleet store"), error);
  return false;
}

void FleetWindow::fill() {
  // The table: vehicle id, grouping fields, features.
  std::set<std::string> fields;
  for (const VehicleFeatures& v : vehicles_) {
    for (const auto& [field, value] : v.fields) fields.insert(field);
  }
  QStringList header{tr("Vehicle")};
  for (const std::string& field : fields) header << QString::fromStdString(field);
  for (const std::string& feature : fleetFeatureNames()) header << QString::fromStdString(feature);
  table_->setSortingEnabled(false);
  table_->clear();
  table_->setColumnCount(static_cast<int>(header.size()));
  table_->setHorizontalHeaderLabels(header);
  table_->setRowCount(static_cast<int>(vehicles_.size()));
  for (int r = 0; r < static_cast<int>(vehicles_.size()); ++r) {
    const VehicleFeatures& v = vehicles_[static_cast<std::size_t>(r)];
    int c = 0;
    table_->setItem(r, c++, new QTableWidgetItem(QString::fromStdString(v.vehicle_id)));
    for (const std::string& field : fields) {
      const auto it = v.fields.find(field);
      table_->setItem(r, c++, new QTableWidgetItem(it == v.fields.end() ? QString() : QString::fromStdString(it->second)));
    }
    for (const std::string& feature : fleetFeatureNames()) {
      auto* item = new QTableWidgetItem;
      const auto it = v.values.find(feature);
      if (it != v.values.end()) item->setData(Qt::DisplayRole, it->second);
      table_->setItem(r, c++, item);
    }
  }
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->resizeSections(QHeaderView::ResizeToContents);

  // The choices, each filled without signals, then every view drawn once.
  const auto refill = [](QComboBox* box, const QStringList& items, int current) {
    const QSignalBlocker block(box);
    box->clear();
    box->addItems(items);
    box->setCurrentIndex(std::min(current, static_cast<int>(items.size()) - 1));
  };
  const QStringList features = fleet_.value(QStringLiteral("features")).toObject().keys();
  const QStringList group_fields = fleet_.value(QStringLiteral("groups")).toObject().keys();
  QStringList persona_features;
  for (const QJsonValue& p : fleet_.value(QStringLiteral("personas")).toObject().value(QStringLiteral("features")).toArray()) {
    persona_features << p.toString();
  }
  const auto at = [](const QStringList& items, const QString& wanted) { return std::max(0, static_cast<int>(items.indexOf(wanted))); };
  refill(feature_, features, at(features, QStringLiteral("distance_km")));
  refill(box_feature_, features, at(features, QStringLiteral("distance_km")));
  refill(field_, group_fields, 0);
  refill(persona_x_, persona_features, 0);
  refill(persona_y_, persona_features, 1);
  histogram_->setFeature(fleet_, vehicles_, feature_->currentText());
  boxes_->setGroups(fleet_, field_->currentText(), box_feature_->currentText());
  personas_->setFeatures(fleet_, vehicles_, persona_x_->currentText(), persona_y_->currentText());
}

}  // namespace ridescope
