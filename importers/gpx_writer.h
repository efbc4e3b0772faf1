#pragma once
// GPS tracks out: positions in a local east-north-up frame carried to WGS84 with
// GeographicLib's LocalCartesian projection, and written as a GPX 1.1 track.

#include <QIODevice>
#include <QString>

#include <span>
#include <vector>

namespace ridescope {

struct GeoFix {
  double t_s = 0.0;  // since the start of the ride
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

// East, north, up (m) about the origin (lat0, lon0, alt0) to WGS84.
std::vector<GeoFix> localToGeodetic(std::span<const double> t_s, std::span<const double> east_m,
                                    std::span<const double> north_m, std::span<const double> up_m,
                                    double lat0_deg, double lon0_deg, double alt0_m);

// A GPX 1.1 document with one track of one segment; fix times are `start_utc` (ISO 8601,
// e.g. "2000-01-01T00:00:00Z") plus t_s, to the millisecond. Throws WriteError.
void writeGpx(QIODevice& out, const QString& track_name, const QString& start_utc, std::span<const GeoFix> fixes);

}  // namespace ridescope
