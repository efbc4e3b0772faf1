// The "New virtual ride" dialog: a scenario in and out unchanged, the file format's
// refusals shown with their key, rows added, speed pairs read.

#include "importers/scenario_file.h"
#include "widgets/scenario_editor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QAbstractItemModel>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>

#include <string>

namespace ridescope {
namespace {

using ::testing::HasSubstr;

sim::Scenario sampleRide() { return loadScenario(RIDESCOPE_SOURCE_DIR "/resources/scenarios/sample_ride.json"); }

class ScenarioEditorTest : public ::testing::Test {
 protected:
  void SetUp() override { QLocale::setDefault(QLocale::c()); }

  // Sets a cell through the model, as an edit in the view would.
  void setCell(QTableWidget* table, int row, int column, const QString& text) {
    ASSERT_TRUE(table->model()->setData(table->model()->index(row, column), text));
  }

  ScenarioEditor editor{{QStringLiteral("reference"), QStringLiteral("touring")}};
};

TEST_F(ScenarioEditorTest, StartsValidWithOneSegment) {
  EXPECT_EQ(editor.windowTitle(), QStringLiteral("New virtual ride"));
  EXPECT_EQ(editor.simulateButton()->text(), QStringLiteral("Simulate"));
  EXPECT_EQ(editor.validationError(), QString());
  EXPECT_TRUE(editor.simulateButton()->isEnabled());
  EXPECT_EQ(editor.scenario().segments.size(), 1u);
}

TEST_F(ScenarioEditorTest, SampleRideRoundTrips) {
  const sim::Scenario sample = sampleRide();
  editor.setScenario(sample);
  EXPECT_EQ(editor.validationError(), QString());
  const sim::Scenario s = editor.scenario();

  EXPECT_EQ(s.name, sample.name);
  EXPECT_EQ(s.vehicle, sample.vehicle);
  EXPECT_EQ(s.seed, sample.seed);
  EXPECT_EQ(s.sample_rate_hz, sample.sample_rate_hz);
  EXPECT_EQ(s.gps_rate_hz, sample.gps_rate_hz);
  EXPECT_EQ(s.start.lat_deg, sample.start.lat_deg);
  EXPECT_EQ(s.start.heading_deg, sample.start.heading_deg);
  EXPECT_EQ(s.load.rider_kg, sample.load.rider_kg);
  EXPECT_EQ(s.load.passenger_kg, sample.load.passenger_kg);
  EXPECT_EQ(s.load.luggage_kg, sample.load.luggage_kg);
  EXPECT_EQ(s.rider.accel_mps2, sample.rider.accel_mps2);
  EXPECT_EQ(s.rider.brake_mps2, sample.rider.brake_mps2);
  EXPECT_EQ(s.rider.max_roll_deg, sample.rider.max_roll_deg);

  ASSERT_EQ(s.segments.size(), sample.segments.size());
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    const sim::SegmentSpec& a = s.segments[i];
    const sim::SegmentSpec& b = sample.segments[i];
    EXPECT_EQ(a.length_m, b.length_m);
    EXPECT_EQ(a.road_class, b.road_class);
    EXPECT_EQ(a.road_profile.has_value(), b.road_profile.has_value());
    EXPECT_EQ(a.speed_start_mps, b.speed_start_mps);
    EXPECT_EQ(a.speed_end_mps, b.speed_end_mps);
    EXPECT_EQ(a.slope, b.slope);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (std::size_t k = 0; k < a.curves.size(); ++k) {
      EXPECT_EQ(a.curves[k].at_m, b.curves[k].at_m);
      EXPECT_EQ(a.curves[k].radius_m, b.curves[k].radius_m);
      EXPECT_EQ(a.curves[k].angle_deg, b.curves[k].angle_deg);
      EXPECT_EQ(a.curves[k].direction, b.curves[k].direction);
      EXPECT_EQ(a.curves[k].clothoid_m, b.curves[k].clothoid_m);
    }
  }
  ASSERT_EQ(s.obstacles.size(), sample.obstacles.size());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    EXPECT_EQ(s.obstacles[i].at_m, sample.obstacles[i].at_m);
    EXPECT_EQ(s.obstacles[i].type, sample.obstacles[i].type);
    EXPECT_EQ(s.obstacles[i].height_m, sample.obstacles[i].height_m);
    EXPECT_EQ(s.obstacles[i].length_m, sample.obstacles[i].length_m);
    EXPECT_EQ(s.obstacles[i].speed_mps, sample.obstacles[i].speed_mps);
  }
  ASSERT_EQ(s.stops.size(), sample.stops.size());
  for (std::size_t i = 0; i < s.stops.size(); ++i) {
    SCOPED_TRACE("stop " + std::to_string(i));
    EXPECT_EQ(s.stops[i].at_m, sample.stops[i].at_m);
    EXPECT_EQ(s.stops[i].duration_s, sample.stops[i].duration_s);
    ASSERT_EQ(s.stops[i].load_after.has_value(), sample.stops[i].load_after.has_value());
    if (s.stops[i].load_after) {
      EXPECT_EQ(s.stops[i].load_after->rider_kg, sample.stops[i].load_after->rider_kg);
      EXPECT_EQ(s.stops[i].load_after->passenger_kg, sample.stops[i].load_after->passenger_kg);
      EXPECT_EQ(s.stops[i].load_after->luggage_kg, sample.stops[i].load_after->luggage_kg);
    }
  }
}

TEST_F(ScenarioEditorTest, ShowsTheCellsInTheFileUnits) {
  editor.setScenario(sampleRide());
  const QTableWidget* segments = editor.segmentsTable();
  EXPECT_EQ(segments->item(4, ScenarioEditor::SegmentSlopeColumn)->text(), QStringLiteral("9"));
  EXPECT_EQ(segments->item(3, ScenarioEditor::SegmentSpeedColumn)->text(), QStringLiteral("90"));
  EXPECT_EQ(segments->item(0, ScenarioEditor::SegmentCurvesColumn)->text(),
            QStringLiteral("150 m: R 18 m, 90° right, clothoid 5 m"));
  EXPECT_EQ(editor.stopsTable()->item(1, ScenarioEditor::StopPassengerColumn)->text(), QStringLiteral("94"));
  EXPECT_EQ(editor.stopsTable()->item(0, ScenarioEditor::StopPassengerColumn)->text(), QString());
}

TEST_F(ScenarioEditorTest, UnknownRoadClassNamesTheKeyAndDisablesSimulate) {
  editor.setScenario(sampleRide());
  setCell(editor.segmentsTable(), 2, ScenarioEditor::SegmentRoadClassColumn, QStringLiteral("Z"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("segments[2].road_class"));
  EXPECT_EQ(editor.validationMessage(), editor.validationError());
  EXPECT_FALSE(editor.simulateButton()->isEnabled());

  setCell(editor.segmentsTable(), 2, ScenarioEditor::SegmentRoadClassColumn, QStringLiteral("C"));
  EXPECT_EQ(editor.validationError(), QString());
  EXPECT_TRUE(editor.simulateButton()->isEnabled());
  EXPECT_EQ(editor.scenario().segments[2].road_class, road::RoadClass::C);
}

TEST_F(ScenarioEditorTest, NegativeLengthIsTheFileFormatsRefusal) {
  setCell(editor.segmentsTable(), 0, ScenarioEditor::SegmentLengthColumn, QStringLiteral("-5"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("key 'segments[0].length_m': must be positive"));
  EXPECT_THAT(editor.validationMessage().toStdString(), HasSubstr("segments[0].length_m"));
  EXPECT_FALSE(editor.simulateButton()->isEnabled());
}

TEST_F(ScenarioEditorTest, TextThatIsNoNumberNamesItsKey) {
  editor.addObstacleRow();
  setCell(editor.obstaclesTable(), 0, ScenarioEditor::ObstacleHeightColumn, QStringLiteral("deep"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("obstacles[0].height_m"));
  EXPECT_FALSE(editor.simulateButton()->isEnabled());
}

TEST_F(ScenarioEditorTest, CurveNotationIsReadAndCheckedByTheFileFormat) {
  QTableWidget* segments = editor.segmentsTable();
  setCell(segments, 0, ScenarioEditor::SegmentCurvesColumn,
          QStringLiteral("400 m: R 80 m, 90° right; 100 m: R 40 m, 120° left, clothoid 20 m"));
  ASSERT_EQ(editor.validationError(), QString());
  const sim::Scenario s = editor.scenario();
  ASSERT_EQ(s.segments[0].curves.size(), 2u);
  EXPECT_EQ(s.segments[0].curves[0].at_m, 100.0);  // sorted by at_m, as a file reader returns them
  EXPECT_EQ(s.segments[0].curves[0].radius_m, 40.0);
  EXPECT_EQ(s.segments[0].curves[0].angle_deg, 120.0);
  EXPECT_EQ(s.segments[0].curves[0].direction, sim::Turn::Left);
  EXPECT_EQ(s.segments[0].curves[0].clothoid_m, 20.0);
  EXPECT_EQ(s.segments[0].curves[1].direction, sim::Turn::Right);
  EXPECT_EQ(s.segments[0].curves[1].clothoid_m, 0.0);

  setCell(segments, 0, ScenarioEditor::SegmentCurvesColumn, QStringLiteral("100 m: R 40 m, left"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("segments[0].curves[0]"));
  // Beyond the segment's 1000 m: the file reader's check.
  setCell(segments, 0, ScenarioEditor::SegmentCurvesColumn, QStringLiteral("990 m: R 40 m, 90° left"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("segments[0].curves[0]"));
  EXPECT_FALSE(editor.simulateButton()->isEnabled());
}

TEST_F(ScenarioEditorTest, AddedRowsAddASegmentAndAnObstacle) {
  editor.setScenario(sampleRide());
  const sim::Scenario before = editor.scenario();
  editor.addSegmentRow();
  editor.addObstacleRow();
  EXPECT_EQ(editor.validationError(), QString());
  const sim::Scenario after = editor.scenario();
  EXPECT_EQ(after.segments.size(), before.segments.size() + 1);
  EXPECT_EQ(after.obstacles.size(), before.obstacles.size() + 1);
  EXPECT_GT(after.segments.back().length_m, 0.0);
  EXPECT_EQ(after.obstacles.back().type, sim::ObstacleType::Pothole);
}

TEST_F(ScenarioEditorTest, SpeedPairIsAConstantAcceleration) {
  setCell(editor.segmentsTable(), 0, ScenarioEditor::SegmentSpeedColumn, QStringLiteral("40–80"));
  EXPECT_EQ(editor.validationError(), QString());
  const sim::Scenario s = editor.scenario();
  EXPECT_DOUBLE_EQ(s.segments[0].speed_start_mps, 40.0 / 3.6);
  EXPECT_DOUBLE_EQ(s.segments[0].speed_end_mps, 80.0 / 3.6);

  setCell(editor.segmentsTable(), 0, ScenarioEditor::SegmentSpeedColumn, QStringLiteral("40-300"));
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("segments[0].speed_kmh[1]"));
}

TEST_F(ScenarioEditorTest, StopLoadCellsChangeTheLoadFromTheStopOn) {
  editor.addStopRow();
  editor.addStopRow();
  QTableWidget* stops = editor.stopsTable();
  setCell(stops, 0, ScenarioEditor::StopAtColumn, QStringLiteral("800"));
  setCell(stops, 0, ScenarioEditor::StopLuggageColumn, QStringLiteral("0"));
  setCell(stops, 1, ScenarioEditor::StopAtColumn, QStringLiteral("300"));
  setCell(stops, 1, ScenarioEditor::StopPassengerColumn, QStringLiteral("70"));
  ASSERT_EQ(editor.validationError(), QString());
  const sim::Scenario s = editor.scenario();
  ASSERT_EQ(s.stops.size(), 2u);
  EXPECT_EQ(s.stops[0].at_m, 300.0);
  ASSERT_TRUE(s.stops[0].load_after);
  EXPECT_EQ(s.stops[0].load_after->passenger_kg, 70.0);
  ASSERT_TRUE(s.stops[1].load_after);
  EXPECT_EQ(s.stops[1].load_after->passenger_kg, 70.0);  // carried on
  EXPECT_EQ(s.stops[1].load_after->luggage_kg, 0.0);
}

TEST_F(ScenarioEditorTest, RemovingTheOnlySegmentIsRefused) {
  editor.segmentsTable()->setCurrentCell(0, 0);
  editor.segmentsTable()->removeRow(0);
  EXPECT_THAT(editor.validationError().toStdString(), HasSubstr("segments"));
}

}  // namespace
}  // namespace ridescope
