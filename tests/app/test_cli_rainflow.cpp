// `ridescope rainflow` as a user runs it (cli.md): the ASTM E1049 Fig. 6 history as a
// one-column CSV, a ride log, and files it must refuse.

#include "cli_test_support.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

namespace {

using RainflowRun = ridescope::test::CommandRun;
RainflowRun rainflow(const QStringList& args) {
  return ridescope::test::runRidescope(QStringList{QStringLiteral("rainflow")} + args);
}
QString writeCsv(const QTemporaryDir& dir, const QByteArray& text) {
  return ridescope::test::writeFile(dir, QStringLiteral("series.csv"), text);
}


// ASTM E1049-85 Fig. 6 (reference/rainflow/astm_e1049_fig6.json).
const QByteArray kAstmCsv = "load\n-2\n1\n-3\n5\n-1\n3\n-4\n4\n-2\n";

TEST(CliRainflow, AstmHistoryGivesTheCycleAndTheResidueAsJson) {
  QTemporaryDir dir;
  const RainflowRun r = rainflow({writeCsv(dir, kAstmCsv), QStringLiteral("--column"), QStringLiteral("load"), QStringLiteral("--json")});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  const QJsonObject doc = QJsonDocument::fromJson(r.out.toUtf8()).object();

  // The four-point method closes −1 → 3 (range 4, mean 1) and nothing else.
  const QJsonArray cycles = doc[QStringLiteral("cycles")].toArray();
  ASSERT_EQ(cycles.size(), 1);
  const QJsonObject c = cycles[0].toObject();
  EXPECT_EQ(c[QStringLiteral("from")].toDouble(), -1.0);
  EXPECT_EQ(c[QStringLiteral("to")].toDouble(), 3.0);
  EXPECT_EQ(c[QStringLiteral("range")].toDouble(), 4.0);
  EXPECT_EQ(c[QStringLiteral("mean")].toDouble(), 1.0);
  EXPECT_EQ(c[QStringLiteral("count")].toDouble(), 1.0);

  QList<double> residue;
  for (const auto v : doc[QStringLiteral("residue")].toArray()) residue << v.toDouble();
  EXPECT_EQ(residue, (QList<double>{-2, 1, -3, 5, -4, 4, -2}));

  // 100 bins over the column's range [−4, 5] (width 0.09): −1 is in bin 33, 3 in bin 77.
  const QJsonObject m = doc[QStringLiteral("matrix")].toObject();
  EXPECT_EQ(m[QStringLiteral("bins")].toInt(), 100);
  EXPECT_EQ(m[QStringLiteral("lower")].toDouble(), -4.0);
  EXPECT_EQ(m[QStringLiteral("upper")].toDouble(), 5.0);
  const QJsonArray rows = m[QStringLiteral("from_to")].toArray();
  ASSERT_EQ(rows.size(), 100);
  for (const auto row : rows) ASSERT_EQ(row.toArray().size(), 100);
  EXPECT_EQ(rows[33].toArray()[77].toDouble(), 1.0);
}

TEST(CliRainflow, BinsOptionAndTextSummary) {
  QTemporaryDir dir;
  const QString csv = writeCsv(dir, kAstmCsv);
  const RainflowRun json = rainflow({csv, QStringLiteral("--column"), QStringLiteral("load"), QStringLiteral("--bins"),
                             QStringLiteral("9"), QStringLiteral("--json")});
  ASSERT_EQ(json.status, 0) << json.err.toStdString();
  EXPECT_EQ(QJsonDocument::fromJson(json.out.toUtf8())[QStringLiteral("matrix")][QStringLiteral("bins")].toInt(), 9);

  const RainflowRun text = rainflow({csv, QStringLiteral("--column"), QStringLiteral("load")});
  ASSERT_EQ(text.status, 0) << text.err.toStdString();
  EXPECT_TRUE(text.out.contains(QStringLiteral("closed cycles (four-point method): 1"))) << text.out.toStdString();
  EXPECT_TRUE(text.out.contains(QStringLiteral("residue: -2 1 -3 5 -4 4 -2"))) << text.out.toStdString();

  EXPECT_EQ(rainflow({csv, QStringLiteral("--column"), QStringLiteral("load"), QStringLiteral("--bins"), QStringLiteral("0")}).status, 2);
  EXPECT_EQ(rainflow({csv}).status, 2);
}

TEST(CliRainflow, ColumnOfARideLog) {
  const RainflowRun r = rainflow({QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv"), QStringLiteral("--column"),
                          QStringLiteral("az"), QStringLiteral("--json")});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  const QJsonObject doc = QJsonDocument::fromJson(r.out.toUtf8()).object();
  EXPECT_FALSE(doc[QStringLiteral("cycles")].toArray().isEmpty());
  EXPECT_EQ(doc[QStringLiteral("matrix")][QStringLiteral("from_to")].toArray().size(), 100);
}

TEST(CliRainflow, MissingColumnIsBadInputWithFileAndLine) {
  QTemporaryDir dir;
  const QString csv = writeCsv(dir, kAstmCsv);
  const RainflowRun r = rainflow({csv, QStringLiteral("--column"), QStringLiteral("force"), QStringLiteral("--json")});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(csv + QStringLiteral(":1:"))) << r.err.toStdString();
  EXPECT_TRUE(r.err.contains(QStringLiteral("force"))) << r.err.toStdString();
  EXPECT_TRUE(r.out.isEmpty());

  const RainflowRun ride = rainflow({QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv"), QStringLiteral("--column"),
                             QStringLiteral("FYZ_rr")});
  EXPECT_EQ(ride.status, 3);
  EXPECT_TRUE(ride.err.contains(QStringLiteral("short_ride.csv:1:"))) << ride.err.toStdString();
}

TEST(CliRainflow, BadCellIsBadInputWithItsLine) {
  QTemporaryDir dir;
  const QString csv = writeCsv(dir, "load\n-2\n1\nabc\n5\n");
  const RainflowRun r = rainflow({csv, QStringLiteral("--column"), QStringLiteral("load")});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(csv + QStringLiteral(":4:"))) << r.err.toStdString();
  EXPECT_TRUE(r.out.isEmpty());

  EXPECT_EQ(rainflow({dir.filePath(QStringLiteral("none.csv")), QStringLiteral("--column"), QStringLiteral("x")}).status, 3);
}

}  // namespace
