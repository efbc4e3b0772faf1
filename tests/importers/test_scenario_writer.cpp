// Scenario files written by scenarioToJson / saveScenario read back to the same scenario.

#include "importers/atomic_file.h"
#include "importers/scenario_file.h"
#include "importers/scenario_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <string>

namespace ridescope {
namespace {

using ::testing::HasSubstr;

// Field by field. Speeds and slopes pass through km/h and percent and are compared to the
// last bits; every other number is written exactly.
void expectSameScenario(const sim::Scenario& a, const sim::Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.vehicle, b.vehicle);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.sample_rate_hz, b.sample_rate_hz);
  EXPECT_EQ(a.gps_rate_hz, b.gps_rate_hz);
  EXPECT_EQ(a.start.lat_deg, b.start.lat_deg);
  EXPECT_EQ(a.start.lon_deg, b.start.lon_deg);
  EXPECT_EQ(a.start.alt_m, b.start.alt_m);
  EXPECT_EQ(a.start.heading_deg, b.start.heading_deg);
  EXPECT_EQ(a.load.rider_kg, b.load.rider_kg);
  EXPECT_EQ(a.load.passenger_kg, b.load.passenger_kg);
  EXPECT_EQ(a.load.luggage_kg, b.load.luggage_kg);
  EXPECT_EQ(a.rider.accel_mps2, b.rider.accel_mps2);
  EXPECT_EQ(a.rider.brake_mps2, b.rider.brake_mps2);
  EXPECT_EQ(a.rider.max_roll_deg, b.rider.max_roll_deg);

  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    const sim::SegmentSpec& x = a.segments[i];
    const sim::SegmentSpec& y = b.segments[i];
    EXPECT_EQ(x.length_m, y.length_m);
    EXPECT_EQ(x.road_class, y.road_class);
    ASSERT_EQ(x.road_profile.has_value(), y.road_profile.has_value());
    if (x.road_profile) {
      EXPECT_EQ(x.road_profile->x_m, y.road_profile->x_m);
      EXPECT_EQ(x.road_profile->z_m, y.road_profile->z_m);
    }
    EXPECT_DOUBLE_EQ(x.speed_start_mps, y.speed_start_mps);
    EXPECT_DOUBLE_EQ(x.speed_end_mps, y.speed_end_mps);
    EXPECT_EQ(x.speed_start_mps == x.speed_end_mps, y.speed_start_mps == y.speed_end_mps);
    EXPECT_DOUBLE_EQ(x.slope, y.slope);
    ASSERT_EQ(x.curves.size(), y.curves.size());
    for (std::size_t k = 0; k < x.curves.size(); ++k) {
      EXPECT_EQ(x.curves[k].at_m, y.curves[k].at_m);
      EXPECT_EQ(x.curves[k].radius_m, y.curves[k].radius_m);
      EXPECT_EQ(x.curves[k].angle_deg, y.curves[k].angle_deg);
      EXPECT_EQ(x.curves[k].direction, y.curves[k].direction);
      EXPECT_EQ(x.curves[k].clothoid_m, y.curves[k].clothoid_m);
    }
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    EXPECT_EQ(a.obstacles[i].at_m, b.obstacles[i].at_m);
    EXPECT_EQ(a.obstacles[i].type, b.obstacles[i].type);
    EXPECT_EQ(a.obstacles[i].height_m, b.obstacles[i].height_m);
    EXPECT_EQ(a.obstacles[i].length_m, b.obstacles[i].length_m);
    ASSERT_EQ(a.obstacles[i].speed_mps.has_value(), b.obstacles[i].speed_mps.has_value());
    if (a.obstacles[i].speed_mps) {
      EXPECT_DOUBLE_EQ(*a.obstacles[i].speed_mps, *b.obstacles[i].speed_mps);
    }
  }
  ASSERT_EQ(a.stops.size(), b.stops.size());
  for (std::size_t i = 0; i < a.stops.size(); ++i) {
    SCOPED_TRACE("stop " + std::to_string(i));
    EXPECT_EQ(a.stops[i].at_m, b.stops[i].at_m);
    EXPECT_EQ(a.stops[i].duration_s, b.stops[i].duration_s);
    ASSERT_EQ(a.stops[i].load_after.has_value(), b.stops[i].load_after.has_value());
    if (a.stops[i].load_after) {
      EXPECT_EQ(a.stops[i].load_after->rider_kg, b.stops[i].load_after->rider_kg);
      EXPECT_EQ(a.stops[i].load_after->passenger_kg, b.stops[i].load_after->passenger_kg);
      EXPECT_EQ(a.stops[i].load_after->luggage_kg, b.stops[i].load_after->luggage_kg);
    }
  }
}

sim::Scenario roundTrip(const sim::Scenario& s) {
  const QByteArray json = scenarioToJson(s);
  return parseScenarioJson(std::string_view(json.constData(), static_cast<std::size_t>(json.size())), "ride.json");
}

// Curves, obstacles of every type, stops in and out of order with and without load
// changes, constant speeds and pairs, numbers that are not binary fractions.
sim::Scenario richScenario() {
  sim::Scenario s;
  s.name = "Rich \"ride\" — über the pass\\back";
  s.vehicle = "reference";
  s.seed = 9007199254740992u;  // 2^53, the largest seed a file holds
  s.sample_rate_hz = 200.0;
  s.gps_rate_hz = 5.0;
  s.start = {-33.8688, 151.2093, 12.5, 270.0};
  s.load = {78.3, 0.0, 12.25};
  s.rider = {1.8, 4.2, 38.5};

  sim::SegmentSpec town;
  town.length_m = 1234.5;
  town.road_class = road::RoadClass::C;
  town.speed_start_mps = town.speed_end_mps = 50.0 / 3.6;
  town.slope = 0.015;
  town.curves = {{100.0, 40.0, 120.0, sim::Turn::Left, 20.0}, {600.0, 18.3, 90.0, sim::Turn::Right, 0.0}};
  sim::SegmentSpec ramp;
  ramp.length_m = 800.0;
  ramp.road_class = road::RoadClass::H;
  ramp.speed_start_mps = 40.0 / 3.6;
  ramp.speed_end_mps = 80.0 / 3.6;
  ramp.slope = -0.08;
  sim::SegmentSpec fast;
  fast.length_m = 3000.0;
  fast.road_class = road::RoadClass::A;
  fast.speed_start_mps = fast.speed_end_mps = 27.7;  // m/s that is no round number of km/h
  fast.slope = 0.0;
  fast.curves = {{0.0, 300.0, 30.0, sim::Turn::Right, 50.0}};
  s.segments = {town, ramp, fast};

  s.obstacles = {{1500.0, sim::ObstacleType::Pothole, 0.05, 0.3, 25.0 / 3.6},
                 {200.0, sim::ObstacleType::Kerb, 0.14, 0.3, std::nullopt},
                 {2500.0, sim::ObstacleType::SpeedTable, 0.08, 4.0, 20.0 / 3.6},
                 {4000.0, sim::ObstacleType::RailCrossing, 0.03, 1.5, 65.0 / 3.6}};

  sim::StopSpec first{700.0, 15.0, std::nullopt};
  sim::StopSpec passenger{1800.0, 60.0, sim::Load{78.3, 94.0, 12.25}};
  sim::StopSpec drop{4500.0, 30.0, sim::Load{78.3, 0.0, 0.0}};
  sim::StopSpec same{3000.0, 5.0, sim::Load{78.3, 94.0, 12.25}};  // load given, nothing changes
  s.stops = {first, passenger, same, drop};
  return s;
}

TEST(ScenarioWriter, ReadsBackARichScenarioFieldByField) {
  const sim::Scenario s = richScenario();
  expectSameScenario(roundTrip(s), s);
}

TEST(ScenarioWriter, WritesTheFileUnitsAndTheSpeedPair) {
  const QByteArray json = scenarioToJson(richScenario());
  const std::string text = json.toStdString();
  EXPECT_THAT(text, HasSubstr(R"("speed_kmh": 50,)"));
  EXPECT_THAT(text, HasSubstr(R"("speed_kmh": [40, 80])"));
  EXPECT_THAT(text, HasSubstr(R"("slope_pct": 1.5)"));
  EXPECT_THAT(text, HasSubstr(R"("slope_pct": -8)"));
  EXPECT_THAT(text, HasSubstr(R"("road_class": "H")"));
  EXPECT_THAT(text, HasSubstr(R"("type": "rail_crossing")"));
  EXPECT_THAT(text, HasSubstr(R"("seed": 9007199254740992)"));
  QJsonParseError error;
  QJsonDocument::fromJson(json, &error);
  EXPECT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
}

TEST(ScenarioWriter, LoadChangeHoldsOnlyTheKeysThatChange) {
  const std::string text = scenarioToJson(richScenario()).toStdString();
  EXPECT_THAT(text, HasSubstr(R"("at_m": 1800, "duration_s": 60, "load_change": {"passenger_kg": 94}})"));
  EXPECT_THAT(text, HasSubstr(R"("at_m": 3000, "duration_s": 5, "load_change": {}})"));
  EXPECT_THAT(text, HasSubstr(R"("at_m": 4500, "duration_s": 30, "load_change": {"passenger_kg": 0, "luggage_kg": 0}})"));
  EXPECT_THAT(text, HasSubstr(R"("at_m": 700, "duration_s": 15})"));
}

TEST(ScenarioWriter, NonFiniteValueIsRefusedNamingItsKey) {
  sim::Scenario s = richScenario();
  s.segments[1].length_m = std::nan("");
  try {
    roundTrip(s);
    FAIL() << "accepted a NaN length";
  } catch (const ImportError& e) {
    EXPECT_THAT(e.message(), HasSubstr("segments[1].length_m"));
  }
}

TEST(ScenarioWriter, BundledSampleRideSavedAndLoadedIsTheSame) {
  const sim::Scenario sample = loadScenario(RIDESCOPE_SOURCE_DIR "/resources/scenarios/sample_ride.json");
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath(QStringLiteral("sample_copy.json"));
  saveScenario(path, sample);
  expectSameScenario(loadScenario(QFile::encodeName(path).toStdString()), sample);
}

TEST(ScenarioWriter, RoadProfileIsWrittenRelativeToTheSavedFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("roads")));
  ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("rides")));
  writeFileAtomically(dir.filePath(QStringLiteral("roads/cobbles.csv")), QByteArrayLiteral("x,z\n0,0\n0.5,0.01\n1,0\n"));
  writeFileAtomically(dir.filePath(QStringLiteral("roads/ride.json")), QByteArrayLiteral(R"({"segments": [
    {"length_m": 100, "road_class": "D", "road_profile": "cobbles.csv", "speed_kmh": 30}]})"));
  const sim::Scenario original = loadScenario(QFile::encodeName(dir.filePath(QStringLiteral("roads/ride.json"))).toStdString());
  ASSERT_TRUE(original.segments[0].road_profile);

  const QString saved = dir.filePath(QStringLiteral("rides/copy.json"));
  saveScenario(saved, original);
  QFile file(saved);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_THAT(file.readAll().toStdString(), HasSubstr(R"("road_profile": "../roads/cobbles.csv")"));
  expectSameScenario(loadScenario(QFile::encodeName(saved).toStdString()), original);
}

TEST(ScenarioWriter, SavingToAFolderThatIsNotThereThrowsAndLeavesNothing) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath(QStringLiteral("missing/ride.json"));
  EXPECT_THROW(saveScenario(path, richScenario()), WriteError);
  EXPECT_FALSE(QFile::exists(path));
}

}  // namespace
}  // namespace ridescope
