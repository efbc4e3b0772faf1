#include "importers/json_object.h"
#include "importers/labels_file.h"

#include "importers/atomic_file.h"

#include <QDateTime>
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
#include <cmath>

namespace ridescope {
namespace {

const QString kFormatKey = QStringLiteral("format");
const QString kVersionKey = QStringLiteral("version");
const QString kRidesKey = QStringLiteral("rides");
const QString kPathKey = QStringLiteral("path");
const QString kShaKey = QStringLiteral("sha256");
const QString kEventsKey = QStringLiteral("events");
const QString kTimeKey = QStringLiteral("t_s");
const QString kLabelKey = QStringLiteral("label");
const QString kAuthorKey = QStringLiteral("author");
const QString kTimestampKey = QStringLiteral("timestamp");

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }
QString qpath(const std::string& s) { return QFile::decodeName(QByteArray::fromStdString(s)); }
std::string spath(const QString& s) { return QFile::encodeName(s).toStdString(); }

[[noreturn]] void refuse(const std::string& source, const std::string& key, const std::string& problem) {
  throw ImportError(source, "key '" + key + "': " + problem);
}

std::string labelList() {
  std::string out;
  for (std::size_t i = 0; i < impact::kImpactClassLabels.size(); ++i) {
    if (i > 0) out += i + 1 == impact::kImpactClassLabels.size() ? " or " : ", ";
    out += impact::kImpactClassLabels[i];
  }
  return out;
}

std::optional<impact::ImpactClass> classOf(std::string_view label) {
  for (std::size_t i = 0; i < impact::kImpactClassLabels.size(); ++i) {
    if (impact::kImpactClassLabels[i] == label) return static_cast<impact::ImpactClass>(i);
  }
  return std::nullopt;
}

std::string_view labelOf(impact::ImpactClass c) {
  const auto i = static_cast<std::size_t>(c);
  return i < impact::kImpactClassLabels.size() ? impact::kImpactClassLabels[i] : std::string_view("service");
}

bool isSha256(const QString& s) {
  if (s.size() != 64) return false;
  return std::all_of(s.begin(), s.end(), [](QChar c) { return (c >= u'0' && c <= u'9') || (c >= u'a' && c <= u'f'); });
}

QString stringAt(const QJsonObject& o, const QString& key, const std::string& source, const std::string& where) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) refuse(source, where + "." + key.toStdString(), "missing");
  if (!v.isString()) refuse(source, where + "." + key.toStdString(), "expected a string");
  return v.toString();
}

ImpactLabel readEvent(const QJsonValue& value, const std::string& source, const std::string& where) {
  if (!value.isObject()) refuse(source, where, "expected an object");
  const QJsonObject o = value.toObject();
  ImpactLabel event;
  const QJsonValue t = o.value(kTimeKey);
  if (t.isUndefined()) refuse(source, where + ".t_s", "missing");
  if (!t.isDouble() || !std::isfinite(t.toDouble())) refuse(source, where + ".t_s", "expected a number of seconds");
  event.t_s = t.toDouble();
  const QString label = stringAt(o, kLabelKey, source, where);
  const std::optional<impact::ImpactClass> c = classOf(label.toStdString());
  if (!c) refuse(source, where + ".label", "unknown label '" + label.toStdString() + "' (" + labelList() + ")");
  event.label = *c;
  event.author = stringAt(o, kAuthorKey, source, where).toStdString();
  const QString stamp = stringAt(o, kTimestampKey, source, where);
  const QDateTime when = QDateTime::fromString(stamp, Qt::ISODateWithMs);
  if (!when.isValid() || when.timeSpec() == Qt::LocalTime) {
    refuse(source, where + ".timestamp",
           "expected an ISO 8601 time in UTC such as 2024-05-01T10:00:00Z, not '" + stamp.toStdString() + "'");
  }
  event.timestamp = stamp.toStdString();
  return event;
}

LabelledRide readRide(const QJsonValue& value, const std::string& source, const std::string& where,
                      const std::string& base_dir) {
  if (!value.isObject()) refuse(source, where, "expected an object");
  const QJsonObject o = value.toObject();
  LabelledRide ride;
  const QString path = stringAt(o, kPathKey, source, where);
  if (path.isEmpty()) refuse(source, where + ".path", "empty");
  ride.path = absoluteRidePath(path.toStdString(), base_dir);
  const QString sha = stringAt(o, kShaKey, source, where);
  if (!isSha256(sha)) refuse(source, where + ".sha256", "expected 64 lower-case hex digits");
  ride.sha256 = sha.toStdString();
  const QJsonValue events = o.value(kEventsKey);
  if (events.isUndefined()) refuse(source, where + ".events", "missing");
  if (!events.isArray()) refuse(source, where + ".events", "expected an array");
  const QJsonArray list = events.toArray();
  for (qsizetype i = 0; i < list.size(); ++i) {
    ride.events.push_back(readEvent(list.at(i), source, where + ".events[" + std::to_string(i) + "]"));
  }
  std::stable_sort(ride.events.begin(), ride.events.end(),
                   [](const ImpactLabel& a, const ImpactLabel& b) { return a.t_s < b.t_s; });
  for (std::size_t i = 1; i < ride.events.size(); ++i) {
    if (ride.events[i].t_s == ride.events[i - 1].t_s) {
      refuse(source, where + ".events", "two events at t_s " + QString::number(ride.events[i].t_s).toStdString());
    }
  }
  return ride;
}

}  // namespace

const ImpactLabel* LabelledRide::near(double t_s, double tolerance_s) const {
  const ImpactLabel* best = nullptr;
  double best_d = tolerance_s;
  const auto first = std::lower_bound(events.begin(), events.end(), t_s - tolerance_s,
                                      [](const ImpactLabel& e, double t) { return e.t_s < t; });
  for (auto it = first; it != events.end() && it->t_s <= t_s + tolerance_s; ++it) {
    const double d = std::abs(it->t_s - t_s);
    if (d <= best_d) {
      if (best && d == best_d) continue;  // the earlier of two as near
      best = &*it;
      best_d = d;
    }
  }
  return best;
}

RideLookup LabelSet::lookup(std::string_view path, std::string_view sha256) const {
  const int same = indexOf(sha256);
  if (same >= 0) return {RideMatch::Same, static_cast<std::size_t>(same)};
  // The version labelled last of a file labelled in several versions.
  for (std::size_t i = rides.size(); i-- > 0;) {
    if (rides[i].path == path) return {RideMatch::Changed, i};
  }
  return {};
}

int LabelSet::indexOf(std::string_view sha256) const {
  if (sha256.empty()) return -1;
  for (std::size_t i = 0; i < rides.size(); ++i) {
    if (rides[i].sha256 == sha256) return static_cast<int>(i);
  }
  return -1;
}

std::size_t LabelSet::eventCount() const {
  std::size_t n = 0;
  for (const LabelledRide& r : rides) n += r.events.size();
  return n;
}

std::optional<ImpactLabel> LabelSet::put(std::string_view path, std::string_view sha256, const ImpactLabel& event) {
  int index = indexOf(sha256);
  if (index < 0) {
    rides.push_back(LabelledRide{std::string(path), std::string(sha256), {}});
    index = static_cast<int>(rides.size()) - 1;
  }
  std::vector<ImpactLabel>& events = rides[static_cast<std::size_t>(index)].events;
  const auto at = std::lower_bound(events.begin(), events.end(), event.t_s,
                                   [](const ImpactLabel& e, double t) { return e.t_s < t; });
  if (at != events.end() && at->t_s == event.t_s) {
    ImpactLabel replaced = *at;
    *at = event;
    return replaced;
  }
  events.insert(at, event);
  return std::nullopt;
}

std::optional<ImpactLabel> LabelSet::remove(std::string_view sha256, double t_s, bool drop_empty_ride) {
  const int index = indexOf(sha256);
  if (index < 0) return std::nullopt;
  std::vector<ImpactLabel>& events = rides[static_cast<std::size_t>(index)].events;
  const auto at = std::lower_bound(events.begin(), events.end(), t_s,
                                   [](const ImpactLabel& e, double t) { return e.t_s < t; });
  if (at == events.end() || at->t_s != t_s) return std::nullopt;
  ImpactLabel removed = *at;
  events.erase(at);
  if (drop_empty_ride && events.empty()) rides.erase(rides.begin() + index);
  return removed;
}

LabelSet parseLabelsJson(std::string_view json_text, const std::string& source_name, const std::string& base_dir) {
  const QJsonObject root = parseJsonObject(json_text, source_name, "a labels file");

  const QJsonValue format = root.value(kFormatKey);
  if (format.isUndefined()) refuse(source_name, "format", "missing (a labels file says \"ridescope-labels\")");
  if (!format.isString()) refuse(source_name, "format", "expected the string \"ridescope-labels\"");
  if (format.toString() != qs(kLabelsFormat)) {
    refuse(source_name, "format", "expected \"ridescope-labels\", not \"" + format.toString().toStdString() + "\"");
  }
  const QJsonValue version = root.value(kVersionKey);
  if (version.isUndefined()) refuse(source_name, "version", "missing");
  if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toDouble() < 1) {
    refuse(source_name, "version", "expected a whole number ≥ 1");
  }
  if (version.toDouble() > kLabelsVersion) {
    refuse(source_name, "version",
           QString::number(version.toDouble()).toStdString() + " is newer than this version of ridescope reads (" +
               std::to_string(kLabelsVersion) + ")");
  }

  const QJsonValue rides = root.value(kRidesKey);
  if (rides.isUndefined()) refuse(source_name, "rides", "missing");
  if (!rides.isArray()) refuse(source_name, "rides", "expected an array");
  LabelSet set;
  const QJsonArray list = rides.toArray();
  for (qsizetype i = 0; i < list.size(); ++i) {
    const std::string where = "rides[" + std::to_string(i) + "]";
    LabelledRide ride = readRide(list.at(i), source_name, where, base_dir);
    for (std::size_t j = 0; j < set.rides.size(); ++j) {
      if (set.rides[j].sha256 == ride.sha256) {
        refuse(source_name, where + ".sha256", "the same file as rides[" + std::to_string(j) + "]");
      }
    }
    set.rides.push_back(std::move(ride));
  }
  return set;
}

QByteArray labelsJson(const LabelSet& set, const std::string& base_dir) {
  QJsonArray rides;
  for (const LabelledRide& ride : set.rides) {
    QJsonArray events;
    for (const ImpactLabel& e : ride.events) {
      events.append(QJsonObject{{kTimeKey, e.t_s},
                                {kLabelKey, qs(labelOf(e.label))},
                                {kAuthorKey, QString::fromStdString(e.author)},
                                {kTimestampKey, QString::fromStdString(e.timestamp)}});
    }
    rides.append(QJsonObject{{kPathKey, qpath(storedRidePath(ride.path, base_dir))},
                             {kShaKey, QString::fromStdString(ride.sha256)},
                             {kEventsKey, events}});
  }
  const QJsonObject root{{kFormatKey, qs(kLabelsFormat)}, {kVersionKey, kLabelsVersion}, {kRidesKey, rides}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

LabelSet loadLabelsFile(const std::string& path) {
  const QString name = qpath(path);
  if (QFileInfo(name).isDir()) throw ImportError(path, "cannot open: it is a folder");
  QFile file(name);
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, "cannot open: " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError) throw ImportError(path, "cannot read: " + file.errorString().toStdString());
  return parseLabelsJson(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path,
                         spath(QFileInfo(name).absolutePath()));
}

void saveLabelsFile(const std::string& path, const LabelSet& set) {
  const QString name = qpath(path);
  writeFileAtomically(name, labelsJson(set, spath(QFileInfo(name).absolutePath())));
}

std::string storedRidePath(const std::string& ride_path, const std::string& base_dir) {
  const QString ride = qpath(absoluteRidePath(ride_path, base_dir));
  const QString base = QDir::cleanPath(QDir(qpath(base_dir)).absolutePath());
  const QString relative = QDir(base).relativeFilePath(ride);
  // Climbing out of every folder of `base` means the two share only the root: absolute.
  const auto ups = static_cast<qsizetype>(relative.count(QStringLiteral("../")));
  const auto depth = base.count(u'/') - (base.endsWith(u'/') ? 1 : 0);
  if (QDir::isAbsolutePath(relative) || (base != QStringLiteral("/") && ups >= depth)) return spath(ride);
  return spath(relative);
}

std::string absoluteRidePath(const std::string& path, const std::string& base_dir) {
  const QString p = qpath(path);
  if (QDir::isAbsolutePath(p)) return spath(QDir::cleanPath(p));
  return spath(QDir::cleanPath(QDir(qpath(base_dir)).absoluteFilePath(p)));
}

std::string currentLabelTimestamp() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
}

}  // namespace ridescope
