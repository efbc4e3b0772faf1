#include "importers/fleet_store.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStringList>
#include <QUrl>
#include <QVariant>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <tuple>

namespace ridescope {
namespace {

// The version of the schema below, kept in fleet_meta as "schema_version". A store without
// it is of version 1 (one row per profile and rainflow cell), which this store cannot read.
constexpr int kSchemaVersion = 2;

// One schema for SQLite and PostgreSQL: types both know, fixed-point BIGINT aggregates. The
// tables of the histograms and matrices are clustered on their key in SQLite (WITHOUT ROWID),
// so that a group's rows, written in key order, are appended.
struct Table {
  const char* sql;
  bool clustered;  // SQLite: WITHOUT ROWID
};
const Table kSchema[] = {
    {"CREATE TABLE IF NOT EXISTS fleet_meta (key VARCHAR(200) PRIMARY KEY, value TEXT NOT NULL)", false},
    // vehicle_key: the vehicle's number, by which the groups name it.
    {"CREATE TABLE IF NOT EXISTS vehicles (vehicle_id VARCHAR(200) PRIMARY KEY, vehicle_key BIGINT NOT NULL UNIQUE)", false},
    {"CREATE TABLE IF NOT EXISTS vehicle_fields (vehicle_id VARCHAR(200) NOT NULL, field VARCHAR(200) NOT NULL, "
     "value TEXT NOT NULL, PRIMARY KEY (vehicle_id, field))", false},
    {"CREATE TABLE IF NOT EXISTS profiles (input_sha256 VARCHAR(64) PRIMARY KEY, profile_id BIGINT NOT NULL UNIQUE, "
     "group_id BIGINT NOT NULL, vehicle_id VARCHAR(200) NOT NULL, "
     "software_version TEXT NOT NULL, duration_us BIGINT NOT NULL, distance_mm BIGINT NOT NULL, "
     "mass_kg DOUBLE PRECISION, hp_mm BIGINT, hn_mm BIGINT, curviness_urad BIGINT, "
     "mild_events BIGINT, severe_events BIGINT)", false},
    // A group: profiles of one vehicle ingested together, whose histograms and matrices
    // are kept summed (the GROUP BY queries sum the groups); split back into its profiles
    // when a run takes some of them only.
    {"CREATE TABLE IF NOT EXISTS profile_groups (group_id BIGINT PRIMARY KEY, vehicle_key BIGINT NOT NULL)", false},
    // Keyed by vehicle first: the GROUP BY vehicle queries read them in key order.
    {"CREATE TABLE IF NOT EXISTS group_classes (vehicle_key BIGINT NOT NULL, road_class VARCHAR(16) NOT NULL, "
     "group_id BIGINT NOT NULL, distance_mm BIGINT NOT NULL, PRIMARY KEY (vehicle_key, road_class, group_id))", true},
    {"CREATE TABLE IF NOT EXISTS group_levels (vehicle_key BIGINT NOT NULL, variable VARCHAR(64) NOT NULL, "
     "bin INTEGER NOT NULL, group_id BIGINT NOT NULL, seconds_us BIGINT NOT NULL, "
     "PRIMARY KEY (vehicle_key, variable, bin, group_id))", true},
    // cell: from_bin × bins + to_bin.
    {"CREATE TABLE IF NOT EXISTS group_rainflow (vehicle_key BIGINT NOT NULL, component VARCHAR(64) NOT NULL, "
     "cell INTEGER NOT NULL, group_id BIGINT NOT NULL, half_cycles BIGINT NOT NULL, "
     "PRIMARY KEY (vehicle_key, component, cell, group_id))", true},
    // Each profile's own histograms and matrices as text (encodeAggregates), read only to
    // split a group.
    {"CREATE TABLE IF NOT EXISTS profile_aggregates (profile_id BIGINT PRIMARY KEY, aggregates TEXT NOT NULL)", false},
};

QVariant nullable(const std::optional<std::int64_t>& v) {
  return v ? QVariant(static_cast<qlonglong>(*v)) : QVariant(QMetaType(QMetaType::LongLong));
}

std::optional<std::int64_t> optionalInt(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toLongLong();
}

QString edgesText(const std::vector<double>& edges) {
  QJsonArray a;
  for (double e : edges) a.append(e);
  return QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Compact));
}

std::vector<double> edgesOf(const QString& text) {
  std::vector<double> out;
  for (const QJsonValue& v : QJsonDocument::fromJson(text.toUtf8()).array()) out.push_back(v.toDouble());
  return out;
}

// A class, variable or component name goes into SQL text: letters, digits and '_' only.
bool plainName(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// The histograms and matrices of one group, summed (whole numbers: exact in any order).
struct GroupSums {
  std::int64_t group_id = 0;
  QString vehicle;
  std::int64_t vehicle_key = 0;
  int profiles = 0;
  std::map<std::string, std::int64_t> classes;
  std::map<std::string, std::vector<std::int64_t>> levels;    // per bin
  std::map<std::string, std::vector<std::int64_t>> rainflow;  // bins × bins, row-major

  // Empty again, keeping the buffers for the next group.
  void clear() {
    profiles = 0;
    classes.clear();
    for (auto& [name, bins] : levels) std::fill(bins.begin(), bins.end(), 0);
    for (auto& [name, m] : rainflow) std::fill(m.begin(), m.end(), 0);
  }

  void add(const FleetProfile& p, const FleetLayout& layout) {
    ++profiles;
    for (const auto& [name, mm] : p.class_distance_mm) classes[name] += mm;
    for (const auto& [name, l] : p.time_at_level) {
      auto& bins = levels[name];
      if (bins.size() < l.seconds_us.size()) bins.resize(l.seconds_us.size(), 0);
      for (std::size_t b = 0; b < l.seconds_us.size(); ++b) bins[b] += l.seconds_us[b];
    }
    for (const auto& [name, rf] : p.rainflow) {
      const auto n = static_cast<std::size_t>(layout.rainflow.at(name).bins);
      auto& m = rainflow[name];
      m.resize(n * n, 0);
      for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
        if (c.from >= 0 && c.to >= 0 && static_cast<std::size_t>(c.from) < n && static_cast<std::size_t>(c.to) < n) {
          m[static_cast<std::size_t>(c.from) * n + static_cast<std::size_t>(c.to)] += c.half_cycles;
        }
      }
    }
  }
};

void appendNumber(std::string& out, std::int64_t v) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  out.append(buffer, end);
}

// A profile's histograms and matrices as text, one line each: "c CLASS MM", "l VARIABLE
// BIN:US …" and "r COMPONENT FROM:TO:HALF_CYCLES …" (non-zero bins and cells; names are
// plain, so a space ends them).
std::string encodeAggregates(const FleetProfile& p) {
  std::string out;
  for (const auto& [name, mm] : p.class_distance_mm) {
    out += "c " + name + ' ';
    appendNumber(out, mm);
    out += '\n';
  }
  for (const auto& [name, l] : p.time_at_level) {
    out += "l " + name;
    for (std::size_t b = 0; b < l.seconds_us.size(); ++b) {
      if (l.seconds_us[b] == 0) continue;
      out += ' ';
      appendNumber(out, static_cast<std::int64_t>(b));
      out += ':';
      appendNumber(out, l.seconds_us[b]);
    }
    out += '\n';
  }
  for (const auto& [name, rf] : p.rainflow) {
    out += "r " + name;
    for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
      out += ' ';
      appendNumber(out, c.from);
      out += ':';
      appendNumber(out, c.to);
      out += ':';
      appendNumber(out, c.half_cycles);
    }
    out += '\n';
  }
  return out;
}

// encodeAggregates read back into a profile's classes, levels and cells (the level's bins
// as many as the store's edges give). false: not such text.
bool decodeAggregates(const std::string& text, const FleetLayout& layout, FleetProfile& p) {
  std::size_t pos = 0;
  auto number = [&](std::int64_t& v) {
    const auto r = std::from_chars(text.data() + pos, text.data() + text.size(), v);
    if (r.ec != std::errc()) return false;
    pos = static_cast<std::size_t>(r.ptr - text.data());
    return true;
  };
  auto expect = [&](char c) {
    if (pos >= text.size() || text[pos] != c) return false;
    ++pos;
    return true;
  };
  while (pos < text.size()) {
    const char kind = text[pos++];
    if (!expect(' ')) return false;
    const std::size_t end = text.find_first_of(" \n", pos);
    if (end == std::string::npos) return false;
    const std::string name = text.substr(pos, end - pos);
    pos = end;
    if (kind == 'c') {
      std::int64_t mm = 0;
      if (!expect(' ') || !number(mm)) return false;
      p.class_distance_mm[name] = mm;
    } else if (kind == 'l') {
      const auto edges = layout.level_edges.find(name);
      if (edges == layout.level_edges.end() || edges->second.empty()) return false;
      FleetProfile::Levels& l = p.time_at_level[name];
      l.edges = edges->second;
      l.seconds_us.assign(edges->second.size() - 1, 0);
      while (pos < text.size() && text[pos] == ' ') {
        ++pos;
        std::int64_t bin = 0, us = 0;
        if (!number(bin) || !expect(':') || !number(us) || bin < 0 || static_cast<std::size_t>(bin) >= l.seconds_us.size()) return false;
        l.seconds_us[static_cast<std::size_t>(bin)] = us;
      }
    } else if (kind == 'r') {
      const auto bins = layout.rainflow.find(name);
      if (bins == layout.rainflow.end()) return false;
      FleetProfile::Rainflow& rf = p.rainflow[name];
      rf.bins = bins->second.bins;
      rf.lower_N = bins->second.lower_N;
      rf.upper_N = bins->second.upper_N;
      while (pos < text.size() && text[pos] == ' ') {
        ++pos;
        std::int64_t from = 0, to = 0, n = 0;
        if (!number(from) || !expect(':') || !number(to) || !expect(':') || !number(n)) return false;
        rf.cells.push_back({static_cast<int>(from), static_cast<int>(to), n});
      }
    } else {
      return false;
    }
    if (!expect('\n')) return false;
  }
  return true;
}

}  // namespace

struct FleetStore::Impl {
  QString url;
  QString connection;
  bool sqlite = false;
  bool read_only = false;
  FleetLayout layout;
  std::int64_t next_profile_id = 1;  // one more than the store's largest
  std::int64_t next_group_id = 1;
  std::int64_t next_vehicle_key = 1;
  std::map<QString, std::int64_t> vehicle_keys;  // those looked up or added
  bool in_transaction = false;
  // The group the last ingests of one vehicle add to, written when another vehicle's
  // profile comes, and at the commit.
  GroupSums pending;
  bool pending_open = false;
  // The statements every ingest runs, prepared once; those of Rows by their row count, row
  // and head.
  std::map<QString, QSqlQuery> prepared;
  std::map<std::tuple<int, QString, QString>, std::unique_ptr<QSqlQuery>> rows_statements;

  QSqlDatabase db() const { return QSqlDatabase::database(connection, false); }

  // What a read-only store cannot do.
  void refuseWrite(const QString& what) const {
    if (read_only) {
      throw FleetStoreError(QStringLiteral("%1: opened read-only, and %2 would write to it").arg(url, what).toStdString());
    }
  }

  [[noreturn]] void fail(const QString& what, const QSqlError& error) const {
    throw FleetStoreError(QStringLiteral("%1: %2: %3").arg(url, what, error.text()).toStdString());
  }

  QSqlQuery run(const QString& sql) const {
    QSqlQuery q(db());
    q.setForwardOnly(true);
    if (!q.exec(sql)) fail(sql.left(60), q.lastError());
    return q;
  }

  QSqlQuery prepare(const QString& sql) const {
    QSqlQuery q(db());
    q.setForwardOnly(true);
    if (!q.prepare(sql)) fail(sql.left(60), q.lastError());
    return q;
  }

  QSqlQuery& preparedOnce(const QString& sql) {
    auto it = prepared.find(sql);
    if (it == prepared.end()) it = prepared.emplace(sql, prepare(sql)).first;
    return it->second;
  }

  void exec(QSqlQuery& q, const QString& what) const {
    if (!q.exec()) fail(what, q.lastError());
  }

  void beginTransaction() {
    if (!db().transaction()) fail(QStringLiteral("cannot begin a transaction"), db().lastError());
    in_transaction = true;
  }
  void commitTransaction() {
    flush();
    if (!db().commit()) fail(QStringLiteral("cannot commit"), db().lastError());
    in_transaction = false;
  }
  void rollbackTransaction() {
    pending.clear();
    pending_open = false;
    prepared.clear();
    rows_statements.clear();
    vehicle_keys.clear();
    db().rollback();
    in_transaction = false;
    load();  // the layout and numbers as the store has them
  }

  // The next numbers and the layout the first profile fixed, as the store has them.
  void load() {
    next_profile_id = next_group_id = next_vehicle_key = 1;
    layout = {};
    QSqlQuery largest = run(QStringLiteral("SELECT MAX(profile_id) FROM profiles"));
    if (largest.next() && !largest.value(0).isNull()) next_profile_id = largest.value(0).toLongLong() + 1;
    largest = run(QStringLiteral("SELECT MAX(group_id) FROM profile_groups"));
    if (largest.next() && !largest.value(0).isNull()) next_group_id = largest.value(0).toLongLong() + 1;
    largest = run(QStringLiteral("SELECT MAX(vehicle_key) FROM vehicles"));
    if (largest.next() && !largest.value(0).isNull()) next_vehicle_key = largest.value(0).toLongLong() + 1;
    QSqlQuery meta = run(QStringLiteral("SELECT key, value FROM fleet_meta"));
    while (meta.next()) {
      const QString key = meta.value(0).toString();
      const QString value = meta.value(1).toString();
      if (key.startsWith(QLatin1String("levels."))) {
        layout.level_edges[key.mid(7).toStdString()] = edgesOf(value);
      } else if (key.startsWith(QLatin1String("rainflow."))) {
        const QJsonObject o = QJsonDocument::fromJson(value.toUtf8()).object();
        layout.rainflow[key.mid(9).toStdString()] = {o.value(QStringLiteral("bins")).toInt(),
                                                     o.value(QStringLiteral("lower_N")).toDouble(),
                                                     o.value(QStringLiteral("upper_N")).toDouble()};
      }
    }
  }

  // Rows of one table as multi-row INSERTs of whole numbers and plain names written out
  // (fewer than Qt's binding costs a value), kRows rows a statement: `head` up to the first
  // row, `tail` after the last.
  class Rows {
   public:
    Rows(Impl& store, std::string head, const char* tail) : store_(store), head_(std::move(head)), tail_(tail) {}
    // The statement, to append one row "(…)" to.
    std::string& next() {
      if (rows_ == kRows) finish();
      if (rows_ == 0) {
        sql_ = head_;
      } else {
        sql_ += ',';
      }
      ++rows_;
      return sql_;
    }
    void finish() {
      if (rows_ == 0) return;
      sql_ += tail_;
      store_.run(QString::fromLatin1(sql_.data(), static_cast<qsizetype>(sql_.size())));
      rows_ = 0;
    }

   private:
    static constexpr int kRows = 1000;
    Impl& store_;
    std::string head_;
    const char* tail_;
    std::string sql_;
    int rows_ = 0;
  };

  void writeGroup(const GroupSums& g) {
    QSqlQuery& q = preparedOnce(QStringLiteral("INSERT INTO profile_groups (group_id, vehicle_key) VALUES (?, ?)"));
    q.bindValue(0, static_cast<qlonglong>(g.group_id));
    q.bindValue(1, static_cast<qlonglong>(g.vehicle_key));
    exec(q, QStringLiteral("adding a group of vehicle ") + g.vehicle);
    // The rows' vehicle, name and group stated once a statement: "SELECT VEHICLE, 'NAME',
    // column1, GROUP, column2 FROM (VALUES (BIN, VALUE), …) AS v".
    auto head = [&g](const char* table, const std::string& name) {
      std::string sql = "INSERT INTO ";
      sql += table;
      sql += " SELECT ";
      appendNumber(sql, g.vehicle_key);
      sql += ",'" + name + "',column1,";
      appendNumber(sql, g.group_id);
      sql += ",column2 FROM (VALUES ";
      return sql;
    };
    auto row = [](std::string& sql, std::int64_t a, std::int64_t b) {
      sql += '(';
      appendNumber(sql, a);
      sql += ',';
      appendNumber(sql, b);
      sql += ')';
    };
    for (const auto& [name, mm] : g.classes) {
      QSqlQuery& c = preparedOnce(QStringLiteral("INSERT INTO group_classes (vehicle_key, road_class, group_id, distance_mm) VALUES (?, ?, ?, ?)"));
      c.bindValue(0, static_cast<qlonglong>(g.vehicle_key));
      c.bindValue(1, QString::fromStdString(name));
      c.bindValue(2, static_cast<qlonglong>(g.group_id));
      c.bindValue(3, static_cast<qlonglong>(mm));
      exec(c, QStringLiteral("adding a group of vehicle ") + g.vehicle);
    }
    for (const auto& [name, bins] : g.levels) {
      Rows levels(*this, head("group_levels (vehicle_key, variable, bin, group_id, seconds_us)", name), ") AS v");
      for (std::size_t b = 0; b < bins.size(); ++b) {
        if (bins[b] != 0) row(levels.next(), static_cast<std::int64_t>(b), bins[b]);
      }
      levels.finish();
    }
    for (const auto& [name, m] : g.rainflow) {
      Rows cells(*this, head("group_rainflow (vehicle_key, component, cell, group_id, half_cycles)", name), ") AS v");
      for (std::size_t c = 0; c < m.size(); ++c) {
        if (m[c] != 0) row(cells.next(), static_cast<std::int64_t>(c), m[c]);
      }
      cells.finish();
    }
  }

  // The vehicle's number; a vehicle new to the store is added.
  std::int64_t vehicleKey(const QString& vehicle) {
    const auto known = vehicle_keys.find(vehicle);
    if (known != vehicle_keys.end()) return known->second;
    QSqlQuery& find = preparedOnce(QStringLiteral("SELECT vehicle_key FROM vehicles WHERE vehicle_id = ?"));
    find.bindValue(0, vehicle);
    exec(find, QStringLiteral("reading vehicle ") + vehicle);
    std::int64_t key = 0;
    if (find.next()) {
      key = find.value(0).toLongLong();
      find.finish();
    } else {
      find.finish();
      key = next_vehicle_key++;
      QSqlQuery& add = preparedOnce(QStringLiteral("INSERT INTO vehicles (vehicle_id, vehicle_key) VALUES (?, ?)"));
      add.bindValue(0, vehicle);
      add.bindValue(1, static_cast<qlonglong>(key));
      exec(add, QStringLiteral("adding vehicle ") + vehicle);
    }
    vehicle_keys.emplace(vehicle, key);
    return key;
  }

  void flush() {
    if (pending_open && pending.profiles > 0) writeGroup(pending);
    pending.clear();
    pending_open = false;
  }

  // Each group of which the run (run_inputs) has some profiles but not all becomes one group
  // a profile, from the profiles' own aggregates, so that the run's groups are whole.
  void splitPartialGroups() {
    std::vector<std::int64_t> partial;
    QSqlQuery q = run(QStringLiteral("SELECT p.group_id FROM profiles p LEFT JOIN run_inputs r ON r.input_sha256 = p.input_sha256 "
                                     "GROUP BY p.group_id HAVING COUNT(r.input_sha256) > 0 AND COUNT(r.input_sha256) < COUNT(*)"));
    while (q.next()) partial.push_back(q.value(0).toLongLong());
    q.finish();
    if (partial.empty()) return;
    refuseWrite(QStringLiteral("the profiles asked for share %1 group(s) with other profiles, which must be split first "
                               "(the store's groups)").arg(partial.size()));
    const bool own = !in_transaction;
    if (own) beginTransaction();
    try {
      for (const std::int64_t group : partial) split(group);
      if (own) commitTransaction();
    } catch (...) {
      if (own) rollbackTransaction();
      throw;
    }
  }

  void split(std::int64_t group) {
    struct Member {
      std::int64_t profile_id;
      std::string aggregates;
      std::int64_t vehicle_key;
    };
    std::vector<Member> members;
    QSqlQuery q = prepare(QStringLiteral("SELECT p.profile_id, a.aggregates, g.vehicle_key FROM profiles p "
                                         "JOIN profile_aggregates a ON a.profile_id = p.profile_id "
                                         "JOIN profile_groups g ON g.group_id = p.group_id WHERE p.group_id = ?"));
    q.bindValue(0, static_cast<qlonglong>(group));
    exec(q, QStringLiteral("reading group %1").arg(group));
    while (q.next()) members.push_back({q.value(0).toLongLong(), q.value(1).toString().toStdString(), q.value(2).toLongLong()});
    q.finish();
    for (const Member& m : members) {
      FleetProfile p;
      if (!decodeAggregates(m.aggregates, layout, p)) {
        throw FleetStoreError(QStringLiteral("%1: profile_aggregates of profile %2: not the store's histograms and matrices")
                                  .arg(url)
                                  .arg(m.profile_id)
                                  .toStdString());
      }
      GroupSums own;
      own.group_id = next_group_id++;
      own.vehicle_key = m.vehicle_key;
      own.add(p, layout);
      writeGroup(own);
      QSqlQuery& moved = preparedOnce(QStringLiteral("UPDATE profiles SET group_id = ? WHERE profile_id = ?"));
      moved.bindValue(0, static_cast<qlonglong>(own.group_id));
      moved.bindValue(1, static_cast<qlonglong>(m.profile_id));
      exec(moved, QStringLiteral("splitting group %1").arg(group));
    }
    if (members.empty()) return;
    for (const char* table : {"group_classes", "group_levels", "group_rainflow"}) {
      QSqlQuery& gone = preparedOnce(QStringLiteral("DELETE FROM %1 WHERE vehicle_key = ? AND group_id = ?").arg(QLatin1String(table)));
      gone.bindValue(0, static_cast<qlonglong>(members.front().vehicle_key));
      gone.bindValue(1, static_cast<qlonglong>(group));
      exec(gone, QStringLiteral("splitting group %1").arg(group));
    }
    QSqlQuery& gone = preparedOnce(QStringLiteral("DELETE FROM profile_groups WHERE group_id = ?"));
    gone.bindValue(0, static_cast<qlonglong>(group));
    exec(gone, QStringLiteral("splitting group %1").arg(group));
  }
};

QString fleetUrlWithoutPassword(const QString& url) {
  // The user information's ":PASSWORD", up to the last '@' (a password may hold one).
  static const QRegularExpression password(QStringLiteral("^(postgres(?:ql)?://[^:@/]*):.*@"));
  QString shown = url;
  return shown.replace(password, QStringLiteral("\\1@"));
}

FleetStore::FleetStore(const QString& url, FleetStoreMode mode) : url_(url), impl_(std::make_unique<Impl>()) {
  static std::atomic<int> counter{0};
  impl_->url = fleetUrlWithoutPassword(url);
  impl_->read_only = mode == FleetStoreMode::ReadOnly;
  impl_->connection = QStringLiteral("ridescope-fleet-%1").arg(++counter);
  QSqlDatabase db;
  if (url.startsWith(QLatin1String("sqlite:"))) {
    const QString path = url.mid(7);
    const QFileInfo file(path);
    // A file that cannot be written (mode 0444, a read-only medium) is read, never written.
    if (file.exists() && !file.isWritable()) impl_->read_only = true;
    if (impl_->read_only && !file.exists()) throw FleetStoreError(url.toStdString() + ": no such file");
    db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), impl_->connection);
    db.setDatabaseName(path);
    // Explicitly, for where the file's mode does not stop a write (as root).
    if (impl_->read_only) db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
    impl_->sqlite = true;
  } else if (url.startsWith(QLatin1String("postgresql://")) || url.startsWith(QLatin1String("postgres://"))) {
    const QUrl u(url);
    if (!u.isValid() || u.host().isEmpty() || u.path().size() < 2) {
      throw FleetStoreError(impl_->url.toStdString() + ": expected postgresql://USER@HOST:PORT/DBNAME");
    }
    db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), impl_->connection);
    db.setHostName(u.host());
    db.setPort(u.port(5432));
    db.setUserName(u.userName());
    db.setPassword(u.password());
    db.setDatabaseName(u.path().mid(1));
  } else {
    throw FleetStoreError(impl_->url.toStdString() + ": expected sqlite:PATH or postgresql://USER@HOST:PORT/DBNAME");
  }
  if (!db.isValid()) {
    const QString driver = db.driverName();
    QSqlDatabase::removeDatabase(impl_->connection);
    throw FleetStoreError(impl_->url.toStdString() + ": the Qt SQL driver " + driver.toStdString() + " is not installed");
  }
  if (!db.open()) {
    const QSqlError error = db.lastError();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(impl_->connection);
    throw FleetStoreError(QStringLiteral("%1: cannot open: %2").arg(impl_->url, error.text()).toStdString());
  }
  try {
    if (impl_->sqlite) {
      // A larger page cache and sorting in memory for the run's one big transaction;
      // journal and synchronous stay SQLite's safe defaults: a crash loses the run in
      // progress, never the store.
      impl_->run(QStringLiteral("PRAGMA cache_size = -131072"));
      impl_->run(QStringLiteral("PRAGMA temp_store = MEMORY"));
    }
    // A store of another schema version is refused, naming it.
    const QStringList tables = db.tables();
    if (impl_->read_only && !tables.contains(QStringLiteral("fleet_meta"))) {
      throw FleetStoreError(impl_->url.toStdString() + ": not a fleet store (it has no fleet_meta table), and it is opened read-only");
    }
    if (tables.contains(QStringLiteral("fleet_meta")) || tables.contains(QStringLiteral("profiles"))) {
      int version = 1;  // before the version was kept
      if (tables.contains(QStringLiteral("fleet_meta"))) {
        QSqlQuery v = impl_->run(QStringLiteral("SELECT value FROM fleet_meta WHERE key = 'schema_version'"));
        if (v.next()) version = v.value(0).toString().toInt();
      }
      if (version != kSchemaVersion) {
        throw FleetStoreError(QStringLiteral("%1: a fleet store of schema version %2; this ridescope reads version %3 only "
                                             "(ingest the profiles into a new store)")
                                  .arg(impl_->url)
                                  .arg(version)
                                  .arg(kSchemaVersion)
                                  .toStdString());
      }
    }
    if (!impl_->read_only) {
      for (const Table& t : kSchema) {
        QString sql = QString::fromLatin1(t.sql);
        if (t.clustered && impl_->sqlite) sql += QStringLiteral(" WITHOUT ROWID");
        impl_->run(sql);
      }
      impl_->run(QStringLiteral("INSERT INTO fleet_meta (key, value) VALUES ('schema_version', '%1') ON CONFLICT (key) DO NOTHING")
                     .arg(kSchemaVersion));
    }
    impl_->run(QStringLiteral("CREATE TEMPORARY TABLE IF NOT EXISTS run_inputs (input_sha256 VARCHAR(64) PRIMARY KEY)"));
    impl_->run(QStringLiteral("CREATE TEMPORARY TABLE IF NOT EXISTS run_groups (group_id BIGINT PRIMARY KEY)"));
    impl_->load();
  } catch (...) {
    impl_->prepared.clear();
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(impl_->connection);
    throw;
  }
}

FleetStore::~FleetStore() {
  impl_->prepared.clear();
  impl_->rows_statements.clear();
  {
    QSqlDatabase db = impl_->db();
    if (db.isOpen()) db.close();
  }
  QSqlDatabase::removeDatabase(impl_->connection);
}

bool FleetStore::readOnly() const { return impl_->read_only; }

void FleetStore::begin() { impl_->beginTransaction(); }

void FleetStore::commit() { impl_->commitTransaction(); }

void FleetStore::rollback() { impl_->rollbackTransaction(); }

bool FleetStore::ingest(const FleetProfile& profile, const std::string& vehicle_id,
                        const std::map<std::string, std::string>& fields) {
  auto refuseName = [](const char* key, const std::string& name) {
    if (!plainName(name)) throw FleetProfileRefused(std::string(key) + " '" + name + "': a name of letters, digits and '_' is needed");
  };
  for (const auto& [name, mm] : profile.class_distance_mm) refuseName("roughness.distance_m", name);
  for (const auto& [name, l] : profile.time_at_level) refuseName("time_at_level", name);
  for (const auto& [name, rf] : profile.rainflow) refuseName("loads.rainflow", name);
  // The histograms and matrices must add up with the store's: the same edges and bins.
  FleetLayout fixed = impl_->layout;
  std::vector<std::pair<QString, QString>> new_meta;
  for (const auto& [name, levels] : profile.time_at_level) {
    const auto known = fixed.level_edges.find(name);
    if (levels.edges.size() != levels.seconds_us.size() + 1) {
      throw FleetProfileRefused("time_at_level." + name + ": " + std::to_string(levels.seconds_us.size()) + " bins for " +
                                std::to_string(levels.edges.size()) + " edges");
    }
    if (known == fixed.level_edges.end()) {
      fixed.level_edges[name] = levels.edges;
      new_meta.emplace_back(QStringLiteral("levels.") + QString::fromStdString(name), edgesText(levels.edges));
    } else if (known->second != levels.edges) {
      throw FleetProfileRefused("time_at_level." + name + ": the edges differ from the store's " +
                                edgesText(known->second).toStdString());
    }
  }
  for (const auto& [name, rf] : profile.rainflow) {
    const auto known = fixed.rainflow.find(name);
    if (known == fixed.rainflow.end()) {
      fixed.rainflow[name] = {rf.bins, rf.lower_N, rf.upper_N};
      const QJsonObject o{{QStringLiteral("bins"), rf.bins}, {QStringLiteral("lower_N"), rf.lower_N},
                          {QStringLiteral("upper_N"), rf.upper_N}};
      new_meta.emplace_back(QStringLiteral("rainflow.") + QString::fromStdString(name),
                            QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)));
    } else if (known->second.bins != rf.bins || known->second.lower_N != rf.lower_N ||
               known->second.upper_N != rf.upper_N) {
      throw FleetProfileRefused("loads.rainflow." + name + ": the bins differ from the store's (" +
                                std::to_string(known->second.bins) + " bins from " +
                                std::to_string(known->second.lower_N) + " to " +
                                std::to_string(known->second.upper_N) + " N)");
    }
    for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
      if (c.from < 0 || c.to < 0 || c.from >= rf.bins || c.to >= rf.bins) {
        throw FleetProfileRefused("loads.rainflow." + name + ": the cell " + std::to_string(c.from) + ", " + std::to_string(c.to) +
                                  " lies outside its " + std::to_string(rf.bins) + " bins");
      }
    }
  }
  // A vehicle has one value of each grouping field.
  const QString vehicle = QString::fromStdString(vehicle_id);
  QSqlQuery& field_query = impl_->preparedOnce(QStringLiteral("SELECT value FROM vehicle_fields WHERE vehicle_id = ? AND field = ?"));
  std::vector<std::pair<std::string, std::string>> new_fields;
  for (const auto& [field, value] : fields) {
    field_query.bindValue(0, vehicle);
    field_query.bindValue(1, QString::fromStdString(field));
    impl_->exec(field_query, QStringLiteral("reading vehicle_fields"));
    if (field_query.next()) {
      const std::string stored = field_query.value(0).toString().toStdString();
      field_query.finish();
      if (stored != value) {
        throw FleetProfileRefused("vehicle " + vehicle_id + ": " + field + " is '" + stored + "' in the store, not '" +
                                  value + "'");
      }
    } else {
      new_fields.emplace_back(field, value);
    }
    field_query.finish();
  }

  impl_->refuseWrite(QStringLiteral("adding profile ") + QString::fromStdString(profile.input_sha256));
  // One transaction of its own where the caller has none.
  const bool own = !impl_->in_transaction;
  if (own) impl_->beginTransaction();
  try {
    // The profile joins the group of the vehicle's profiles just before it.
    if (impl_->pending_open && impl_->pending.vehicle != vehicle) impl_->flush();
    if (!impl_->pending_open) {
      impl_->pending_open = true;
      impl_->pending.group_id = impl_->next_group_id++;
      impl_->pending.vehicle = vehicle;
    }
    const QString sha = QString::fromStdString(profile.input_sha256);
    QSqlQuery& insert = impl_->preparedOnce(
        QStringLiteral("INSERT INTO profiles (input_sha256, profile_id, group_id, vehicle_id, software_version, duration_us, "
                       "distance_mm, mass_kg, hp_mm, hn_mm, curviness_urad, mild_events, severe_events) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (input_sha256) DO NOTHING"));
    const std::int64_t profile_id = impl_->next_profile_id;
    int i = 0;
    insert.bindValue(i++, sha);
    insert.bindValue(i++, static_cast<qlonglong>(profile_id));
    insert.bindValue(i++, static_cast<qlonglong>(impl_->pending.group_id));
    insert.bindValue(i++, vehicle);
    insert.bindValue(i++, QString::fromStdString(profile.software_version));
    insert.bindValue(i++, static_cast<qlonglong>(profile.duration_us));
    insert.bindValue(i++, static_cast<qlonglong>(profile.distance_mm));
    insert.bindValue(i++, profile.mass_kg ? QVariant(*profile.mass_kg) : QVariant(QMetaType(QMetaType::Double)));
    insert.bindValue(i++, nullable(profile.hp_mm));
    insert.bindValue(i++, nullable(profile.hn_mm));
    insert.bindValue(i++, nullable(profile.curviness_urad));
    insert.bindValue(i++, nullable(profile.mild_events));
    insert.bindValue(i++, nullable(profile.severe_events));
    impl_->exec(insert, QStringLiteral("adding profile ") + sha);
    if (insert.numRowsAffected() == 0) {  // in the store already
      if (own) impl_->rollbackTransaction();
      return false;
    }
    impl_->pending.vehicle_key = impl_->vehicleKey(vehicle);
    for (const auto& [field, value] : new_fields) {
      QSqlQuery& f = impl_->preparedOnce(QStringLiteral("INSERT INTO vehicle_fields (vehicle_id, field, value) VALUES (?, ?, ?)"));
      f.bindValue(0, vehicle);
      f.bindValue(1, QString::fromStdString(field));
      f.bindValue(2, QString::fromStdString(value));
      impl_->exec(f, QStringLiteral("adding the fields of vehicle ") + vehicle);
    }
    for (const auto& [key, value] : new_meta) {
      QSqlQuery& m = impl_->preparedOnce(QStringLiteral("INSERT INTO fleet_meta (key, value) VALUES (?, ?)"));
      m.bindValue(0, key);
      m.bindValue(1, value);
      impl_->exec(m, QStringLiteral("adding the layout ") + key);
    }
    {
      QSqlQuery& a = impl_->preparedOnce(QStringLiteral("INSERT INTO profile_aggregates (profile_id, aggregates) VALUES (?, ?)"));
      a.bindValue(0, static_cast<qlonglong>(profile_id));
      a.bindValue(1, QString::fromStdString(encodeAggregates(profile)));
      impl_->exec(a, QStringLiteral("adding profile ") + sha);
    }
    impl_->layout = std::move(fixed);
    impl_->pending.add(profile, impl_->layout);
    ++impl_->next_profile_id;
    if (own) impl_->commitTransaction();
  } catch (...) {
    if (own) impl_->rollbackTransaction();
    throw;
  }
  return true;
}

std::vector<VehicleAggregate> FleetStore::vehicles(const std::optional<std::vector<std::string>>& only) const {
  impl_->flush();
  // The run's profiles in a temporary table the queries join, and their groups, each whole.
  QString join, groups;
  if (only) {
    impl_->run(QStringLiteral("DELETE FROM run_inputs"));
    QVariantList shas;
    std::vector<std::string> unique = *only;
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    for (const std::string& s : unique) shas << QString::fromStdString(s);
    if (!shas.isEmpty()) {
      QSqlQuery q = impl_->prepare(QStringLiteral("INSERT INTO run_inputs (input_sha256) VALUES (?)"));
      q.addBindValue(shas);
      if (!q.execBatch()) impl_->fail(QStringLiteral("selecting the run's profiles"), q.lastError());
    }
    impl_->splitPartialGroups();
    impl_->run(QStringLiteral("DELETE FROM run_groups"));
    impl_->run(QStringLiteral("INSERT INTO run_groups (group_id) SELECT DISTINCT p.group_id FROM profiles p "
                              "JOIN run_inputs r ON r.input_sha256 = p.input_sha256"));
    join = QStringLiteral(" JOIN run_inputs r ON r.input_sha256 = p.input_sha256");
    groups = QStringLiteral(" WHERE c.group_id IN (SELECT group_id FROM run_groups)");
  }
  std::map<std::string, VehicleAggregate> by_id;  // bytewise order, whatever the database's collation
  QSqlQuery q = impl_->run(
      QStringLiteral("SELECT p.vehicle_id, COUNT(*), CAST(SUM(p.duration_us) AS BIGINT), "
                     "CAST(SUM(p.distance_mm) AS BIGINT), CAST(SUM(p.hp_mm) AS BIGINT), CAST(SUM(p.hn_mm) AS BIGINT), "
                     "CAST(SUM(CASE WHEN p.hp_mm IS NULL THEN 0 ELSE p.distance_mm END) AS BIGINT), "
                     "CAST(SUM(p.curviness_urad) AS BIGINT), "
                     "CAST(SUM(CASE WHEN p.curviness_urad IS NULL THEN 0 ELSE p.distance_mm END) AS BIGINT), "
                     "CAST(SUM(p.mild_events) AS BIGINT), CAST(SUM(p.severe_events) AS BIGINT), "
                     "CAST(SUM(CASE WHEN p.mild_events IS NULL THEN 0 ELSE p.distance_mm END) AS BIGINT) "
                     "FROM profiles p%1 GROUP BY p.vehicle_id")
          .arg(join));
  while (q.next()) {
    VehicleAggregate a;
    a.vehicle_id = q.value(0).toString().toStdString();
    a.profiles = q.value(1).toLongLong();
    a.duration_us = q.value(2).toLongLong();
    a.distance_mm = q.value(3).toLongLong();
    a.hp_mm = optionalInt(q.value(4));
    a.hn_mm = optionalInt(q.value(5));
    a.hilliness_distance_mm = q.value(6).toLongLong();
    a.curviness_urad = optionalInt(q.value(7));
    a.curves_distance_mm = q.value(8).toLongLong();
    a.mild_events = optionalInt(q.value(9));
    a.severe_events = optionalInt(q.value(10));
    a.impacts_distance_mm = q.value(11).toLongLong();
    by_id[a.vehicle_id] = std::move(a);
  }
  auto vehicle = [&by_id](const QVariant& id) -> VehicleAggregate* {
    const auto it = by_id.find(id.toString().toStdString());
    return it == by_id.end() ? nullptr : &it->second;
  };
  q = impl_->run(QStringLiteral("SELECT p.vehicle_id, p.mass_kg FROM profiles p%1 WHERE p.mass_kg IS NOT NULL").arg(join));
  while (q.next()) {
    if (VehicleAggregate* a = vehicle(q.value(0))) a->converged_masses_kg.push_back(q.value(1).toDouble());
  }
  for (auto& [id, a] : by_id) std::sort(a.converged_masses_kg.begin(), a.converged_masses_kg.end());
  q = impl_->run(QStringLiteral("SELECT f.vehicle_id, f.field, f.value FROM vehicle_fields f"));
  while (q.next()) {
    if (VehicleAggregate* a = vehicle(q.value(0))) a->fields[q.value(1).toString().toStdString()] = q.value(2).toString().toStdString();
  }
  // The histograms and matrices: the groups' sums summed by vehicle, by its number.
  std::map<std::int64_t, VehicleAggregate*> by_key;
  q = impl_->run(QStringLiteral("SELECT vehicle_key, vehicle_id FROM vehicles"));
  while (q.next()) {
    if (VehicleAggregate* a = vehicle(q.value(1))) by_key[q.value(0).toLongLong()] = a;
  }
  auto keyed = [&by_key](std::int64_t key) -> VehicleAggregate* {
    const auto it = by_key.find(key);
    return it == by_key.end() ? nullptr : it->second;
  };
  const QString of_run = groups;
  q = impl_->run(QStringLiteral("SELECT c.vehicle_key, c.road_class, CAST(SUM(c.distance_mm) AS BIGINT) "
                                "FROM group_classes c%1 GROUP BY c.vehicle_key, c.road_class")
                     .arg(of_run));
  while (q.next()) {
    if (VehicleAggregate* a = keyed(q.value(0).toLongLong())) a->class_distance_mm[q.value(1).toString().toStdString()] = q.value(2).toLongLong();
  }
  q = impl_->run(QStringLiteral("SELECT c.vehicle_key, c.variable, c.bin, CAST(SUM(c.seconds_us) AS BIGINT) "
                                "FROM group_levels c%1 GROUP BY c.vehicle_key, c.variable, c.bin")
                     .arg(of_run));
  while (q.next()) {
    VehicleAggregate* a = keyed(q.value(0).toLongLong());
    const std::string name = q.value(1).toString().toStdString();
    const auto edges = impl_->layout.level_edges.find(name);
    if (!a || edges == impl_->layout.level_edges.end()) continue;
    auto& bins = a->seconds_us_at_level[name];
    bins.resize(edges->second.size() - 1, 0);
    const int bin = q.value(2).toInt();
    if (bin >= 0 && static_cast<std::size_t>(bin) < bins.size()) bins[static_cast<std::size_t>(bin)] = q.value(3).toLongLong();
  }
  q = impl_->run(QStringLiteral("SELECT c.vehicle_key, c.component, c.cell, CAST(SUM(c.half_cycles) AS BIGINT) "
                                "FROM group_rainflow c%1 GROUP BY c.vehicle_key, c.component, c.cell")
                     .arg(of_run));
  {
    std::int64_t last_key = -1;
    QString last_component;
    std::vector<std::int64_t>* m = nullptr;
    std::size_t n = 0;
    while (q.next()) {
      const std::int64_t key = q.value(0).toLongLong();
      const QString component = q.value(1).toString();
      if (key != last_key || component != last_component) {
        last_key = key;
        last_component = component;
        VehicleAggregate* a = keyed(key);
        const auto layout = impl_->layout.rainflow.find(component.toStdString());
        m = nullptr;
        if (!a || layout == impl_->layout.rainflow.end()) continue;
        n = static_cast<std::size_t>(layout->second.bins);
        m = &a->half_cycles[layout->first];
        m->resize(n * n, 0);
      }
      if (!m) continue;
      const auto cell = static_cast<std::size_t>(q.value(2).toLongLong());
      if (cell < n * n) (*m)[cell] = q.value(3).toLongLong();
    }
  }
  std::vector<VehicleAggregate> out;
  out.reserve(by_id.size());
  for (auto& [id, a] : by_id) out.push_back(std::move(a));
  return out;
}

FleetLayout FleetStore::layout() const { return impl_->layout; }

std::int64_t FleetStore::profileCount() const {
  QSqlQuery q = impl_->run(QStringLiteral("SELECT COUNT(*) FROM profiles"));
  return q.next() ? q.value(0).toLongLong() : 0;
}

}  // namespace ridescope
