// `ridescope fleet` (fleet.md) end to end: profiles with known aggregates give the
// quantiles, groups and distributions worked out by hand; ride logs are analysed and a bad
// input is skipped; SQLite and PostgreSQL give the same fleet.json.

#include "cli_test_support.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>
#include <QRegularExpression>
#include <QTemporaryDir>

namespace {

using ridescope::test::readJson;
using ridescope::test::runRidescope;
using ridescope::test::writeFile;

// A profile of `km` km with h_p = `hp_m`, `curviness_rad` of curves, half of the classified
// distance on class A and half on B, `mild` mild events, and `km` × 36 s at 10–15 m/s.
QByteArray profile(int id, double km, double hp_m, double curviness_rad, int mild) {
  const QString sha = QStringLiteral("%1").arg(id, 64, 10, QLatin1Char('0'));
  QJsonArray impacts;
  for (int i = 0; i < mild; ++i) impacts.append(QJsonObject{{QStringLiteral("class"), QStringLiteral("mild")}});
  QJsonArray seconds{0.0, 0.0, km * 36.0, 0.0};
  const QJsonObject p{
      {QStringLiteral("schema"), QStringLiteral("ridescope.profile/1")},
      {QStringLiteral("software"), QJsonObject{{QStringLiteral("version"), QStringLiteral("t")}, {QStringLiteral("input_sha256"), sha}}},
      {QStringLiteral("ride"), QJsonObject{{QStringLiteral("duration_s"), km * 36.0}, {QStringLiteral("distance_m"), km * 1000.0}}},
      {QStringLiteral("mass"), QJsonObject{{QStringLiteral("estimate_kg"), 280.0 + id}, {QStringLiteral("converged"), true}}},
      {QStringLiteral("hilliness"), QJsonObject{{QStringLiteral("hp_m"), hp_m}, {QStringLiteral("hn_m"), -hp_m}}},
      {QStringLiteral("curves"), QJsonObject{{QStringLiteral("events"), QJsonArray{QJsonObject{{QStringLiteral("curviness_rad"), curviness_rad}}}}}},
      {QStringLiteral("roughness"), QJsonObject{{QStringLiteral("distance_m"), QJsonObject{{QStringLiteral("A"), km * 500.0},
                                                                                         {QStringLiteral("B"), km * 500.0}}}}},
      {QStringLiteral("impacts"), QJsonObject{{QStringLiteral("events"), impacts}}},
      {QStringLiteral("time_at_level"), QJsonObject{{QStringLiteral("v_mps"), QJsonObject{{QStringLiteral("edges"), QJsonArray{0, 5, 10, 15, 20}},
                                                                                      {QStringLiteral("seconds"), seconds}}}}},
  };
  return QJsonDocument(p).toJson();
}

// Five vehicles of 10, 20, 30, 40 and 50 km, h_p 100 m each 10 km, region EU for the first three.
QStringList fiveVehicles(const QTemporaryDir& dir) {
  QStringList paths;
  for (int i = 1; i <= 5; ++i) {
    const double km = 10.0 * i;
    paths << writeFile(dir, QStringLiteral("v%1.json").arg(i), profile(i, km, 10.0 * km, 0.5 * km, i));
  }
  QByteArray meta = "file,vehicle_id,region\n";
  for (int i = 1; i <= 5; ++i) meta += QStringLiteral("v%1.json,veh-%1,%2\n").arg(i).arg(i <= 3 ? "EU" : "US").toUtf8();
  writeFile(dir, QStringLiteral("meta.csv"), meta);
  return paths;
}

TEST(CliFleet, QuantilesGroupsAndDistributionsOfKnownProfiles) {
  QTemporaryDir dir;
  QStringList args{QStringLiteral("fleet")};
  args << fiveVehicles(dir) << QStringLiteral("--meta") << dir.filePath(QStringLiteral("meta.csv")) << QStringLiteral("--out")
       << dir.filePath(QStringLiteral("out")) << QStringLiteral("--bootstrap") << QStringLiteral("500");
  const auto run = runRidescope(args);
  ASSERT_EQ(run.status, 0) << run.err.toStdString();
  const QJsonObject fleet = readJson(dir.filePath(QStringLiteral("out/fleet.json")));
  EXPECT_EQ(fleet[QStringLiteral("schema")].toString(), QStringLiteral("ridescope.fleet/1"));
  EXPECT_EQ(fleet[QStringLiteral("vehicles")].toInt(), 5);
  EXPECT_EQ(fleet[QStringLiteral("quantile_method")].toString(), QStringLiteral("linear"));
  // distance_km 10 … 50: type 7 with h = 4p: Q50 = 30, Q95 = 40 + 0.8·10 = 48, Q99 = 49.6.
  const QJsonObject distance = fleet[QStringLiteral("features")][QStringLiteral("distance_km")].toObject();
  EXPECT_EQ(distance[QStringLiteral("n")].toInt(), 5);
  EXPECT_NEAR(distance[QStringLiteral("q50")].toDouble(), 30.0, 1e-9);
  EXPECT_NEAR(distance[QStringLiteral("q95")].toDouble(), 48.0, 1e-9);
  EXPECT_NEAR(distance[QStringLiteral("q99")].toDouble(), 49.6, 1e-9);
  const QJsonArray ci = distance[QStringLiteral("ci95")][QStringLiteral("q50")].toArray();
  EXPECT_LE(ci[0].toDouble(), 30.0);
  EXPECT_GE(ci[1].toDouble(), 30.0);
  // Every vehicle: 100 m per 10 km = 1000 m per 100 km; 0.5 rad per km; half A, half B;
  // i mild events in 10·i km = 100 per 1000 km.
  const QJsonObject f = fleet[QStringLiteral("features")].toObject();
  EXPECT_NEAR(f[QStringLiteral("elevation_gain_m_per_100km")][QStringLiteral("q50")].toDouble(), 1000.0, 1e-6);
  EXPECT_NEAR(f[QStringLiteral("curviness_rad_per_km")][QStringLiteral("q95")].toDouble(), 0.5, 1e-9);
  EXPECT_NEAR(f[QStringLiteral("share_class_A")][QStringLiteral("q50")].toDouble(), 0.5, 1e-12);
  EXPECT_NEAR(f[QStringLiteral("share_class_C")][QStringLiteral("q99")].toDouble(), 0.0, 1e-12);
  EXPECT_NEAR(f[QStringLiteral("special_events_per_1000km")][QStringLiteral("q50")].toDouble(), 100.0, 1e-9);
  EXPECT_NEAR(f[QStringLiteral("mass_kg")][QStringLiteral("q50")].toDouble(), 283.0, 1e-9);
  // Figure 5.4 by region: EU holds 10, 20, 30 km (Q25 = 15, Q75 = 25), US 40, 50.
  const QJsonObject eu = fleet[QStringLiteral("groups")][QStringLiteral("region")][QStringLiteral("EU")][QStringLiteral("distance_km")].toObject();
  EXPECT_EQ(eu[QStringLiteral("n")].toInt(), 3);
  EXPECT_NEAR(eu[QStringLiteral("q25")].toDouble(), 15.0, 1e-9);
  EXPECT_NEAR(eu[QStringLiteral("q75")].toDouble(), 25.0, 1e-9);
  EXPECT_NEAR(eu[QStringLiteral("q01")].toDouble(), 10.2, 1e-9);
  const QJsonObject us = fleet[QStringLiteral("groups")][QStringLiteral("region")][QStringLiteral("US")][QStringLiteral("distance_km")].toObject();
  EXPECT_NEAR(us[QStringLiteral("q50")].toDouble(), 45.0, 1e-9);
  // Figure 5.5: 36 s per km at 10–15 m/s is 360 000 s at 10 000 km for every vehicle.
  const QJsonObject v = fleet[QStringLiteral("distributions")][QStringLiteral("v_mps")].toObject();
  EXPECT_NEAR(v[QStringLiteral("median_vehicle_seconds")].toArray()[2].toDouble(), 360'000.0, 1e-3);
  EXPECT_NEAR(v[QStringLiteral("summed_seconds_at_target_km")].toArray()[2].toDouble(), 5 * 360'000.0, 1e-2);
  EXPECT_EQ(v[QStringLiteral("median_vehicle_seconds")].toArray()[0].toDouble(), 0.0);
  EXPECT_TRUE(fleet[QStringLiteral("skipped")].toArray().isEmpty());
}

TEST(CliFleet, AProfileIsCountedOnceAndARunSummarisesItsOwnInputs) {
  QTemporaryDir dir;
  const QStringList paths = fiveVehicles(dir);
  const QString out = dir.filePath(QStringLiteral("out"));
  ASSERT_EQ(runRidescope({QStringLiteral("fleet"), paths[0], paths[1], QStringLiteral("--out"), out}).status, 0);
  const auto again = runRidescope({QStringLiteral("fleet"), paths[1], paths[2], QStringLiteral("--out"), out});
  ASSERT_EQ(again.status, 0) << again.err.toStdString();
  EXPECT_TRUE(again.err.contains(QStringLiteral("in the store already"))) << again.err.toStdString();
  // The storing's progress, into a pipe every 25 %, up to its end.
  EXPECT_TRUE(again.err.contains(QStringLiteral("storing 2 profiles 0 %"))) << again.err.toStdString();
  EXPECT_TRUE(again.err.contains(QStringLiteral("storing 2 profiles 100 %"))) << again.err.toStdString();
  const QJsonObject second = readJson(out + QStringLiteral("/fleet.json"));
  EXPECT_EQ(second[QStringLiteral("profiles")].toInt(), 2);
  EXPECT_EQ(second[QStringLiteral("scope")].toString(), QStringLiteral("run"));
  EXPECT_EQ(second[QStringLiteral("inputs_sha256")].toArray().size(), 2);
  ASSERT_EQ(runRidescope({QStringLiteral("fleet"), paths[2], QStringLiteral("--all"), QStringLiteral("--out"), out}).status, 0);
  EXPECT_EQ(readJson(out + QStringLiteral("/fleet.json"))[QStringLiteral("profiles")].toInt(), 3);
  EXPECT_EQ(readJson(out + QStringLiteral("/fleet.json"))[QStringLiteral("scope")].toString(), QStringLiteral("store"));
}

TEST(CliFleet, ABadInputIsSkippedAndNamedAndTheRestSummarised) {
  QTemporaryDir dir;
  QStringList paths = fiveVehicles(dir);
  paths << writeFile(dir, QStringLiteral("broken.json"), "{\"schema\": \"ridescope.profile/1\", \"software\": 3}");
  paths << writeFile(dir, QStringLiteral("broken.csv"), "t,x\n0,1\n");
  QStringList args{QStringLiteral("fleet")};
  args << paths << QStringLiteral("--out") << dir.filePath(QStringLiteral("out"));
  const auto run = runRidescope(args);
  EXPECT_EQ(run.status, 3);
  EXPECT_TRUE(run.err.contains(QStringLiteral("broken.json: software: expected an object"))) << run.err.toStdString();
  EXPECT_TRUE(run.err.contains(QStringLiteral("broken.csv"))) << run.err.toStdString();
  const QJsonObject fleet = readJson(dir.filePath(QStringLiteral("out/fleet.json")));
  EXPECT_EQ(fleet[QStringLiteral("vehicles")].toInt(), 5);
  EXPECT_EQ(fleet[QStringLiteral("skipped")].toArray().size(), 2);
  // A path that does not exist is a usage error; a meta row naming no input is bad input.
  EXPECT_EQ(runRidescope({QStringLiteral("fleet"), dir.filePath(QStringLiteral("none.json")), QStringLiteral("--out"),
                          dir.filePath(QStringLiteral("o2"))})
                .status,
            2);
  writeFile(dir, QStringLiteral("meta2.csv"), "file,vehicle_id\nv1.json,a\nv9.json,b\n");
  const auto meta = runRidescope({QStringLiteral("fleet"), paths[0], QStringLiteral("--meta"), dir.filePath(QStringLiteral("meta2.csv")),
                                  QStringLiteral("--out"), dir.filePath(QStringLiteral("o3"))});
  EXPECT_EQ(meta.status, 3);
  EXPECT_TRUE(meta.err.contains(QStringLiteral("meta2.csv:3: v9.json is not among the inputs"))) << meta.err.toStdString();
}

TEST(CliFleet, RideLogsAreAnalysedAndTheirProfilesKept) {
  QTemporaryDir dir;
  const QString ride = QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv");
  const auto run = runRidescope({QStringLiteral("fleet"), ride, QStringLiteral("--out"), dir.filePath(QStringLiteral("out"))});
  ASSERT_EQ(run.status, 0) << run.err.toStdString();
  const QJsonObject fleet = readJson(dir.filePath(QStringLiteral("out/fleet.json")));
  EXPECT_EQ(fleet[QStringLiteral("profiles")].toInt(), 1);
  EXPECT_NEAR(fleet[QStringLiteral("features")][QStringLiteral("distance_km")][QStringLiteral("q50")].toDouble(),
              readJson(QDir(dir.filePath(QStringLiteral("out/profiles"))).entryInfoList({QStringLiteral("*.json")}).value(0).filePath())
                      [QStringLiteral("ride")][QStringLiteral("distance_m")].toDouble() / 1000.0,
              1e-6);
}

// The same profiles in SQLite and in PostgreSQL (the fleet_postgres fixture's server).
TEST(CliFleet, SqliteAndPostgresqlWriteTheSameFleetJson) {
  QFile url_file(QStringLiteral(RIDESCOPE_TEST_POSTGRES_DIR "/url"));
  ASSERT_TRUE(url_file.open(QIODevice::ReadOnly)) << "the fleet_postgres fixture's server is not running";
  const QString postgres = QString::fromUtf8(url_file.readAll()).trimmed();
  QTemporaryDir dir;
  QStringList common{QStringLiteral("fleet")};
  common << fiveVehicles(dir) << QStringLiteral("--meta") << dir.filePath(QStringLiteral("meta.csv")) << QStringLiteral("--k")
         << QStringLiteral("2");
  ASSERT_EQ(runRidescope(QStringList(common) << QStringLiteral("--out") << dir.filePath(QStringLiteral("a"))).status, 0);
  const auto pg = runRidescope(QStringList(common) << QStringLiteral("--db") << postgres << QStringLiteral("--out")
                                                   << dir.filePath(QStringLiteral("b")));
  ASSERT_EQ(pg.status, 0) << pg.err.toStdString();
  QJsonObject a = readJson(dir.filePath(QStringLiteral("a/fleet.json")));
  QJsonObject b = readJson(dir.filePath(QStringLiteral("b/fleet.json")));
  a.remove(QStringLiteral("store"));
  b.remove(QStringLiteral("store"));
  EXPECT_EQ(a, b);
  EXPECT_TRUE(a.contains(QStringLiteral("personas")));
}

}  // namespace

namespace {
QStringList personas_features(const QJsonObject& fleet) {
  QStringList out;
  for (const QJsonValue& v : fleet[QStringLiteral("personas")][QStringLiteral("features")].toArray()) out << v.toString();
  return out;
}
}  // namespace

// The fleet report: fleet.json's numbers as tables (the hand-worked quantiles of
// fiveVehicles), every figure embedded, a grouping value escaped, the PDF, the default
// formats, and the same report from the same profiles.
TEST(CliFleet, TheReportHoldsTheNumbersOfFleetJsonAsTablesAndFigures) {
  QTemporaryDir dir;
  // As fiveVehicles, but vehicle i climbs 1000·i m per 100 km, so the personas have two features.
  QStringList paths;
  for (int i = 1; i <= 5; ++i) {
    const double km = 10.0 * i;
    paths << writeFile(dir, QStringLiteral("v%1.json").arg(i), profile(i, km, 10.0 * km * i, 0.5 * km, i));
  }
  QByteArray meta = "file,vehicle_id,region\n";
  for (int i = 1; i <= 5; ++i) meta += QStringLiteral("v%1.json,veh-%1,%2\n").arg(i).arg(i <= 3 ? "<b>&" : "US").toUtf8();
  const QString meta_path = writeFile(dir, QStringLiteral("meta-markup.csv"), meta);
  const auto runInto = [&](const QString& out, const QStringList& extra) {
    QStringList args{QStringLiteral("fleet")};
    args << paths << QStringLiteral("--meta") << meta_path << QStringLiteral("--k") << QStringLiteral("2") << QStringLiteral("--bootstrap")
         << QStringLiteral("300") << QStringLiteral("--out") << dir.filePath(out) << extra;
    return runRidescope(args);
  };
  const auto run = runInto(QStringLiteral("a"), {QStringLiteral("--format"), QStringLiteral("json,html,pdf")});
  ASSERT_EQ(run.status, 0) << run.err.toStdString();
  const QJsonObject fleet = readJson(dir.filePath(QStringLiteral("a/fleet.json")));
  QFile html_file(dir.filePath(QStringLiteral("a/fleet.html")));
  ASSERT_TRUE(html_file.open(QIODevice::ReadOnly));
  const QByteArray bytes = html_file.readAll();
  const QString html = QString::fromUtf8(bytes);
  const auto n = [](double v) { return QLocale::c().toString(v, 'g', 6); };

  // distance_km 10 … 50: n 5, mean 30, Q50 30, Q95 48, Q99 49.6 (by hand, as above).
  EXPECT_TRUE(html.contains(QStringLiteral("<td>distance_km</td><td>5</td><td>30</td><td>30</td>"))) << html.toStdString();
  EXPECT_TRUE(html.contains(QStringLiteral("<td>48</td>")));
  EXPECT_TRUE(html.contains(QStringLiteral("<td>49.6</td>")));
  // Every feature's quantiles and intervals as fleet.json has them.
  const QJsonObject features = fleet[QStringLiteral("features")].toObject();
  EXPECT_EQ(features.size(), 14);
  for (auto it = features.begin(); it != features.end(); ++it) {
    const QJsonObject s = it.value().toObject();
    QString cells = QStringLiteral("<td>%1</td><td>%2</td><td>%3</td>").arg(it.key()).arg(s[QStringLiteral("n")].toInt()).arg(n(s[QStringLiteral("mean")].toDouble()));
    for (const char* q : {"q50", "q95", "q99"}) {
      const QJsonArray ci = s[QStringLiteral("ci95")][QLatin1String(q)].toArray();
      cells += QStringLiteral("<td>%1</td><td>%2 … %3</td>").arg(n(s[QLatin1String(q)].toDouble()), n(ci[0].toDouble()), n(ci[1].toDouble()));
    }
    EXPECT_TRUE(html.contains(cells)) << cells.toStdString();
  }
  // The group "<b>&" holds 10, 20, 30 km: Q01 10.2, Q25 15, Q50 20, Q75 25, Q99 29.8; escaped.
  EXPECT_TRUE(html.contains(QStringLiteral("<td>&lt;b&gt;&amp;</td><td>distance_km</td><td>3</td><td>10.2</td><td>15</td><td>20</td>"
                                           "<td>25</td><td>29.8</td>")));
  EXPECT_FALSE(bytes.contains("<b>&"));
  // … and climbs 1000, 2000 and 3000 m per 100 km: Q25 1500, Q75 2500.
  EXPECT_TRUE(html.contains(QStringLiteral("<td>&lt;b&gt;&amp;</td><td>elevation_gain_m_per_100km</td><td>3</td><td>1020</td><td>1500</td>"
                                           "<td>2000</td><td>2500</td><td>2980</td>")));
  EXPECT_EQ(personas_features(fleet), (QStringList{QStringLiteral("distance_km"), QStringLiteral("elevation_gain_m_per_100km")}));
  // 36 s per km at 10–15 m/s: 360 000 s at 10 000 km for the median vehicle, 1 800 000 s summed.
  EXPECT_TRUE(html.contains(QStringLiteral("<td>10 … 15</td><td>360000.0</td><td>1800000.0</td>")));
  // The personas' centres.
  const QJsonObject personas = fleet[QStringLiteral("personas")].toObject();
  for (const QJsonValue& c : personas[QStringLiteral("clusters")].toArray()) {
    const QJsonObject centre = c.toObject()[QStringLiteral("centre")].toObject();
    for (auto it = centre.begin(); it != centre.end(); ++it) EXPECT_TRUE(html.contains(QStringLiteral("<td>%1</td>").arg(n(it.value().toDouble()))));
  }
  // Self-contained, with a histogram of every feature, two box plots and the scatter.
  const QRegularExpression src(QStringLiteral("src=\"([^\"]*)\""));
  int images = 0;
  for (auto it = src.globalMatch(html); it.hasNext();) {
    EXPECT_TRUE(it.next().captured(1).startsWith(QStringLiteral("data:image/png;base64,")));
    ++images;
  }
  EXPECT_EQ(images, 14 + 2 + 1);
  EXPECT_TRUE(html.contains(QStringLiteral("alt=\"elevation_gain_m_per_100km by region (Figure 5.4)\"")));
  EXPECT_FALSE(html.contains(QStringLiteral("href=")));

  QFile pdf(dir.filePath(QStringLiteral("a/fleet.pdf")));
  ASSERT_TRUE(pdf.open(QIODevice::ReadOnly));
  const QByteArray pdf_bytes = pdf.readAll();
  EXPECT_TRUE(pdf_bytes.startsWith("%PDF-"));
  EXPECT_GE(pdf_bytes.count("/Subtype /Image"), 17);

  // The default formats are json and html; the same profiles give the same report.
  const auto again = runInto(QStringLiteral("b"), {});
  ASSERT_EQ(again.status, 0) << again.err.toStdString();
  EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("b/fleet.json"))));
  EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("b/fleet.pdf"))));
  QFile second(dir.filePath(QStringLiteral("b/fleet.html")));
  ASSERT_TRUE(second.open(QIODevice::ReadOnly));
  EXPECT_EQ(second.readAll(), bytes);
  // An unknown format is a usage error.
  EXPECT_EQ(runInto(QStringLiteral("c"), {QStringLiteral("--format"), QStringLiteral("docx")}).status, 2);
}
