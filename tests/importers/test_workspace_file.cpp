// The workspace file (importers/workspace_file.h): a round trip keeps everything, paths are
// written relative to the file, every malformed key is refused with the file and the key
// named, and a process killed while saving leaves a whole file behind.

#include "importers/workspace_file.h"

#include "importers/atomic_file.h"
#include "importers/import_error.h"
#include "../support/save_loop.h"
#include "workspace_save_sets.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace ridescope {
namespace {

std::string_view view(const QByteArray& bytes) { return {bytes.constData(), static_cast<std::size_t>(bytes.size())}; }

class WorkspaceFile : public ::testing::Test {
 protected:
  QString path(const QString& name) const { return QDir::cleanPath(dir_.filePath(name)); }

  // A workspace with every key set: two rides, one decoded with a DBC, GPS on both (one at an
  // offset, one on absolute time), a layout of two plots mixing the rides.
  Workspace full() const {
    Workspace w;
    WorkspaceRide a;
    a.path = path(QStringLiteral("rides/a.csv"));
    a.sha256 = QString(64, u'a');
    a.gps = WorkspaceGps{path(QStringLiteral("gps/a.gpx")), 12.5};
    a.channel_map = QStringLiteral("bench logger 7");
    a.time_offset_s = 12.5;
    a.distance_offset_m = -40.0;
    WorkspaceRide b;
    b.path = path(QStringLiteral("rides/b.asc"));
    b.sha256 = QString(64, u'0');
    b.dbc = path(QStringLiteral("bus.dbc"));
    b.gps = WorkspaceGps{path(QStringLiteral("gps/b.nmea")), std::nullopt};
    w.rides = {a, b};
    w.layout = QJsonDocument::fromJson(R"({"schema":"ridescope.layout/1","x_axis":"time",
        "plots":[{"channels":["v","v"]},{"channels":["ax"]}]})")
                   .object();
    w.layout_rides = {std::vector<int>{0, 1}, std::vector<int>{1}};
    w.window_state = QByteArray("\x00\x01state\xff", 9);
    w.window_geometry = QByteArray("geometry");
    w.labels = path(QStringLiteral("labels.json"));
    w.vehicle = WorkspaceVehicle{WorkspaceVehicle::Kind::File, path(QStringLiteral("bikes/enduro.json"))};
    w.impact_model = path(QStringLiteral("models/impacts.json"));
    return w;
  }

  QTemporaryDir dir_;
};

TEST_F(WorkspaceFile, ARoundTripKeepsEverything) {
  const Workspace w = full();
  const QString file = path(QStringLiteral("work.rsw"));
  saveWorkspaceFile(file, w);
  EXPECT_EQ(loadWorkspaceFile(file), w);
  Workspace preset = w;
  preset.vehicle = WorkspaceVehicle{WorkspaceVehicle::Kind::Preset, QStringLiteral("reference")};
  preset.layout = {};
  preset.layout_rides = {};
  preset.window_state = {};
  preset.window_geometry = {};
  EXPECT_EQ(parseWorkspace(view(workspaceJson(preset, file)), file), preset);
}

TEST_F(WorkspaceFile, PathsAreWrittenRelativeToTheFileAndReadBackAbsolute) {
  const QString file = path(QStringLiteral("projects/work.rsw"));
  const QJsonObject json = QJsonDocument::fromJson(workspaceJson(full(), file)).object();
  EXPECT_EQ(json.value(QStringLiteral("format")).toString(), QStringLiteral("ridescope-workspace"));
  EXPECT_EQ(json.value(QStringLiteral("version")).toInt(), 1);
  const QJsonObject a = json.value(QStringLiteral("rides")).toArray().at(0).toObject();
  EXPECT_EQ(a.value(QStringLiteral("path")).toString(), QStringLiteral("../rides/a.csv"));
  EXPECT_EQ(a.value(QStringLiteral("gps")).toObject().value(QStringLiteral("offset_s")).toDouble(), 12.5);
  const QJsonObject b = json.value(QStringLiteral("rides")).toArray().at(1).toObject();
  EXPECT_EQ(b.value(QStringLiteral("dbc")).toString(), QStringLiteral("../bus.dbc"));
  EXPECT_EQ(b.value(QStringLiteral("gps")).toObject().value(QStringLiteral("offset_s")).toString(),
            QStringLiteral("absolute"));
  // The layout is PlotLayout's JSON with the rides of its channels beside them.
  const QJsonArray plots = json.value(QStringLiteral("layout")).toObject().value(QStringLiteral("plots")).toArray();
  EXPECT_EQ(plots.at(0).toObject().value(QStringLiteral("rides")).toArray(), QJsonArray({0, 1}));
  // Moved with the files it names, a workspace still finds them.
  const Workspace moved = parseWorkspace(view(workspaceJson(full(), file)), QStringLiteral("/elsewhere/deep/work.rsw"));
  EXPECT_EQ(moved.rides[0].path, QStringLiteral("/elsewhere/rides/a.csv"));
  EXPECT_EQ(moved.impact_model, QStringLiteral("/elsewhere/models/impacts.json"));
  // The layout given to PlotLayout carries no ride indices.
  const QJsonObject plot = moved.layout.value(QStringLiteral("plots")).toArray().at(0).toObject();
  EXPECT_FALSE(plot.contains(QStringLiteral("rides")));
}

TEST_F(WorkspaceFile, ALayoutWithoutRidesIsALayoutOfTheFirstRide) {
  const Workspace w = parseWorkspace(R"({"format":"ridescope-workspace","version":1,
      "rides":[{"path":"a.csv","sha256":"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"}],
      "layout":{"schema":"ridescope.layout/1","plots":[{"channels":["v","ax"]}]}})",
                                     QStringLiteral("/w/work.rsw"));
  ASSERT_EQ(w.layout_rides.size(), 1u);
  EXPECT_EQ(w.layout_rides[0], (std::vector<int>{0, 0}));
  EXPECT_EQ(w.rides[0].path, QStringLiteral("/w/a.csv"));
  EXPECT_EQ(w.rides[0].time_offset_s, 0.0);
  EXPECT_FALSE(w.vehicle.has_value());
}

// The key at `path` ("rides.1.gps.offset_s": numbers index arrays) set to `value`;
// Undefined removes it.
QJsonValue setAt(const QJsonValue& at, QStringList path, const QJsonValue& value) {
  if (path.isEmpty()) return value;
  const QString head = path.takeFirst();
  bool index = false;
  const int i = head.toInt(&index);
  if (index) {
    QJsonArray a = at.toArray();
    a[i] = setAt(a.at(i), path, value);
    return a;
  }
  QJsonObject o = at.toObject();
  if (path.isEmpty() && value.isUndefined()) {
    o.remove(head);
  } else {
    o.insert(head, setAt(o.value(head), path, value));
  }
  return o;
}

QJsonValue s(const char* text) { return QString::fromUtf8(text); }

struct BadKey {
  const char* path;
  QJsonValue value;
  std::string expected;  // after "work.rsw: "
};

TEST_F(WorkspaceFile, EveryMalformedKeyIsNamedWithTheFile) {
  const QJsonObject good = QJsonDocument::fromJson(workspaceJson(full(), path(QStringLiteral("work.rsw")))).object();
  const QJsonValue undefined(QJsonValue::Undefined);
  const std::vector<BadKey> cases{
      {"format", undefined, "format: missing; this is not a workspace file"},
      {"format", s("ridescope-layout"), "format: expected \"ridescope-workspace\"; this is not a workspace file"},
      {"version", undefined, "version: missing"},
      {"version", 1.5, "version: expected a whole number from 1"},
      {"version", s("1"), "version: expected a whole number from 1"},
      {"version", 3, "version: version 3 is newer than this ridescope reads (2)"},
      {"version", 1e50, "version: version 1e+50 is newer than this ridescope reads (2)"},
      {"rides", undefined, "rides: missing"},
      {"rides", QJsonObject(), "rides: expected an array"},
      {"rides.1", 3, "rides[1]: expected an object"},
      {"rides.1.path", undefined, "rides[1].path: missing"},
      {"rides.1.path", 7, "rides[1].path: expected a string"},
      {"rides.1.path", s(""), "rides[1].path: expected a file name, not an empty string"},
      {"rides.0.sha256", undefined, "rides[0].sha256: missing"},
      {"rides.0.sha256", s("ABC"), "rides[0].sha256: expected 64 lower-case hex digits"},
      {"rides.1.dbc", true, "rides[1].dbc: expected a string"},
      {"rides.1.gps", s("a.gpx"), "rides[1].gps: expected an object"},
      {"rides.1.gps.path", undefined, "rides[1].gps.path: missing"},
      {"rides.1.gps.offset_s", undefined, "rides[1].gps.offset_s: missing"},
      {"rides.1.gps.offset_s", s("soon"), "rides[1].gps.offset_s: expected a number or \"absolute\""},
      {"rides.1.gps.offset_s", QJsonArray(), "rides[1].gps.offset_s: expected a number or \"absolute\""},
      {"rides.0.channel_map", 1, "rides[0].channel_map: expected a string"},
      {"rides.0.time_offset_s", s("12.5"), "rides[0].time_offset_s: expected a number"},
      {"rides.1.distance_offset_m", QJsonValue::Null, "rides[1].distance_offset_m: expected a number"},
      {"layout", QJsonArray(), "layout: expected an object"},
      {"layout.plots", undefined, "layout.plots: expected an array of plots"},
      {"layout.plots.1", s("ax"), "layout.plots[1]: expected an object"},
      {"layout.plots.0.rides", 0, "layout.plots[0].rides: expected an array of ride indices"},
      {"layout.plots.0.rides", QJsonArray{QJsonValue(0)},
       "layout.plots[0].rides: expected one ride index per channel (2), not 1"},
      {"layout.plots.1.rides", QJsonArray{QJsonValue(2)}, "layout.plots[1].rides[0]: expected the index of a ride (0 to 1)"},
      {"layout.plots.1.rides", QJsonArray{QJsonValue(0.5)},
       "layout.plots[1].rides[0]: expected the index of a ride (0 to 1)"},
      {"window", s("big"), "window: expected an object"},
      {"window.state", 5, "window.state: expected a string"},
      {"window.geometry", s("not*base64!"), "window.geometry: expected base64"},
      {"labels", QJsonArray(), "labels: expected a string"},
      {"labels", s(""), "labels: expected a file name, not an empty string"},
      {"vehicle", s("reference"), "vehicle: expected an object"},
      {"vehicle.preset", s("reference"), "vehicle: expected either \"preset\" or \"file\""},
      {"vehicle.file", undefined, "vehicle: expected either \"preset\" or \"file\""},
      {"impact_model", 3, "impact_model: expected a string"},
  };
  for (const BadKey& c : cases) {
    const QJsonValue bad = setAt(good, QString::fromUtf8(c.path).split(u'.'), c.value);
    const QByteArray text = QJsonDocument(bad.toObject()).toJson();
    try {
      parseWorkspace(view(text), QStringLiteral("work.rsw"));
      ADD_FAILURE() << "accepted: " << c.expected;
    } catch (const ImportError& e) {
      EXPECT_EQ(std::string(e.what()), "work.rsw: " + c.expected);
    }
  }
  // A vehicle preset by name only, and not an empty one.
  QJsonObject preset = good;
  preset.insert(QStringLiteral("vehicle"), QJsonObject{{QStringLiteral("preset"), QString()}});
  EXPECT_THROW(
      {
        try {
          parseWorkspace(view(QJsonDocument(preset).toJson()), QStringLiteral("work.rsw"));
        } catch (const ImportError& e) {
          EXPECT_STREQ(e.what(), "work.rsw: vehicle.preset: expected a preset name, not an empty string");
          throw;
        }
      },
      ImportError);
}

// A simulated ride is its scenario file, vehicle and seed (version 2); a workspace without
// one is still written as version 1, and a version 1 file is read as before.
TEST_F(WorkspaceFile, ASimulatedRideIsItsScenarioVehicleAndSeedInVersion2) {
  const QString file = path(QStringLiteral("projects/work.rsw"));
  Workspace w = full();
  EXPECT_EQ(workspaceVersionFor(w), 1);
  EXPECT_EQ(QJsonDocument::fromJson(workspaceJson(w, file)).object().value(QStringLiteral("version")).toInt(), 1);
  WorkspaceRide sim;
  sim.path = path(QStringLiteral("scenarios/pass.json"));
  sim.sha256 = QString(64, u'9');
  sim.simulation = WorkspaceSimulation{{WorkspaceVehicle::Kind::File, path(QStringLiteral("bikes/enduro.json"))},
                                       9007199254740992ULL};  // 2^53, the largest seed a scenario holds
  sim.time_offset_s = -3.5;
  WorkspaceRide preset = sim;
  preset.simulation = WorkspaceSimulation{{WorkspaceVehicle::Kind::Preset, QStringLiteral("reference")}, 0};
  w.rides.push_back(sim);
  w.rides.push_back(preset);
  WorkspaceRide estimated;  // the estimate of the simulated ride: no file of its own
  estimated.estimate = WorkspaceEstimate{2, {WorkspaceVehicle::Kind::Preset, QStringLiteral("reference")}};
  estimated.distance_offset_m = 15.0;
  w.rides.push_back(estimated);
  w.not_saved = {QStringLiteral("sample (estimated): an estimated ride is not saved")};
  EXPECT_EQ(workspaceVersionFor(w), 2);
  const QJsonObject json = QJsonDocument::fromJson(workspaceJson(w, file)).object();
  EXPECT_EQ(json.value(QStringLiteral("version")).toInt(), 2);
  const QJsonObject entry = json.value(QStringLiteral("rides")).toArray().at(2).toObject();
  EXPECT_EQ(entry.value(QStringLiteral("path")).toString(), QStringLiteral("../scenarios/pass.json"));
  const QJsonObject simulation = entry.value(QStringLiteral("simulation")).toObject();
  EXPECT_EQ(simulation.value(QStringLiteral("seed")).toDouble(), 9007199254740992.0);
  EXPECT_EQ(simulation.value(QStringLiteral("vehicle")).toObject().value(QStringLiteral("file")).toString(),
            QStringLiteral("../bikes/enduro.json"));
  EXPECT_EQ(json.value(QStringLiteral("not_saved")).toArray().at(0).toString(), w.not_saved.at(0));
  const QJsonObject e = json.value(QStringLiteral("rides")).toArray().at(4).toObject();
  EXPECT_EQ(e.keys(), (QStringList{QStringLiteral("distance_offset_m"), QStringLiteral("estimated"),
                                   QStringLiteral("time_offset_s")}));
  EXPECT_EQ(e.value(QStringLiteral("estimated")).toObject().value(QStringLiteral("from")).toInt(), 2);
  WorkspaceRide estimate_only = estimated;
  estimate_only.estimate->from = 0;
  EXPECT_EQ(workspaceVersionFor(Workspace{{full().rides[0], estimate_only}}), 2);
  EXPECT_EQ(parseWorkspace(view(workspaceJson(w, file)), file), w);

  // Version 1 holds no simulated ride: such an entry there is refused, not read as a ride file.
  QJsonObject old = json;
  old.insert(QStringLiteral("version"), 1);
  try {
    parseWorkspace(view(QJsonDocument(old).toJson()), QStringLiteral("work.rsw"));
    ADD_FAILURE() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_STREQ(e.what(), "work.rsw: rides[2].simulation: a simulated ride needs version 2, not 1");
  }
  const QJsonValue undefined(QJsonValue::Undefined);
  const std::vector<BadKey> cases{
      {"rides.2.simulation", s("yes"), "rides[2].simulation: expected an object"},
      {"rides.2.simulation.vehicle", undefined, "rides[2].simulation.vehicle: missing"},
      {"rides.2.simulation.vehicle", QJsonObject(), "rides[2].simulation.vehicle: expected either \"preset\" or \"file\""},
      {"rides.2.simulation.seed", undefined, "rides[2].simulation.seed: missing"},
      {"rides.2.simulation.seed", s("7"), "rides[2].simulation.seed: expected a whole number from 0 to 2^53"},
      {"rides.2.simulation.seed", -1, "rides[2].simulation.seed: expected a whole number from 0 to 2^53"},
      {"rides.2.simulation.seed", 2.5, "rides[2].simulation.seed: expected a whole number from 0 to 2^53"},
      {"rides.2.simulation.seed", 1.8e16, "rides[2].simulation.seed: expected a whole number from 0 to 2^53"},
      {"rides.4.estimated", 2, "rides[4].estimated: expected an object"},
      {"rides.4.estimated.from", undefined, "rides[4].estimated.from: missing"},
      {"rides.4.estimated.from", 4, "rides[4].estimated.from: expected the index of an earlier ride (0 to 3)"},
      {"rides.4.estimated.from", 1.5, "rides[4].estimated.from: expected the index of an earlier ride (0 to 3)"},
      {"rides.4.estimated.vehicle", undefined, "rides[4].estimated.vehicle: missing"},
      {"rides.4.path", s("a.csv"), "rides[4].path: an estimated ride has none of its own"},
      {"rides.4.simulation", QJsonObject(), "rides[4].simulation: an estimated ride has none of its own"},
      {"rides.0.estimated", QJsonObject(), "rides[0].path: an estimated ride has none of its own"},
      {"not_saved", s("sample"), "not_saved: expected an array of strings"},
      {"not_saved.0", 4, "not_saved[0]: expected a string"},
  };
  for (const BadKey& c : cases) {
    const QJsonValue bad = setAt(json, QString::fromUtf8(c.path).split(u'.'), c.value);
    try {
      parseWorkspace(view(QJsonDocument(bad.toObject()).toJson()), QStringLiteral("work.rsw"));
      ADD_FAILURE() << "accepted: " << c.expected;
    } catch (const ImportError& e) {
      EXPECT_EQ(std::string(e.what()), "work.rsw: " + c.expected);
    }
  }
}

TEST_F(WorkspaceFile, TextThatIsNoWorkspaceIsRefusedWithTheFileNamed) {
  try {
    parseWorkspace("{\"format\": \n", QStringLiteral("work.rsw"));
    FAIL() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), "work.rsw");
    EXPECT_EQ(e.line(), 2u);
  }
  try {
    parseWorkspace("[1, 2]", QStringLiteral("work.rsw"));
    FAIL() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), "work.rsw");
  }
  try {
    loadWorkspaceFile(path(QStringLiteral("nowhere.rsw")));
    FAIL() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_EQ(QString::fromStdString(e.file()), path(QStringLiteral("nowhere.rsw")));
  }
  EXPECT_THROW(saveWorkspaceFile(path(QStringLiteral("no/such/folder/work.rsw")), full()), WriteError);
}

TEST_F(WorkspaceFile, TheSha256OfAFileIsTheStandardOne) {
  // FIPS 180-2, appendix B.1: SHA-256("abc").
  QFile f(path(QStringLiteral("abc.txt")));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write("abc");
  f.close();
  EXPECT_EQ(fileSha256(path(QStringLiteral("abc.txt"))),
            QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
  EXPECT_EQ(fileSha256(path(QStringLiteral("missing.txt"))), QString());
}

// A process that saves the workspace over and over is killed at arbitrary moments; every
// time, the file left behind loads and is one of the two whole workspaces it alternates
// between (workspace_save_child.cpp).
TEST_F(WorkspaceFile, AProcessKilledWhileSavingLeavesTheOldFileWhole) {
  const QString file = path(QStringLiteral("work.rsw"));
  const Workspace first = workspaceSaveSet(file, 0);
  const Workspace second = workspaceSaveSet(file, 1);
  ASSERT_NE(first, second);
  ASSERT_GT(workspaceJson(second, file).size(), 1'000'000);  // long enough to be cut mid-write
  saveWorkspaceFile(file, first);
  const test::KillLoopResult result =
      test::killWhileSaving(QStringLiteral(RIDESCOPE_WORKSPACE_CHILD), {file}, 12, [&](int round) {
        const Workspace left = loadWorkspaceFile(file);  // throws if half a file was left
        EXPECT_TRUE(left == first || left == second) << "round " << round;
      });
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(result.killed, 12);
  std::printf("%d of 12 kills came before the save they interrupted had finished\n", result.killed_while_saving);
}

}  // namespace
}  // namespace ridescope
