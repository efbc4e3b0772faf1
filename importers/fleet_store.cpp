#include "importers/fleet_store.h"

#include "importers/fleet_store_groups.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QStringList>
#include <QUrl>
#include <QVariant>

#include <sqlite3.h>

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
    // The own histograms and matrices of each profile of a group of several, as text
    // (encodeAggregates), read only to split the group.
    {"CREATE TABLE IF NOT EXISTS profile_aggregates (profile_id BIGINT PRIMARY KEY, aggregates TEXT NOT NULL)", false},
};

QVariant nullable(const std::optional<std::int64_t>& v) {
  return v ? QVariant(static_cast<qlonglong>(*v)) : QVariant(QMetaType(QMetaType::LongLong));
}

std::optional<std::int64_t> optionalInt(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toLongLong();
}

}  // namespace

using fleet_store_detail::edgesOf;
using fleet_store_detail::GroupSums;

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
  // The statements every ingest runs, prepared once; those of insertRows by table and row
  // count.
  std::map<QString, QSqlQuery> prepared;
  std::map<std::pair<std::string, int>, QSqlQuery> rows_statements;
  // SQLite: the driver's own connection, through which the statements of many rows (the
  // groups' rows in, the rainflow cells out) run the same SQL without Qt's cost a value
  // (a bound value costs Qt a string and a hash lookup; a row read, a list of variants).
  sqlite3* raw = nullptr;
  struct RawStatement {
    sqlite3_stmt* statement = nullptr;
    explicit RawStatement(sqlite3_stmt* s) : statement(s) {}
    RawStatement(const RawStatement&) = delete;
    RawStatement& operator=(const RawStatement&) = delete;
    ~RawStatement() { sqlite3_finalize(statement); }
  };
  std::map<std::pair<std::string, int>, std::unique_ptr<RawStatement>> raw_rows_statements;

  // Every prepared statement finalised: before a rollback reloads, and before closing.
  void clearStatements() {
    prepared.clear();
    rows_statements.clear();
    raw_rows_statements.clear();
  }

  [[noreturn]] void failRaw(const QString& what) const {
    throw FleetStoreError(QStringLiteral("%1: %2: %3").arg(url, what, QString::fromUtf8(sqlite3_errmsg(raw))).toStdString());
  }

  sqlite3_stmt* prepareRaw(const QString& sql) const {
    sqlite3_stmt* statement = nullptr;
    const QByteArray text = sql.toUtf8();
    if (sqlite3_prepare_v2(raw, text.constData(), static_cast<int>(text.size()), &statement, nullptr) != SQLITE_OK) {
      sqlite3_finalize(statement);
      failRaw(sql.left(60));
    }
    return statement;
  }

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
    clearStatements();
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

  // The statement that inserts `rows` rows of (number, number) into `table` with the
  // group's vehicle, name and group bound first: "INSERT INTO TABLE SELECT ?, ?, column1, ?,
  // column2 FROM (VALUES (?, ?), …) AS v" (CAST: PostgreSQL types an unknown parameter as
  // text). Prepared once a table and row count; parsing the rows each time cost more than
  // binding them.
  static QString rowsSql(const char* table, int rows) {
    QString sql = QStringLiteral("INSERT INTO %1 SELECT CAST(? AS BIGINT), ?, column1, CAST(? AS BIGINT), column2 FROM (VALUES ")
                      .arg(QLatin1String(table));
    for (int r = 0; r < rows; ++r) {
      if (r > 0) sql += QLatin1Char(',');
      sql += QLatin1String("(CAST(? AS BIGINT),CAST(? AS BIGINT))");
    }
    sql += QLatin1String(") AS v");
    return sql;
  }
  QSqlQuery& rowsStatement(const char* table, int rows) {
    const auto key = std::make_pair(std::string(table), rows);
    auto it = rows_statements.find(key);
    if (it != rows_statements.end()) return it->second;
    return rows_statements.emplace(key, prepare(rowsSql(table, rows))).first->second;
  }
  sqlite3_stmt* rawRowsStatement(const char* table, int rows) {
    const auto key = std::make_pair(std::string(table), rows);
    auto it = raw_rows_statements.find(key);
    if (it != raw_rows_statements.end()) return it->second->statement;
    return raw_rows_statements.emplace(key, std::make_unique<RawStatement>(prepareRaw(rowsSql(table, rows)))).first->second->statement;
  }

  // The (bin, value) rows of one name of a group into `table`, in statements of the row
  // counts of kRowCounts (largest first), so that at most a few are prepared a table.
  void insertRows(const char* table, const GroupSums& g, const std::string& name,
                  const std::vector<std::pair<std::int64_t, std::int64_t>>& rows) {
    static constexpr int kRowCounts[] = {1000, 256, 64, 16, 4, 1};
    const QVariant vehicle(static_cast<qlonglong>(g.vehicle_key));
    const QVariant named(QString::fromStdString(name));
    const QVariant group(static_cast<qlonglong>(g.group_id));
    std::size_t at = 0;
    for (const int count : kRowCounts) {
      while (raw && rows.size() - at >= static_cast<std::size_t>(count)) {
        sqlite3_stmt* q = rawRowsStatement(table, count);
        int p = 1;
        sqlite3_bind_int64(q, p++, g.vehicle_key);
        sqlite3_bind_text(q, p++, name.data(), static_cast<int>(name.size()), SQLITE_STATIC);
        sqlite3_bind_int64(q, p++, g.group_id);
        for (int r = 0; r < count; ++r, ++at) {
          sqlite3_bind_int64(q, p++, rows[at].first);
          sqlite3_bind_int64(q, p++, rows[at].second);
        }
        const int done = sqlite3_step(q);
        sqlite3_reset(q);
        if (done != SQLITE_DONE) failRaw(QStringLiteral("adding a group of vehicle ") + g.vehicle);
      }
      while (!raw && rows.size() - at >= static_cast<std::size_t>(count)) {
        QSqlQuery& q = rowsStatement(table, count);
        int p = 0;
        q.bindValue(p++, vehicle);
        q.bindValue(p++, named);
        q.bindValue(p++, group);
        for (int r = 0; r < count; ++r, ++at) {
          q.bindValue(p++, static_cast<qlonglong>(rows[at].first));
          q.bindValue(p++, static_cast<qlonglong>(rows[at].second));
        }
        exec(q, QStringLiteral("adding a group of vehicle ") + g.vehicle);
      }
    }
  }

  void writeGroup(GroupSums& g) {
    g.merge();
    QSqlQuery& q = preparedOnce(QStringLiteral("INSERT INTO profile_groups (group_id, vehicle_key) VALUES (?, ?)"));
    q.bindValue(0, static_cast<qlonglong>(g.group_id));
    q.bindValue(1, static_cast<qlonglong>(g.vehicle_key));
    exec(q, QStringLiteral("adding a group of vehicle ") + g.vehicle);
    // A group of one profile is whole in every run and never split: its own rows are the
    // profile's aggregates.
    if (g.aggregates.size() > 1) {
      for (const auto& [profile_id, text] : g.aggregates) {
        QSqlQuery& a = preparedOnce(QStringLiteral("INSERT INTO profile_aggregates (profile_id, aggregates) VALUES (?, ?)"));
        a.bindValue(0, static_cast<qlonglong>(profile_id));
        a.bindValue(1, QString::fromStdString(text));
        exec(a, QStringLiteral("adding a group of vehicle ") + g.vehicle);
      }
    }
    for (const auto& [name, mm] : g.classes) {
      QSqlQuery& c = preparedOnce(QStringLiteral("INSERT INTO group_classes (vehicle_key, road_class, group_id, distance_mm) VALUES (?, ?, ?, ?)"));
      c.bindValue(0, static_cast<qlonglong>(g.vehicle_key));
      c.bindValue(1, QString::fromStdString(name));
      c.bindValue(2, static_cast<qlonglong>(g.group_id));
      c.bindValue(3, static_cast<qlonglong>(mm));
      exec(c, QStringLiteral("adding a group of vehicle ") + g.vehicle);
    }
    std::vector<std::pair<std::int64_t, std::int64_t>> rows;
    for (const auto& [name, bins] : g.levels) {
      rows.clear();
      for (std::size_t b = 0; b < bins.size(); ++b) {
        if (bins[b] != 0) rows.emplace_back(static_cast<std::int64_t>(b), bins[b]);
      }
      insertRows("group_levels (vehicle_key, variable, bin, group_id, seconds_us)", g, name, rows);
    }
    for (const auto& [name, m] : g.rainflow) {  // merged: one row a cell
      rows.clear();
      for (const RainflowCellSum& c : m) rows.emplace_back(c.cell, c.half_cycles);
      insertRows("group_rainflow (vehicle_key, component, cell, group_id, half_cycles)", g, name, rows);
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
      if (!fleet_store_detail::decodeAggregates(m.aggregates, layout, p)) {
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
      const QVariant handle = db.driver()->handle();
      if (handle.isValid() && qstrcmp(handle.typeName(), "sqlite3*") == 0) impl_->raw = *static_cast<sqlite3* const*>(handle.constData());
      if (!impl_->raw) throw FleetStoreError(impl_->url.toStdString() + ": the SQLite driver gives no connection handle");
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
    impl_->run(QStringLiteral("CREATE TEMPORARY TABLE IF NOT EXISTS run_merged (vehicle_key BIGINT PRIMARY KEY)"));
    impl_->load();
  } catch (...) {
    impl_->clearStatements();
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(impl_->connection);
    throw;
  }
}

FleetStore::~FleetStore() {
  impl_->clearStatements();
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
  fleet_store_detail::LayoutCheck fixed = fleet_store_detail::checkAgainstLayout(profile, impl_->layout);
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
    for (const auto& [key, value] : fixed.new_meta) {
      QSqlQuery& m = impl_->preparedOnce(QStringLiteral("INSERT INTO fleet_meta (key, value) VALUES (?, ?)"));
      m.bindValue(0, key);
      m.bindValue(1, value);
      impl_->exec(m, QStringLiteral("adding the layout ") + key);
    }
    impl_->pending.aggregates.emplace_back(profile_id, fleet_store_detail::encodeAggregates(profile));
    impl_->layout = std::move(fixed.layout);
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
  {
    // The vehicles of several groups (in the run) have their cells summed by GROUP BY; the
    // cells of a vehicle of one group are its sums already and are read as they are (a
    // fleet of single-ride vehicles has millions, and summing single rows costs SQLite
    // four times reading them). The run's groups need naming only where the store holds
    // others too, and the vehicles of one group setting apart only where there are others.
    auto count = [this](const QString& sql) {
      QSqlQuery n = impl_->run(sql);
      return n.next() ? n.value(0).toLongLong() : 0;
    };
    const bool whole_store = !only || count(QStringLiteral("SELECT COUNT(*) FROM run_groups")) ==
                                          count(QStringLiteral("SELECT COUNT(*) FROM profile_groups"));
    const QString of_groups = whole_store ? QString() : QStringLiteral(" WHERE g.group_id IN (SELECT group_id FROM run_groups)");
    impl_->run(QStringLiteral("DELETE FROM run_merged"));
    impl_->run(QStringLiteral("INSERT INTO run_merged (vehicle_key) SELECT g.vehicle_key FROM profile_groups g%1 "
                              "GROUP BY g.vehicle_key HAVING COUNT(*) > 1")
                   .arg(of_groups));
    const bool any_merged = count(QStringLiteral("SELECT COUNT(*) FROM run_merged")) > 0;
    auto where = [&](const char* vehicles) {
      QStringList conditions;
      if (vehicles) conditions << QString::fromLatin1(vehicles);
      if (!whole_store) conditions << QStringLiteral("c.group_id IN (SELECT group_id FROM run_groups)");
      return conditions.isEmpty() ? QString() : QStringLiteral(" WHERE ") + conditions.join(QStringLiteral(" AND "));
    };
    QStringList sqls;
    if (any_merged) {
      sqls << QStringLiteral("SELECT c.vehicle_key, c.component, c.cell, CAST(SUM(c.half_cycles) AS BIGINT) FROM group_rainflow c%1 "
                             "GROUP BY c.vehicle_key, c.component, c.cell")
                  .arg(where("c.vehicle_key IN (SELECT vehicle_key FROM run_merged)"));
    }
    sqls << QStringLiteral("SELECT c.vehicle_key, c.component, c.cell, c.half_cycles FROM group_rainflow c%1")
                .arg(where(any_merged ? "c.vehicle_key NOT IN (SELECT vehicle_key FROM run_merged)" : nullptr));
    // The rows of one vehicle and component come together from SQLite, in any order from
    // PostgreSQL's hash aggregate: each matrix is sorted once read.
    std::int64_t last_key = -1;
    std::string last_component;
    std::vector<RainflowCellSum>* m = nullptr;
    std::int64_t cells = 0;
    auto add = [&](std::int64_t key, std::string_view component, std::int64_t cell, std::int64_t half_cycles) {
      if (key != last_key || component != last_component) {
        last_key = key;
        last_component = component;
        VehicleAggregate* a = keyed(key);
        const auto layout = impl_->layout.rainflow.find(last_component);
        m = nullptr;
        if (!a || layout == impl_->layout.rainflow.end()) return;
        cells = static_cast<std::int64_t>(layout->second.bins) * layout->second.bins;
        m = &a->half_cycles[layout->first];
      }
      if (m && cell >= 0 && cell < cells && half_cycles != 0) m->push_back({static_cast<std::int32_t>(cell), half_cycles});
    };
    for (const QString& sql : sqls) {
      last_key = -1;
      if (impl_->raw) {
        const Impl::RawStatement statement(impl_->prepareRaw(sql));
        int step = SQLITE_ROW;
        while ((step = sqlite3_step(statement.statement)) == SQLITE_ROW) {
          const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(statement.statement, 1));
          add(sqlite3_column_int64(statement.statement, 0),
              std::string_view(text ? text : "", static_cast<std::size_t>(sqlite3_column_bytes(statement.statement, 1))),
              sqlite3_column_int64(statement.statement, 2), sqlite3_column_int64(statement.statement, 3));
        }
        if (step != SQLITE_DONE) impl_->failRaw(QStringLiteral("reading the rainflow matrices"));
      } else {
        q = impl_->run(sql);
        while (q.next()) {
          add(q.value(0).toLongLong(), q.value(1).toString().toStdString(), q.value(2).toLongLong(), q.value(3).toLongLong());
        }
      }
    }
  }
  for (auto& [id, a] : by_id) {
    for (auto& [name, matrix] : a.half_cycles) {
      std::sort(matrix.begin(), matrix.end(), [](const RainflowCellSum& x, const RainflowCellSum& y) { return x.cell < y.cell; });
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
