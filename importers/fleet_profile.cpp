#include "importers/fleet_profile.h"

#include "importers/import_error.h"
#include "importers/json_object.h"
#include "importers/profile_json.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace ridescope {
namespace {

// Reads the keys of one profile, naming the path of a key at fault.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const QString& key, const std::string& what) const {
    throw ImportError(source_, key.toStdString() + ": " + what);
  }

  QJsonObject object(const QJsonObject& parent, const QString& path, const QString& key) const {
    const QJsonValue v = parent.value(key);
    if (!v.isObject()) fail(join(path, key), "expected an object");
    return v.toObject();
  }
  QJsonArray array(const QJsonObject& parent, const QString& path, const QString& key) const {
    const QJsonValue v = parent.value(key);
    if (!v.isArray()) fail(join(path, key), "expected an array");
    return v.toArray();
  }
  double number(const QJsonValue& v, const QString& key) const {
    if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, "expected a number");
    return v.toDouble();
  }
  // The number at `index` of the array at `path`; the key is spelled out only to fail.
  double numberAt(const QJsonValue& v, const QString& path, qsizetype index) const {
    if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(path + QStringLiteral("[%1]").arg(index), "expected a number");
    return v.toDouble();
  }
  double number(const QJsonObject& parent, const QString& path, const QString& key) const {
    return number(parent.value(key), join(path, key));
  }
  std::string text(const QJsonObject& parent, const QString& path, const QString& key) const {
    const QJsonValue v = parent.value(key);
    if (!v.isString()) fail(join(path, key), "expected a string");
    return v.toString().toStdString();
  }
  std::vector<double> numbers(const QJsonObject& parent, const QString& path, const QString& key) const {
    const QJsonArray a = array(parent, path, key);
    std::vector<double> out;
    const QString at = join(path, key);
    for (qsizetype i = 0; i < a.size(); ++i) out.push_back(numberAt(a[i], at, i));
    return out;
  }

  static QString join(const QString& path, const QString& key) { return path.isEmpty() ? key : path + QLatin1Char('.') + key; }

 private:
  std::string source_;
};

}  // namespace

std::int64_t toFixed(double value, double units_per_si) { return std::llround(value * units_per_si); }

FleetProfile parseFleetProfile(std::string_view text, const std::string& source) {
  const QJsonObject root = parseJsonObject(text, source, "a usage profile");
  const Reader r(source);
  if (root.value(QStringLiteral("schema")).toString() != QLatin1String(kProfileSchema)) {
    r.fail(QStringLiteral("schema"), std::string("expected \"") + kProfileSchema + "\"");
  }
  FleetProfile p;
  const QJsonObject software = r.object(root, {}, QStringLiteral("software"));
  p.input_sha256 = r.text(software, QStringLiteral("software"), QStringLiteral("input_sha256"));
  if (p.input_sha256.size() != 64) r.fail(QStringLiteral("software.input_sha256"), "expected 64 hexadecimal digits");
  if (software.contains(QStringLiteral("version"))) {
    p.software_version = r.text(software, QStringLiteral("software"), QStringLiteral("version"));
  }
  const QJsonObject ride = r.object(root, {}, QStringLiteral("ride"));
  p.duration_us = toFixed(r.number(ride, QStringLiteral("ride"), QStringLiteral("duration_s")), kStoreMicrosecondsPerSecond);
  p.distance_mm = toFixed(r.number(ride, QStringLiteral("ride"), QStringLiteral("distance_m")), kStoreMillimetresPerMetre);

  if (root.contains(QStringLiteral("mass"))) {
    const QJsonObject mass = r.object(root, {}, QStringLiteral("mass"));
    const QJsonValue converged = mass.value(QStringLiteral("converged"));
    if (!converged.isBool()) r.fail(QStringLiteral("mass.converged"), "expected true or false");
    const double kg = r.number(mass, QStringLiteral("mass"), QStringLiteral("estimate_kg"));
    if (converged.toBool()) p.mass_kg = kg;
  }
  if (root.contains(QStringLiteral("hilliness"))) {
    const QJsonObject h = r.object(root, {}, QStringLiteral("hilliness"));
    p.hp_mm = toFixed(r.number(h, QStringLiteral("hilliness"), QStringLiteral("hp_m")), kStoreMillimetresPerMetre);
    p.hn_mm = toFixed(r.number(h, QStringLiteral("hilliness"), QStringLiteral("hn_m")), kStoreMillimetresPerMetre);
  }
  if (root.contains(QStringLiteral("curves"))) {
    const QJsonArray events = r.array(r.object(root, {}, QStringLiteral("curves")), QStringLiteral("curves"), QStringLiteral("events"));
    double curviness = 0.0;
    for (qsizetype i = 0; i < events.size(); ++i) {
      const QString path = QStringLiteral("curves.events[%1]").arg(i);
      if (!events[i].isObject()) r.fail(path, "expected an object");
      curviness += std::abs(r.number(events[i].toObject(), path, QStringLiteral("curviness_rad")));
    }
    p.curviness_urad = toFixed(curviness, kStoreMicroradiansPerRadian);
  }
  if (root.contains(QStringLiteral("impacts"))) {
    const QJsonArray events = r.array(r.object(root, {}, QStringLiteral("impacts")), QStringLiteral("impacts"), QStringLiteral("events"));
    p.mild_events = 0;
    p.severe_events = 0;
    for (qsizetype i = 0; i < events.size(); ++i) {
      const QString path = QStringLiteral("impacts.events[%1]").arg(i);
      const std::string cls = events[i].isObject() ? r.text(events[i].toObject(), path, QStringLiteral("class")) : "";
      if (cls == "mild") {
        ++*p.mild_events;
      } else if (cls == "severe") {
        ++*p.severe_events;
      } else {
        r.fail(path + QStringLiteral(".class"), "expected \"mild\" or \"severe\"");
      }
    }
  }
  if (root.contains(QStringLiteral("roughness"))) {
    const QJsonObject distance =
        r.object(r.object(root, {}, QStringLiteral("roughness")), QStringLiteral("roughness"), QStringLiteral("distance_m"));
    for (auto it = distance.begin(); it != distance.end(); ++it) {
      p.class_distance_mm[it.key().toStdString()] =
          toFixed(r.number(it.value(), QStringLiteral("roughness.distance_m.") + it.key()), kStoreMillimetresPerMetre);
    }
  }
  if (root.contains(QStringLiteral("time_at_level"))) {
    const QJsonObject levels = r.object(root, {}, QStringLiteral("time_at_level"));
    for (auto it = levels.begin(); it != levels.end(); ++it) {
      const QString path = QStringLiteral("time_at_level.") + it.key();
      if (!it.value().isObject()) r.fail(path, "expected an object");
      FleetProfile::Levels l;
      l.edges = r.numbers(it.value().toObject(), path, QStringLiteral("edges"));
      for (double s : r.numbers(it.value().toObject(), path, QStringLiteral("seconds"))) {
        l.seconds_us.push_back(toFixed(s, kStoreMicrosecondsPerSecond));
      }
      if (l.edges.size() != l.seconds_us.size() + 1) r.fail(path, "expected one edge more than bins");
      p.time_at_level[it.key().toStdString()] = std::move(l);
    }
  }
  if (root.contains(QStringLiteral("loads"))) {
    const QJsonObject rainflow =
        r.object(r.object(root, {}, QStringLiteral("loads")), QStringLiteral("loads"), QStringLiteral("rainflow"));
    for (auto it = rainflow.begin(); it != rainflow.end(); ++it) {
      const QString path = QStringLiteral("loads.rainflow.") + it.key();
      if (!it.value().isObject()) r.fail(path, "expected an object");
      const QJsonObject m = it.value().toObject();
      FleetProfile::Rainflow rf;
      const double bins = r.number(m, path, QStringLiteral("bins"));
      if (!(bins >= 1.0 && bins <= 10000.0) || bins != std::floor(bins)) r.fail(path + QStringLiteral(".bins"), "expected a whole number from 1 to 10000");
      rf.bins = static_cast<int>(bins);
      rf.lower_N = r.number(m, path, QStringLiteral("lower_N"));
      rf.upper_N = r.number(m, path, QStringLiteral("upper_N"));
      const QJsonArray rows = r.array(m, path, QStringLiteral("from_to"));
      if (rf.bins < 1 || rows.size() != rf.bins) r.fail(path + QStringLiteral(".from_to"), "expected bins rows");
      for (int i = 0; i < rf.bins; ++i) {
        const QString row_path = path + QStringLiteral(".from_to[%1]").arg(i);
        if (!rows[i].isArray() || rows[i].toArray().size() != rf.bins) r.fail(row_path, "expected bins numbers");
        const QJsonArray row = rows[i].toArray();
        for (int j = 0; j < rf.bins; ++j) {
          const double cycles = r.numberAt(row[j], row_path, j);
          if (cycles != 0.0) rf.cells.push_back({i, j, toFixed(cycles, kStoreHalfCyclesPerCycle)});
        }
      }
      p.rainflow[it.key().toStdString()] = std::move(rf);
    }
  }
  return p;
}

}  // namespace ridescope
