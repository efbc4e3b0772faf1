// `ridescope validate` (cli.md) as a user runs it: the real executable on the shipped
// validation rides, its exit statuses and DIR/validation.json; and `analyze` taking the
// vehicle file's tuning.

#include "cli_test_support.h"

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

using ridescope::test::readJson;
using ValidateRun = ridescope::test::CommandRun;
// A whole validation takes seconds; allow it ten minutes on a loaded machine.
ValidateRun run(const QStringList& args) { return ridescope::test::runRidescope(args, 600'000); }


TEST(Validate, UnknownValidationsAndAMissingOutAreUsageErrors) {
  QTemporaryDir out;
  EXPECT_EQ(run({QStringLiteral("validate"), QStringLiteral("bridges"), QStringLiteral("--out"), out.path()}).status, 2);
  EXPECT_EQ(run({QStringLiteral("validate"), QStringLiteral("loads")}).status, 2);  // no --out
  EXPECT_EQ(run({QStringLiteral("validate"), QStringLiteral("impacts")}).status, 2);
  EXPECT_TRUE(QDir(out.path()).isEmpty());
}

// `validate impacts`: Table 4.2 as ridden, Table 4.5 and Table 4.4 printed, validation.json
// with the impacts part only, and DIR/impact_model.json, which is the bundled default model
// (tests/validation checks that retraining reproduces it; here the command writes it).
TEST(Validate, ImpactsPrintsTheTablesAndWritesTheBundledModel) {
  QTemporaryDir out;
  const ValidateRun r = run({QStringLiteral("validate"), QStringLiteral("impacts"), QStringLiteral("--out"), out.path()});
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err.toStdString();
  for (const char* s : {"Table 4.2", "Table 4.5", "Table 4.4", "Figure 4.14", "Railway crossing angular", "Kerb",
                        "SVM (Gaussian)", "PPV %", "TPR %"}) {
    EXPECT_TRUE(r.out.contains(QLatin1String(s))) << s;
  }
  const QJsonObject doc = readJson(out.filePath(QStringLiteral("validation.json")));
  const QJsonObject validations = doc[QStringLiteral("validations")].toObject();
  EXPECT_EQ(validations.keys(), QStringList{QStringLiteral("impacts")});
  const QJsonObject impacts = validations[QStringLiteral("impacts")].toObject();
  EXPECT_EQ(r.status, impacts[QStringLiteral("passed")].toBool() ? 0 : 1);
  EXPECT_EQ(impacts[QStringLiteral("obstacles")].toArray().size(), 6);
  EXPECT_EQ(impacts[QStringLiteral("classifiers")].toArray().size(), 9);
  const QJsonObject tree = impacts[QStringLiteral("tree")].toObject();
  const QJsonArray matrix = tree[QStringLiteral("matrix_actual_by_predicted")].toArray();
  ASSERT_EQ(matrix.size(), 3);
  // 46 mild and 6 severe crossings (Table 4.2), each one window; rows are the actual class.
  double mild = 0, severe = 0;
  for (const QJsonValue& v : matrix[1].toArray()) mild += v.toDouble();
  for (const QJsonValue& v : matrix[2].toArray()) severe += v.toDouble();
  EXPECT_EQ(mild, 46);
  EXPECT_EQ(severe, 6);
  EXPECT_EQ(tree[QStringLiteral("tpr")].toArray()[2].toDouble(), matrix[2].toArray()[2].toDouble() / severe);

  const QJsonObject model = readJson(out.filePath(QStringLiteral("impact_model.json")));
  EXPECT_EQ(model[QStringLiteral("format")].toString(), QStringLiteral("ridescope-impact-model"));
  const QJsonObject bundled = readJson(QStringLiteral(RIDESCOPE_SOURCE_DIR "/resources/models/impact_default.json"));
  EXPECT_EQ(model, bundled) << "the bundled model is not what `validate impacts` trains (docs/impacts.md)";
  EXPECT_EQ(QDir(out.path()).entryList(QDir::Files),
            (QStringList{QStringLiteral("impact_model.json"), QStringLiteral("validation.json")}));
}

TEST(Validate, HelpNamesTheFiguresAndTheExitStatus) {
  const ValidateRun r = run({QStringLiteral("validate"), QStringLiteral("--help")});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.out.startsWith(QStringLiteral("Usage: ridescope validate [loads|road|impacts|all] --out DIR")));
  for (const char* s : {"Figure 2.9", "Figure 2.10", "Figure 2.11", "Table 2.2", "Table 3.5", "Table 3.4", "Exit status"}) {
    EXPECT_TRUE(r.out.contains(QLatin1String(s))) << s;
  }
}

// The whole validation, as `validate all` runs it (loads, road and impacts), checked
// against the thesis' rides: the plateaus of Figure 2.9 at two speeds, the masses of Figure
// 2.11, the four components of Table 2.2. Whether each acceptance is met is the
// estimators' business (tests/validation); here the exit status must agree with it.
TEST(Validate, AllRunsEveryValidation) {
  QTemporaryDir out;
  const ValidateRun r = run({QStringLiteral("validate"), QStringLiteral("all"), QStringLiteral("--out"), out.path()});
  const QJsonObject doc = readJson(out.filePath(QStringLiteral("validation.json")));
  ASSERT_FALSE(doc.isEmpty()) << r.err.toStdString();
  EXPECT_EQ(r.status, doc[QStringLiteral("passed")].toBool() ? 0 : 1) << r.err.toStdString();
  EXPECT_EQ(doc[QStringLiteral("schema")].toString(), QStringLiteral("ridescope.validation/1"));
  EXPECT_TRUE(doc[QStringLiteral("skipped")].toArray().isEmpty());
  EXPECT_EQ(doc[QStringLiteral("validations")].toObject().keys(),
            (QStringList{QStringLiteral("impacts"), QStringLiteral("loads"), QStringLiteral("road")}));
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
  const bool loads_pass = plateaus_pass && damage_pass && elevation[0][QStringLiteral("pass")].toBool() &&
                          mass[0][QStringLiteral("pass")].toBool();
  EXPECT_EQ(loads[QStringLiteral("passed")].toBool(), loads_pass);

  // Road: Table 3.5 on the A-H track of Figure 3.13 (100 one-second windows per class).
  const QJsonObject road = doc[QStringLiteral("validations")][QStringLiteral("road")].toObject();
  const QJsonObject classes = road[QStringLiteral("road_classes")].toObject();
  const QJsonArray matrix = classes[QStringLiteral("matrix")].toArray();
  ASSERT_EQ(matrix.size(), 8);
  int windows = 0, correct = 0, far_off = 0;
  for (int a = 0; a < 8; ++a) {
    const QJsonArray row = matrix[a].toArray();
    ASSERT_EQ(row.size(), 9);  // A-H, unknown
    int in_row = 0;
    for (int p = 0; p < 9; ++p) {
      const int n = row[p].toInt();
      in_row += n;
      if (p == a) correct += n;
      if (p == 8 || std::abs(p - a) > 1) far_off += n;
    }
    EXPECT_EQ(in_row, 100) << "class " << a;
    windows += in_row;
  }
  EXPECT_EQ(classes[QStringLiteral("windows")].toInt(), windows);
  EXPECT_EQ(classes[QStringLiteral("correct")].toInt(), correct);
  EXPECT_EQ(classes[QStringLiteral("far_off")].toInt(), far_off);
  const bool classes_pass = correct >= 0.99 * windows && far_off == 0;  // Table 3.5: 99.5 %
  EXPECT_EQ(classes[QStringLiteral("pass")].toBool(), classes_pass);
  // Table 3.4: the fourteen curves with their radii and angles.
  const double radius[] = {43, 49, 35, 98, 38, 77, 35, 42, 70, 35, 61, 33, 28, 30};
  const double angle[] = {113, 85, 254, 119, 218, 103, 208, 78, 74, 112, 182, 184, 237, 130};
  const QJsonObject curves = road[QStringLiteral("curves")].toObject();
  const QJsonArray rows = curves[QStringLiteral("rows")].toArray();
  ASSERT_EQ(rows.size(), 14);
  bool curves_pass = curves[QStringLiteral("spurious")].toInt() == 0;
  for (int i = 0; i < 14; ++i) {
    const QJsonObject c = rows[i].toObject();
    EXPECT_EQ(c[QStringLiteral("radius_m")].toDouble(), radius[i]);
    EXPECT_NEAR(c[QStringLiteral("angle_deg")].toDouble(), angle[i], 1e-9);
    // The truth of the mean radius: the curve's length over its angle, between the arc's radius
    // and that plus the two clothoids' share (15 m each side of a shorter arc).
    const double mean_radius = c[QStringLiteral("radius_mean_m")].toDouble();
    EXPECT_GT(mean_radius, radius[i]);
    EXPECT_NEAR(mean_radius, (radius[i] * angle[i] * 3.14159265358979 / 180.0 + 15.0) / (angle[i] * 3.14159265358979 / 180.0), 1e-6);
    const double r_err = c[QStringLiteral("radius_estimated_m")].toDouble() / mean_radius - 1.0;
    const double a_err = c[QStringLiteral("angle_estimated_deg")].toDouble() / angle[i] - 1.0;
    const bool pass = c[QStringLiteral("found")].toInt() == 1 && std::abs(r_err) <= 0.25 && std::abs(a_err) <= 0.25;
    EXPECT_EQ(c[QStringLiteral("pass")].toBool(), pass) << "curve " << i + 1;
    curves_pass = curves_pass && pass;
  }
  EXPECT_EQ(curves[QStringLiteral("pass")].toBool(), curves_pass);
  // Hilliness of the mountain ride: h_p is its climb (Figure 2.10), h_n negative.
  const QJsonArray hills = road[QStringLiteral("hilliness")].toArray();
  ASSERT_EQ(hills.size(), 1);
  const QJsonObject h = hills[0].toObject();
  EXPECT_GT(h[QStringLiteral("hp_true_m")].toDouble(), 300.0);
  EXPECT_LT(h[QStringLiteral("hn_true_m")].toDouble(), -300.0);
  const bool hills_pass = std::abs(h[QStringLiteral("hp_estimated_m")].toDouble() / h[QStringLiteral("hp_true_m")].toDouble() - 1.0) <= 0.05 &&
                          std::abs(h[QStringLiteral("hn_estimated_m")].toDouble() / h[QStringLiteral("hn_true_m")].toDouble() - 1.0) <= 0.05;
  EXPECT_EQ(h[QStringLiteral("pass")].toBool(), hills_pass);
  EXPECT_EQ(road[QStringLiteral("passed")].toBool(), classes_pass && curves_pass && hills_pass);

  EXPECT_EQ(doc[QStringLiteral("passed")].toBool(), loads_pass && classes_pass && curves_pass && hills_pass);
  // The tables, printed.
  for (const char* s : {"Figure 2.9", "Figure 2.10", "Figure 2.11", "Table 2.2", "FYZ_rr", "Table 3.5", "Table 3.4",
                        "Hilliness"}) {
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

TEST(Validate, RoadAloneWritesTheRoadPartAndExitsByItsAcceptance) {
  QTemporaryDir out;
  const ValidateRun r =
      run({QStringLiteral("validate"), QStringLiteral("road"), QStringLiteral("--out"), out.path(), QStringLiteral("--json")});
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err.toStdString();
  const QJsonObject printed = QJsonDocument::fromJson(r.out.toUtf8()).object();
  const QJsonObject validations = printed[QStringLiteral("validations")].toObject();
  EXPECT_EQ(validations.keys(), QStringList{QStringLiteral("road")});
  EXPECT_TRUE(printed[QStringLiteral("skipped")].toArray().isEmpty());
  EXPECT_EQ(printed[QStringLiteral("passed")].toBool(), validations[QStringLiteral("road")][QStringLiteral("passed")].toBool());
  EXPECT_EQ(r.status, printed[QStringLiteral("passed")].toBool() ? 0 : 1);
  EXPECT_EQ(QDir(out.path()).entryList(QDir::Files), QStringList{QStringLiteral("validation.json")});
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
