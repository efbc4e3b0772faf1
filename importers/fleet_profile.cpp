#include "importers/fleet_profile.h"

#include "importers/import_error.h"
#include "importers/json_object.h"
#include "importers/json_tree.h"
#include "importers/profile_json.h"

#include <cmath>
#include <optional>
#include <string>

namespace ridescope {
namespace {

using json::Value;

// Reads the keys of one profile, naming the path of a key at fault. Paths are spelled out
// only to fail: a fleet reads thousands of profiles, each with four 100 × 100 matrices.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const { throw ImportError(source_, key + ": " + what); }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + '.' + std::string(key);
  }
  static std::string at(const std::string& path, std::size_t index) { return path + '[' + std::to_string(index) + ']'; }

  Value object(const Value& e, const std::string& path) const {
    if (!e.isObject()) fail(path, "expected an object");
    return e;
  }
  Value object(const Value& parent, const std::string& path, std::string_view key) const {
    const auto e = parent.member(key);
    if (!e) fail(join(path, key), "expected an object");
    return object(*e, join(path, key));
  }
  Value array(const Value& e, const std::string& path) const {
    if (!e.isArray()) fail(path, "expected an array");
    return e;
  }
  Value array(const Value& parent, const std::string& path, std::string_view key) const {
    const auto e = parent.member(key);
    if (!e) fail(join(path, key), "expected an array");
    return array(*e, join(path, key));
  }
  // A finite number; `path` is called only to fail.
  template <typename Path>
  double number(const Value& e, const Path& path) const {
    if (!e.isNumber() || !std::isfinite(e.number())) fail(path(), "expected a number");
    return e.number();
  }
  double number(const Value& parent, const std::string& path, std::string_view key) const {
    const auto e = parent.member(key);
    if (!e) fail(join(path, key), "expected a number");
    return number(*e, [&] { return join(path, key); });
  }
  std::string text(const Value& e, const std::string& path) const {
    if (!e.isString()) fail(path, "expected a string");
    return std::string(e.text());
  }
  std::string text(const Value& parent, const std::string& path, std::string_view key) const {
    const auto e = parent.member(key);
    if (!e) fail(join(path, key), "expected a string");
    return text(*e, join(path, key));
  }
  std::vector<double> numbers(const Value& parent, const std::string& path, std::string_view key) const {
    const std::string where = join(path, key);
    std::vector<double> out;
    std::size_t i = 0;
    array(parent, path, key).forEachElement([&](const Value& e) {
      out.push_back(number(e, [&] { return at(where, i); }));
      ++i;
    });
    return out;
  }

 private:
  std::string source_;
};

// The text parsed (json_tree.h: numbers to the nearest double, as Qt's reader gives them).
// Not JSON: the ImportError of parseJsonObject, which names the line; not an object: the same.
void parseDocument(std::string_view text, const std::string& source, json::Tree& tree) {
  if (!json::parseJsonTree(text, tree) || !tree.root().isObject()) {
    parseJsonObject(text, source, "a usage profile");  // throws, naming the line
    // JSON to Qt but not here (a number beyond a double's range, a lone surrogate).
    throw ImportError(source, "not JSON: a number beyond a double's range, or a lone surrogate");
  }
}

}  // namespace

std::int64_t toFixed(double value, double units_per_si) { return std::llround(value * units_per_si); }

FleetProfile parseFleetProfile(std::string_view text, const std::string& source) {
  // One tree a thread, its nodes reused: reading thousands of profiles allocates once.
  thread_local json::Tree tree;
  parseDocument(text, source, tree);
  const Reader r(source);
  const Value root = tree.root();
  {
    const auto schema = root.member("schema");
    if (!schema || !schema->isString() || schema->text() != kProfileSchema) {
      r.fail("schema", std::string("expected \"") + kProfileSchema + "\"");
    }
  }
  FleetProfile p;
  const Value software = r.object(root, {}, "software");
  p.input_sha256 = r.text(software, "software", "input_sha256");
  if (p.input_sha256.size() != 64) r.fail("software.input_sha256", "expected 64 hexadecimal digits");
  if (software.member("version")) p.software_version = r.text(software, "software", "version");
  const Value ride = r.object(root, {}, "ride");
  p.duration_us = toFixed(r.number(ride, "ride", "duration_s"), kStoreMicrosecondsPerSecond);
  p.distance_mm = toFixed(r.number(ride, "ride", "distance_m"), kStoreMillimetresPerMetre);

  if (root.member("mass")) {
    const Value mass = r.object(root, {}, "mass");
    const auto converged = mass.member("converged");
    if (!converged || !converged->isBool()) r.fail("mass.converged", "expected true or false");
    const double kg = r.number(mass, "mass", "estimate_kg");
    if (converged->boolean()) p.mass_kg = kg;
  }
  if (root.member("hilliness")) {
    const Value h = r.object(root, {}, "hilliness");
    p.hp_mm = toFixed(r.number(h, "hilliness", "hp_m"), kStoreMillimetresPerMetre);
    p.hn_mm = toFixed(r.number(h, "hilliness", "hn_m"), kStoreMillimetresPerMetre);
  }
  if (root.member("curves")) {
    double curviness = 0.0;
    std::size_t i = 0;
    r.array(r.object(root, {}, "curves"), "curves", "events").forEachElement([&](const Value& e) {
      const std::string path = Reader::at("curves.events", i++);
      curviness += std::abs(r.number(r.object(e, path), path, "curviness_rad"));
    });
    p.curviness_urad = toFixed(curviness, kStoreMicroradiansPerRadian);
  }
  if (root.member("impacts")) {
    p.mild_events = 0;
    p.severe_events = 0;
    std::size_t i = 0;
    r.array(r.object(root, {}, "impacts"), "impacts", "events").forEachElement([&](const Value& e) {
      const std::string path = Reader::at("impacts.events", i++);
      const std::string cls = e.isObject() ? r.text(e, path, "class") : "";
      if (cls == "mild") {
        ++*p.mild_events;
      } else if (cls == "severe") {
        ++*p.severe_events;
      } else {
        r.fail(path + ".class", "expected \"mild\" or \"severe\"");
      }
    });
  }
  if (root.member("roughness")) {
    r.object(r.object(root, {}, "roughness"), "roughness", "distance_m").forEachMember([&](std::string_view name, const Value& v) {
      const std::string key(name);
      p.class_distance_mm[key] = toFixed(r.number(v, [&] { return Reader::join("roughness.distance_m", key); }), kStoreMillimetresPerMetre);
    });
  }
  if (root.member("time_at_level")) {
    r.object(root, {}, "time_at_level").forEachMember([&](std::string_view name, const Value& v) {
      const std::string key(name);
      const std::string path = Reader::join("time_at_level", key);
      const Value level = r.object(v, path);
      FleetProfile::Levels l;
      l.edges = r.numbers(level, path, "edges");
      for (double s : r.numbers(level, path, "seconds")) l.seconds_us.push_back(toFixed(s, kStoreMicrosecondsPerSecond));
      if (l.edges.size() != l.seconds_us.size() + 1) r.fail(path, "expected one edge more than bins");
      p.time_at_level[key] = std::move(l);
    });
  }
  if (root.member("loads")) {
    r.object(r.object(root, {}, "loads"), "loads", "rainflow").forEachMember([&](std::string_view name, const Value& v) {
      const std::string key(name);
      const std::string path = Reader::join("loads.rainflow", key);
      const Value m = r.object(v, path);
      FleetProfile::Rainflow rf;
      const double bins = r.number(m, path, "bins");
      if (!(bins >= 1.0 && bins <= 10000.0) || bins != std::floor(bins)) r.fail(path + ".bins", "expected a whole number from 1 to 10000");
      rf.bins = static_cast<int>(bins);
      rf.lower_N = r.number(m, path, "lower_N");
      rf.upper_N = r.number(m, path, "upper_N");
      const Value rows = r.array(m, path, "from_to");
      if (rows.size() != static_cast<std::uint32_t>(rf.bins)) r.fail(path + ".from_to", "expected bins rows");
      int i = 0;
      rows.forEachElement([&](const Value& row) {
        const std::string row_path = Reader::at(path + ".from_to", static_cast<std::size_t>(i));
        if (!row.isArray() || row.size() != static_cast<std::uint32_t>(rf.bins)) r.fail(row_path, "expected bins numbers");
        int j = 0;
        row.forEachElement([&](const Value& cell) {
          const double cycles = r.number(cell, [&] { return Reader::at(row_path, static_cast<std::size_t>(j)); });
          if (cycles != 0.0) rf.cells.push_back({i, j, toFixed(cycles, kStoreHalfCyclesPerCycle)});
          ++j;
        });
        ++i;
      });
      p.rainflow[key] = std::move(rf);
    });
  }
  return p;
}

}  // namespace ridescope
