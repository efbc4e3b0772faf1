// GPS tracks out: the local frame to WGS84, and GPX 1.1 that an independent reader
// (Python's gpxpy, from Debian) reads back to the same fixes.

#include "importers/gpx_writer.h"

#include <gtest/gtest.h>

#include <QBuffer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <cmath>
#include <numbers>

using namespace ridescope;

TEST(LocalToGeodetic, AKilometreNorthIsOneMeridianArc) {
  // WGS84 meridian radius of curvature at 48.18°: M = a (1 − e²) / (1 − e² sin²φ)^1.5.
  const double a = 6378137.0;
  const double e2 = 6.69437999014e-3;
  const double phi = 48.18 * std::numbers::pi / 180.0;
  const double M = a * (1.0 - e2) / std::pow(1.0 - e2 * std::sin(phi) * std::sin(phi), 1.5);
  // The frame's origin is 520 m up, so the arc is on a radius of M + 520 m.
  const double dlat_deg = 1000.0 / (M + 520.0) * 180.0 / std::numbers::pi;
  const double t[] = {0.0, 1.0};
  const double east[] = {0.0, 0.0};
  const double north[] = {0.0, 1000.0};
  const double up[] = {0.0, 0.0};
  const auto fixes = localToGeodetic(t, east, north, up, 48.18, 11.56, 520.0);
  EXPECT_DOUBLE_EQ(fixes[0].lat_deg, 48.18);
  EXPECT_NEAR(fixes[1].lat_deg - 48.18, dlat_deg, 1e-8);  // 1 mm: the plane leaves the arc
  EXPECT_NEAR(fixes[1].lon_deg, 11.56, 1e-9);
  // A kilometre along a tangent plane rises above the ellipsoid by about d²/(2R) = 7.8 cm.
  EXPECT_NEAR(fixes[1].alt_m - 520.0, 1000.0 * 1000.0 / (2.0 * M), 0.01);
}

TEST(GpxWriter, IndependentReaderGetsTheFixesBack) {
  const std::vector<GeoFix> fixes{{0.0, 48.18, 11.56, 520.0}, {0.1, 48.1800123, 11.5600456, 520.25}};
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("track.gpx"));
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    writeGpx(f, QStringLiteral("test <ride> & more"), QStringLiteral("2000-01-01T00:00:00Z"), fixes);
  }
  // Debian's interpreter, which has Debian's python3-gpxpy.
  const QString python = QStringLiteral("/usr/bin/python3");
  QProcess p;
  p.start(python, {QStringLiteral("-c"), QStringLiteral(
                                             "import sys, gpxpy\n"
                                             "g = gpxpy.parse(open(sys.argv[1]))\n"
                                             "print(g.tracks[0].name)\n"
                                             "for q in g.tracks[0].segments[0].points:\n"
                                             "    print('%.8f %.8f %.3f %s' % (q.latitude, q.longitude, q.elevation, q.time.isoformat()))\n"),
                   path});
  ASSERT_TRUE(p.waitForFinished(30'000));
  ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
  const QStringList lines = QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 3);
  EXPECT_EQ(lines[0], QStringLiteral("test <ride> & more"));
  EXPECT_EQ(lines[1], QStringLiteral("48.18000000 11.56000000 520.000 2000-01-01T00:00:00+00:00"));
  EXPECT_EQ(lines[2], QStringLiteral("48.18001230 11.56004560 520.250 2000-01-01T00:00:00.100000+00:00"));
}
