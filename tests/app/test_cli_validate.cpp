// `ridescope validate` (cli.md) as a user runs it: the real executable on the shipped
// validation rides, its exit statuses and DIR/validation.json; and `analyze` taking the
// vehicle file's tuning.

#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <cmath>
#include <set>

namespace {

struct ValidateRun {
  int status = -1;
  QString out;
  QString err;
};

ValidateRun run(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(RIDESCOPE_EXECUTABLE), args);
  EXPECT_TRUE(p.waitForFinished(600'000));
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

QJsonObject readJson(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  return QJsonDocument::fromJson(f.readAll()).object();
}

TEST(Validate, RoadAndImpactsAreNotInThisVersion) {
  QTemporaryDir out;
  for (const char* what : {"road", "impacts"}) {
    const ValidateRun r = run({QStringLiteral("validate"), QLatin1String(what), QStringLiteral("--out"), out.path()});
    EXPECT_EQ(r.status, 2) << what;
    EXPECT_TRUE(r.err.contains(QStringLiteral("'%1' is not available in this version").arg(QLatin1String(what))))
        << r.err.toStdString();
  }
  EXPECT_EQ(run({QStringLiteral("validate"), QStringLiteral("bridges"), QStringLiteral("--out"), out.path()}).status, 2);
  EXPECT_EQ(run({QStringLiteral("validate"), QStringLiteral("loads")}).status, 2);  // no --out
  EXPECT_TRUE(QDir(out.path()).isEmpty());
}

TEST(Validate, HelpNamesTheFiguresAndTheExitStatus) {
  const ValidateRun r = run({QStringLiteral("validate"), QStringLiteral("--help")});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.out.startsWith(QStringLiteral("Usage: ridescope validate [loads|road|impacts|all] --out DIR")));
  for (const char* s : {"Figure 2.9", "Figure 2.10", "Figure 2.11", "Table 2.2", "Exit status"}) {
    EXPECT_TRUE(r.out.contains(QLatin1String(s))) << s;
  }
}

// The whole validation, as `validate all` runs it (what this version has: loads), checked
// against the thesis' rides: the plateaus of Figure 2.9 at two speeds, the masses of Figure
// 2.11, the four components of Table 2.2. Whether each acceptance is met is the
// estimators' business (tests/validation); here the exit status must agree with it.
TEST(Validate, AllRunsTheLoadsAndNamesWhatItSkipped) {
  QTemporaryDir out;
  const ValidateRun r = run({QStringLiteral("validate"), QStringLiteral("all"), QStringLiteral("--out"), out.path()});
  const QJsonObject doc = readJson(out.filePath(QStringLiteral("validation.json")));
  ASSERT_FALSE(doc.isEmpty()) << r.err.toStdString();
  EXPECT_EQ(r.status, doc[QStringLiteral("passed")].toBool() ? 0 : 1) << r.err.toStdString();
  EXPECT_EQ(doc[QStringLiteral("schema")].toString(), QStringLiteral("ridescope.validation/1"));
  EXPECT_EQ(doc[QStringLiteral("skipped")].toArray(), (QJsonArray{QStringLiteral("road"), QStringLiteral("impacts")}));
  EXPECT_TRUE(r.out.contains(QStringLiteral("skipped, not in this version: road, impacts")));
  // The reference preset, the thesis' BMW R1200GS (resources/vehicles/README.md).
  EXPECT_TRUE(doc[QStringLiteral("software")][QStringLiteral("vehicle")].toString().contains(QStringLiteral("R1200GS")));
  // R_s = 0.01 of section 2.3.1, the tuning the reference file gives.
  EXPECT_EQ(doc[QStringLiteral("software")][QStringLiteral("tuning")][QStringLiteral("slope")]
               [QStringLiteral("velocity_noise_variance_m2_per_s2")].toDouble(),
            0.01);

  const QJsonObject loads = doc[QStringLiteral("validations")][QStringLiteral("loads")].toObject();
  EXPECT_EQ(loads[QStringLiteral("passed")].toBool(), doc[QStringLiteral("passed")].toBool());
  const QJsonArray plateaus = loads[QStringLiteral("slope_plateaus")].toArray();
  ASSERT_EQ(plateaus.size(), 8);
  std::multiset<double> grades;
  bool plateaus_pass = true;
  for (const QJsonValue& p : plateaus) {
    const QJsonObject o = p.toObject();
    grades.insert(o[QStringLiteral("grade_pct")].toDouble());
    const double error = o[QStringLiteral("estimate_pct")].toDouble() - o[QStringLiteral("grade_pct")].toDouble();
    EXPECT_NEAR(o[QStringLiteral("error_pp")].toDouble(), error, 1e-9);
    EXPECT_EQ(o[QStringLiteral("pass")].toBool(), std::abs(error) <= 1.0);
    plateaus_pass = plateaus_pass && o[QStringLiteral("pass")].toBool();
  }
  for (const double g : {12.0, -16.0, 32.0, -20.0}) EXPECT_EQ(grades.count(g), 2u) << g;  // Figure 2.9, two speeds

  const QJsonArray elevation = loads[QStringLiteral("elevation")].toArray();
  ASSERT_EQ(elevation.size(), 1);
  EXPECT_GT(elevation[0][QStringLiteral("gain_true_m")].toDouble(), 300.0);
  EXPECT_GT(elevation[0][QStringLiteral("gain_gps_m")].toDouble(), 300.0);

  const QJsonArray mass = loads[QStringLiteral("mass")].toArray();
  ASSERT_EQ(mass.size(), 1);
  EXPECT_DOUBLE_EQ(mass[0][QStringLiteral("solo_true_kg")].toDouble(), 330.0);    // Figure 2.11
  EXPECT_DOUBLE_EQ(mass[0][QStringLiteral("two_up_true_kg")].toDouble(), 424.0);
  EXPECT_DOUBLE_EQ(mass[0][QStringLiteral("start_kg")].toDouble(), 100.0);
  EXPECT_GT(mass[0][QStringLiteral("checkpoints")].toArray().size(), 5);

  const QJsonArray damage = loads[QStringLiteral("pseudo_damage")].toArray();
  ASSERT_EQ(damage.size(), 4);
  QStringList components;
  bool damage_pass = true;
  for (const QJsonValue& d : damage) {
    const QJsonObject o = d.toObject();
    components << o[QStringLiteral("component")].toString();
    const double ratio = o[QStringLiteral("d_truth")].toDouble() / o[QStringLiteral("d_estimated")].toDouble();
    EXPECT_NEAR(o[QStringLiteral("ratio")].toDouble(), ratio, 1e-9 * ratio);
    EXPECT_EQ(o[QStringLiteral("pass")].toBool(), ratio >= 0.90 && ratio <= 1.10);
    damage_pass = damage_pass && o[QStringLiteral("pass")].toBool();
  }
  EXPECT_EQ(components, (QStringList{QStringLiteral("FYZ_ft"), QStringLiteral("FYZ_rr"), QStringLiteral("FX_ft"),
                                     QStringLiteral("FX_rr")}));
  const bool all_pass = plateaus_pass && damage_pass && elevation[0][QStringLiteral("pass")].toBool() &&
                        mass[0][QStringLiteral("pass")].toBool();
  EXPECT_EQ(doc[QStringLiteral("passed")].toBool(), all_pass);
  // The tables, printed.
  for (const char* s : {"Figure 2.9", "Figure 2.10", "Figure 2.11", "Table 2.2", "FYZ_rr"}) {
    EXPECT_TRUE(r.out.contains(QLatin1String(s))) << s;
  }
}

TEST(Validate, LoadsWritesOneFileAndPrintsItWithJson) {
  // validation.json is written through a temporary file: no stray file beside it.
  QTemporaryDir out;
  const ValidateRun r =
      run({QStringLiteral("validate"), QStringLiteral("loads"), QStringLiteral("--out"), out.path(), QStringLiteral("--json")});
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err.toStdString();
  EXPECT_EQ(QDir(out.path()).entryList(QDir::Files), QStringList{QStringLiteral("validation.json")});
  const QJsonObject printed = QJsonDocument::fromJson(r.out.toUtf8()).object();
  EXPECT_EQ(printed[QStringLiteral("output")].toString(), out.filePath(QStringLiteral("validation.json")));
  EXPECT_TRUE(printed[QStringLiteral("skipped")].toArray().isEmpty());
  EXPECT_EQ(r.status, printed[QStringLiteral("passed")].toBool() ? 0 : 1);
}

TEST(AnalyzeTuning, TheVehicleFilesTuningIsUsedAndRecorded) {
  QTemporaryDir dir;
  auto write = [&dir](const QString& name, const QByteArray& text) {
    QFile f(dir.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
  };
  write(QStringLiteral("s.json"), R"({"name": "loads", "seed": 4,
    "segments": [{"length_m": 400, "road_class": "B", "speed_kmh": 50, "slope_pct": 3}]})");
  ASSERT_EQ(run({QStringLiteral("simulate"), dir.filePath(QStringLiteral("s.json")), QStringLiteral("--out"), dir.path()}).status, 0);
  QFile reference(QStringLiteral(RIDESCOPE_SOURCE_DIR "/resources/vehicles/reference.json"));
  ASSERT_TRUE(reference.open(QIODevice::ReadOnly));
  QJsonObject bike = QJsonDocument::fromJson(reference.readAll()).object();
  bike.insert(QStringLiteral("name"), QStringLiteral("tuned"));
  bike.insert(QStringLiteral("tuning"), QJsonObject{{QStringLiteral("rainflow"), QJsonObject{{QStringLiteral("bins"), 40},
                                                                                          {QStringLiteral("damage_exponent"), 3}}}});
  write(QStringLiteral("bike.json"), QJsonDocument(bike).toJson());
  const ValidateRun r = run({QStringLiteral("analyze"), dir.filePath(QStringLiteral("ride.csv")), QStringLiteral("--vehicle"),
                             dir.filePath(QStringLiteral("bike.json")), QStringLiteral("--out"), dir.path()});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  const QJsonObject profile = readJson(dir.filePath(QStringLiteral("profile.json")));
  EXPECT_EQ(profile[QStringLiteral("loads")][QStringLiteral("rainflow")][QStringLiteral("FYZ_rr")][QStringLiteral("bins")].toInt(), 40);
  EXPECT_DOUBLE_EQ(profile[QStringLiteral("loads")][QStringLiteral("damage_exponent")].toDouble(), 3.0);
  const QJsonObject tuning = profile[QStringLiteral("software")][QStringLiteral("tuning")].toObject();
  EXPECT_EQ(tuning[QStringLiteral("rainflow")][QStringLiteral("bins")].toInt(), 40);
  EXPECT_DOUBLE_EQ(tuning[QStringLiteral("slope")][QStringLiteral("velocity_noise_variance_m2_per_s2")].toDouble(), 0.01);

  // A misspelt key: bad input, naming the file and the key; nothing written.
  bike.insert(QStringLiteral("tuning"), QJsonObject{{QStringLiteral("rainflow"), QJsonObject{{QStringLiteral("bin"), 40}}}});
  write(QStringLiteral("bike.json"), QJsonDocument(bike).toJson());
  const QString out = dir.filePath(QStringLiteral("out"));
  const ValidateRun bad = run({QStringLiteral("analyze"), dir.filePath(QStringLiteral("ride.csv")), QStringLiteral("--vehicle"),
                               dir.filePath(QStringLiteral("bike.json")), QStringLiteral("--out"), out});
  EXPECT_EQ(bad.status, 3);
  EXPECT_TRUE(bad.err.contains(QStringLiteral("bike.json: tuning.rainflow.bin: unknown key (valid: bins,"))) << bad.err.toStdString();
  EXPECT_FALSE(QFileInfo::exists(out));
}

}  // namespace
