// The simulator as a whole: same seed, same files; refusals with the key at fault; the
// physics the closed forms predict; GPS a reader other than ours accepts.

#include "importers/simulation_files.h"
#include "simulation_test_support.h"

#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace ridescope;

namespace {

constexpr double kG = 9.81;

const char* kShortRide = R"({
  "name": "short", "seed": 7,
  "segments": [
    {"length_m": 300, "road_class": "B", "speed_kmh": 50, "slope_pct": 0},
    {"length_m": 400, "road_class": "C", "speed_kmh": 40, "slope_pct": 5,
     "curves": [{"at_m": 100, "radius_m": 60, "angle_deg": 90, "direction": "left", "clothoid_m": 15}]}
  ],
  "obstacles": [{"at_m": 200, "type": "pothole", "height_m": 0.05, "length_m": 0.3, "speed_kmh": 30}]
})";

QByteArray sha(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

std::span<const double> values(const sim::SimulationResult& r, const char* name) {
  const Channel* c = r.ride.find(name);
  EXPECT_NE(c, nullptr) << name;
  return c ? c->values() : std::span<const double>{};
}

}  // namespace

TEST(Simulation, SameSeedSameFilesByteForByte) {
  const sim::Scenario scenario = test::scenarioFrom(kShortRide);
  QTemporaryDir a, b, c;
  writeSimulationFiles(a.path(), sim::simulate(scenario, test::referenceVehicle()), scenario);
  writeSimulationFiles(b.path(), sim::simulate(scenario, test::referenceVehicle()), scenario);
  for (const char* f : {"ride.csv", "truth.csv", "ride.gpx"}) {
    EXPECT_EQ(sha(a.filePath(QLatin1String(f))), sha(b.filePath(QLatin1String(f)))) << f;
  }
  sim::Scenario other = scenario;
  other.seed = 8;
  writeSimulationFiles(c.path(), sim::simulate(other, test::referenceVehicle()), other);
  EXPECT_NE(sha(a.filePath(QStringLiteral("ride.csv"))), sha(c.filePath(QStringLiteral("ride.csv"))));
}

TEST(Simulation, RideReachesTheEndAndStops) {
  const sim::SimulationResult r = sim::simulate(test::scenarioFrom(kShortRide), test::referenceVehicle());
  const auto v = values(r, "v");
  ASSERT_GT(v.size(), 100u);
  EXPECT_LT(std::abs(v.back()), 0.1);
  // 700 m at 40–50 km/h with starting, a curve, a pothole and a stop: about a minute.
  const double duration = r.ride.find("v")->time_s().back();
  EXPECT_GT(duration, 700.0 / (50.0 / 3.6));
  EXPECT_LT(duration, 120.0);
}

TEST(Simulation, AtRestEveryForceBalancesTheWeight) {
  // The first samples stand still on a flat road: F_z,ft + F_z,rr = m g and the lever rule.
  const sim::Scenario scenario = test::scenarioFrom(kShortRide);
  const sim::SimulationResult r = sim::simulate(scenario, test::referenceVehicle());
  const VehicleParameters& veh = test::referenceVehicle();
  const double m = veh.vehicleMass_kg() + scenario.load.total_kg();
  const double fz = values(r, "true_Fz_ft")[0] + values(r, "true_Fz_rr")[0];
  EXPECT_NEAR(fz, m * kG, 0.01 * m * kG);
  EXPECT_NEAR(values(r, "true_mass")[0], m, 1e-9);
  EXPECT_NEAR(values(r, "az")[0], kG, 0.2);  // the IMU reads g (plus noise and bias)
}

TEST(Simulation, SteadyCorneringRollAngle) {
  // A long arc of 80 m ridden at 50 km/h: φ = atan(v² / (g R)) (eq. 3.3), the yaw rate
  // v / R seen by the leaned IMU as v / R cos φ.
  const sim::Scenario scenario = test::scenarioFrom(R"({
    "segments": [{"length_m": 1000, "road_class": "A", "speed_kmh": 50,
      "curves": [{"at_m": 200, "radius_m": 80, "angle_deg": 350, "direction": "left", "clothoid_m": 20}]}],
    "rider": {"max_roll_deg": 45}})");
  const sim::SimulationResult r = sim::simulate(scenario, test::referenceVehicle());
  const auto roll = values(r, "roll");
  const auto yaw = values(r, "yaw_rate");
  const auto v = values(r, "v");
  const auto id = values(r, "true_curve_id");
  // The gyro's bias (sensors.h) from the straight before the curve, where ψ̇ = 0.
  const auto first = static_cast<std::size_t>(std::find(id.begin(), id.end(), 1.0) - id.begin());
  const auto last = static_cast<std::size_t>(id.rend() - std::find(id.rbegin(), id.rend(), 1.0));
  double bias = 0;
  for (std::size_t k = first - 500; k < first; ++k) bias += yaw[k] / 500.0;
  // The circular arc alone: 3 s after the curve began (the entry clothoid and the lean's
  // lag) to 3 s before it ends.
  double sum_roll = 0, sum_expected = 0, sum_yaw = 0, sum_yaw_expected = 0;
  int n = 0;
  for (std::size_t k = first + 300; k + 300 < last; ++k) {
    const double phi = std::atan(v[k] * v[k] / (kG * 80.0));
    sum_roll += roll[k];
    sum_expected += phi;
    sum_yaw += yaw[k] - bias;
    sum_yaw_expected += v[k] / 80.0 * std::cos(phi);
    ++n;
  }
  ASSERT_GT(n, 500);
  EXPECT_NEAR(sum_roll / n, sum_expected / n, 0.5 * std::numbers::pi / 180.0);
  EXPECT_NEAR(sum_yaw / n, sum_yaw_expected / n, 0.01 * sum_yaw_expected / n);
}

TEST(Simulation, ClimbAtConstantSpeedReadsGSinAlpha) {
  // thesis-notes.md: on a grade at constant speed a_x reads g sin α.
  const sim::Scenario scenario = test::scenarioFrom(R"({
    "segments": [{"length_m": 300, "road_class": "A", "speed_kmh": 45, "slope_pct": 0},
                 {"length_m": 800, "road_class": "A", "speed_kmh": 45, "slope_pct": 12}]})");
  const sim::SimulationResult r = sim::simulate(scenario, test::referenceVehicle());
  const auto ax = values(r, "ax");
  const auto slope = values(r, "true_slope");
  const auto v = values(r, "v");
  double sum = 0, expected = 0;
  int n = 0;
  for (std::size_t k = 1; k < ax.size(); ++k) {
    if (std::abs(slope[k] - std::atan(0.12)) > 1e-6 || std::abs(v[k] - 12.5) > 0.2) continue;
    sum += ax[k];
    expected += kG * std::sin(slope[k]);
    ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(sum / n, expected / n, 0.1);  // the IMU's bias is a few cm/s²
}

TEST(Simulation, RefusesAnUnrideableCurveWithItsKey) {
  const sim::Scenario scenario = test::scenarioFrom(R"({
    "segments": [{"length_m": 300, "road_class": "A", "speed_kmh": 30,
      "curves": [{"at_m": 100, "radius_m": 0.5, "angle_deg": 90, "direction": "left", "clothoid_m": 0.2}]}]})");
  try {
    sim::simulate(scenario, test::referenceVehicle());
    FAIL() << "an unrideable curve was ridden";
  } catch (const sim::ScenarioError& e) {
    EXPECT_EQ(e.fault().key, "segments[0].curves[0].radius_m");
  }
}

TEST(Simulation, RefusesASlopeBeyondTraction) {
  const sim::Scenario scenario = test::scenarioFrom(R"({
    "segments": [{"length_m": 300, "road_class": "A", "speed_kmh": 30, "slope_pct": 95}]})");
  try {
    sim::simulate(scenario, test::referenceVehicle());
    FAIL() << "a 95 % grade was climbed";
  } catch (const sim::ScenarioError& e) {
    EXPECT_EQ(e.fault().key, "segments[0].slope_pct");
  }
}

TEST(Simulation, GpxIsReadByGpxpyAtTheGpsRate) {
  const sim::Scenario scenario = test::scenarioFrom(kShortRide);
  const sim::SimulationResult r = sim::simulate(scenario, test::referenceVehicle());
  QTemporaryDir dir;
  const SimulationFiles files = writeSimulationFiles(dir.path(), r, scenario);
  QProcess p;
  p.start(QStringLiteral("/usr/bin/python3"),
          {QStringLiteral("-c"), QStringLiteral("import sys, gpxpy\n"
                                                "g = gpxpy.parse(open(sys.argv[1]))\n"
                                                "pts = g.tracks[0].segments[0].points\n"
                                                "print(len(pts), pts[0].latitude, pts[0].longitude,\n"
                                                "      (pts[-1].time - pts[0].time).total_seconds())\n"),
           files.ride_gpx});
  ASSERT_TRUE(p.waitForFinished(30'000));
  ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
  const QStringList out = QString::fromUtf8(p.readAllStandardOutput()).trimmed().split(QLatin1Char(' '));
  ASSERT_EQ(out.size(), 4);
  const double duration = r.ride.find("v")->time_s().back();
  EXPECT_NEAR(out[0].toDouble(), std::floor(duration * 10.0) + 1, 1.0);  // 10 Hz
  // The first fix is the start, within the GPS error (a few metres: 1e-4° ≈ 11 m).
  EXPECT_NEAR(out[1].toDouble(), scenario.start.lat_deg, 1e-4);
  EXPECT_NEAR(out[2].toDouble(), scenario.start.lon_deg, 1e-4);
  EXPECT_NEAR(out[3].toDouble(), duration, 0.1);
}
