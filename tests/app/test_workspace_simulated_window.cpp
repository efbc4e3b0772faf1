// Simulated rides in a workspace (app/workspace_controller.h): saved as their scenario file
// (with its sha256), vehicle and seed, and simulated again in the worker thread when the
// workspace opens. The simulator is deterministic given scenario, vehicle and seed, so the
// ride that comes back must be the one saved bit for bit, at its offsets, in its plots, with
// its labels; a scenario file changed or missing since is reported like a changed ride file
// and the rest opens. An estimated ride is estimated again from the ride it was estimated
// from (the analysis is deterministic too); a ride simulated from a scenario in no file
// cannot be rebuilt, and the file and a message say so.

#include "app/labelling_controller.h"
#include "app/main_window.h"
#include "app/ride_controller.h"
#include "app/workspace_controller.h"
#include "importers/file_hash.h"
#include "importers/scenario_file.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include "window_test_support.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <memory>

using namespace ridescope;

namespace {

// A 500 m ride on an ISO 8608 class C road (its unevenness drawn from the seed) with a curve.
constexpr const char* kScenario = R"({
 "name": "short pass",
 "vehicle": "reference",
 "seed": 7,
 "sample_rate_hz": 100,
 "gps_rate_hz": 10,
 "start": {"lat": 47.68, "lon": 11.15, "alt_m": 650, "heading_deg": 90},
 "load": {"rider_kg": 85, "passenger_kg": 0, "luggage_kg": 0},
 "segments": [
  {"length_m": 500, "road_class": "C", "speed_kmh": 40, "slope_pct": 3,
   "curves": [{"at_m": 200, "radius_m": 40, "angle_deg": 60, "direction": "left", "clothoid_m": 5}]}
 ]
}
)";

bool writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QStringList openWorkspace(MainWindow& window, const QString& path) {
  QSignalSpy restored(window.workspace(), &WorkspaceController::restored);
  QString error;
  EXPECT_TRUE(window.workspace()->open(path, &error)) << error.toStdString();
  EXPECT_TRUE(restored.wait(120'000)) << "not restored";
  return restored.isEmpty() ? QStringList{QStringLiteral("not restored")} : restored.first().at(0).toStringList();
}

int rideNamed(const MainWindow& window, const QString& name) {
  for (int id : window.rides()->ids())
    if (window.rides()->find(id)->name == name) return id;
  return 0;
}

// The ride's channels, each time base and value bit for bit.
void expectBitIdentical(const Ride& got, const Ride& want) {
  ASSERT_EQ(got.channels().size(), want.channels().size());
  ASSERT_GT(want.channels().size(), 10u);
  for (std::size_t i = 0; i < want.channels().size(); ++i) {
    const Channel& a = got.channels()[i];
    const Channel& b = want.channels()[i];
    SCOPED_TRACE(b.name());
    ASSERT_EQ(a.name(), b.name());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.time_s().data(), b.time_s().data(), b.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.values().data(), b.values().data(), b.size() * sizeof(double)), 0);
  }
}

int simulateAndWait(MainWindow& window, const sim::Scenario& scenario, const QString& dir, const QString& file) {
  QSignalSpy opened(window.rideController(), &RideController::rideOpened);
  window.rideController()->simulate(scenario, dir, file);
  if (!opened.wait(120'000)) return 0;
  return opened.takeFirst().at(0).toInt();
}

}  // namespace

TEST(WorkspaceSimulatedWindow, ASimulatedRideComesBackBitIdenticalWithItsOffsetsPlotsAndLabels) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString scenario_file = QDir::cleanPath(dir.filePath(QStringLiteral("pass.json")));
  ASSERT_TRUE(writeFile(scenario_file, kScenario));
  const QString ride_file = dir.filePath(QStringLiteral("short_ride.csv"));
  ASSERT_TRUE(QFile::copy(QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv"), ride_file));
  const QString file = dir.filePath(QStringLiteral("work.rsw"));
  // Simulated with another seed than the file's: the workspace keeps the seed of its own.
  sim::Scenario scenario = loadScenario(QFile::encodeName(scenario_file).toStdString());
  scenario.seed = 11;

  std::shared_ptr<const Ride> saved_ride, saved_estimate;
  double label_t = 0.0;
  {
    MainWindow window;
    window.show();
    const int ride = test::openAndWait(window, ride_file);
    ASSERT_NE(ride, 0);
    const int sim = simulateAndWait(window, scenario, dir.path(), scenario_file);
    ASSERT_NE(sim, 0);
    saved_ride = window.rides()->find(sim)->ride;
    // Its estimate beside it, and a ride simulated from a scenario in no file.
    QSignalSpy opened(window.rideController(), &RideController::rideOpened);
    window.rideController()->analyze(sim);
    ASSERT_TRUE(opened.wait(120'000));
    const int estimated = opened.takeFirst().at(0).toInt();
    saved_estimate = window.rides()->find(estimated)->ride;
    sim::Scenario edited = scenario;
    edited.name = "edited pass";
    ASSERT_NE(simulateAndWait(window, edited, dir.path(), {}), 0);
    PlotArea* plots = window.plotArea();
    plots->clear();
    plots->addTrace(0, {ride, QStringLiteral("v")});
    plots->addTrace(0, {sim, QStringLiteral("v")});
    plots->addTrace(1, {sim, QStringLiteral("az")});
    plots->setRideOffset(sim, {12.5, 40.0});
    plots->setRideOffset(estimated, {-2.0, 0.0});
    plots->addTrace(1, {estimated, QStringLiteral("slope_est")});
    // A label on the simulated ride, 20 s into it (drawn at 32.5 s).
    LabellingController* labelling = window.labellingController();
    ASSERT_TRUE(labelling->openLabels(dir.filePath(QStringLiteral("labels.json"))));
    labelling->setAuthor(QStringLiteral("tester"));
    labelling->setModel(nullptr);
    labelling->setThreshold(50.0);
    labelling->setRide(sim);
    ASSERT_TRUE(labelling->editable());
    plots->setCursorX(32.5);
    labelling->label(impact::ImpactClass::Severe);
    ASSERT_EQ(labelling->rideLabels().size(), 1u);
    label_t = labelling->rideLabels()[0].t_s;
    EXPECT_NEAR(label_t, 20.0, 1.0);
    ASSERT_TRUE(labelling->saveNow());
    QSignalSpy message(window.workspace(), &WorkspaceController::message);
    QString error;
    ASSERT_TRUE(window.workspace()->saveAs(file, &error)) << error.toStdString();
    // Saving tells which ride the workspace does not hold.
    ASSERT_EQ(message.size(), 1);
    EXPECT_TRUE(message.first().at(0).toString().contains(QStringLiteral("edited pass: simulated from a scenario that is in no file")))
        << message.first().at(0).toString().toStdString();
  }
  // The file: version 2, the simulated ride as its scenario file, vehicle and seed, the
  // estimated ride as the ride it estimates and the vehicle; the edited ride in not_saved.
  QFile f(file);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();
  EXPECT_EQ(json.value(QStringLiteral("version")).toInt(), 2);
  const QJsonArray rides = json.value(QStringLiteral("rides")).toArray();
  ASSERT_EQ(rides.size(), 3);
  const QJsonObject estimate = rides.at(2).toObject().value(QStringLiteral("estimated")).toObject();
  EXPECT_EQ(estimate.value(QStringLiteral("from")).toInt(), 1);
  EXPECT_EQ(estimate.value(QStringLiteral("vehicle")).toObject().value(QStringLiteral("preset")).toString(),
            QStringLiteral("reference"));
  const QJsonObject entry = rides.at(1).toObject();
  EXPECT_EQ(entry.value(QStringLiteral("path")).toString(), QStringLiteral("pass.json"));
  EXPECT_EQ(entry.value(QStringLiteral("sha256")).toString(), fileSha256(scenario_file));
  const QJsonObject simulation = entry.value(QStringLiteral("simulation")).toObject();
  EXPECT_EQ(simulation.value(QStringLiteral("seed")).toInt(), 11);
  EXPECT_EQ(simulation.value(QStringLiteral("vehicle")).toObject().value(QStringLiteral("preset")).toString(),
            QStringLiteral("reference"));
  EXPECT_EQ(entry.value(QStringLiteral("time_offset_s")).toDouble(), 12.5);
  const QJsonArray not_saved = json.value(QStringLiteral("not_saved")).toArray();
  ASSERT_EQ(not_saved.size(), 1);
  EXPECT_TRUE(not_saved.at(0).toString().startsWith(QStringLiteral("edited pass: ")));

  // Copies for the windows after the next one (each autosaves to the file it opened).
  const QString changed_file = dir.filePath(QStringLiteral("changed.rsw"));
  const QString missing_file = dir.filePath(QStringLiteral("missing.rsw"));
  ASSERT_TRUE(QFile::copy(file, changed_file));
  ASSERT_TRUE(QFile::copy(file, missing_file));
  {
    MainWindow fresh;
    fresh.show();
    EXPECT_EQ(openWorkspace(fresh, file), QStringList());
    ASSERT_EQ(fresh.rides()->count(), 3);
    const int sim = rideNamed(fresh, QStringLiteral("short pass"));
    const int ride = rideNamed(fresh, QStringLiteral("short_ride.csv"));
    const int estimated = rideNamed(fresh, QStringLiteral("short pass (estimated)"));
    ASSERT_TRUE(sim && ride && estimated);
    expectBitIdentical(*fresh.rides()->find(sim)->ride, *saved_ride);
    expectBitIdentical(*fresh.rides()->find(estimated)->ride, *saved_estimate);
    EXPECT_NE(fresh.rides()->find(estimated)->analysis, nullptr);
    EXPECT_EQ(fresh.plotArea()->rideOffset(estimated), (PlotArea::RideOffset{-2.0, 0.0}));
    EXPECT_EQ(fresh.plotArea()->rideOffset(sim), (PlotArea::RideOffset{12.5, 40.0}));
    ASSERT_EQ(fresh.plotArea()->plotCount(), 2);
    EXPECT_EQ(fresh.plotArea()->traces(0), (QList<TraceRef>{{ride, QStringLiteral("v")}, {sim, QStringLiteral("v")}}));
    EXPECT_EQ(fresh.plotArea()->traces(1),
              (QList<TraceRef>{{sim, QStringLiteral("az")}, {estimated, QStringLiteral("slope_est")}}));
    // The label is the simulated ride's again, at its own time, drawn at its offset.
    fresh.labellingController()->setRide(sim);
    ASSERT_EQ(fresh.labellingController()->rideLabels().size(), 1u);
    EXPECT_EQ(fresh.labellingController()->rideLabels()[0].t_s, label_t);
    EXPECT_TRUE(fresh.labellingController()->editable());
    // The seed is what makes the road: the file's own seed gives another ride.
    sim::Scenario file_seed = scenario;
    file_seed.seed = 7;
    const int other = simulateAndWait(fresh, file_seed, dir.path(), scenario_file);
    ASSERT_NE(other, 0);
    EXPECT_NE(fresh.rides()->find(other)->ride->find("az")->values()[500], saved_ride->find("az")->values()[500]);
  }

  // The scenario file changed: reported, not simulated, kept in the workspace; the ride file opens.
  ASSERT_TRUE(writeFile(scenario_file, QByteArray(kScenario).replace("\"seed\": 7", "\"seed\": 8")));
  {
    MainWindow changed;
    changed.show();
    const QStringList problems = openWorkspace(changed, changed_file);
    ASSERT_EQ(problems.size(), 2);
    EXPECT_TRUE(problems[0].contains(QStringLiteral("the scenario file changed since the workspace was saved")))
        << problems[0].toStdString();
    EXPECT_TRUE(problems[0].contains(scenario_file));
    EXPECT_EQ(problems[1], QStringLiteral("pass.json (estimated): not estimated again, as its ride was not restored"));
    ASSERT_EQ(changed.rides()->count(), 1);
    EXPECT_NE(rideNamed(changed, QStringLiteral("short_ride.csv")), 0);
    const Workspace again = changed.workspace()->current();
    ASSERT_EQ(again.rides.size(), 2u);  // the estimate of a ride not restored is left out
    EXPECT_EQ(again.rides[1], loadWorkspaceFile(missing_file).rides[1]);
  }
  // Missing: reported as missing.
  ASSERT_TRUE(QFile::remove(scenario_file));
  {
    MainWindow missing;
    missing.show();
    const QStringList problems = openWorkspace(missing, missing_file);
    ASSERT_EQ(problems.size(), 2);
    EXPECT_TRUE(problems[0].contains(QStringLiteral("the scenario file is missing"))) << problems[0].toStdString();
    EXPECT_EQ(missing.rides()->count(), 1);
  }
}

// A workspace written before simulated rides were saved (version 1) still opens.
TEST(WorkspaceSimulatedWindow, AVersion1WorkspaceStillOpens) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString ride_file = dir.filePath(QStringLiteral("short_ride.csv"));
  ASSERT_TRUE(QFile::copy(QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv"), ride_file));
  const QString file = dir.filePath(QStringLiteral("old.rsw"));
  const QByteArray v1 = QStringLiteral(R"({"format": "ridescope-workspace", "version": 1,
      "rides": [{"path": "short_ride.csv", "sha256": "%1", "time_offset_s": 4.5}],
      "layout": {"schema": "ridescope.layout/1", "x_axis": "time", "plots": [{"channels": ["v"]}]}})")
                            .arg(fileSha256(ride_file))
                            .toUtf8();
  ASSERT_TRUE(writeFile(file, v1));
  MainWindow window;
  window.show();
  EXPECT_EQ(openWorkspace(window, file), QStringList());
  const int ride = rideNamed(window, QStringLiteral("short_ride.csv"));
  ASSERT_NE(ride, 0);
  EXPECT_EQ(window.plotArea()->rideOffset(ride), (PlotArea::RideOffset{4.5, 0.0}));
  EXPECT_EQ(window.plotArea()->traces(0), (QList<TraceRef>{{ride, QStringLiteral("v")}}));
  // Saved again without a simulated ride, it stays version 1.
  EXPECT_EQ(workspaceVersionFor(window.workspace()->current()), 1);
}
