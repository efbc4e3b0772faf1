#include "importers/gpx_writer.h"

#include "importers/atomic_file.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <QDateTime>
#include <QXmlStreamWriter>

namespace ridescope {

std::vector<GeoFix> localToGeodetic(std::span<const double> t_s, std::span<const double> east_m,
                                    std::span<const double> north_m, std::span<const double> up_m,
                                    double lat0_deg, double lon0_deg, double alt0_m) {
  const GeographicLib::LocalCartesian frame(lat0_deg, lon0_deg, alt0_m);
  std::vector<GeoFix> out(t_s.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    out[i].t_s = t_s[i];
    frame.Reverse(east_m[i], north_m[i], up_m[i], out[i].lat_deg, out[i].lon_deg, out[i].alt_m);
  }
  return out;
}

void writeGpx(QIODevice& out, const QString& track_name, const QString& start_utc, std::span<const GeoFix> fixes) {
  const QDateTime start = QDateTime::fromString(start_utc, Qt::ISODate);
  QXmlStreamWriter xml(&out);
  xml.setAutoFormatting(true);
  xml.writeStartDocument();
  xml.writeStartElement(QStringLiteral("gpx"));
  xml.writeDefaultNamespace(QStringLiteral("http://www.topografix.com/GPX/1/1"));
  xml.writeAttribute(QStringLiteral("version"), QStringLiteral("1.1"));
  xml.writeAttribute(QStringLiteral("creator"), QStringLiteral("ridescope"));
  xml.writeStartElement(QStringLiteral("trk"));
  xml.writeTextElement(QStringLiteral("name"), track_name);
  xml.writeStartElement(QStringLiteral("trkseg"));
  for (const GeoFix& f : fixes) {
    xml.writeStartElement(QStringLiteral("trkpt"));
    xml.writeAttribute(QStringLiteral("lat"), QString::number(f.lat_deg, 'f', 8));
    xml.writeAttribute(QStringLiteral("lon"), QString::number(f.lon_deg, 'f', 8));
    xml.writeTextElement(QStringLiteral("ele"), QString::number(f.alt_m, 'f', 3));
    xml.writeTextElement(QStringLiteral("time"),
                         start.addMSecs(qRound64(f.t_s * 1000.0)).toUTC().toString(Qt::ISODateWithMs));
    xml.writeEndElement();
  }
  xml.writeEndDocument();
  if (xml.hasError()) throw WriteError(out.errorString().toStdString());
}

}  // namespace ridescope
