// Scenario files (scenario.md): defaults, unit conversions, curves, obstacles, stops and
// measured road profiles, and every refusal naming the key as the file spells it.

#include "importers/scenario_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QString>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace ridescope {
namespace {

using ::testing::DoubleNear;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kScenarios = std::string(RIDESCOPE_TEST_DATA_DIR) + "/scenarios";

// The example of scenario.md, with one obstacle type picked out of the list.
constexpr std::string_view kExample = R"({
 "name": "Example",
 "vehicle": "reference",
 "seed": 1,
 "sample_rate_hz": 100, "gps_rate_hz": 10,
 "start": {"lat": 48.18, "lon": 11.56, "alt_m": 520, "heading_deg": 90},
 "load": {"rider_kg": 85, "passenger_kg": 0, "luggage_kg": 0},
 "segments": [
   {"length_m": 1000, "road_class": "B", "speed_kmh": 60, "slope_pct": 0},
   {"length_m": 800,  "road_class": "A", "speed_kmh": [40, 80], "slope_pct": 8,
    "curves": [{"at_m": 100, "radius_m": 40, "angle_deg": 120, "direction": "left",
                "clothoid_m": 20}]}
 ],
 "obstacles": [{"at_m": 1500, "type": "pothole",
                "height_m": 0.05, "length_m": 0.3, "speed_kmh": 25}],
 "stops": [{"at_m": 1800, "duration_s": 60, "load_change": {"passenger_kg": 94}}],
 "rider": {"accel_mps2": 1.5, "brake_mps2": 3.0, "max_roll_deg": 45}
})";

// One segment of 1000 m and whatever `more` adds at the top level.
std::string oneSegment(std::string_view segment_keys, std::string_view more = "") {
  return std::string(R"({"segments": [{"length_m": 1000, "road_class": "B", "speed_kmh": 50)") +
         (segment_keys.empty() ? "" : ", ") + std::string(segment_keys) + "}]" +
         (more.empty() ? "" : ", ") + std::string(more) + "}";
}

std::optional<ImportError> refusal(std::string_view json) {
  try {
    parseScenarioJson(json, "ride.json");
  } catch (const ImportError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << json;
  return std::nullopt;
}

std::string refusalMessage(std::string_view json) {
  const auto e = refusal(json);
  return e ? e->message() : std::string();
}

TEST(ScenarioFile, TakesTheDefaultsOfScenarioMd) {
  const sim::Scenario s =
      parseScenarioJson(R"({"segments": [{"length_m": 100, "road_class": "B", "speed_kmh": 36}]})", "dir/quiet.json");
  EXPECT_EQ(s.name, "quiet");
  EXPECT_EQ(s.vehicle, "reference");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.sample_rate_hz, 100.0);
  EXPECT_EQ(s.gps_rate_hz, 10.0);
  EXPECT_EQ(s.start.lat_deg, 48.18);
  EXPECT_EQ(s.start.lon_deg, 11.56);
  EXPECT_EQ(s.start.alt_m, 520.0);
  EXPECT_EQ(s.start.heading_deg, 90.0);
  EXPECT_EQ(s.load.rider_kg, 85.0);
  EXPECT_EQ(s.load.passenger_kg, 0.0);
  EXPECT_EQ(s.load.luggage_kg, 0.0);
  EXPECT_EQ(s.rider.accel_mps2, 1.5);
  EXPECT_EQ(s.rider.brake_mps2, 3.0);
  EXPECT_EQ(s.rider.max_roll_deg, 45.0);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_TRUE(s.stops.empty());
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_EQ(s.segments[0].slope, 0.0);
  EXPECT_TRUE(s.segments[0].curves.empty());
  EXPECT_FALSE(s.segments[0].road_profile.has_value());
}

TEST(ScenarioFile, ConvertsKilometresPerHourAndPercent) {
  const sim::Scenario s = parseScenarioJson(
      R"({"segments": [{"length_m": 500, "road_class": "C", "speed_kmh": 36, "slope_pct": 8},
                       {"length_m": 500, "road_class": "c", "speed_kmh": [18, 72], "slope_pct": -12.5}],
          "obstacles": [{"at_m": 600, "type": "kerb", "height_m": 0.1, "length_m": 0.2, "speed_kmh": 9}]})",
      "ride.json");
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(s.segments[0].speed_start_mps, 10.0);
  EXPECT_DOUBLE_EQ(s.segments[0].speed_end_mps, 10.0);
  EXPECT_DOUBLE_EQ(s.segments[0].slope, 0.08);
  EXPECT_EQ(s.segments[0].road_class, road::RoadClass::C);
  EXPECT_DOUBLE_EQ(s.segments[1].speed_start_mps, 5.0);
  EXPECT_DOUBLE_EQ(s.segments[1].speed_end_mps, 20.0);
  EXPECT_DOUBLE_EQ(s.segments[1].slope, -0.125);
  EXPECT_EQ(s.segments[1].road_class, road::RoadClass::C);
  ASSERT_EQ(s.obstacles.size(), 1u);
  ASSERT_TRUE(s.obstacles[0].speed_mps.has_value());
  EXPECT_DOUBLE_EQ(*s.obstacles[0].speed_mps, 2.5);
}

TEST(ScenarioFile, ReadsTheExampleOfScenarioMd) {
  const sim::Scenario s = parseScenarioJson(kExample, "example.json");
  EXPECT_EQ(s.name, "Example");
  EXPECT_DOUBLE_EQ(s.length_m(), 1800.0);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_EQ(s.segments[0].road_class, road::RoadClass::B);
  EXPECT_EQ(s.segments[1].road_class, road::RoadClass::A);
  ASSERT_EQ(s.segments[1].curves.size(), 1u);
  const sim::CurveSpec& c = s.segments[1].curves[0];
  EXPECT_EQ(c.at_m, 100.0);
  EXPECT_EQ(c.radius_m, 40.0);
  EXPECT_EQ(c.angle_deg, 120.0);
  EXPECT_EQ(c.direction, sim::Turn::Left);
  EXPECT_EQ(c.clothoid_m, 20.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].type, sim::ObstacleType::Pothole);
  EXPECT_EQ(s.obstacles[0].at_m, 1500.0);
  EXPECT_EQ(s.obstacles[0].height_m, 0.05);
  EXPECT_EQ(s.obstacles[0].length_m, 0.3);
  ASSERT_EQ(s.stops.size(), 1u);
  EXPECT_EQ(s.stops[0].at_m, 1800.0);
  EXPECT_EQ(s.stops[0].duration_s, 60.0);
  ASSERT_TRUE(s.stops[0].load_after.has_value());
  EXPECT_EQ(s.stops[0].load_after->rider_kg, 85.0);
  EXPECT_EQ(s.stops[0].load_after->passenger_kg, 94.0);
  EXPECT_EQ(s.stops[0].load_after->luggage_kg, 0.0);
}

TEST(ScenarioFile, ReadsEveryObstacleType) {
  const sim::Scenario s = parseScenarioJson(
      oneSegment("", R"("obstacles": [
        {"at_m": 10, "type": "pothole", "height_m": 0.05, "length_m": 0.3},
        {"at_m": 20, "type": "kerb", "height_m": 0.12, "length_m": 0.2},
        {"at_m": 30, "type": "speed_table", "height_m": 0.08, "length_m": 6},
        {"at_m": 40, "type": "rail_crossing", "height_m": 0.02, "length_m": 1.5}])"),
      "ride.json");
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[0].type, sim::ObstacleType::Pothole);
  EXPECT_EQ(s.obstacles[1].type, sim::ObstacleType::Kerb);
  EXPECT_EQ(s.obstacles[2].type, sim::ObstacleType::SpeedTable);
  EXPECT_EQ(s.obstacles[3].type, sim::ObstacleType::RailCrossing);
  EXPECT_FALSE(s.obstacles[0].speed_mps.has_value());
}

TEST(ScenarioFile, LoadChangesReplaceTheLoadFromTheirStopOn) {
  // Written out of order: the luggage goes on at 600 m, the passenger at 300 m.
  const sim::Scenario s = parseScenarioJson(
      oneSegment("", R"("load": {"rider_kg": 70, "luggage_kg": 5},
        "stops": [{"at_m": 600, "duration_s": 30, "load_change": {"luggage_kg": 20}},
                  {"at_m": 300, "duration_s": 120, "load_change": {"passenger_kg": 60}},
                  {"at_m": 800, "duration_s": 10}])"),
      "ride.json");
  ASSERT_EQ(s.stops.size(), 3u);
  EXPECT_EQ(s.stops[0].at_m, 300.0);
  ASSERT_TRUE(s.stops[0].load_after.has_value());
  EXPECT_EQ(s.stops[0].load_after->rider_kg, 70.0);
  EXPECT_EQ(s.stops[0].load_after->passenger_kg, 60.0);
  EXPECT_EQ(s.stops[0].load_after->luggage_kg, 5.0);
  EXPECT_EQ(s.stops[1].at_m, 600.0);
  ASSERT_TRUE(s.stops[1].load_after.has_value());
  EXPECT_EQ(s.stops[1].load_after->passenger_kg, 60.0);
  EXPECT_EQ(s.stops[1].load_after->luggage_kg, 20.0);
  EXPECT_EQ(s.stops[2].at_m, 800.0);
  EXPECT_FALSE(s.stops[2].load_after.has_value());
}

TEST(ScenarioFile, CurvesComeSortedAlongTheirSegment) {
  const sim::Scenario s = parseScenarioJson(
      oneSegment(R"("curves": [{"at_m": 500, "radius_m": 100, "angle_deg": 90, "direction": "right"},
                              {"at_m": 100, "radius_m": 50, "angle_deg": 60, "direction": "left"}])"),
      "ride.json");
  ASSERT_EQ(s.segments[0].curves.size(), 2u);
  EXPECT_EQ(s.segments[0].curves[0].at_m, 100.0);
  EXPECT_EQ(s.segments[0].curves[0].direction, sim::Turn::Left);
  EXPECT_EQ(s.segments[0].curves[0].clothoid_m, 0.0);
  EXPECT_EQ(s.segments[0].curves[1].at_m, 500.0);
  EXPECT_EQ(s.segments[0].curves[1].direction, sim::Turn::Right);
}

TEST(ScenarioFile, ACurveMayEndExactlyWhereItsSegmentEnds) {
  // 20 m clothoid + 40 m · π/2: the curve is L + R·θ long.
  const double curve_m = 20.0 + 40.0 * std::numbers::pi / 2.0;
  const std::string at = QString::number(1000.0 - curve_m, 'g', 17).toStdString();
  EXPECT_NO_THROW(parseScenarioJson(
      oneSegment(R"("curves": [{"at_m": )" + at +
                 R"(, "radius_m": 40, "angle_deg": 90, "direction": "left", "clothoid_m": 20}])"),
      "ride.json"));
}

TEST(ScenarioFile, TheRoadsBandEndsWhereTheScenarioSays) {
  EXPECT_DOUBLE_EQ(parseScenarioJson(oneSegment(""), "ride.json").road_max_cpm, road::kIsoBandMax_cpm);
  EXPECT_DOUBLE_EQ(parseScenarioJson(oneSegment("", R"("road_max_cycles_per_m": 5.66)"), "ride.json").road_max_cpm,
                   5.66);
  EXPECT_EQ(refusalMessage(oneSegment("", R"("road_max_cycles_per_m": 1)")),
            "key 'road_max_cycles_per_m': must lie in [2.83, 10], not 1");
}

TEST(ScenarioFile, UnknownKeysAreIgnored) {
  const sim::Scenario s = parseScenarioJson(
      R"({"author": "me", "segments": [{"length_m": 100, "road_class": "B", "speed_kmh": 36, "surface": "wet",
          "curves": [{"at_m": 0, "radius_m": 50, "angle_deg": 90, "direction": "left", "banking_deg": 3}]}],
          "rider": {"accel_mps2": 2, "style": "sporty"}})",
      "ride.json");
  EXPECT_EQ(s.rider.accel_mps2, 2.0);
  EXPECT_EQ(s.segments[0].curves.size(), 1u);
}

TEST(ScenarioFile, ARoadProfileIsNamedAndReadByLoadScenario) {
  const sim::Scenario parsed = parseScenarioJson(
      R"({"segments": [{"length_m": 100, "road_profile": "roads/a.csv", "speed_kmh": 36}]})", "ride.json");
  ASSERT_TRUE(parsed.segments[0].road_profile.has_value());
  EXPECT_EQ(parsed.segments[0].road_profile->source, "roads/a.csv");
  EXPECT_TRUE(parsed.segments[0].road_profile->x_m.empty());
}

TEST(ScenarioFile, LoadScenarioResolvesTheRoadProfileAgainstTheScenariosFolder) {
  const sim::Scenario s = loadScenario(kScenarios + "/measured_crossing.json");
  EXPECT_EQ(s.name, "Measured crossing");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.vehicle, kScenarios + "/vehicles/light.json");
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_FALSE(s.segments[0].road_profile.has_value());
  EXPECT_FALSE(s.segments[2].road_profile.has_value());
  EXPECT_EQ(s.segments[2].road_class, road::RoadClass::C);
  ASSERT_TRUE(s.segments[1].road_profile.has_value());
  const sim::MeasuredProfile& profile = *s.segments[1].road_profile;
  EXPECT_EQ(profile.source, kScenarios + "/profiles/cobbles.csv");
  EXPECT_THAT(profile.x_m, ElementsAre(0.0, 0.5, 1.0, 1.5, 2.0));
  EXPECT_THAT(profile.z_m, ElementsAre(0.0, 0.004, -0.003, 0.006, 0.0));
  EXPECT_DOUBLE_EQ(s.segments[1].speed_start_mps, 10.0);
  EXPECT_DOUBLE_EQ(s.segments[1].speed_end_mps, 5.0);
  EXPECT_DOUBLE_EQ(s.segments[1].slope, -0.02);
}

TEST(ScenarioFile, AMissingRoadProfileNamesItsKey) {
  const std::string path = kScenarios + "/missing_profile.json";
  try {
    loadScenario(path);
    FAIL() << "accepted " << path;
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.message(), StartsWith("key 'segments[1].road_profile': no such file: "));
    EXPECT_THAT(e.message(), HasSubstr("profiles/no_such_road.csv"));
  }
}

// --- refusals ---------------------------------------------------------------------------

TEST(ScenarioRefusal, SegmentsMissingOrEmpty) {
  EXPECT_EQ(refusalMessage(R"({"name": "x"})"), "key 'segments': missing");
  EXPECT_EQ(refusalMessage(R"({"segments": []})"), "key 'segments': needs at least one segment");
  EXPECT_EQ(refusalMessage(R"({"segments": {}})"), "key 'segments': expected an array");
}

TEST(ScenarioRefusal, SegmentLengthAndSpeed) {
  EXPECT_EQ(refusalMessage(R"({"segments": [{"road_class": "B", "speed_kmh": 50}]})"),
            "key 'segments[0].length_m': missing");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 0, "road_class": "B", "speed_kmh": 50}]})"),
            "key 'segments[0].length_m': must be positive, not 0");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B"}]})"),
            "key 'segments[0].speed_kmh': missing");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": 0}]})"),
            "key 'segments[0].speed_kmh': must be positive, not 0");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": 300}]})"),
            "key 'segments[0].speed_kmh': 300 is beyond the plausible 250");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": "fast"}]})"),
            "key 'segments[0].speed_kmh': expected a number or a pair [from, to]");
}

TEST(ScenarioRefusal, SpeedPairOfTheWrongArity) {
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": 50},
                                           {"length_m": 10, "road_class": "B", "speed_kmh": [40, 60, 80]}]})"),
            "key 'segments[1].speed_kmh': expected a number or a pair [from, to], not an array of 3");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": [40]}]})"),
            "key 'segments[0].speed_kmh': expected a number or a pair [from, to], not an array of 1");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": [40, "60"]}]})"),
            "key 'segments[0].speed_kmh[1]': expected a number");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": [-5, 60]}]})"),
            "key 'segments[0].speed_kmh[0]': must be positive, not -5");
}

TEST(ScenarioRefusal, UnknownRoadClass) {
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "B", "speed_kmh": 50},
                                           {"length_m": 10, "road_class": "Z", "speed_kmh": 50}]})"),
            "key 'segments[1].road_class': unknown ISO 8608 class 'Z' (A–H)");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": "AB", "speed_kmh": 50}]})"),
            "key 'segments[0].road_class': unknown ISO 8608 class 'AB' (A–H)");
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "road_class": 2, "speed_kmh": 50}]})"),
            "key 'segments[0].road_class': expected a string");
}

TEST(ScenarioRefusal, NeitherRoadClassNorProfile) {
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 10, "speed_kmh": 50}]})"),
            "key 'segments[0]': needs a road_class or a road_profile");
}

TEST(ScenarioRefusal, SlopeBeyondOneHundredPercent) {
  EXPECT_EQ(refusalMessage(oneSegment(R"("slope_pct": -120)")),
            "key 'segments[0].slope_pct': must lie in [-100, 100], not -120");
}

TEST(ScenarioRefusal, CurveValues) {
  EXPECT_EQ(refusalMessage(R"({"segments": [
                {"length_m": 10, "road_class": "B", "speed_kmh": 50},
                {"length_m": 10, "road_class": "B", "speed_kmh": 50},
                {"length_m": 1000, "road_class": "B", "speed_kmh": 50,
                 "curves": [{"at_m": 0, "radius_m": -40, "angle_deg": 90, "direction": "left"}]}]})"),
            "key 'segments[2].curves[0].radius_m': must be positive, not -40");
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [{"at_m": 0, "radius_m": 40, "angle_deg": 0, "direction": "left"}])")),
            "key 'segments[0].curves[0].angle_deg': must lie in (0, 360], not 0");
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [{"at_m": 0, "radius_m": 40, "angle_deg": 361, "direction": "left"}])")),
            "key 'segments[0].curves[0].angle_deg': must lie in (0, 360], not 361");
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [{"at_m": 0, "radius_m": 40, "angle_deg": 90, "direction": "up"}])")),
            "key 'segments[0].curves[0].direction': unknown direction 'up' (left, right)");
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [{"at_m": 0, "radius_m": 40, "angle_deg": 90}])")),
            "key 'segments[0].curves[0].direction': missing");
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [{"at_m": -1, "radius_m": 40, "angle_deg": 90, "direction": "left"}])")),
            "key 'segments[0].curves[0].at_m': must be zero or positive, not -1");
}

TEST(ScenarioRefusal, ClothoidsThatTurnMoreThanTheCurve) {
  // Two clothoids of 40 m into 40 m turn 1 rad (57.3°) together: more than 45°.
  EXPECT_EQ(refusalMessage(oneSegment(
                R"("curves": [{"at_m": 0, "radius_m": 40, "angle_deg": 45, "direction": "left", "clothoid_m": 40}])")),
            "key 'segments[0].curves[0].clothoid_m': the two clothoids alone turn 57.29578°, more than angle_deg 45");
}

TEST(ScenarioRefusal, ACurveThatDoesNotFitItsSegment) {
  // 20 m + 40 m · 120° (2.0944 rad) = 103.7758 m from 700 m: past the 800 m segment.
  EXPECT_EQ(refusalMessage(R"({"segments": [
                {"length_m": 1000, "road_class": "B", "speed_kmh": 60},
                {"length_m": 800, "road_class": "A", "speed_kmh": 60,
                 "curves": [{"at_m": 700, "radius_m": 40, "angle_deg": 120, "direction": "left", "clothoid_m": 20}]}]})"),
            "key 'segments[1].curves[0]': runs from 700 m to 803.7758 m, beyond the segment's length_m 800");
}

TEST(ScenarioRefusal, OverlappingCurves) {
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [
                {"at_m": 100, "radius_m": 40, "angle_deg": 120, "direction": "left", "clothoid_m": 20},
                {"at_m": 150, "radius_m": 60, "angle_deg": 90, "direction": "right"}])")),
            "key 'segments[0].curves[1]': starts at 150 m, inside segments[0].curves[0] (100 m to 203.7758 m)");
  // Listed out of order: the one that starts inside the other is named by its place in the file.
  EXPECT_EQ(refusalMessage(oneSegment(R"("curves": [
                {"at_m": 150, "radius_m": 60, "angle_deg": 90, "direction": "right"},
                {"at_m": 100, "radius_m": 40, "angle_deg": 120, "direction": "left", "clothoid_m": 20}])")),
            "key 'segments[0].curves[0]': starts at 150 m, inside segments[0].curves[1] (100 m to 203.7758 m)");
}

TEST(ScenarioRefusal, ObstacleBeyondTheRoute) {
  EXPECT_EQ(refusalMessage(R"({"segments": [{"length_m": 1000, "road_class": "B", "speed_kmh": 60},
                                           {"length_m": 800, "road_class": "A", "speed_kmh": 60}],
              "obstacles": [{"at_m": 1900, "type": "pothole", "height_m": 0.05, "length_m": 0.3}]})"),
            "key 'obstacles[0].at_m': 1900 m is beyond the route's end at 1800 m");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": 999.9, "type": "kerb", "height_m": 0.1, "length_m": 0.3}])")),
            "key 'obstacles[0].length_m': the obstacle ends at 1000.2 m, beyond the route's end at 1000 m");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": -3, "type": "kerb", "height_m": 0.1, "length_m": 0.3}])")),
            "key 'obstacles[0].at_m': must be zero or positive, not -3");
}

TEST(ScenarioRefusal, ObstacleValues) {
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": 5, "type": "bump", "height_m": 0.1, "length_m": 0.3}])")),
            "key 'obstacles[0].type': unknown obstacle type 'bump' (pothole, kerb, speed_table, rail_crossing)");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": 5, "type": "kerb", "height_m": 0.8, "length_m": 0.3}])")),
            "key 'obstacles[0].height_m': 0.8 is beyond the plausible 0.5");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": 5, "type": "kerb", "height_m": 0, "length_m": 0.3}])")),
            "key 'obstacles[0].height_m': must be positive, not 0");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("obstacles": [{"at_m": 5, "type": "kerb", "height_m": 0.1}])")),
            "key 'obstacles[0].length_m': missing");
}

TEST(ScenarioRefusal, StopValues) {
  EXPECT_EQ(refusalMessage(oneSegment("", R"("stops": [{"at_m": 1200, "duration_s": 60}])")),
            "key 'stops[0].at_m': 1200 m is beyond the route's end at 1000 m");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("stops": [{"at_m": 100, "duration_s": 0}])")),
            "key 'stops[0].duration_s': must be positive, not 0");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("stops": [{"at_m": 100, "duration_s": 5, "load_change": {"passenger_kg": -70}}])")),
            "key 'stops[0].load_change.passenger_kg': must be zero or positive, not -70");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("stops": [{"at_m": 100, "duration_s": 5, "load_change": 70}])")),
            "key 'stops[0].load_change': expected an object");
}

TEST(ScenarioRefusal, RatesLoadRiderAndSeed) {
  EXPECT_EQ(refusalMessage(oneSegment("", R"("sample_rate_hz": 5)")),
            "key 'sample_rate_hz': must lie in [10, 10000], not 5");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("sample_rate_hz": 50, "gps_rate_hz": 100)")),
            "key 'gps_rate_hz': must be positive and at most sample_rate_hz (50), not 100");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("gps_rate_hz": 0)")),
            "key 'gps_rate_hz': must be positive and at most sample_rate_hz (100), not 0");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("load": {"rider_kg": 0})")), "key 'load.rider_kg': must be positive, not 0");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("rider": {"max_roll_deg": 95})")), "key 'rider.max_roll_deg': must lie in (0, 90)");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("seed": 1.5)")), "key 'seed': must be a whole number from 0 to 2^53");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("start": {"lat": 91})")), "key 'start.lat': must lie in [-90, 90]");
  EXPECT_EQ(refusalMessage(oneSegment("", R"("vehicle": 3)")), "key 'vehicle': expected a string");
}

TEST(ScenarioRefusal, MalformedJsonWithItsLine) {
  const auto e = refusal("{\n  \"segments\": [\n    {\"length_m\": 100 \"road_class\": \"A\"}\n  ]\n}\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->file(), "ride.json");
  EXPECT_EQ(e->line(), 3u);
  EXPECT_THAT(e->message(), StartsWith("not JSON: "));
  EXPECT_THAT(std::string(e->what()), StartsWith("ride.json:3: not JSON: "));
}

TEST(ScenarioRefusal, NotAnObject) {
  EXPECT_EQ(refusalMessage("[]"), "not a scenario: expected a JSON object");
}

// --- measured road profiles --------------------------------------------------------------

std::optional<ImportError> profileRefusal(std::string_view csv) {
  try {
    parseRoadProfileCsv(csv, "road.csv");
  } catch (const ImportError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << csv;
  return std::nullopt;
}

TEST(RoadProfileCsv, ReadsUnitsCrLfQuotesAndExtraColumns) {
  const sim::MeasuredProfile p =
      parseRoadProfileCsv("\xEF\xBB\xBF\"note\",z[m], X [m]\r\na,0.001,0\r\nb,-0.002,0.25\r\n\r\n", "road.csv");
  EXPECT_EQ(p.source, "road.csv");
  EXPECT_THAT(p.x_m, ElementsAre(0.0, 0.25));
  EXPECT_THAT(p.z_m, ElementsAre(DoubleNear(0.001, 1e-15), DoubleNear(-0.002, 1e-15)));
}

TEST(RoadProfileCsv, RefusesWithTheLine) {
  auto e = profileRefusal("x,z\n0,0\n0,0.1\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->line(), 3u);
  EXPECT_THAT(e->message(), HasSubstr("x must increase"));

  e = profileRefusal("x,z\n0,0\n1,high\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->line(), 3u);
  EXPECT_EQ(e->message(), "expected a number in column 'z', not 'high'");

  e = profileRefusal("x,y\n0,0\n1,0\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->line(), 1u);
  EXPECT_THAT(e->message(), HasSubstr("columns x and z"));

  e = profileRefusal("x[mm],z\n0,0\n1,0\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message(), "column 'x' must be in metres ([m])");

  e = profileRefusal("x,z\n0,0\n");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message(), "needs at least two rows of x and z");
}

}  // namespace
}  // namespace ridescope
