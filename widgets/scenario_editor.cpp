#include "widgets/scenario_editor.h"

#include "importers/scenario_units.h"

#include "importers/import_error.h"
#include "importers/scenario_file.h"
#include "importers/scenario_writer.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QList>
#include <QLocale>
#include <QMessageBox>
#include <QPair>
#include <QPushButton>
#include <QRegularExpression>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ridescope {
namespace {

using namespace scenario_units;

// Digits shown for a value that went through a unit conversion (50 km/h, not 50.00000000000001).
constexpr int kConvertedDigits = 12;
// Largest seed a scenario file holds (a JSON number is a double).
constexpr qulonglong kMaxSeed = qulonglong{1} << 53;

const QChar kEnDash(0x2013);

const char* const kContext = "ridescope::ScenarioEditor";
QString translated(const char* text) { return QCoreApplication::translate(kContext, text); }

QLocale numberLocale() {
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  return locale;
}

QString shown(double value) {
  return std::isfinite(value) ? numberLocale().toString(value, 'g', QLocale::FloatingPointShortest) : QString();
}
QString shownConverted(double value) {
  return std::isfinite(value) ? numberLocale().toString(value, 'g', kConvertedDigits) : QString();
}

// A number as the user's locale or the C locale writes it; NaN when it is none.
double readNumber(const QString& text) {
  const QString t = text.trimmed();
  bool ok = false;
  double value = numberLocale().toDouble(t, &ok);
  if (!ok) value = QLocale::c().toDouble(t, &ok);
  return ok ? value : std::numeric_limits<double>::quiet_NaN();
}
std::optional<double> readOptionalNumber(const QString& text) {
  if (text.trimmed().isEmpty()) return std::nullopt;
  return readNumber(text);
}

QString key(const char* prefix, int row, const char* field) {
  return QString::fromLatin1(prefix) + QLatin1Char('[') + QString::number(row) + QLatin1Char(']') +
         (field[0] != '\0' ? QString(QLatin1Char('.') + QString::fromLatin1(field)) : QString());
}

// Road classes and obstacle types: what the file says and what the user reads.
using Choices = QList<QPair<QString, QString>>;

Choices roadClassChoices() {
  Choices out;
  for (const road::RoadClass c : road::kAllRoadClasses) {
    const QString letter(QLatin1Char(road::letter(c)));
    out.append({letter, letter});
  }
  return out;
}

struct ObstacleName {
  sim::ObstacleType type;
  const char* file;
  const char* label;
};
const ObstacleName kObstacleNames[] = {
    {sim::ObstacleType::Pothole, "pothole", QT_TRANSLATE_NOOP("ridescope::ScenarioEditor", "Pothole")},
    {sim::ObstacleType::Kerb, "kerb", QT_TRANSLATE_NOOP("ridescope::ScenarioEditor", "Kerb")},
    {sim::ObstacleType::SpeedTable, "speed_table", QT_TRANSLATE_NOOP("ridescope::ScenarioEditor", "Speed table")},
    {sim::ObstacleType::RailCrossing, "rail_crossing",
     QT_TRANSLATE_NOOP("ridescope::ScenarioEditor", "Rail crossing")}};

Choices obstacleChoices() {
  Choices out;
  for (const ObstacleName& n : kObstacleNames) out.append({QString::fromLatin1(n.file), translated(n.label)});
  return out;
}
QString obstacleFileName(sim::ObstacleType type) {
  for (const ObstacleName& n : kObstacleNames) {
    if (n.type == type) return QString::fromLatin1(n.file);
  }
  return QString();
}

// A cell edited through a combo box of choices; the model holds the file's word.
class ChoiceDelegate : public QStyledItemDelegate {
 public:
  ChoiceDelegate(Choices choices, QObject* parent) : QStyledItemDelegate(parent), choices_(std::move(choices)) {}

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* box = new QComboBox(parent);
    for (const auto& [value, label] : choices_) box->addItem(label, value);
    return box;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    auto* box = static_cast<QComboBox*>(editor);
    box->setCurrentIndex(std::max(0, box->findData(index.data(Qt::EditRole).toString())));
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override {
    model->setData(index, static_cast<QComboBox*>(editor)->currentData(), Qt::EditRole);
  }
  QString displayText(const QVariant& value, const QLocale& locale) const override {
    for (const auto& [file, label] : choices_) {
      if (file == value.toString()) return label;
    }
    return QStyledItemDelegate::displayText(value, locale);
  }

 private:
  Choices choices_;
};

// The curve notation: "100 m: R 40 m, 120° left, clothoid 20 m", curves joined by "; ".
QString curvesText(const std::vector<sim::CurveSpec>& curves) {
  QStringList parts;
  for (const sim::CurveSpec& c : curves) {
    QString part = shown(c.at_m) + QStringLiteral(" m: R ") + shown(c.radius_m) + QStringLiteral(" m, ") +
                   shown(c.angle_deg) + QStringLiteral("° ") +
                   (c.direction == sim::Turn::Left ? translated("left") : translated("right"));
    if (c.clothoid_m != 0.0) part += QStringLiteral(", ") + translated("clothoid") + QLatin1Char(' ') + shown(c.clothoid_m) + QStringLiteral(" m");
    parts.append(part);
  }
  return parts.join(QStringLiteral("; "));
}

QString alternatives(const QString& english, const char* text) {
  return QStringLiteral("(?:") + QRegularExpression::escape(english) + QLatin1Char('|') +
         QRegularExpression::escape(translated(text)) + QLatin1Char(')');
}

// One curve of the notation; nullopt when the text does not follow it.
std::optional<sim::CurveSpec> readCurve(const QString& text) {
  static const QString number = QStringLiteral(R"(([-+]?[0-9]*[.,]?[0-9]+(?:[eE][-+]?[0-9]+)?))");
  const QRegularExpression pattern(
      QStringLiteral(R"(^\s*)") + number + QStringLiteral(R"(\s*m\s*:\s*R\s*)") + number +
          QStringLiteral(R"(\s*m\s*,\s*)") + number + QStringLiteral(R"(\s*(?:°|deg)?\s*()") +
          alternatives(QStringLiteral("left"), "left") + QLatin1Char('|') +
          alternatives(QStringLiteral("right"), "right") + QStringLiteral(R"()\s*(?:,\s*)") +
          alternatives(QStringLiteral("clothoid"), "clothoid") + QStringLiteral(R"(\s*)") + number +
          QStringLiteral(R"(\s*m)?\s*$)"),
      QRegularExpression::CaseInsensitiveOption);
  const QRegularExpressionMatch m = pattern.match(text);
  if (!m.hasMatch()) return std::nullopt;
  const auto value = [&](int group) {
    QString t = m.captured(group);
    return readNumber(t.replace(QLatin1Char(','), QLatin1Char('.')));
  };
  sim::CurveSpec c;
  c.at_m = value(1);
  c.radius_m = value(2);
  c.angle_deg = value(3);
  const QString direction = m.captured(4);
  c.direction = direction.compare(QStringLiteral("right"), Qt::CaseInsensitive) == 0 ||
                        direction.compare(translated("right"), Qt::CaseInsensitive) == 0
                    ? sim::Turn::Right
                    : sim::Turn::Left;
  c.clothoid_m = m.captured(5).isEmpty() ? 0.0 : value(5);
  return c;
}

// "60" or "40–80" (also "40-80", "40..80"), in km/h; NaN where a number cannot be read.
std::pair<double, double> readSpeed(const QString& text) {
  const double single = readNumber(text);
  if (!std::isnan(single) || text.trimmed().isEmpty()) return {single, single};
  static const QRegularExpression pair(QStringLiteral(R"(^\s*(\S+?)\s*(?:–|—|-|\.\.)\s*(\S+)\s*$)"));
  const QRegularExpressionMatch m = pair.match(text);
  if (!m.hasMatch()) return {single, single};
  return {readNumber(m.captured(1)), readNumber(m.captured(2))};
}

QString speedText(double start_mps, double end_mps) {
  if (start_mps == end_mps) return shownConverted(start_mps * kKmhPerMps);
  return shownConverted(start_mps * kKmhPerMps) + kEnDash + shownConverted(end_mps * kKmhPerMps);
}

// Sorting by at_m that stays a strict weak order when a value is NaN (not read yet).
double sortKey(double at_m) { return std::isnan(at_m) ? std::numeric_limits<double>::infinity() : at_m; }

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  table->setHorizontalHeaderLabels(headers);
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->setVisible(true);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  return table;
}

void setRow(QTableWidget* table, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) table->setItem(row, c, new QTableWidgetItem(cells[c]));
}

QString cell(const QTableWidget* table, int row, int column) {
  const QTableWidgetItem* item = table->item(row, column);
  return item != nullptr ? item->text() : QString();
}

}  // namespace

ScenarioEditor::ScenarioEditor(const QStringList& vehicle_presets, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("New virtual ride"));

  name_ = new QLineEdit(this);
  vehicle_ = new QComboBox(this);
  vehicle_->setEditable(true);
  vehicle_->addItems(vehicle_presets);
  vehicle_->setToolTip(tr("A vehicle preset, or the path of a vehicle file"));
  seed_ = new QLineEdit(this);
  seed_->setToolTip(tr("The same seed gives the same ride"));
  auto* general = new QFormLayout;
  general->addRow(tr("Name"), name_);
  general->addRow(tr("Vehicle"), vehicle_);
  general->addRow(tr("Seed"), seed_);

  const auto numberRow = [this](QFormLayout* form, const QString& label) {
    auto* edit = new QLineEdit(this);
    form->addRow(label, edit);
    return edit;
  };
  auto* load_box = new QGroupBox(tr("Load"), this);
  auto* load_form = new QFormLayout(load_box);
  rider_kg_ = numberRow(load_form, tr("Rider (kg)"));
  passenger_kg_ = numberRow(load_form, tr("Passenger (kg)"));
  luggage_kg_ = numberRow(load_form, tr("Luggage (kg)"));
  auto* rider_box = new QGroupBox(tr("Rider"), this);
  auto* rider_form = new QFormLayout(rider_box);
  accel_ = numberRow(rider_form, tr("Acceleration (m/s²)"));
  brake_ = numberRow(rider_form, tr("Braking (m/s²)"));
  max_roll_ = numberRow(rider_form, tr("Maximum roll (°)"));
  auto* top = new QHBoxLayout;
  top->addLayout(general, 2);
  top->addWidget(load_box, 1);
  top->addWidget(rider_box, 1);

  segments_ = makeTable({tr("Length (m)"), tr("Road class"), tr("Road profile (x,z CSV)"), tr("Speed (km/h)"),
                         tr("Slope (%)"), tr("Curves")},
                        this);
  segments_->setItemDelegateForColumn(SegmentRoadClassColumn, new ChoiceDelegate(roadClassChoices(), segments_));
  segments_->horizontalHeaderItem(SegmentSpeedColumn)
      ->setToolTip(tr("A constant speed, \"60\", or a constant acceleration over the segment, \"40–80\""));
  segments_->horizontalHeaderItem(SegmentCurvesColumn)
      ->setToolTip(tr("Curves along the segment, for example \"100 m: R 40 m, 120° left, clothoid 20 m; "
                      "400 m: R 80 m, 90° right\""));
  segments_->horizontalHeaderItem(SegmentRoadProfileColumn)
      ->setToolTip(tr("A measured road profile that replaces the road class; empty for none"));
  obstacles_ = makeTable({tr("At (m)"), tr("Type"), tr("Height (m)"), tr("Length (m)"), tr("Speed (km/h)")}, this);
  obstacles_->setItemDelegateForColumn(ObstacleTypeColumn, new ChoiceDelegate(obstacleChoices(), obstacles_));
  obstacles_->horizontalHeaderItem(ObstacleHeightColumn)->setToolTip(tr("The depth of a pothole"));
  obstacles_->horizontalHeaderItem(ObstacleSpeedColumn)->setToolTip(tr("Empty: the segment's speed"));
  stops_ = makeTable({tr("At (m)"), tr("Duration (s)"), tr("Rider after (kg)"), tr("Passenger after (kg)"),
                      tr("Luggage after (kg)")},
                     this);
  for (int c = StopRiderColumn; c <= StopLuggageColumn; ++c) {
    stops_->horizontalHeaderItem(c)->setToolTip(tr("The load from this stop on; empty: unchanged"));
  }

  const auto tableBox = [this](const QString& title, QTableWidget* table, void (ScenarioEditor::*add)()) {
    auto* box = new QGroupBox(title, this);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(table);
    auto* buttons = new QHBoxLayout;
    auto* add_button = new QPushButton(tr("Add row"), box);
    auto* remove_button = new QPushButton(tr("Remove row"), box);
    buttons->addWidget(add_button);
    buttons->addWidget(remove_button);
    buttons->addStretch();
    layout->addLayout(buttons);
    connect(add_button, &QPushButton::clicked, this, add);
    connect(remove_button, &QPushButton::clicked, this, [this, table] {
      QList<int> rows;
      for (const QModelIndex& index : table->selectionModel()->selectedRows()) rows.append(index.row());
      if (rows.isEmpty() && table->currentRow() >= 0) rows.append(table->currentRow());
      std::sort(rows.begin(), rows.end(), std::greater<>());
      for (const int row : rows) table->removeRow(row);
      revalidate();
    });
    return box;
  };

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("validationMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  simulate_ = buttons->button(QDialogButtonBox::Ok);
  simulate_->setText(tr("Simulate"));
  auto* load_button = buttons->addButton(tr("Load scenario…"), QDialogButtonBox::ActionRole);
  save_ = buttons->addButton(tr("Save scenario…"), QDialogButtonBox::ActionRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(load_button, &QPushButton::clicked, this, &ScenarioEditor::loadDialog);
  connect(save_, &QPushButton::clicked, this, &ScenarioEditor::saveDialog);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(tableBox(tr("Segments"), segments_, &ScenarioEditor::addSegmentRow), 3);
  layout->addWidget(tableBox(tr("Obstacles"), obstacles_, &ScenarioEditor::addObstacleRow), 2);
  layout->addWidget(tableBox(tr("Stops"), stops_, &ScenarioEditor::addStopRow), 1);
  layout->addWidget(message_);
  layout->addWidget(buttons);

  for (QLineEdit* edit : {name_, seed_, rider_kg_, passenger_kg_, luggage_kg_, accel_, brake_, max_roll_}) {
    connect(edit, &QLineEdit::textChanged, this, &ScenarioEditor::revalidate);
  }
  connect(vehicle_, &QComboBox::currentTextChanged, this, &ScenarioEditor::revalidate);
  for (QTableWidget* table : {segments_, obstacles_, stops_}) {
    connect(table, &QTableWidget::itemChanged, this, &ScenarioEditor::revalidate);
  }

  sim::Scenario start;
  start.name = tr("Virtual ride").toStdString();
  sim::SegmentSpec segment;
  segment.length_m = 1000.0;
  segment.road_class = road::RoadClass::B;
  segment.speed_start_mps = segment.speed_end_mps = 50.0 * kMpsPerKmh;
  start.segments.push_back(segment);
  setScenario(start);
  resize(1000, 750);
}

void ScenarioEditor::setScenario(const sim::Scenario& s) {
  filling_ = true;
  held_ = s;
  profiles_.clear();
  name_->setText(QString::fromStdString(s.name));
  vehicle_->setCurrentText(QString::fromStdString(s.vehicle));
  seed_->setText(QString::number(s.seed));
  rider_kg_->setText(shown(s.load.rider_kg));
  passenger_kg_->setText(shown(s.load.passenger_kg));
  luggage_kg_->setText(shown(s.load.luggage_kg));
  accel_->setText(shown(s.rider.accel_mps2));
  brake_->setText(shown(s.rider.brake_mps2));
  max_roll_->setText(shown(s.rider.max_roll_deg));

  segments_->setRowCount(static_cast<int>(s.segments.size()));
  for (int i = 0; i < segments_->rowCount(); ++i) {
    const sim::SegmentSpec& seg = s.segments[static_cast<std::size_t>(i)];
    QString profile;
    if (seg.road_profile) {
      profile = QFile::decodeName(QByteArray::fromStdString(seg.road_profile->source));
      profiles_[profile] = *seg.road_profile;
    }
    setRow(segments_, i,
           {shown(seg.length_m), QString(QLatin1Char(road::letter(seg.road_class))), profile,
            speedText(seg.speed_start_mps, seg.speed_end_mps), shownConverted(seg.slope * kPercentPerFraction),
            curvesText(seg.curves)});
  }
  obstacles_->setRowCount(static_cast<int>(s.obstacles.size()));
  for (int i = 0; i < obstacles_->rowCount(); ++i) {
    const sim::ObstacleSpec& o = s.obstacles[static_cast<std::size_t>(i)];
    setRow(obstacles_, i,
           {shown(o.at_m), obstacleFileName(o.type), shown(o.height_m), shown(o.length_m),
            o.speed_mps ? shownConverted(*o.speed_mps * kKmhPerMps) : QString()});
  }

  // A stop's cells show the keys of its load that change, the stops taken in order of at_m.
  std::vector<std::size_t> order(s.stops.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sortKey(s.stops[a].at_m) < sortKey(s.stops[b].at_m);
  });
  stops_->setRowCount(static_cast<int>(s.stops.size()));
  sim::Load before = s.load;
  for (const std::size_t i : order) {
    const sim::StopSpec& stop = s.stops[i];
    QStringList cells = {shown(stop.at_m), shown(stop.duration_s), QString(), QString(), QString()};
    if (stop.load_after) {
      const sim::Load& after = *stop.load_after;
      if (after.rider_kg != before.rider_kg) cells[StopRiderColumn] = shown(after.rider_kg);
      if (after.passenger_kg != before.passenger_kg) cells[StopPassengerColumn] = shown(after.passenger_kg);
      if (after.luggage_kg != before.luggage_kg) cells[StopLuggageColumn] = shown(after.luggage_kg);
      // A load given but unchanged still shows, so that it stays given.
      if (cells[StopRiderColumn].isEmpty() && cells[StopPassengerColumn].isEmpty() && cells[StopLuggageColumn].isEmpty()) {
        cells[StopPassengerColumn] = shown(after.passenger_kg);
      }
      before = after;
    }
    setRow(stops_, static_cast<int>(i), cells);
  }
  filling_ = false;
  revalidate();
}

ScenarioEditor::Built ScenarioEditor::build() const {
  Built b;
  sim::Scenario& s = b.scenario;
  s = held_;
  const auto refuse = [&b](const QString& key, const QString& problem) {
    if (b.error.isEmpty()) b.error = tr("key '%1': %2").arg(key, problem);
  };

  s.name = name_->text().toStdString();
  s.vehicle = vehicle_->currentText().trimmed().toStdString();
  bool seed_ok = false;
  const qulonglong seed = seed_->text().trimmed().toULongLong(&seed_ok);
  if (!seed_ok || seed > kMaxSeed) {
    refuse(QStringLiteral("seed"), tr("must be a whole number from 0 to 2^53, not '%1'").arg(seed_->text()));
  }
  s.seed = seed;
  s.load = {readNumber(rider_kg_->text()), readNumber(passenger_kg_->text()), readNumber(luggage_kg_->text())};
  s.rider = {readNumber(accel_->text()), readNumber(brake_->text()), readNumber(max_roll_->text())};

  s.segments.clear();
  for (int i = 0; i < segments_->rowCount(); ++i) {
    sim::SegmentSpec seg;
    seg.length_m = readNumber(cell(segments_, i, SegmentLengthColumn));
    const QString road_class = cell(segments_, i, SegmentRoadClassColumn).trimmed();
    if (const auto parsed = road::parseRoadClass(road_class.toStdString())) {
      seg.road_class = *parsed;
    } else {
      refuse(key("segments", i, "road_class"), tr("unknown ISO 8608 class '%1' (A–H)").arg(road_class));
    }
    const QString profile = cell(segments_, i, SegmentRoadProfileColumn).trimmed();
    if (!profile.isEmpty()) {
      auto known = profiles_.find(profile);
      if (known == profiles_.end()) {
        try {
          known = profiles_.emplace(profile, readRoadProfileCsv(QFile::encodeName(profile).toStdString())).first;
        } catch (const ImportError& e) {
          refuse(key("segments", i, "road_profile"), QString::fromStdString(e.what()));
        }
      }
      seg.road_profile = known != profiles_.end() ? known->second
                                                  : sim::MeasuredProfile{profile.toStdString(), {}, {}};
    }
    const auto [from_kmh, to_kmh] = readSpeed(cell(segments_, i, SegmentSpeedColumn));
    seg.speed_start_mps = from_kmh * kMpsPerKmh;
    seg.speed_end_mps = to_kmh * kMpsPerKmh;
    seg.slope = readNumber(cell(segments_, i, SegmentSlopeColumn)) * kFractionPerPercent;
    const QStringList curves = cell(segments_, i, SegmentCurvesColumn).split(QLatin1Char(';'), Qt::SkipEmptyParts);
    for (const QString& text : curves) {
      if (text.trimmed().isEmpty()) continue;
      const std::optional<sim::CurveSpec> c = readCurve(text);
      if (!c) {
        refuse(key("segments", i, "curves") + QLatin1Char('[') + QString::number(seg.curves.size()) + QLatin1Char(']'),
               tr("expected \"AT m: R RADIUS m, ANGLE° left or right, clothoid LENGTH m\", not \"%1\"")
                   .arg(text.trimmed()));
        continue;
      }
      seg.curves.push_back(*c);
    }
    std::stable_sort(seg.curves.begin(), seg.curves.end(), [](const sim::CurveSpec& a, const sim::CurveSpec& c) {
      return sortKey(a.at_m) < sortKey(c.at_m);
    });
    s.segments.push_back(std::move(seg));
  }

  s.obstacles.clear();
  for (int i = 0; i < obstacles_->rowCount(); ++i) {
    sim::ObstacleSpec o;
    o.at_m = readNumber(cell(obstacles_, i, ObstacleAtColumn));
    const QString type = cell(obstacles_, i, ObstacleTypeColumn).trimmed();
    const auto known = std::find_if(std::begin(kObstacleNames), std::end(kObstacleNames), [&](const ObstacleName& n) {
      return type == QLatin1String(n.file);
    });
    if (known != std::end(kObstacleNames)) {
      o.type = known->type;
    } else {
      refuse(key("obstacles", i, "type"),
             tr("unknown obstacle type '%1' (pothole, kerb, speed_table, rail_crossing)").arg(type));
    }
    o.height_m = readNumber(cell(obstacles_, i, ObstacleHeightColumn));
    o.length_m = readNumber(cell(obstacles_, i, ObstacleLengthColumn));
    if (const auto kmh = readOptionalNumber(cell(obstacles_, i, ObstacleSpeedColumn))) o.speed_mps = *kmh * kMpsPerKmh;
    s.obstacles.push_back(o);
  }

  // The load cells change the load from a stop on, the stops taken in order of at_m.
  struct Row {
    sim::StopSpec stop;
    std::optional<double> rider, passenger, luggage;
  };
  std::vector<Row> rows;
  for (int i = 0; i < stops_->rowCount(); ++i) {
    Row r;
    r.stop.at_m = readNumber(cell(stops_, i, StopAtColumn));
    r.stop.duration_s = readNumber(cell(stops_, i, StopDurationColumn));
    r.rider = readOptionalNumber(cell(stops_, i, StopRiderColumn));
    r.passenger = readOptionalNumber(cell(stops_, i, StopPassengerColumn));
    r.luggage = readOptionalNumber(cell(stops_, i, StopLuggageColumn));
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& c) { return sortKey(a.stop.at_m) < sortKey(c.stop.at_m); });
  s.stops.clear();
  sim::Load current = s.load;
  for (Row& r : rows) {
    if (r.rider || r.passenger || r.luggage) {
      current.rider_kg = r.rider.value_or(current.rider_kg);
      current.passenger_kg = r.passenger.value_or(current.passenger_kg);
      current.luggage_kg = r.luggage.value_or(current.luggage_kg);
      r.stop.load_after = current;
    }
    s.stops.push_back(r.stop);
  }
  return b;
}

sim::Scenario ScenarioEditor::scenario() const { return build().scenario; }

QString ScenarioEditor::validationError() const {
  const Built b = build();
  if (!b.error.isEmpty()) return b.error;
  try {
    const QByteArray json = scenarioToJson(b.scenario);
    parseScenarioJson(std::string_view(json.constData(), static_cast<std::size_t>(json.size())), "scenario");
  } catch (const ImportError& e) {
    return QString::fromStdString(e.message());
  }
  return QString();
}

QString ScenarioEditor::validationMessage() const { return message_->text(); }

void ScenarioEditor::revalidate() {
  if (filling_) return;
  const QString error = validationError();
  message_->setText(error);
  message_->setVisible(!error.isEmpty());
  simulate_->setEnabled(error.isEmpty());
  save_->setEnabled(error.isEmpty());
}

void ScenarioEditor::addSegmentRow() {
  const int row = segments_->rowCount();
  const bool was_filling = std::exchange(filling_, true);
  segments_->insertRow(row);
  setRow(segments_, row, {shown(1000.0), QStringLiteral("B"), QString(), shown(50.0), shown(0.0), QString()});
  filling_ = was_filling;
  revalidate();
}

void ScenarioEditor::addObstacleRow() {
  const int row = obstacles_->rowCount();
  const bool was_filling = std::exchange(filling_, true);
  obstacles_->insertRow(row);
  setRow(obstacles_, row, {shown(0.0), QStringLiteral("pothole"), shown(0.05), shown(0.3), QString()});
  filling_ = was_filling;
  revalidate();
}

void ScenarioEditor::addStopRow() {
  const int row = stops_->rowCount();
  const bool was_filling = std::exchange(filling_, true);
  stops_->insertRow(row);
  setRow(stops_, row, {shown(0.0), shown(30.0), QString(), QString(), QString()});
  filling_ = was_filling;
  revalidate();
}

void ScenarioEditor::loadDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Load scenario"), QString(), tr("Scenario files (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    setScenario(loadScenario(QFile::encodeName(path).toStdString()));
    file_ = path;
  } catch (const ImportError& e) {
    QMessageBox::warning(this, tr("Load scenario"),
                         tr("The scenario cannot be loaded:\n%1").arg(QString::fromStdString(e.what())));
  }
}

void ScenarioEditor::saveDialog() {
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save scenario"), QString(), tr("Scenario files (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  try {
    saveScenario(path, scenario());
    file_ = path;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Save scenario"),
                         tr("The scenario cannot be saved:\n%1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace ridescope
