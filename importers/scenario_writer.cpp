#include "importers/scenario_writer.h"

#include "importers/scenario_units.h"

#include "importers/atomic_file.h"
#include "importers/vehicle_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <numeric>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ridescope {
namespace {

using namespace scenario_units;


std::string shortest(double value) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

// The shortest text d of a number in the file that the reader turns back into `held`
// (d * held_per_file == held); the nearest value when no text does.
std::string number(double held, double file_per_held = 1.0, double held_per_file = 1.0) {
  if (!std::isfinite(held)) return "null";
  const double value = held * file_per_held;
  if (file_per_held == 1.0 && held_per_file == 1.0) return shortest(value);
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    const std::to_chars_result r =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
    double rounded = 0.0;
    std::from_chars(buffer, r.ptr, rounded);
    if (rounded * held_per_file == held) return shortest(rounded);
  }
  return shortest(value);
}

std::string speed(double mps) { return number(mps, kKmhPerMps, kMpsPerKmh); }

std::string jsonString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out += c;  // UTF-8 passes through
        }
    }
  }
  return out + "\"";
}

using Member = std::pair<std::string_view, std::string>;  // key and the value's JSON text

// {"a": 1, "b": 2} on one line.
std::string object(std::initializer_list<Member> members) {
  std::string out = "{";
  for (const auto& [key, value] : members) {
    if (out.size() > 1) out += ", ";
    out += jsonString(key) + ": " + value;
  }
  return out + "}";
}

// An array of one element a line, each indented by `indent` spaces.
std::string array(const std::vector<std::string>& elements, std::size_t indent) {
  if (elements.empty()) return "[]";
  const std::string pad(indent, ' ');
  std::string out = "[\n";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    out += pad + elements[i] + (i + 1 < elements.size() ? ",\n" : "\n");
  }
  return out + std::string(indent - 1, ' ') + "]";
}

std::string curve(const sim::CurveSpec& c) {
  return object({{"at_m", number(c.at_m)},
                 {"radius_m", number(c.radius_m)},
                 {"angle_deg", number(c.angle_deg)},
                 {"direction", jsonString(c.direction == sim::Turn::Left ? "left" : "right")},
                 {"clothoid_m", number(c.clothoid_m)}});
}

std::string segment(const sim::SegmentSpec& s) {
  std::string out = "{" + jsonString("length_m") + ": " + number(s.length_m);
  out += ", " + jsonString("road_class") + ": " + jsonString(std::string(1, road::letter(s.road_class)));
  if (s.road_profile) out += ", " + jsonString("road_profile") + ": " + jsonString(s.road_profile->source);
  out += ", " + jsonString("speed_kmh") + ": " +
         (s.speed_start_mps == s.speed_end_mps ? speed(s.speed_start_mps)
                                               : "[" + speed(s.speed_start_mps) + ", " + speed(s.speed_end_mps) + "]");
  out += ", " + jsonString("slope_pct") + ": " + number(s.slope, kPercentPerFraction, kFractionPerPercent);
  if (!s.curves.empty()) {
    std::vector<std::string> curves;
    for (const sim::CurveSpec& c : s.curves) curves.push_back(curve(c));
    out += ",\n   " + jsonString("curves") + ": " + array(curves, 4);
  }
  return out + "}";
}

std::string obstacleType(sim::ObstacleType type) {
  switch (type) {
    case sim::ObstacleType::Pothole: return "pothole";
    case sim::ObstacleType::Kerb: return "kerb";
    case sim::ObstacleType::SpeedTable: return "speed_table";
    case sim::ObstacleType::RailCrossing: return "rail_crossing";
  }
  return "pothole";
}

std::string obstacle(const sim::ObstacleSpec& o) {
  std::string out = "{" + jsonString("at_m") + ": " + number(o.at_m) + ", " + jsonString("type") + ": " +
                    jsonString(obstacleType(o.type)) + ", " + jsonString("height_m") + ": " + number(o.height_m) + ", " +
                    jsonString("length_m") + ": " + number(o.length_m);
  if (o.speed_mps) out += ", " + jsonString("speed_kmh") + ": " + speed(*o.speed_mps);
  return out + "}";
}

// The keys of `after` that differ from `before`, as a load_change object.
std::string loadChange(const sim::Load& before, const sim::Load& after) {
  std::string out = "{";
  const auto add = [&](std::string_view key, double was, double is) {
    if (was == is) return;
    if (out.size() > 1) out += ", ";
    out += jsonString(key) + ": " + number(is);
  };
  add("rider_kg", before.rider_kg, after.rider_kg);
  add("passenger_kg", before.passenger_kg, after.passenger_kg);
  add("luggage_kg", before.luggage_kg, after.luggage_kg);
  return out + "}";
}

std::vector<std::string> stops(const sim::Scenario& s) {
  // The reader applies the load changes in order of at_m (stable), whatever the file's order.
  std::vector<std::size_t> order(s.stops.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.stops[a].at_m < s.stops[b].at_m; });
  std::vector<std::string> out(s.stops.size());
  sim::Load current = s.load;
  for (const std::size_t i : order) {
    const sim::StopSpec& stop = s.stops[i];
    std::string text = "{" + jsonString("at_m") + ": " + number(stop.at_m) + ", " + jsonString("duration_s") + ": " +
                       number(stop.duration_s);
    if (stop.load_after) {
      text += ", " + jsonString("load_change") + ": " + loadChange(current, *stop.load_after);
      current = *stop.load_after;
    }
    out[i] = text + "}";
  }
  return out;
}

std::string load(const sim::Load& l) {
  return object({{"rider_kg", number(l.rider_kg)},
                 {"passenger_kg", number(l.passenger_kg)},
                 {"luggage_kg", number(l.luggage_kg)}});
}

QString decode(const std::string& path) { return QFile::decodeName(QByteArray::fromStdString(path)); }
std::string encode(const QString& path) { return QFile::encodeName(path).toStdString(); }

// `name` relative to `folder` when it names an existing file, else unchanged.
std::string relativeTo(const QDir& folder, const std::string& name) {
  const QFileInfo file(decode(name));
  if (name.empty() || !file.isFile()) return name;
  return encode(folder.relativeFilePath(file.absoluteFilePath()));
}

}  // namespace

QByteArray scenarioToJson(const sim::Scenario& s) {
  std::vector<std::string> segments;
  for (const sim::SegmentSpec& segment_spec : s.segments) segments.push_back(segment(segment_spec));
  std::vector<std::string> obstacles;
  for (const sim::ObstacleSpec& o : s.obstacles) obstacles.push_back(obstacle(o));

  const std::pair<std::string_view, std::string> top[] = {
      {"name", jsonString(s.name)},
      {"vehicle", jsonString(s.vehicle)},
      {"seed", std::to_string(s.seed)},
      {"road_max_cycles_per_m", number(s.road_max_cpm)},
      {"sample_rate_hz", number(s.sample_rate_hz)},
      {"gps_rate_hz", number(s.gps_rate_hz)},
      {"start", object({{"lat", number(s.start.lat_deg)},
                        {"lon", number(s.start.lon_deg)},
                        {"alt_m", number(s.start.alt_m)},
                        {"heading_deg", number(s.start.heading_deg)}})},
      {"load", load(s.load)},
      {"segments", array(segments, 2)},
      {"obstacles", array(obstacles, 2)},
      {"stops", array(stops(s), 2)},
      {"rider", object({{"accel_mps2", number(s.rider.accel_mps2)},
                        {"brake_mps2", number(s.rider.brake_mps2)},
                        {"max_roll_deg", number(s.rider.max_roll_deg)}})},
  };
  std::string out = "{\n";
  for (std::size_t i = 0; i < std::size(top); ++i) {
    out += " " + jsonString(top[i].first) + ": " + top[i].second + (i + 1 < std::size(top) ? ",\n" : "\n");
  }
  out += "}\n";
  return QByteArray::fromStdString(out);
}

void saveScenario(const QString& path, const sim::Scenario& scenario) {
  const QDir folder = QFileInfo(path).absoluteDir();
  sim::Scenario relative = scenario;
  if (isVehicleFilePath(relative.vehicle)) relative.vehicle = relativeTo(folder, relative.vehicle);
  for (sim::SegmentSpec& s : relative.segments) {
    if (s.road_profile) s.road_profile->source = relativeTo(folder, s.road_profile->source);
  }
  writeFileAtomically(path, scenarioToJson(relative));
}

}  // namespace ridescope
