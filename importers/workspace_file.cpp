#include "importers/workspace_file.h"

#include "importers/atomic_file.h"
#include "importers/import_error.h"
#include "importers/json_object.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>

#include <algorithm>
#include <cmath>

namespace ridescope {
namespace {

const QString kFormat = QStringLiteral("format");
const QString kVersion = QStringLiteral("version");
const QString kRides = QStringLiteral("rides");
const QString kPath = QStringLiteral("path");
const QString kSha = QStringLiteral("sha256");
const QString kDbc = QStringLiteral("dbc");
const QString kGps = QStringLiteral("gps");
const QString kOffset = QStringLiteral("offset_s");
const QString kAbsolute = QStringLiteral("absolute");
const QString kChannelMap = QStringLiteral("channel_map");
const QString kTimeOffset = QStringLiteral("time_offset_s");
const QString kDistanceOffset = QStringLiteral("distance_offset_m");
const QString kLayout = QStringLiteral("layout");
const QString kPlots = QStringLiteral("plots");
const QString kChannels = QStringLiteral("channels");
const QString kWindow = QStringLiteral("window");
const QString kState = QStringLiteral("state");
const QString kGeometry = QStringLiteral("geometry");
const QString kLabels = QStringLiteral("labels");
const QString kVehicle = QStringLiteral("vehicle");
const QString kPreset = QStringLiteral("preset");
const QString kFile = QStringLiteral("file");
const QString kImpactModel = QStringLiteral("impact_model");
const QString kSimulation = QStringLiteral("simulation");
const QString kSeed = QStringLiteral("seed");
const QString kNotSaved = QStringLiteral("not_saved");
const QString kEstimated = QStringLiteral("estimated");
const QString kFrom = QStringLiteral("from");
// The largest whole number a JSON number holds exactly: the bound of a scenario's seed.
constexpr double kMaxSeed = 9007199254740992.0;  // 2^53

// What a reader carries: the file's name for the errors and its folder for the paths.
struct Reader {
  std::string source;
  QDir dir;

  [[noreturn]] void refuse(const std::string& key, const std::string& problem) const {
    throw ImportError(source, key + ": " + problem);
  }

  static std::string at(const std::string& where, const QString& key) {
    return where.empty() ? key.toStdString() : where + "." + key.toStdString();
  }

  QString string(const QJsonObject& o, const QString& key, const std::string& where, bool required) const {
    const QJsonValue v = o.value(key);
    if (v.isUndefined()) {
      if (required) refuse(at(where, key), "missing");
      return {};
    }
    if (!v.isString()) refuse(at(where, key), "expected a string");
    return v.toString();
  }

  QString path(const QJsonObject& o, const QString& key, const std::string& where, bool required) const {
    const QJsonValue v = o.value(key);
    const QString p = string(o, key, where, required);
    if (!v.isUndefined() && p.isEmpty()) refuse(at(where, key), "expected a file name, not an empty string");
    if (p.isEmpty()) return {};
    return QDir::cleanPath(dir.absoluteFilePath(p));
  }

  double number(const QJsonObject& o, const QString& key, const std::string& where) const {
    const QJsonValue v = o.value(key);
    if (v.isUndefined()) return 0.0;
    if (!v.isDouble() || !std::isfinite(v.toDouble())) refuse(at(where, key), "expected a number");
    return v.toDouble();
  }

  QJsonObject object(const QJsonValue& v, const std::string& where) const {
    if (!v.isObject()) refuse(where, "expected an object");
    return v.toObject();
  }

  QByteArray base64(const QJsonObject& o, const QString& key, const std::string& where) const {
    const QString text = string(o, key, where, false);
    const auto decoded = QByteArray::fromBase64Encoding(text.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded) refuse(at(where, key), "expected base64");
    return *decoded;
  }
};

bool isSha256(const QString& s) {
  return s.size() == 64 &&
         std::all_of(s.begin(), s.end(), [](QChar c) { return (c >= u'0' && c <= u'9') || (c >= u'a' && c <= u'f'); });
}

// {"preset": NAME} or {"file": PATH}.
WorkspaceVehicle readVehicle(const Reader& r, const QJsonValue& value, const std::string& where) {
  const QJsonObject v = r.object(value, where);
  if (v.contains(kPreset) == v.contains(kFile)) r.refuse(where, "expected either \"preset\" or \"file\"");
  if (v.contains(kPreset)) {
    const QString name = r.string(v, kPreset, where, true);
    if (name.isEmpty()) r.refuse(where + ".preset", "expected a preset name, not an empty string");
    return WorkspaceVehicle{WorkspaceVehicle::Kind::Preset, name};
  }
  return WorkspaceVehicle{WorkspaceVehicle::Kind::File, r.path(v, kFile, where, true)};
}

WorkspaceSimulation readSimulation(const Reader& r, const QJsonValue& value, const std::string& where) {
  const QJsonObject o = r.object(value, where);
  WorkspaceSimulation sim;
  if (!o.contains(kVehicle)) r.refuse(where + ".vehicle", "missing");
  sim.vehicle = readVehicle(r, o.value(kVehicle), where + ".vehicle");
  const QJsonValue seed = o.value(kSeed);
  if (seed.isUndefined()) r.refuse(where + ".seed", "missing");
  const double s = seed.toDouble(-1.0);
  if (!seed.isDouble() || !(s >= 0.0 && s <= kMaxSeed) || std::floor(s) != s) {
    r.refuse(where + ".seed", "expected a whole number from 0 to 2^53");
  }
  sim.seed = static_cast<std::uint64_t>(s);
  return sim;
}

WorkspaceEstimate readEstimate(const Reader& r, const QJsonValue& value, const std::string& where, int index) {
  const QJsonObject o = r.object(value, where);
  WorkspaceEstimate e;
  const QJsonValue from = o.value(kFrom);
  if (from.isUndefined()) r.refuse(where + ".from", "missing");
  const double f = from.toDouble(-1.0);
  if (!from.isDouble() || !(f >= 0.0 && f < index) || std::floor(f) != f) {
    r.refuse(where + ".from", index == 0 ? std::string("expected the index of an earlier ride; this is the first")
                                         : "expected the index of an earlier ride (0 to " + std::to_string(index - 1) + ")");
  }
  e.from = static_cast<int>(f);
  if (!o.contains(kVehicle)) r.refuse(where + ".vehicle", "missing");
  e.vehicle = readVehicle(r, o.value(kVehicle), where + ".vehicle");
  return e;
}

WorkspaceRide readRide(const Reader& r, const QJsonValue& value, const std::string& where, int version, int index) {
  const QJsonObject o = r.object(value, where);
  WorkspaceRide ride;
  if (o.contains(kEstimated)) {
    if (version < 2) r.refuse(where + ".estimated", "an estimated ride needs version 2, not " + std::to_string(version));
    for (const QString& key : {kPath, kSha, kDbc, kGps, kChannelMap, kSimulation}) {
      if (o.contains(key)) r.refuse(Reader::at(where, key), "an estimated ride has none of its own");
    }
    ride.estimate = readEstimate(r, o.value(kEstimated), where + ".estimated", index);
    ride.time_offset_s = r.number(o, kTimeOffset, where);
    ride.distance_offset_m = r.number(o, kDistanceOffset, where);
    return ride;
  }
  ride.path = r.path(o, kPath, where, true);
  ride.sha256 = r.string(o, kSha, where, true);
  if (!isSha256(ride.sha256)) r.refuse(where + ".sha256", "expected 64 lower-case hex digits");
  if (o.contains(kSimulation)) {
    if (version < 2) r.refuse(where + ".simulation", "a simulated ride needs version 2, not " + std::to_string(version));
    ride.simulation = readSimulation(r, o.value(kSimulation), where + ".simulation");
  }
  ride.dbc = r.path(o, kDbc, where, false);
  if (o.contains(kGps)) {
    const std::string gps_where = where + ".gps";
    const QJsonObject g = r.object(o.value(kGps), gps_where);
    WorkspaceGps gps;
    gps.path = r.path(g, kPath, gps_where, true);
    const QJsonValue offset = g.value(kOffset);
    if (offset.isUndefined()) r.refuse(gps_where + ".offset_s", "missing");
    if (offset.isString() && offset.toString() == kAbsolute) {
      gps.offset_s.reset();
    } else if (offset.isDouble() && std::isfinite(offset.toDouble())) {
      gps.offset_s = offset.toDouble();
    } else {
      r.refuse(gps_where + ".offset_s", "expected a number or \"absolute\"");
    }
    ride.gps = gps;
  }
  ride.channel_map = r.string(o, kChannelMap, where, false);
  ride.time_offset_s = r.number(o, kTimeOffset, where);
  ride.distance_offset_m = r.number(o, kDistanceOffset, where);
  return ride;
}

// The layout is PlotLayout's to read; here only the rides of its traces.
std::vector<std::vector<int>> readLayoutRides(const Reader& r, const QJsonObject& layout, int ride_count) {
  std::vector<std::vector<int>> out;
  const QJsonValue plots = layout.value(kPlots);
  if (!plots.isArray()) r.refuse("layout.plots", "expected an array of plots");
  const QJsonArray list = plots.toArray();
  for (qsizetype i = 0; i < list.size(); ++i) {
    const std::string where = "layout.plots[" + std::to_string(i) + "]";
    const QJsonObject plot = r.object(list.at(i), where);
    const qsizetype channels = plot.value(kChannels).toArray().size();
    std::vector<int> rides;
    const QJsonValue value = plot.value(kRides);
    if (value.isUndefined()) {
      rides.assign(static_cast<std::size_t>(channels), 0);  // a layout of one ride
    } else {
      if (!value.isArray()) r.refuse(where + ".rides", "expected an array of ride indices");
      const QJsonArray indices = value.toArray();
      if (indices.size() != channels) {
        r.refuse(where + ".rides", "expected one ride index per channel (" + std::to_string(channels) + "), not " +
                                       std::to_string(indices.size()));
      }
      for (qsizetype j = 0; j < indices.size(); ++j) {
        const double d = indices.at(j).toDouble(-1.0);
        if (!indices.at(j).isDouble() || d != std::floor(d) || d < 0 || d >= ride_count) {
          r.refuse(where + ".rides[" + std::to_string(j) + "]",
                   "expected the index of a ride (0 to " + std::to_string(ride_count - 1) + ")");
        }
        rides.push_back(static_cast<int>(d));
      }
    }
    out.push_back(std::move(rides));
  }
  return out;
}

QString relative(const QDir& dir, const QString& path) {
  if (path.isEmpty()) return {};
  const QString rel = dir.relativeFilePath(path);
  return QDir::isAbsolutePath(rel) ? path : rel;  // another drive: as it is
}

}  // namespace

QString workspaceFormat() { return QStringLiteral("ridescope-workspace"); }
int workspaceVersion() { return 2; }

int workspaceVersionFor(const Workspace& w) {
  return std::any_of(w.rides.begin(), w.rides.end(),
                     [](const WorkspaceRide& r) { return r.simulation.has_value() || r.estimate.has_value(); })
             ? 2
             : 1;
}

namespace {
QJsonObject vehicleJson(const QDir& dir, const WorkspaceVehicle& vehicle) {
  QJsonObject v;
  if (vehicle.kind == WorkspaceVehicle::Kind::Preset) {
    v.insert(kPreset, vehicle.name);
  } else {
    v.insert(kFile, relative(dir, vehicle.name));
  }
  return v;
}
}  // namespace

QByteArray workspaceJson(const Workspace& w, const QString& file_path) {
  const QDir dir = QFileInfo(file_path).absoluteDir();
  QJsonArray rides;
  for (const WorkspaceRide& ride : w.rides) {
    QJsonObject o;
    if (ride.estimate) {
      o.insert(kEstimated, QJsonObject{{kFrom, ride.estimate->from}, {kVehicle, vehicleJson(dir, ride.estimate->vehicle)}});
      o.insert(kTimeOffset, ride.time_offset_s);
      o.insert(kDistanceOffset, ride.distance_offset_m);
      rides.append(o);
      continue;
    }
    o.insert(kPath, relative(dir, ride.path));
    o.insert(kSha, ride.sha256);
    if (!ride.dbc.isEmpty()) o.insert(kDbc, relative(dir, ride.dbc));
    if (ride.gps) {
      QJsonObject g;
      g.insert(kPath, relative(dir, ride.gps->path));
      g.insert(kOffset, ride.gps->offset_s ? QJsonValue(*ride.gps->offset_s) : QJsonValue(kAbsolute));
      o.insert(kGps, g);
    }
    if (!ride.channel_map.isEmpty()) o.insert(kChannelMap, ride.channel_map);
    if (ride.simulation) {
      QJsonObject sim;
      sim.insert(kVehicle, vehicleJson(dir, ride.simulation->vehicle));
      sim.insert(kSeed, static_cast<double>(ride.simulation->seed));
      o.insert(kSimulation, sim);
    }
    o.insert(kTimeOffset, ride.time_offset_s);
    o.insert(kDistanceOffset, ride.distance_offset_m);
    rides.append(o);
  }
  QJsonObject json;
  json.insert(kFormat, workspaceFormat());
  json.insert(kVersion, workspaceVersionFor(w));
  json.insert(kRides, rides);
  if (!w.layout.isEmpty()) {
    QJsonObject layout = w.layout;
    QJsonArray plots = layout.value(kPlots).toArray();
    for (qsizetype i = 0; i < plots.size() && i < static_cast<qsizetype>(w.layout_rides.size()); ++i) {
      QJsonObject plot = plots.at(i).toObject();
      QJsonArray indices;
      for (int r : w.layout_rides[static_cast<std::size_t>(i)]) indices.append(r);
      plot.insert(kRides, indices);
      plots.replace(i, plot);
    }
    layout.insert(kPlots, plots);
    json.insert(kLayout, layout);
  }
  if (!w.window_state.isEmpty() || !w.window_geometry.isEmpty()) {
    QJsonObject window;
    window.insert(kState, QString::fromLatin1(w.window_state.toBase64()));
    window.insert(kGeometry, QString::fromLatin1(w.window_geometry.toBase64()));
    json.insert(kWindow, window);
  }
  if (!w.labels.isEmpty()) json.insert(kLabels, relative(dir, w.labels));
  if (w.vehicle) json.insert(kVehicle, vehicleJson(dir, *w.vehicle));
  if (!w.impact_model.isEmpty()) json.insert(kImpactModel, relative(dir, w.impact_model));
  if (!w.not_saved.isEmpty()) json.insert(kNotSaved, QJsonArray::fromStringList(w.not_saved));
  return QJsonDocument(json).toJson(QJsonDocument::Indented);
}

Workspace parseWorkspace(std::string_view text, const QString& file_path) {
  const Reader r{QFile::encodeName(file_path).toStdString(), QFileInfo(file_path).absoluteDir()};
  const QJsonObject json = parseJsonObject(text, r.source, "a workspace");
  const QJsonValue format = json.value(kFormat);
  if (format.isUndefined()) r.refuse("format", "missing; this is not a workspace file");
  if (format.toString() != workspaceFormat()) {
    r.refuse("format", "expected \"" + workspaceFormat().toStdString() + "\"; this is not a workspace file");
  }
  const QJsonValue version = json.value(kVersion);
  if (version.isUndefined()) r.refuse("version", "missing");
  if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toDouble() < 1) {
    r.refuse("version", "expected a whole number from 1");
  }
  if (version.toDouble() > workspaceVersion()) {
    r.refuse("version", "version " + QString::number(version.toDouble()).toStdString() + " is newer than this ridescope reads (" +
                            std::to_string(workspaceVersion()) + ")");
  }
  Workspace w;
  const QJsonValue rides = json.value(kRides);
  if (rides.isUndefined()) r.refuse("rides", "missing");
  if (!rides.isArray()) r.refuse("rides", "expected an array");
  const QJsonArray list = rides.toArray();
  for (qsizetype i = 0; i < list.size(); ++i) {
    w.rides.push_back(readRide(r, list.at(i), "rides[" + std::to_string(i) + "]", static_cast<int>(version.toDouble()),
                               static_cast<int>(i)));
  }
  if (json.contains(kLayout)) {
    w.layout = r.object(json.value(kLayout), "layout");
    w.layout_rides = readLayoutRides(r, w.layout, static_cast<int>(w.rides.size()));
    QJsonArray plots = w.layout.value(kPlots).toArray();  // PlotLayout's JSON as it was, without the rides
    for (qsizetype i = 0; i < plots.size(); ++i) {
      QJsonObject plot = plots.at(i).toObject();
      plot.remove(kRides);
      plots.replace(i, plot);
    }
    w.layout.insert(kPlots, plots);
  }
  if (json.contains(kWindow)) {
    const QJsonObject window = r.object(json.value(kWindow), "window");
    w.window_state = r.base64(window, kState, "window");
    w.window_geometry = r.base64(window, kGeometry, "window");
  }
  w.labels = r.path(json, kLabels, {}, false);
  if (json.contains(kVehicle)) w.vehicle = readVehicle(r, json.value(kVehicle), "vehicle");
  w.impact_model = r.path(json, kImpactModel, {}, false);
  if (json.contains(kNotSaved)) {
    const QJsonValue list = json.value(kNotSaved);
    if (!list.isArray()) r.refuse("not_saved", "expected an array of strings");
    const QJsonArray items = list.toArray();
    for (qsizetype i = 0; i < items.size(); ++i) {
      if (!items.at(i).isString()) r.refuse("not_saved[" + std::to_string(i) + "]", "expected a string");
      w.not_saved.append(items.at(i).toString());
    }
  }
  return w;
}

Workspace loadWorkspaceFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    throw ImportError(QFile::encodeName(path).toStdString(), "cannot open: " + file.errorString().toStdString());
  }
  const QByteArray bytes = file.readAll();
  return parseWorkspace(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path);
}

void saveWorkspaceFile(const QString& path, const Workspace& w) { writeFileAtomically(path, workspaceJson(w, path)); }

}  // namespace ridescope
