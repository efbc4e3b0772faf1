// `ridescope convert`, `ridescope export` and `roadclass` on OpenCRG files as a user runs
// them (cli.md): a ride converted to RPC III and back keeps its values within the
// SHORT_INTEGER step, channels and ranges are chosen, the exported wheel forces are the
// forces `analyze` writes to series.csv, the ride's start time goes into the RPC III
// file, a CRG made from `roadgen` output classifies as
// its CSV does, and the inputs they must refuse.

#include "cli_test_support.h"

#include "../support/independent_rpc_reader.h"

#include <gtest/gtest.h>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTimeZone>

#include <cmath>
#include <map>
#include <vector>

namespace {

using ridescope::test::runRidescope;
using ridescope::test::writeFile;
using ConvertRun = ridescope::test::CommandRun;

QString shortRide() { return QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rides/short_ride.csv"); }

// A CSV's columns by header name (units in brackets kept), empty cells as NaN.
std::map<QString, std::vector<double>> readCsv(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  const QList<QByteArray> header = f.readLine().trimmed().split(',');
  std::map<QString, std::vector<double>> columns;
  while (!f.atEnd()) {
    const QList<QByteArray> cells = f.readLine().trimmed().split(',');
    for (qsizetype c = 0; c < header.size(); ++c) {
      bool ok = false;
      const double v = c < cells.size() ? cells[c].toDouble(&ok) : 0.0;
      columns[QString::fromUtf8(header[c])].push_back(ok ? v : NAN);
    }
  }
  return columns;
}

QJsonObject json(const ConvertRun& r) { return QJsonDocument::fromJson(r.out.toUtf8()).object(); }

double peak(const std::vector<double>& v) {
  double p = 0.0;
  for (double y : v) p = std::isfinite(y) ? std::max(p, std::abs(y)) : p;
  return p;
}

TEST(CliConvert, RideToRpcAndBackKeepsTheValuesWithinTheIntegerStep) {
  QTemporaryDir dir;
  const QString rsp = dir.filePath(QStringLiteral("ride.rsp"));
  const ConvertRun to = runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--out"), rsp, QStringLiteral("--json")});
  ASSERT_EQ(to.status, 0) << to.err.toStdString();
  // GPS fixes at 10 Hz are a clock of their own: every channel is carried onto 100 Hz.
  EXPECT_DOUBLE_EQ(json(to)[QStringLiteral("resampled_hz")].toDouble(), 100.0);
  EXPECT_EQ(json(to)[QStringLiteral("samples")].toInt(), 6001);
  EXPECT_TRUE(to.err.contains(QStringLiteral("one even time base of 100 Hz"))) << to.err.toStdString();

  const QString back = dir.filePath(QStringLiteral("back.csv"));
  const ConvertRun from = runRidescope({QStringLiteral("convert"), rsp, QStringLiteral("--out"), back});
  ASSERT_EQ(from.status, 0) << from.err.toStdString();
  auto original = readCsv(shortRide());
  auto converted = readCsv(back);
  ASSERT_EQ(converted[QStringLiteral("t")].size(), 6001u);
  EXPECT_DOUBLE_EQ(converted[QStringLiteral("t")][6000], 60.0);
  // name in the log, in the converted file (SI), the factor from the log's unit to SI.
  const struct {
    const char* log;
    const char* out;
    double to_si;
  } kChecked[] = {{"v[km/h]", "v[m/s]", 1.0 / 3.6}, {"s_ft[mm]", "s_ft[m]", 1e-3}, {"Te[Nm]", "Te[N m]", 1.0},
                  {"coolant_temp[degC]", "coolant_temp[degC]", 1.0}};
  for (const auto& c : kChecked) {
    SCOPED_TRACE(c.out);
    const std::vector<double>& in = original[QLatin1String(c.log)];
    const std::vector<double>& out = converted[QLatin1String(c.out)];
    ASSERT_EQ(out.size(), in.size());
    const double step = peak(in) * c.to_si / 32752.0;  // SCALE.CHAN_n of the writer
    for (std::size_t k = 0; k < in.size(); ++k) ASSERT_NEAR(out[k], in[k] * c.to_si, step / 2.0 * 1.000001) << k;
  }
}

TEST(CliConvert, ChannelsAndRangeChooseWhatIsWritten) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("part.csv"));
  const ConvertRun r = runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--channels"), QStringLiteral("s_ft,v"),
                                     QStringLiteral("--range"), QStringLiteral("10:20"), QStringLiteral("--out"), csv, QStringLiteral("--json")});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  EXPECT_EQ(json(r)[QStringLiteral("channels")].toArray(), (QJsonArray{QStringLiteral("s_ft"), QStringLiteral("v")}));
  EXPECT_EQ(json(r)[QStringLiteral("samples")].toInt(), 1001);
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readLine(), QByteArray("t,s_ft[m],v[m/s]\n"));
  EXPECT_TRUE(f.readLine().startsWith("10,"));
  f.close();
  auto part = readCsv(csv);
  auto original = readCsv(shortRide());
  EXPECT_DOUBLE_EQ(part[QStringLiteral("v[m/s]")][0], original[QStringLiteral("v[km/h]")][1000] / 3.6);
  EXPECT_DOUBLE_EQ(part[QStringLiteral("t")].back(), 20.0);

  const QString mat = dir.filePath(QStringLiteral("part.mat"));
  ASSERT_EQ(runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--range"), QStringLiteral(":5"),
                          QStringLiteral("--out"), mat}).status, 0);
  QFile m(mat);
  ASSERT_TRUE(m.open(QIODevice::ReadOnly));
  EXPECT_TRUE(m.read(19).startsWith("MATLAB 5.0 MAT-file"));
}

// The value of header record `keyword` of an RPC III file, read from its bytes ("" when absent).
QByteArray rpcHeaderValue(const QString& path, const char* keyword) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  const QByteArray bytes = f.readAll();
  for (qsizetype at = 0; at + 128 <= bytes.size(); at += 128) {
    if (bytes.mid(at, 32) == QByteArray(keyword).leftJustified(32, '\0')) {
      const QByteArray value = bytes.mid(at + 32, 96);
      return value.left(value.indexOf('\0'));
    }
  }
  return {};
}

TEST(CliConvert, TheRidesStartTimeGoesIntoTheRpcFileFromTheRangesStart) {
  QTemporaryDir dir;
  // The MDF4 header's start is 2024-05-17T08:30:15.25Z (tests/data/mdf4/make_mdf4.py);
  // the range starts 0.1 s later, at the file's first point.
  const QString rsp = dir.filePath(QStringLiteral("part.rsp"));
  const ConvertRun r = runRidescope({QStringLiteral("convert"), QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/mdf4/sorted_le.mf4"),
                                     QStringLiteral("--range"), QStringLiteral("0.1:"), QStringLiteral("--out"), rsp});
  ASSERT_EQ(r.status, 0) << r.err.toStdString();
  EXPECT_EQ(rpcHeaderValue(rsp, "RIDESCOPE_START_TIME"), QByteArray("2024-05-17T08:30:15.350Z"));
  // A CSV log has no start time: no keyword.
  const QString plain = dir.filePath(QStringLiteral("plain.rsp"));
  ASSERT_EQ(runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--out"), plain}).status, 0);
  EXPECT_EQ(rpcHeaderValue(plain, "RIDESCOPE_START_TIME"), QByteArray());
  EXPECT_EQ(rpcHeaderValue(plain, "FILE_TYPE"), QByteArray("TIME_HISTORY"));
}

TEST(CliConvert, RefusesBadInputAndUsageAndWritesNothing) {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("out.rsp"));
  ConvertRun r = runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--channels"), QStringLiteral("v,warp"),
                               QStringLiteral("--out"), out});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(QStringLiteral("no channel 'warp'"))) << r.err.toStdString();
  // RPC III has no gaps: a channel with an empty cell is refused, with its time.
  const QString gap = writeFile(dir, QStringLiteral("gap.csv"), "t,v,ax\n0,1,0\n0.01,2,0\n0.02,3,\n0.03,4,0\n0.04,5,0\n");
  r = runRidescope({QStringLiteral("convert"), gap, QStringLiteral("--out"), out});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(QStringLiteral("channel 'ax' has no value at t = 0.02 s"))) << r.err.toStdString();
  EXPECT_EQ(runRidescope({QStringLiteral("convert"), gap, QStringLiteral("--channels"), QStringLiteral("v"),
                          QStringLiteral("--out"), dir.filePath(QStringLiteral("v.rsp"))}).status, 0);
  // A truncated RPC III file names the byte offset.
  QFile whole(dir.filePath(QStringLiteral("v.rsp")));
  ASSERT_TRUE(whole.open(QIODevice::ReadOnly));
  const QString cut = writeFile(dir, QStringLiteral("cut.rsp"), whole.readAll().chopped(10));
  r = runRidescope({QStringLiteral("convert"), cut, QStringLiteral("--out"), dir.filePath(QStringLiteral("cut.csv"))});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(cut + QStringLiteral(": data truncated at byte offset"))) << r.err.toStdString();
  EXPECT_EQ(runRidescope({QStringLiteral("convert"), dir.filePath(QStringLiteral("none.csv")), QStringLiteral("--out"), out}).status, 3);

  for (const QStringList& args :
       {QStringList{shortRide(), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.xlsx"))},
        QStringList{shortRide(), QStringLiteral("--out"), out, QStringLiteral("--range"), QStringLiteral("5")},
        QStringList{shortRide(), QStringLiteral("--out"), out, QStringLiteral("--range"), QStringLiteral("9:3")},
        QStringList{shortRide(), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.csv")), QStringLiteral("--data-type"),
                    QStringLiteral("float")},
        QStringList{shortRide(), QStringLiteral("--out"), out, QStringLiteral("--data-type"), QStringLiteral("double")},
        QStringList{shortRide(), QStringLiteral("--channels"), QStringLiteral("v,,ax"), QStringLiteral("--out"), out},
        QStringList{shortRide()}}) {
    EXPECT_EQ(runRidescope(QStringList{QStringLiteral("convert")} + args).status, 2) << args.join(QLatin1Char(' ')).toStdString();
  }
  EXPECT_EQ(runRidescope({QStringLiteral("convert"), shortRide(), QStringLiteral("--out"),
                          dir.filePath(QStringLiteral("missing/folder/x.mat"))}).status, 1);
  const QStringList left = QDir(dir.path()).entryList(QDir::Files);
  EXPECT_EQ(left, (QStringList{QStringLiteral("cut.rsp"), QStringLiteral("gap.csv"), QStringLiteral("v.rsp")}))
      << left.join(QLatin1Char(' ')).toStdString();
}

TEST(CliExport, TheDriveFileStartsAtTheRidesStartPlusRideT0) {
  QTemporaryDir dir;
  const QString drv = dir.filePath(QStringLiteral("forces.drv"));
  const ConvertRun e = runRidescope({QStringLiteral("export"), QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/same_ride/ride.blf"),
                                     QStringLiteral("--dbc"), QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/same_ride/bike.dbc"),
                                     QStringLiteral("--rpc"), drv, QStringLiteral("--json")});
  ASSERT_EQ(e.status, 0) << e.err.toStdString();
  // tests/data/same_ride/make_same_ride.py: the log's first frame at T0_S = 1715934615 s
  // (2024-05-17T08:30:15Z); the file's first point is ride_t0 later.
  const double t0 = json(e)[QStringLiteral("ride_t0")].toDouble();
  const QDateTime expected = QDateTime::fromMSecsSinceEpoch(1715934615000LL + std::llround(t0 * 1000.0), QTimeZone::utc());
  const QDateTime written = QDateTime::fromString(QString::fromLatin1(rpcHeaderValue(drv, "RIDESCOPE_START_TIME")),
                                                  Qt::ISODateWithMs);
  ASSERT_TRUE(written.isValid());
  EXPECT_EQ(written.toMSecsSinceEpoch(), expected.toMSecsSinceEpoch());
  EXPECT_EQ(written.timeSpec(), Qt::UTC);
}

TEST(CliExport, WheelForcesAreThoseAnalyzeEstimates) {
  QTemporaryDir dir;
  const QString scenario = writeFile(dir, QStringLiteral("s.json"), R"({"name": "export", "seed": 7,
    "segments": [{"length_m": 300, "road_class": "C", "speed_kmh": 50, "slope_pct": 2}]})");
  ASSERT_EQ(runRidescope({QStringLiteral("simulate"), scenario, QStringLiteral("--out"), dir.path()}).status, 0);
  const QString ride = dir.filePath(QStringLiteral("ride.csv"));
  ASSERT_EQ(runRidescope({QStringLiteral("analyze"), ride, QStringLiteral("--out"), dir.path(), QStringLiteral("--format"),
                          QStringLiteral("csv")}).status, 0);
  auto series = readCsv(dir.filePath(QStringLiteral("series.csv")));

  for (const char* type : {"float", "short"}) {
    SCOPED_TRACE(type);
    const QString drv = dir.filePath(QStringLiteral("forces_%1.drv").arg(QLatin1String(type)));
    const ConvertRun e = runRidescope({QStringLiteral("export"), ride, QStringLiteral("--rpc"), drv, QStringLiteral("--data-type"),
                                       QLatin1String(type), QStringLiteral("--json")});
    ASSERT_EQ(e.status, 0) << e.err.toStdString();
    const QJsonObject doc = json(e);
    EXPECT_EQ(doc[QStringLiteral("channels")].toArray(),
              (QJsonArray{QStringLiteral("FX_ft"), QStringLiteral("FY_ft"), QStringLiteral("FZ_ft"), QStringLiteral("FX_rr"),
                          QStringLiteral("FY_rr"), QStringLiteral("FZ_rr")}));
    const double t0 = doc[QStringLiteral("ride_t0")].toDouble();
    const QString back = dir.filePath(QStringLiteral("forces_%1.csv").arg(QLatin1String(type)));
    ASSERT_EQ(runRidescope({QStringLiteral("convert"), drv, QStringLiteral("--out"), back}).status, 0);
    auto forces = readCsv(back);
    const std::vector<double>& t = forces[QStringLiteral("t")];
    ASSERT_EQ(static_cast<qint64>(t.size()), doc[QStringLiteral("samples")].toInteger());
    ASSERT_GT(t.size(), 1000u);
    // Row k of the drive file is the analysis sample at t0 + k / 100 s.
    const std::vector<double>& ts = series[QStringLiteral("t")];
    const auto first = static_cast<std::size_t>(std::lround((t0 - ts[0]) * 100.0));
    ASSERT_NEAR(ts[first], t0, 1e-9);
    for (const char* name : {"FX_ft", "FY_ft", "FZ_ft", "FX_rr", "FY_rr", "FZ_rr"}) {
      SCOPED_TRACE(name);
      const std::vector<double>& want = series[QLatin1String(name)];
      const std::vector<double>& got = forces[QStringLiteral("%1[N]").arg(QLatin1String(name))];
      ASSERT_EQ(got.size(), t.size());
      double p = 0.0;
      for (std::size_t k = 0; k < got.size(); ++k) p = std::max(p, std::abs(want[first + k]));
      const bool floats = std::string(type) == "float";
      for (std::size_t k = 0; k < got.size(); ++k) {
        const double tolerance = floats ? 1e-7 * std::abs(want[first + k]) + 1e-30 : p / 32752.0 / 2.0 * 1.000001;
        ASSERT_NEAR(got[k], want[first + k], tolerance) << k;
      }
    }
    // A rig's reader is not ours: the drive file read by an independent one
    // (tests/data/rpc/read_rpc.py) holds the same forces, the integers within half their
    // channel's step.
    if (const std::string why = ridescope::test::independentRpcReaderMissing(); !why.empty()) {
      ADD_FAILURE() << why;
      continue;
    }
    const ridescope::test::IndependentRpc rig = ridescope::test::readRpcIndependently(drv);
    ASSERT_EQ(rig.channels.size(), 6u);
    EXPECT_EQ(rig.header.at("DELTA_T"), "0.01");
    for (const ridescope::test::IndependentRpcChannel& c : rig.channels) {
      SCOPED_TRACE(c.desc);
      EXPECT_EQ(c.units, "N");
      const std::vector<double>& want = series[QString::fromStdString(c.desc)];
      ASSERT_EQ(c.values.size(), t.size());
      ASSERT_LE(first + c.values.size(), want.size());
      const bool floats = std::string(type) == "float";
      for (std::size_t k = 0; k < c.values.size(); ++k) {
        const double tolerance = floats ? 1e-7 * std::abs(want[first + k]) + 1e-30 : c.scale / 2.0 * (1.0 + 1e-9);
        ASSERT_NEAR(c.values[k], want[first + k], tolerance) << k;
      }
    }
  }
  // A ride without the channels of the loads chain gets no forces: bad input, nothing written.
  const QString none = dir.filePath(QStringLiteral("none.rsp"));
  const ConvertRun r = runRidescope({QStringLiteral("export"), shortRide(), QStringLiteral("--rpc"), none});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(QStringLiteral("wheel forces not estimated"))) << r.err.toStdString();
  EXPECT_FALSE(QFile::exists(none));
  EXPECT_EQ(runRidescope({QStringLiteral("export"), ride, QStringLiteral("--rpc"), dir.filePath(QStringLiteral("f.csv"))}).status, 2);
  EXPECT_EQ(runRidescope({QStringLiteral("export"), ride}).status, 2);
}

// A CRG with the profile of a CSV along lateral 0, between long sections at v = -0.75 and
// 0.25 m: the sections hold z + 0.004 v (so the interpolation at 0 gives z again).
QString crgFromCsv(const QTemporaryDir& dir, const QString& csv, const QString& name) {
  auto columns = readCsv(csv);
  const std::vector<double>& x = columns[QStringLiteral("x")];
  const std::vector<double>& z = columns[QStringLiteral("z")];
  QByteArray text = "$CT\nroadgen profile as an OpenCRG road\n$\n$ROAD_CRG\n";
  text += "REFERENCE_LINE_START_U = " + QByteArray::number(x.front(), 'g', 17) + "\n";
  text += "REFERENCE_LINE_END_U = " + QByteArray::number(x.back(), 'g', 17) + "\n";
  text += "REFERENCE_LINE_INCREMENT = " + QByteArray::number(x[1] - x[0], 'g', 17) + "\n$\n";
  text += "$KD_DEFINITION\n#:LDFI\nD:long section at v = -0.75,m\nD:long section at v = 0.25,m\n"
          "D:long section at v = 1.25,m\n$\n$$$$\n";
  for (double zk : z) {
    for (double v : {-0.75, 0.25, 1.25}) text += QString::asprintf("%20.12E", zk + 0.004 * v).toLatin1();
    text += '\n';
  }
  return writeFile(dir, name, text);
}

TEST(CliRoadCrg, CrgOfARoadgenProfileGivesTheClassAndGdOfTheCsv) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("c.csv"));
  ASSERT_EQ(runRidescope({QStringLiteral("roadgen"), QStringLiteral("--class"), QStringLiteral("C"), QStringLiteral("--length"),
                          QStringLiteral("800"), QStringLiteral("--dx"), QStringLiteral("0.1"), QStringLiteral("--out"), csv}).status,
            0);
  const QString crg = crgFromCsv(dir, csv, QStringLiteral("c.crg"));
  const ConvertRun a = runRidescope({QStringLiteral("roadclass"), csv, QStringLiteral("--json")});
  const ConvertRun b = runRidescope({QStringLiteral("roadclass"), crg, QStringLiteral("--json")});
  const ConvertRun c = runRidescope({QStringLiteral("roadclass"), crg, QStringLiteral("--lateral"), QStringLiteral("0.25"),
                                     QStringLiteral("--json")});
  ASSERT_EQ(a.status, 0) << a.err.toStdString();
  ASSERT_EQ(b.status, 0) << b.err.toStdString();
  ASSERT_EQ(c.status, 0) << c.err.toStdString();
  EXPECT_EQ(json(a)[QStringLiteral("class")].toString(), QStringLiteral("C"));
  EXPECT_EQ(json(b)[QStringLiteral("class")].toString(), QStringLiteral("C"));
  EXPECT_EQ(json(b)[QStringLiteral("class_by_gd_n0")].toString(), json(a)[QStringLiteral("class_by_gd_n0")].toString());
  EXPECT_EQ(json(b)[QStringLiteral("samples")].toInt(), json(a)[QStringLiteral("samples")].toInt());
  const double gd = json(a)[QStringLiteral("gd_n0")].toDouble();
  EXPECT_NEAR(json(b)[QStringLiteral("gd_n0")].toDouble(), gd, 1e-9 * gd);
  EXPECT_NEAR(json(b)[QStringLiteral("iri_m_per_km")].toDouble(), json(a)[QStringLiteral("iri_m_per_km")].toDouble(), 1e-6);
  // On the section at 0.25 m the profile is z + 0.001 m: the same spectrum.
  EXPECT_EQ(json(c)[QStringLiteral("class")].toString(), QStringLiteral("C"));
  EXPECT_NEAR(json(c)[QStringLiteral("gd_n0")].toDouble(), gd, 1e-6 * gd);

  ConvertRun r = runRidescope({QStringLiteral("roadclass"), crg, QStringLiteral("--lateral"), QStringLiteral("2")});
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(r.err.contains(QStringLiteral("lateral position 2 m lies outside"))) << r.err.toStdString();
  // The hand-made road half-way left: its 9 cross sections, the one without a value at
  // section 3 filled from section 2 and said so.
  r = runRidescope({QStringLiteral("roadclass"), QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/crg/handmade_ramp.crg"),
                    QStringLiteral("--lateral"), QStringLiteral("0.5")});
  EXPECT_EQ(r.status, 0) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains(QStringLiteral("9 samples every 0.5 m over 4 m"))) << r.out.toStdString();
  EXPECT_TRUE(r.err.contains(QStringLiteral("1 samples without elevation next to the lateral position took the nearest "
                                            "valid value")))
      << r.err.toStdString();
}

}  // namespace
