#include "importers/simulation_files.h"

#include "importers/atomic_file.h"
#include "importers/csv_table_writer.h"
#include "importers/gpx_writer.h"
#include "ridescope/engine/channel_catalog.h"

#include <QDir>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

// A fixed clock for the GPS track: the scenario has no date, and the same scenario must give
// the same files.
const QString kStartUtc = QStringLiteral("2000-01-01T00:00:00Z");

std::vector<GeoFix> geoFixes(const sim::SimulationResult& result, const sim::Scenario& scenario) {
  const Channel* v = result.ride.find("v");
  std::vector<double> t;
  t.reserve(result.gps_sample.size());
  for (std::size_t i : result.gps_sample) t.push_back(v ? v->time_s()[i] : 0.0);
  return localToGeodetic(t, result.gps_east_m, result.gps_north_m, result.gps_up_m, scenario.start.lat_deg,
                         scenario.start.lon_deg, scenario.start.alt_m);
}

// The columns of `group` in the catalogue's order, on the bus time base of the ride.
std::vector<CsvColumn> columnsOf(const Ride& ride, ChannelGroup group) {
  std::vector<CsvColumn> columns;
  for (const CanonicalChannel& c : canonicalChannels()) {
    if (c.group != group || c.name == "t" || c.name == "lat" || c.name == "lon" || c.name == "alt") continue;
    if (const Channel* ch = ride.find(c.name)) {
      columns.push_back({ch->name(), ch->values(), ch->isCategorical() ? &ch->categories() : nullptr});
    }
  }
  return columns;
}

}  // namespace

void addGpsChannels(sim::SimulationResult& result, const sim::Scenario& scenario) {
  const std::vector<GeoFix> fixes = geoFixes(result, scenario);
  auto time = std::make_shared<SampleVector>();
  SampleVector lat, lon, alt;
  for (const GeoFix& f : fixes) {
    time->push_back(f.t_s);
    lat.push_back(f.lat_deg);
    lon.push_back(f.lon_deg);
    alt.push_back(f.alt_m);
  }
  const TimeBase base = std::move(time);
  result.ride.addChannel(Channel("lat", "deg", base, std::move(lat), ChannelGroup::Onboard, Interpolation::Linear));
  result.ride.addChannel(Channel("lon", "deg", base, std::move(lon), ChannelGroup::Onboard, Interpolation::Linear));
  result.ride.addChannel(Channel("alt", "m", base, std::move(alt), ChannelGroup::Onboard, Interpolation::Linear));
}

SimulationFiles writeSimulationFiles(const QString& dir, const sim::SimulationResult& result,
                                     const sim::Scenario& scenario) {
  if (!QDir().mkpath(dir)) throw WriteError(dir.toStdString() + ": cannot create the folder");
  const Channel* v = result.ride.find("v");
  if (!v) throw WriteError("the simulation has no speed channel");
  const std::span<const double> t = v->time_s();
  const std::vector<GeoFix> fixes = geoFixes(result, scenario);

  // GPS columns: the fix where one was taken, empty in between (channels.md: "may be empty
  // between fixes").
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> lat(t.size(), nan), lon(t.size(), nan), alt(t.size(), nan);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const std::size_t k = result.gps_sample[i];
    lat[k] = fixes[i].lat_deg;
    lon[k] = fixes[i].lon_deg;
    alt[k] = fixes[i].alt_m;
  }
  std::vector<CsvColumn> onboard = columnsOf(result.ride, ChannelGroup::Onboard);
  onboard.push_back({"lat", lat});
  onboard.push_back({"lon", lon});
  onboard.push_back({"alt", alt});
  const std::vector<CsvColumn> truth = columnsOf(result.ride, ChannelGroup::Truth);

  SimulationFiles files{QDir(dir).filePath(QStringLiteral("ride.csv")), QDir(dir).filePath(QStringLiteral("truth.csv")),
                        QDir(dir).filePath(QStringLiteral("ride.gpx"))};
  writeFileAtomically(files.ride_csv, [&](QIODevice& out) { writeCsvTable(out, t, onboard); });
  writeFileAtomically(files.truth_csv, [&](QIODevice& out) { writeCsvTable(out, t, truth); });
  writeFileAtomically(files.ride_gpx, [&](QIODevice& out) {
    writeGpx(out, QString::fromStdString(scenario.name), kStartUtc, fixes);
  });
  return files;
}

}  // namespace ridescope
