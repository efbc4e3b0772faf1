#include "importers/json_object.h"
#include "importers/scenario_file.h"

#include "importers/scenario_units.h"

#include "importers/vehicle_file.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <QString>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace ridescope {
namespace {

using namespace scenario_units;

using sim::CurveSpec;
using sim::ObstacleSpec;
using sim::Scenario;
using sim::SegmentSpec;
using sim::StopSpec;

// Unit conversions at the file's boundary (scenario.md: km/h and percent in the file).
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Plausibility limits of the values scenario.md leaves open.
constexpr double kMaxSpeed_kmh = 250.0;
constexpr double kMaxSlope_pct = 100.0;      // 45°
constexpr double kMinSampleRate_hz = 10.0;
constexpr double kMaxSampleRate_hz = 10000.0;
constexpr double kMaxObstacleHeight_m = 0.5;  // a kerb is ~0.15 m, a deep pothole ~0.2 m
constexpr double kMaxObstacleLength_m = 20.0;  // a long speed table is ~10 m
constexpr double kMaxCurveAngle_deg = 360.0;
constexpr double kMaxRiderAcceleration_mps2 = 15.0;  // beyond 1.5 g no tyre holds
constexpr double kMaxRollAngle_deg = 90.0;
// Largest integer a JSON number (an IEEE double) holds exactly, the bound of `seed`.
constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53

// Lengths that agree to this many metres are the same: a curve may end exactly where its
// segment does even if angle and radius are not binary fractions.
constexpr double kLengthTolerance_m = 1e-9;

QString qs(std::string_view latin1) {
  return QString::fromLatin1(latin1.data(), static_cast<qsizetype>(latin1.size()));
}

std::string num(double value) { return QString::number(value, 'g', 7).toStdString(); }

std::string member(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string element(const std::string& path, qsizetype i) { return path + "[" + std::to_string(i) + "]"; }

QString decode(const std::string& path) { return QFile::decodeName(QByteArray::fromStdString(path)); }
std::string encode(const QString& path) { return QFile::encodeName(path).toStdString(); }

QByteArray readBytes(const std::string& path) {
  const QString file_name = decode(path);
  if (QFileInfo(file_name).isDir()) throw ImportError(path, "cannot open: it is a folder");
  QFile file(file_name);
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, "cannot open: " + file.errorString().toStdString());
  QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError) throw ImportError(path, "cannot read: " + file.errorString().toStdString());
  return bytes;
}

// Reads typed values out of the scenario's objects; every refusal names the key's path.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw ImportError(source_, "key '" + path + "': " + problem);
  }

  std::optional<double> optionalNumber(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const QJsonValue v = o.value(qs(key));
    if (v.isUndefined()) return std::nullopt;
    return number(v, member(prefix, key));
  }
  double number(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const QJsonValue v = o.value(qs(key));
    if (v.isUndefined()) fail(member(prefix, key), "missing");
    return number(v, member(prefix, key));
  }
  double number(const QJsonValue& v, const std::string& path) const {
    if (!v.isDouble()) fail(path, "expected a number");
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }

  std::optional<std::string> optionalString(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const QJsonValue v = o.value(qs(key));
    if (v.isUndefined()) return std::nullopt;
    if (!v.isString()) fail(member(prefix, key), "expected a string");
    return v.toString().toStdString();
  }
  std::string string(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const std::optional<std::string> s = optionalString(o, prefix, key);
    if (!s) fail(member(prefix, key), "missing");
    return *s;
  }

  std::optional<QJsonObject> optionalObject(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const QJsonValue v = o.value(qs(key));
    if (v.isUndefined()) return std::nullopt;
    return object(v, member(prefix, key));
  }
  QJsonObject object(const QJsonValue& v, const std::string& path) const {
    if (!v.isObject()) fail(path, "expected an object");
    return v.toObject();
  }

  std::optional<QJsonArray> optionalArray(const QJsonObject& o, const std::string& prefix, std::string_view key) const {
    const QJsonValue v = o.value(qs(key));
    if (v.isUndefined()) return std::nullopt;
    if (!v.isArray()) fail(member(prefix, key), "expected an array");
    return v.toArray();
  }

  // Range checks; `path` names the value.
  void positive(double value, const std::string& path) const {
    if (!(value > 0.0)) fail(path, "must be positive, not " + num(value));
  }
  void nonNegative(double value, const std::string& path) const {
    if (!(value >= 0.0)) fail(path, "must be zero or positive, not " + num(value));
  }
  void atMost(double value, double limit, const std::string& path) const {
    if (value > limit) fail(path, num(value) + " is beyond the plausible " + num(limit));
  }

 private:
  const std::string& source_;
};

// A speed in km/h: positive, at most kMaxSpeed_kmh; returned in m/s.
double speedMps(const Reader& r, const QJsonValue& v, const std::string& path) {
  const double kmh = r.number(v, path);
  r.positive(kmh, path);
  r.atMost(kmh, kMaxSpeed_kmh, path);
  return kmh * kMpsPerKmh;
}

void readStart(const Reader& r, const QJsonObject& root, sim::GeoStart& start) {
  const std::optional<QJsonObject> o = r.optionalObject(root, "", "start");
  if (!o) return;
  const std::string p = "start";
  start.lat_deg = r.optionalNumber(*o, p, "lat").value_or(start.lat_deg);
  if (std::abs(start.lat_deg) > 90.0) r.fail(member(p, "lat"), "must lie in [-90, 90]");
  start.lon_deg = r.optionalNumber(*o, p, "lon").value_or(start.lon_deg);
  if (std::abs(start.lon_deg) > 180.0) r.fail(member(p, "lon"), "must lie in [-180, 180]");
  start.alt_m = r.optionalNumber(*o, p, "alt_m").value_or(start.alt_m);
  start.heading_deg = r.optionalNumber(*o, p, "heading_deg").value_or(start.heading_deg);
  if (start.heading_deg < 0.0 || start.heading_deg > 360.0) r.fail(member(p, "heading_deg"), "must lie in [0, 360]");
}

// The keys of `o` replace those of `load` (scenario.md: `load`, and a stop's `load_change`).
void readLoadKeys(const Reader& r, const QJsonObject& o, const std::string& p, sim::Load& load) {
  if (const auto rider = r.optionalNumber(o, p, "rider_kg")) {
    r.positive(*rider, member(p, "rider_kg"));
    load.rider_kg = *rider;
  }
  if (const auto passenger = r.optionalNumber(o, p, "passenger_kg")) {
    r.nonNegative(*passenger, member(p, "passenger_kg"));
    load.passenger_kg = *passenger;
  }
  if (const auto luggage = r.optionalNumber(o, p, "luggage_kg")) {
    r.nonNegative(*luggage, member(p, "luggage_kg"));
    load.luggage_kg = *luggage;
  }
}

void readRider(const Reader& r, const QJsonObject& root, sim::RiderSpec& rider) {
  const std::optional<QJsonObject> o = r.optionalObject(root, "", "rider");
  if (!o) return;
  const std::string p = "rider";
  const std::pair<std::string_view, double*> accelerations[] = {{"accel_mps2", &rider.accel_mps2},
                                                                {"brake_mps2", &rider.brake_mps2}};
  for (const auto& [key, target] : accelerations) {
    if (const auto value = r.optionalNumber(*o, p, key)) {
      r.positive(*value, member(p, key));
      r.atMost(*value, kMaxRiderAcceleration_mps2, member(p, key));
      *target = *value;
    }
  }
  if (const auto roll = r.optionalNumber(*o, p, "max_roll_deg")) {
    if (!(*roll > 0.0 && *roll < kMaxRollAngle_deg)) r.fail(member(p, "max_roll_deg"), "must lie in (0, 90)");
    rider.max_roll_deg = *roll;
  }
}

// Where a curve starts and ends along its segment.
struct CurveExtent {
  double begin_m;
  double end_m;
};

CurveSpec readCurve(const Reader& r, const QJsonValue& v, const std::string& p, double segment_length_m,
                    CurveExtent& extent) {
  const QJsonObject o = r.object(v, p);
  CurveSpec c;
  c.at_m = r.number(o, p, "at_m");
  r.nonNegative(c.at_m, member(p, "at_m"));
  c.radius_m = r.number(o, p, "radius_m");
  r.positive(c.radius_m, member(p, "radius_m"));
  c.angle_deg = r.number(o, p, "angle_deg");
  if (!(c.angle_deg > 0.0 && c.angle_deg <= kMaxCurveAngle_deg)) {
    r.fail(member(p, "angle_deg"), "must lie in (0, 360], not " + num(c.angle_deg));
  }
  const std::string direction = r.string(o, p, "direction");
  if (direction == "left") {
    c.direction = sim::Turn::Left;
  } else if (direction == "right") {
    c.direction = sim::Turn::Right;
  } else {
    r.fail(member(p, "direction"), "unknown direction '" + direction + "' (left, right)");
  }
  c.clothoid_m = r.optionalNumber(o, p, "clothoid_m").value_or(0.0);
  r.nonNegative(c.clothoid_m, member(p, "clothoid_m"));

  // A clothoid of length L into radius R turns L/(2R); entry and exit together L/R, and
  // the arc between them the rest of the angle.
  const double angle_rad = c.angle_deg * kRadPerDeg;
  const double clothoids_rad = c.clothoid_m / c.radius_m;
  if (clothoids_rad > angle_rad) {
    r.fail(member(p, "clothoid_m"), "the two clothoids alone turn " + num(clothoids_rad / kRadPerDeg) +
                                        "°, more than angle_deg " + num(c.angle_deg));
  }
  const double arc_m = c.radius_m * (angle_rad - clothoids_rad);
  extent = {c.at_m, c.at_m + 2.0 * c.clothoid_m + arc_m};
  if (extent.end_m > segment_length_m + kLengthTolerance_m) {
    r.fail(p, "runs from " + num(extent.begin_m) + " m to " + num(extent.end_m) +
                  " m, beyond the segment's length_m " + num(segment_length_m));
  }
  return c;
}

// The curves of one segment, sorted by at_m, after checking that none overlaps another.
std::vector<CurveSpec> readCurves(const Reader& r, const QJsonArray& array, const std::string& p,
                                  double segment_length_m) {
  struct Read {
    CurveSpec curve;
    CurveExtent extent;
    qsizetype index;
  };
  std::vector<Read> read;
  for (qsizetype i = 0; i < array.size(); ++i) {
    Read item{{}, {}, i};
    item.curve = readCurve(r, array.at(i), element(p, i), segment_length_m, item.extent);
    read.push_back(item);
  }
  std::stable_sort(read.begin(), read.end(),
                   [](const Read& a, const Read& b) { return a.extent.begin_m < b.extent.begin_m; });
  const Read* reaching_furthest = nullptr;
  for (const Read& item : read) {
    if (reaching_furthest != nullptr && item.extent.begin_m < reaching_furthest->extent.end_m - kLengthTolerance_m) {
      r.fail(element(p, item.index), "starts at " + num(item.extent.begin_m) + " m, inside " +
                                         element(p, reaching_furthest->index) + " (" +
                                         num(reaching_furthest->extent.begin_m) + " m to " +
                                         num(reaching_furthest->extent.end_m) + " m)");
    }
    if (reaching_furthest == nullptr || item.extent.end_m > reaching_furthest->extent.end_m) reaching_furthest = &item;
  }
  std::vector<CurveSpec> curves;
  curves.reserve(read.size());
  for (const Read& item : read) curves.push_back(item.curve);
  return curves;
}

SegmentSpec readSegment(const Reader& r, const QJsonValue& v, const std::string& p) {
  const QJsonObject o = r.object(v, p);
  SegmentSpec s;
  s.length_m = r.number(o, p, "length_m");
  r.positive(s.length_m, member(p, "length_m"));

  const std::string speed_path = member(p, "speed_kmh");
  const QJsonValue speed = o.value(QStringLiteral("speed_kmh"));
  if (speed.isUndefined()) r.fail(speed_path, "missing");
  if (speed.isArray()) {
    // A pair: constant acceleration from the first to the second value (Figure 3.13).
    const QJsonArray pair = speed.toArray();
    if (pair.size() != 2) {
      r.fail(speed_path, "expected a number or a pair [from, to], not an array of " + std::to_string(pair.size()));
    }
    s.speed_start_mps = speedMps(r, pair.at(0), element(speed_path, 0));
    s.speed_end_mps = speedMps(r, pair.at(1), element(speed_path, 1));
  } else {
    if (!speed.isDouble()) r.fail(speed_path, "expected a number or a pair [from, to]");
    s.speed_start_mps = s.speed_end_mps = speedMps(r, speed, speed_path);
  }

  const std::optional<std::string> road_class = r.optionalString(o, p, "road_class");
  if (road_class) {
    const auto parsed = road::parseRoadClass(*road_class);
    if (!parsed) r.fail(member(p, "road_class"), "unknown ISO 8608 class '" + *road_class + "' (A–H)");
    s.road_class = *parsed;
  }
  if (const auto profile = r.optionalString(o, p, "road_profile")) {
    if (profile->empty()) r.fail(member(p, "road_profile"), "must name a file");
    s.road_profile = sim::MeasuredProfile{*profile, {}, {}};
  }
  if (!road_class && !s.road_profile) r.fail(p, "needs a road_class or a road_profile");

  const double slope_pct = r.optionalNumber(o, p, "slope_pct").value_or(0.0);
  if (std::abs(slope_pct) > kMaxSlope_pct) r.fail(member(p, "slope_pct"), "must lie in [-100, 100], not " + num(slope_pct));
  s.slope = slope_pct * kFractionPerPercent;

  if (const auto curves = r.optionalArray(o, p, "curves")) s.curves = readCurves(r, *curves, member(p, "curves"), s.length_m);
  return s;
}

ObstacleSpec readObstacle(const Reader& r, const QJsonValue& v, const std::string& p, double route_length_m) {
  const QJsonObject o = r.object(v, p);
  ObstacleSpec ob;
  ob.at_m = r.number(o, p, "at_m");
  r.nonNegative(ob.at_m, member(p, "at_m"));
  if (ob.at_m > route_length_m) {
    r.fail(member(p, "at_m"), num(ob.at_m) + " m is beyond the route's end at " + num(route_length_m) + " m");
  }
  const std::string type = r.string(o, p, "type");
  constexpr std::pair<std::string_view, sim::ObstacleType> kTypes[] = {
      {"pothole", sim::ObstacleType::Pothole},
      {"kerb", sim::ObstacleType::Kerb},
      {"speed_table", sim::ObstacleType::SpeedTable},
      {"rail_crossing", sim::ObstacleType::RailCrossing}};
  const auto known = std::find_if(std::begin(kTypes), std::end(kTypes), [&](const auto& t) { return t.first == type; });
  if (known == std::end(kTypes)) {
    r.fail(member(p, "type"), "unknown obstacle type '" + type + "' (pothole, kerb, speed_table, rail_crossing)");
  }
  ob.type = known->second;
  ob.height_m = r.number(o, p, "height_m");
  r.positive(ob.height_m, member(p, "height_m"));
  r.atMost(ob.height_m, kMaxObstacleHeight_m, member(p, "height_m"));
  ob.length_m = r.number(o, p, "length_m");
  r.positive(ob.length_m, member(p, "length_m"));
  r.atMost(ob.length_m, kMaxObstacleLength_m, member(p, "length_m"));
  if (ob.at_m + ob.length_m > route_length_m + kLengthTolerance_m) {
    r.fail(member(p, "length_m"), "the obstacle ends at " + num(ob.at_m + ob.length_m) +
                                      " m, beyond the route's end at " + num(route_length_m) + " m");
  }
  const QJsonValue speed = o.value(QStringLiteral("speed_kmh"));
  if (!speed.isUndefined()) ob.speed_mps = speedMps(r, speed, member(p, "speed_kmh"));
  return ob;
}

// The stops sorted by at_m, each load_after the load once its load_change and those of
// the stops before it apply.
std::vector<StopSpec> readStops(const Reader& r, const QJsonArray& array, double route_length_m, const sim::Load& load) {
  struct Read {
    StopSpec stop;
    std::optional<QJsonObject> change;
    std::string change_path;
  };
  std::vector<Read> read;
  for (qsizetype i = 0; i < array.size(); ++i) {
    const std::string p = element("stops", i);
    const QJsonObject o = r.object(array.at(i), p);
    Read item;
    item.stop.at_m = r.number(o, p, "at_m");
    r.nonNegative(item.stop.at_m, member(p, "at_m"));
    if (item.stop.at_m > route_length_m) {
      r.fail(member(p, "at_m"), num(item.stop.at_m) + " m is beyond the route's end at " + num(route_length_m) + " m");
    }
    item.stop.duration_s = r.number(o, p, "duration_s");
    r.positive(item.stop.duration_s, member(p, "duration_s"));
    item.change = r.optionalObject(o, p, "load_change");
    item.change_path = member(p, "load_change");
    if (item.change) {
      sim::Load probe;  // checks the values where the file has them, whatever the order
      readLoadKeys(r, *item.change, item.change_path, probe);
    }
    read.push_back(std::move(item));
  }
  std::stable_sort(read.begin(), read.end(), [](const Read& a, const Read& b) { return a.stop.at_m < b.stop.at_m; });
  std::vector<StopSpec> stops;
  sim::Load current = load;
  for (Read& item : read) {
    if (item.change) {
      readLoadKeys(r, *item.change, item.change_path, current);
      item.stop.load_after = current;
    }
    stops.push_back(item.stop);
  }
  return stops;
}

std::string baseName(const std::string& path) { return QFileInfo(decode(path)).completeBaseName().toStdString(); }

// A cell of a CSV line without surrounding blanks and double quotes.
std::string_view trimmed(std::string_view cell) {
  while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
  while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r')) cell.remove_suffix(1);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
  return cell;
}

std::vector<std::string_view> cells(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = line.find(',', from);
    out.push_back(trimmed(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
    if (comma == std::string_view::npos) return out;
    from = comma + 1;
  }
}

}  // namespace

sim::Scenario parseScenarioJson(std::string_view json_text, const std::string& source_name) {
  const QJsonObject root = parseJsonObject(json_text, source_name, "a scenario");
  const Reader r(source_name);

  Scenario s;
  s.name = r.optionalString(root, "", "name").value_or(baseName(source_name));
  s.vehicle = r.optionalString(root, "", "vehicle").value_or(s.vehicle);
  if (s.vehicle.empty()) r.fail("vehicle", "must name a preset or a vehicle file");

  if (const auto seed = r.optionalNumber(root, "", "seed")) {
    if (!(*seed >= 0.0 && *seed <= kMaxExactInteger && std::floor(*seed) == *seed)) {
      r.fail("seed", "must be a whole number from 0 to 2^53");
    }
    s.seed = static_cast<std::uint64_t>(*seed);
  }
  s.road_max_cpm = r.optionalNumber(root, "", "road_max_cycles_per_m").value_or(s.road_max_cpm);
  if (!(s.road_max_cpm >= road::kIsoBandMax_cpm && s.road_max_cpm <= 10.0)) {
    r.fail("road_max_cycles_per_m", "must lie in [2.83, 10], not " + num(s.road_max_cpm));
  }
  s.sample_rate_hz = r.optionalNumber(root, "", "sample_rate_hz").value_or(s.sample_rate_hz);
  if (!(s.sample_rate_hz >= kMinSampleRate_hz && s.sample_rate_hz <= kMaxSampleRate_hz)) {
    r.fail("sample_rate_hz", "must lie in [10, 10000], not " + num(s.sample_rate_hz));
  }
  s.gps_rate_hz = r.optionalNumber(root, "", "gps_rate_hz").value_or(s.gps_rate_hz);
  if (!(s.gps_rate_hz > 0.0 && s.gps_rate_hz <= s.sample_rate_hz)) {
    r.fail("gps_rate_hz", "must be positive and at most sample_rate_hz (" + num(s.sample_rate_hz) + "), not " +
                              num(s.gps_rate_hz));
  }

  readStart(r, root, s.start);
  if (const auto load = r.optionalObject(root, "", "load")) readLoadKeys(r, *load, "load", s.load);
  readRider(r, root, s.rider);

  const std::optional<QJsonArray> segments = r.optionalArray(root, "", "segments");
  if (!segments) r.fail("segments", "missing");
  if (segments->isEmpty()) r.fail("segments", "needs at least one segment");
  for (qsizetype i = 0; i < segments->size(); ++i) {
    s.segments.push_back(readSegment(r, segments->at(i), element("segments", i)));
  }
  const double route_length_m = s.length_m();

  if (const auto obstacles = r.optionalArray(root, "", "obstacles")) {
    for (qsizetype i = 0; i < obstacles->size(); ++i) {
      s.obstacles.push_back(readObstacle(r, obstacles->at(i), element("obstacles", i), route_length_m));
    }
  }
  if (const auto stops = r.optionalArray(root, "", "stops")) s.stops = readStops(r, *stops, route_length_m, s.load);
  return s;
}

sim::Scenario loadScenario(const std::string& path) {
  const QByteArray bytes = readBytes(path);
  Scenario s = parseScenarioJson(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path);

  const QDir folder = QFileInfo(decode(path)).dir();
  const auto resolve = [&](const std::string& relative) {
    return encode(QDir::cleanPath(folder.filePath(decode(relative))));
  };
  if (isVehicleFilePath(s.vehicle) && QFileInfo(decode(s.vehicle)).isRelative()) s.vehicle = resolve(s.vehicle);

  std::map<std::string, sim::MeasuredProfile> read;  // a profile named twice is read once
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    std::optional<sim::MeasuredProfile>& profile = s.segments[i].road_profile;
    if (!profile) continue;
    const std::string file = resolve(profile->source);
    if (!QFileInfo(decode(file)).isFile()) {
      throw ImportError(path, "key 'segments[" + std::to_string(i) + "].road_profile': no such file: " + file);
    }
    auto known = read.find(file);
    if (known == read.end()) known = read.emplace(file, readRoadProfileCsv(file)).first;
    profile = known->second;
  }
  return s;
}

sim::MeasuredProfile parseRoadProfileCsv(std::string_view text, const std::string& source_name) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());

  sim::MeasuredProfile profile;
  profile.source = source_name;
  std::optional<std::size_t> x_column, z_column;
  std::size_t line_number = 0;
  std::size_t from = 0;
  bool header_seen = false;
  while (from < text.size()) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    const std::string_view line = text.substr(from, end - from);
    from = end + 1;
    ++line_number;
    if (trimmed(line).empty()) continue;
    const std::vector<std::string_view> row = cells(line);

    if (!header_seen) {
      header_seen = true;
      for (std::size_t c = 0; c < row.size(); ++c) {
        std::string name(row[c]);
        std::transform(name.begin(), name.end(), name.begin(), [](char ch) {
          return (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
        });
        const std::size_t bracket = name.find('[');
        if (bracket != std::string::npos) {
          const std::string unit = name.substr(bracket);
          name = std::string(trimmed(name.substr(0, bracket)));
          if ((name == "x" || name == "z") && unit != "[m]") {
            throw ImportError(source_name, line_number, "column '" + name + "' must be in metres ([m])");
          }
        }
        if (name == "x" && !x_column) x_column = c;
        if (name == "z" && !z_column) z_column = c;
      }
      if (!x_column || !z_column) {
        throw ImportError(source_name, line_number, "expected a header naming the columns x and z (metres)");
      }
      continue;
    }

    double values[2] = {0.0, 0.0};
    const std::size_t columns[2] = {*x_column, *z_column};
    const char* names[2] = {"x", "z"};
    for (int k = 0; k < 2; ++k) {
      if (columns[k] >= row.size()) {
        throw ImportError(source_name, line_number, std::string("no value in column '") + names[k] + "'");
      }
      const std::string_view cell = row[columns[k]];
      const char* const first = cell.data();
      const char* const last = cell.data() + cell.size();
      const std::from_chars_result parsed = std::from_chars(first, last, values[k]);
      if (cell.empty() || parsed.ec != std::errc() || parsed.ptr != last || !std::isfinite(values[k])) {
        throw ImportError(source_name, line_number,
                          std::string("expected a number in column '") + names[k] + "', not '" + std::string(cell) + "'");
      }
    }
    if (!profile.x_m.empty() && !(values[0] > profile.x_m.back())) {
      throw ImportError(source_name, line_number,
                        "x must increase from row to row (" + num(values[0]) + " after " + num(profile.x_m.back()) + ")");
    }
    profile.x_m.push_back(values[0]);
    profile.z_m.push_back(values[1]);
  }
  if (!header_seen) throw ImportError(source_name, "empty: expected a header naming the columns x and z");
  if (profile.x_m.size() < 2) throw ImportError(source_name, "needs at least two rows of x and z");
  return profile;
}

sim::MeasuredProfile readRoadProfileCsv(const std::string& path) {
  const QByteArray bytes = readBytes(path);
  return parseRoadProfileCsv(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path);
}

}  // namespace ridescope
