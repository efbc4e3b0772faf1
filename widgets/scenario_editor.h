#pragma once
// "New virtual ride": a dialog that edits a scenario (scenario.md) — name, seed, vehicle,
// load, rider, and tables of segments, obstacles and stops — loads and saves scenario
// files, and is accepted with "Simulate". It does not simulate; its caller does, with
// scenario() once exec() returns QDialog::Accepted.
//
// Cells hold the file's units (m, km/h, %, °, kg, s). A segment's speed is "60" or
// "40–80" (a constant acceleration over the segment); its curves are one text,
//   "100 m: R 40 m, 120° left, clothoid 20 m; 400 m: R 80 m, 90° right"
// (start along the segment, radius, angle, direction, optional clothoid length), and its
// road profile the name of an x,z CSV file that replaces the road class (empty: none). A
// stop's load cells hold the load from that stop on; an empty cell keeps the value of the
// load before the stop.
//
// Validation is the file format's: the scenario the fields describe is written with
// scenarioToJson and read back with parseScenarioJson, so the editor refuses exactly what
// a scenario file would refuse, naming the key ("key 'segments[0].length_m': must be
// positive, not -5"). Only what the text of a cell means (a number, a road class letter, the
// curve notation) is checked here, named the same way. While the scenario is refused the
// message is shown and "Simulate" and "Save scenario…" are disabled.

#include "ridescope/engine/sim/scenario.h"

#include <QDialog>
#include <QString>
#include <QStringList>

#include <map>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace ridescope {

class ScenarioEditor : public QDialog {
  Q_OBJECT
 public:
  enum SegmentColumn {
    SegmentLengthColumn,
    SegmentRoadClassColumn,
    SegmentRoadProfileColumn,
    SegmentSpeedColumn,
    SegmentSlopeColumn,
    SegmentCurvesColumn,
    SegmentColumnCount
  };
  enum ObstacleColumn {
    ObstacleAtColumn,
    ObstacleTypeColumn,
    ObstacleHeightColumn,
    ObstacleLengthColumn,
    ObstacleSpeedColumn,  // empty: the segment's speed
    ObstacleColumnCount
  };
  enum StopColumn {
    StopAtColumn,
    StopDurationColumn,
    StopRiderColumn,  // the load after the stop; empty: unchanged
    StopPassengerColumn,
    StopLuggageColumn,
    StopColumnCount
  };

  // `vehicle_presets` fill the vehicle box; it is editable, for a vehicle file's path.
  // Starts with a one-segment scenario.
  explicit ScenarioEditor(const QStringList& vehicle_presets, QWidget* parent = nullptr);

  void setScenario(const sim::Scenario& scenario);
  // The scenario the fields describe; curves and stops sorted by at_m as a file reader
  // returns them. A number that cannot be read is NaN (validationError() names it).
  sim::Scenario scenario() const;
  // Empty when the scenario is valid, else the refusal naming the key.
  QString validationError() const;
  // The scenario file last loaded or saved here; empty before. What the fields hold now may
  // differ from it.
  QString fileName() const { return file_; }

  QTableWidget* segmentsTable() const { return segments_; }
  QTableWidget* obstaclesTable() const { return obstacles_; }
  QTableWidget* stopsTable() const { return stops_; }
  QPushButton* simulateButton() const { return simulate_; }
  QString validationMessage() const;  // the text the dialog shows

  void addSegmentRow();
  void addObstacleRow();
  void addStopRow();

 private:
  struct Built {
    sim::Scenario scenario;
    QString error;  // the first cell whose text means nothing, naming its key
  };
  Built build() const;
  void revalidate();
  void loadDialog();
  void saveDialog();

  QLineEdit* name_;
  QComboBox* vehicle_;
  QLineEdit* seed_;
  QLineEdit* rider_kg_;
  QLineEdit* passenger_kg_;
  QLineEdit* luggage_kg_;
  QLineEdit* accel_;
  QLineEdit* brake_;
  QLineEdit* max_roll_;
  QTableWidget* segments_;
  QTableWidget* obstacles_;
  QTableWidget* stops_;
  QLabel* message_;
  QPushButton* simulate_;
  QPushButton* save_;

  QString file_;
  sim::Scenario held_;  // what the dialog does not edit (rates, start) comes from here
  mutable std::map<QString, sim::MeasuredProfile> profiles_;  // read road profiles, by name
  bool filling_ = false;  // setScenario is filling the fields: no validation yet
};

}  // namespace ridescope
