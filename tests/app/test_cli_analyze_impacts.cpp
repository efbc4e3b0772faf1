// `ridescope analyze` detects the special events of section 4.5 (profile.md `impacts`, the
// series' `impact` column) with the bundled model or --model FILE, on a simulated ride whose
// truth (truth.csv `true_event`) says where the kerb and the pothole were crossed.

#include "cli_test_support.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>

#include <cmath>
#include <map>
#include <vector>

namespace {

using ridescope::test::readJson;
using ridescope::test::runRidescope;
using ridescope::test::writeFile;

// 25 km/h over a 14 cm kerb (Table 4.2 #6; the simulator judges it severe at this speed),
// then 40 km/h through the large pothole (#5, mild).
const QByteArray kScenario = R"({"name": "kerb and pothole", "vehicle": "reference", "seed": 3,
  "segments": [{"length_m": 420, "road_class": "A", "speed_kmh": 40, "slope_pct": 0}],
  "obstacles": [{"at_m": 150, "type": "kerb", "height_m": 0.14, "length_m": 3.0, "speed_kmh": 25},
                {"at_m": 300, "type": "pothole", "height_m": 0.05, "length_m": 1.0, "speed_kmh": 40}]})";

// A CSV's columns by header name (no quoting in these files).
std::map<QString, QStringList> readCsv(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  QTextStream in(&f);
  const QStringList header = in.readLine().split(QLatin1Char(','));
  std::map<QString, QStringList> columns;
  while (!in.atEnd()) {
    const QStringList cells = in.readLine().split(QLatin1Char(','));
    for (qsizetype i = 0; i < header.size(); ++i) columns[header[i]] << cells.value(i);
  }
  return columns;
}

// The spans [first, last] of the truth's samples labelled `label`.
std::vector<std::pair<double, double>> spans(const std::map<QString, QStringList>& csv, const QString& label) {
  std::vector<std::pair<double, double>> out;
  const QStringList& t = csv.at(QStringLiteral("t"));
  const QStringList& e = csv.at(QStringLiteral("true_event"));
  for (qsizetype k = 0; k < t.size(); ++k) {
    if (e[k] != label) continue;
    if (out.empty() || e[k - 1] != label) out.emplace_back(t[k].toDouble(), t[k].toDouble());
    out.back().second = t[k].toDouble();
  }
  return out;
}

struct Simulated {
  QTemporaryDir dir;
  QString ride;
  std::vector<std::pair<double, double>> severe, mild;
};

const Simulated& simulated() {
  static Simulated* s = [] {
    auto* out = new Simulated;
    const QString scenario = writeFile(out->dir, QStringLiteral("scenario.json"), kScenario);
    const auto r = runRidescope({QStringLiteral("simulate"), scenario, QStringLiteral("--out"), out->dir.path()});
    EXPECT_EQ(r.status, 0) << r.err.toStdString();
    out->ride = out->dir.filePath(QStringLiteral("ride.csv"));
    const auto truth = readCsv(out->dir.filePath(QStringLiteral("truth.csv")));
    out->severe = spans(truth, QStringLiteral("severe"));
    out->mild = spans(truth, QStringLiteral("mild"));
    return out;
  }();
  return *s;
}

bool within(double t, const std::pair<double, double>& span, double tolerance_s = 0.5) {
  return t >= span.first - tolerance_s && t <= span.second + tolerance_s;
}

}  // namespace

TEST(AnalyzeImpacts, TheBundledModelFindsTheKerbSevereAndThePotholeMild) {
  const Simulated& sim = simulated();
  ASSERT_EQ(sim.severe.size(), 1u) << "the truth judges the kerb severe";
  ASSERT_EQ(sim.mild.size(), 1u) << "and the pothole mild";
  QTemporaryDir out;
  const auto r = runRidescope({QStringLiteral("analyze"), sim.ride, QStringLiteral("--out"), out.path()});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  const QJsonArray events =
      readJson(out.filePath(QStringLiteral("profile.json")))[QStringLiteral("impacts")][QStringLiteral("events")].toArray();
  int severe_at_kerb = 0, mild_at_pothole = 0, elsewhere = 0;
  for (const QJsonValue& v : events) {
    const QJsonObject e = v.toObject();
    const double t = e[QStringLiteral("t_s")].toDouble();
    const QString c = e[QStringLiteral("class")].toString();
    EXPECT_TRUE(c == QLatin1String("mild") || c == QLatin1String("severe")) << c.toStdString();
    EXPECT_TRUE(std::isfinite(e[QStringLiteral("x1")].toDouble()) && std::isfinite(e[QStringLiteral("x2")].toDouble()));
    if (within(t, sim.severe.front()) && c == QLatin1String("severe")) {
      ++severe_at_kerb;
    } else if (within(t, sim.mild.front()) && c == QLatin1String("mild")) {
      ++mild_at_pothole;
    } else {
      ++elsewhere;
    }
  }
  EXPECT_EQ(severe_at_kerb, 1);
  EXPECT_EQ(mild_at_pothole, 1);
  EXPECT_EQ(elsewhere, 0);

  // series.csv: the impact column, none / mild / severe, severe only at the kerb.
  const auto series = readCsv(out.filePath(QStringLiteral("series.csv")));
  ASSERT_TRUE(series.contains(QStringLiteral("impact")));
  const QStringList& t = series.at(QStringLiteral("t"));
  const QStringList& impact = series.at(QStringLiteral("impact"));
  int severe_samples = 0;
  for (qsizetype k = 0; k < impact.size(); ++k) {
    ASSERT_TRUE(impact[k] == QLatin1String("none") || impact[k] == QLatin1String("mild") ||
                impact[k] == QLatin1String("severe"))
        << impact[k].toStdString();
    if (impact[k] == QLatin1String("severe")) {
      ++severe_samples;
      EXPECT_TRUE(within(t[k].toDouble(), sim.severe.front(), 1.0)) << t[k].toStdString();
    }
  }
  EXPECT_GT(severe_samples, 0);
  // profile.md's column order: road_class, impact, curve_id.
  QFile f(out.filePath(QStringLiteral("series.csv")));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QString header = QString::fromUtf8(f.readLine()).trimmed();
  EXPECT_TRUE(header.contains(QStringLiteral("road_class,impact,curve_id"))) << header.toStdString();
}

TEST(AnalyzeImpacts, ModelFileIsUsedAndABadOneIsRefusedNamingIt) {
  const Simulated& sim = simulated();
  QTemporaryDir out;
  const QString bundled = QStringLiteral(RIDESCOPE_SOURCE_DIR "/resources/models/impact_default.json");
  const auto with_bundled = runRidescope({QStringLiteral("analyze"), sim.ride, QStringLiteral("--model"), bundled,
                                          QStringLiteral("--out"), out.filePath(QStringLiteral("a"))});
  ASSERT_EQ(with_bundled.status, 0) << with_bundled.err.toStdString();
  const auto without = runRidescope({QStringLiteral("analyze"), sim.ride, QStringLiteral("--out"), out.filePath(QStringLiteral("b"))});
  ASSERT_EQ(without.status, 0) << without.err.toStdString();
  const QJsonValue a = readJson(out.filePath(QStringLiteral("a/profile.json")))[QStringLiteral("impacts")];
  const QJsonValue b = readJson(out.filePath(QStringLiteral("b/profile.json")))[QStringLiteral("impacts")];
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a.toObject()[QStringLiteral("events")].toArray().isEmpty());

  // A model whose tree never leaves the service leaf finds nothing.
  const QString quiet = writeFile(out, QStringLiteral("quiet.json"), R"({"format": "ridescope-impact-model", "version": 1,
    "tuning": {"window_s": 1, "hop_s": 0.1, "merge_gap_s": 0.2},
    "standardisation": {"features": ["alpha_pp_radps2", "sdot_pp_mps"], "mean": [0, 0], "stddev": [1, 1]},
    "classifier": {"kind": "tree", "parameters": {"feature": [-1], "threshold": [0], "left": [-1], "right": [-1],
                                                  "score": [1, 0, 0]}}})");
  const auto q = runRidescope({QStringLiteral("analyze"), sim.ride, QStringLiteral("--model"), quiet,
                               QStringLiteral("--out"), out.filePath(QStringLiteral("c"))});
  ASSERT_EQ(q.status, 0) << q.err.toStdString();
  EXPECT_TRUE(readJson(out.filePath(QStringLiteral("c/profile.json")))[QStringLiteral("impacts")][QStringLiteral("events")]
                  .toArray()
                  .isEmpty());

  const QString bad = writeFile(out, QStringLiteral("bad.json"), R"({"format": "ridescope-impact-model", "version": 1})");
  const auto r = runRidescope({QStringLiteral("analyze"), sim.ride, QStringLiteral("--model"), bad, QStringLiteral("--out"),
                               out.filePath(QStringLiteral("d"))});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(QStringLiteral("bad.json"))) << r.err.toStdString();
  EXPECT_FALSE(QDir(out.filePath(QStringLiteral("d"))).exists());
}
