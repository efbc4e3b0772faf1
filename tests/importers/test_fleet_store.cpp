// The fleet store (fleet.md) on SQLite and on a private PostgreSQL server (the CTest
// fixture fleet_postgres, tests/support/postgres_server.sh): the same tests against both,
// aggregates against sums done by hand, and the two databases against each other.

#include "importers/fleet_profile.h"
#include "importers/fleet_store.h"
#include "importers/import_error.h"

#include "../support/postgres_test_database.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUrl>
#include <QUuid>

#include <random>

namespace {

using namespace ridescope;

QString freshPostgresDatabase() { return test::freshPostgresDatabase(QStringLiteral("fleet_")); }

FleetProfile profile(const std::string& sha_digit, std::int64_t distance_mm, std::int64_t duration_us) {
  FleetProfile p;
  p.input_sha256 = std::string(63, '0') + sha_digit;
  p.software_version = "test";
  p.distance_mm = distance_mm;
  p.duration_us = duration_us;
  return p;
}

FleetProfile::Levels speedLevels(std::vector<std::int64_t> seconds_us) {
  FleetProfile::Levels l;
  for (std::size_t i = 0; i <= seconds_us.size(); ++i) l.edges.push_back(5.0 * static_cast<double>(i));
  l.seconds_us = std::move(seconds_us);
  return l;
}

FleetProfile::Rainflow matrix(std::vector<FleetProfile::Rainflow::Cell> cells) {
  FleetProfile::Rainflow r;
  r.bins = 4;
  r.lower_N = 0.0;
  r.upper_N = 24000.0;
  r.cells = std::move(cells);
  return r;
}

class FleetStoreTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    if (std::string(GetParam()) == "sqlite") {
      url_ = QStringLiteral("sqlite:") + dir_.filePath(QStringLiteral("fleet.sqlite"));
    } else {
      url_ = freshPostgresDatabase();
      ASSERT_FALSE(url_.isEmpty()) << "the fleet_postgres fixture's server is not running";
    }
  }
  QTemporaryDir dir_;
  QString url_;
};

TEST_P(FleetStoreTest, MergesAVehiclesProfilesInTheDatabase) {
  FleetStore store(url_);
  FleetProfile a1 = profile("1", 10'000'000, 600'000'000);  // 10 km, 10 min
  a1.mass_kg = 290.0;
  a1.hp_mm = 150'000;
  a1.hn_mm = -140'000;
  a1.curviness_urad = 3'000'000;
  a1.mild_events = 2;
  a1.severe_events = 0;
  a1.class_distance_mm = {{"A", 6'000'000}, {"B", 3'000'000}, {"unknown", 1'000'000}};
  a1.time_at_level["v_mps"] = speedLevels({100'000'000, 500'000'000, 0});
  a1.rainflow["FYZ_rr"] = matrix({{0, 1, 4}, {2, 3, 1}});
  FleetProfile a2 = profile("2", 30'000'000, 1'200'000'000);
  a2.mass_kg = 310.0;
  a2.class_distance_mm = {{"B", 30'000'000}};
  a2.time_at_level["v_mps"] = speedLevels({0, 700'000'000, 500'000'000});
  a2.rainflow["FYZ_rr"] = matrix({{0, 1, 6}, {1, 1, 2}});
  FleetProfile b1 = profile("3", 5'000'000, 300'000'000);  // no mass converged, no sections
  EXPECT_TRUE(store.ingest(a1, "A-7", {{"region", "EU"}}));
  EXPECT_TRUE(store.ingest(a2, "A-7", {{"region", "EU"}}));
  EXPECT_TRUE(store.ingest(b1, "B-2", {{"region", "US"}, {"segment", "touring"}}));
  EXPECT_EQ(store.profileCount(), 3);

  const std::vector<VehicleAggregate> v = store.vehicles(std::nullopt);
  ASSERT_EQ(v.size(), 2U);
  const VehicleAggregate& a = v[0];
  EXPECT_EQ(a.vehicle_id, "A-7");
  EXPECT_EQ(a.profiles, 2);
  EXPECT_EQ(a.distance_mm, 40'000'000);
  EXPECT_EQ(a.duration_us, 1'800'000'000);
  EXPECT_EQ(a.converged_masses_kg, (std::vector<double>{290.0, 310.0}));
  EXPECT_EQ(a.hp_mm, 150'000);
  EXPECT_EQ(a.hilliness_distance_mm, 10'000'000);  // only a1 has hilliness
  EXPECT_EQ(a.curviness_urad, 3'000'000);
  EXPECT_EQ(a.mild_events, 2);
  EXPECT_EQ(a.impacts_distance_mm, 10'000'000);
  EXPECT_EQ(a.class_distance_mm, (std::map<std::string, std::int64_t>{{"A", 6'000'000}, {"B", 33'000'000}, {"unknown", 1'000'000}}));
  EXPECT_EQ(a.seconds_us_at_level.at("v_mps"), (std::vector<std::int64_t>{100'000'000, 1'200'000'000, 500'000'000}));
  // The non-zero cells (from × 4 + to) in ascending order.
  EXPECT_EQ(a.half_cycles.at("FYZ_rr"), (std::vector<RainflowCellSum>{{0 * 4 + 1, 10}, {1 * 4 + 1, 2}, {2 * 4 + 3, 1}}));
  EXPECT_EQ(a.fields, (std::map<std::string, std::string>{{"region", "EU"}}));
  const VehicleAggregate& b = v[1];
  EXPECT_EQ(b.vehicle_id, "B-2");
  EXPECT_TRUE(b.converged_masses_kg.empty());
  EXPECT_FALSE(b.hp_mm.has_value());
  EXPECT_FALSE(b.mild_events.has_value());
  EXPECT_EQ(b.fields.at("segment"), "touring");

  // A run summarises its own inputs.
  const std::vector<VehicleAggregate> run = store.vehicles(std::vector<std::string>{a2.input_sha256});
  ASSERT_EQ(run.size(), 1U);
  EXPECT_EQ(run[0].distance_mm, 30'000'000);
  EXPECT_EQ(run[0].converged_masses_kg, (std::vector<double>{310.0}));
}

TEST_P(FleetStoreTest, TheSameProfileTwiceCountsOnce) {
  FleetStore store(url_);
  const FleetProfile p = profile("4", 1000, 1000);
  EXPECT_TRUE(store.ingest(p, "V", {}));
  EXPECT_FALSE(store.ingest(p, "V", {}));
  EXPECT_FALSE(store.ingest(p, "W", {}));
  EXPECT_EQ(store.profileCount(), 1);
  ASSERT_EQ(store.vehicles(std::nullopt).size(), 1U);
  EXPECT_EQ(store.vehicles(std::nullopt)[0].distance_mm, 1000);
}

TEST_P(FleetStoreTest, RefusesOtherEdgesOtherBinsAndAContradictingFieldAndAddsNothing) {
  {
    FleetStore store(url_);
    FleetProfile p = profile("5", 1000, 1000);
    p.time_at_level["v_mps"] = speedLevels({1, 2});
    p.rainflow["FYZ_rr"] = matrix({{0, 0, 2}});
    ASSERT_TRUE(store.ingest(p, "V", {{"region", "EU"}}));
  }
  FleetStore store(url_);  // the layout outlives the connection
  FleetProfile edges = profile("6", 1000, 1000);
  edges.time_at_level["v_mps"] = speedLevels({1, 2, 3});
  try {
    store.ingest(edges, "V", {});
    ADD_FAILURE() << "other edges were taken";
  } catch (const FleetProfileRefused& e) {
    EXPECT_NE(std::string(e.what()).find("time_at_level.v_mps"), std::string::npos) << e.what();
  }
  FleetProfile bins = profile("7", 1000, 1000);
  bins.rainflow["FYZ_rr"] = matrix({});
  bins.rainflow["FYZ_rr"].upper_N = 30000.0;
  EXPECT_THROW(store.ingest(bins, "V", {}), FleetProfileRefused);
  try {
    store.ingest(profile("8", 1000, 1000), "V", {{"region", "US"}});
    ADD_FAILURE() << "a second region was taken";
  } catch (const FleetProfileRefused& e) {
    EXPECT_NE(std::string(e.what()).find("region is 'EU'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.profileCount(), 1);
}

// Profiles ingested in one transaction are kept summed by vehicle; a run that takes some of
// them gets exactly those, summed here by hand.
TEST_P(FleetStoreTest, ARunOfSomeOfTheProfilesIngestedTogetherGetsExactlyThose) {
  FleetProfile p1 = profile("a", 1'000'000, 100'000'000);
  p1.class_distance_mm = {{"A", 1000}};
  p1.time_at_level["v_mps"] = speedLevels({1, 2, 0});
  p1.rainflow["FYZ_rr"] = matrix({{0, 1, 4}, {2, 3, 1}});
  FleetProfile p2 = profile("b", 2'000'000, 200'000'000);
  p2.class_distance_mm = {{"A", 20}, {"B", 300}};
  p2.time_at_level["v_mps"] = speedLevels({0, 5, 7});
  p2.rainflow["FYZ_rr"] = matrix({{0, 1, 6}});
  FleetProfile p3 = profile("c", 4'000'000, 400'000'000);
  p3.class_distance_mm = {{"B", 5}};
  p3.time_at_level["v_mps"] = speedLevels({9, 0, 1});
  p3.rainflow["FYZ_rr"] = matrix({{1, 1, 2}, {2, 3, 3}});
  FleetProfile q1 = profile("d", 8'000'000, 800'000'000);
  q1.rainflow["FYZ_rr"] = matrix({{3, 3, 8}});
  {
    FleetStore store(url_);
    store.begin();
    ASSERT_TRUE(store.ingest(p1, "A", {}));
    ASSERT_TRUE(store.ingest(p2, "A", {}));
    ASSERT_TRUE(store.ingest(p3, "A", {}));
    ASSERT_TRUE(store.ingest(q1, "B", {}));
    store.commit();
  }
  auto cells = [](std::initializer_list<RainflowCellSum> nonzero) { return std::vector<RainflowCellSum>(nonzero); };
  FleetStore store(url_);
  for (int pass = 0; pass < 2; ++pass) {  // the second reads the store as the first left it
    const auto only2 = store.vehicles(std::vector<std::string>{p2.input_sha256});
    ASSERT_EQ(only2.size(), 1U);
    EXPECT_EQ(only2[0].profiles, 1);
    EXPECT_EQ(only2[0].distance_mm, 2'000'000);
    EXPECT_EQ(only2[0].class_distance_mm, (std::map<std::string, std::int64_t>{{"A", 20}, {"B", 300}}));
    EXPECT_EQ(only2[0].seconds_us_at_level.at("v_mps"), (std::vector<std::int64_t>{0, 5, 7}));
    EXPECT_EQ(only2[0].half_cycles.at("FYZ_rr"), cells({{0 * 4 + 1, 6}}));

    const auto others = store.vehicles(std::vector<std::string>{p1.input_sha256, p3.input_sha256, q1.input_sha256});
    ASSERT_EQ(others.size(), 2U);
    EXPECT_EQ(others[0].vehicle_id, "A");
    EXPECT_EQ(others[0].profiles, 2);
    EXPECT_EQ(others[0].distance_mm, 5'000'000);
    EXPECT_EQ(others[0].class_distance_mm, (std::map<std::string, std::int64_t>{{"A", 1000}, {"B", 5}}));
    EXPECT_EQ(others[0].seconds_us_at_level.at("v_mps"), (std::vector<std::int64_t>{10, 2, 1}));
    EXPECT_EQ(others[0].half_cycles.at("FYZ_rr"), cells({{0 * 4 + 1, 4}, {1 * 4 + 1, 2}, {2 * 4 + 3, 4}}));
    EXPECT_EQ(others[1].half_cycles.at("FYZ_rr"), cells({{3 * 4 + 3, 8}}));

    const auto all = store.vehicles(std::nullopt);
    ASSERT_EQ(all.size(), 2U);
    EXPECT_EQ(all[0].profiles, 3);
    EXPECT_EQ(all[0].class_distance_mm, (std::map<std::string, std::int64_t>{{"A", 1020}, {"B", 305}}));
    EXPECT_EQ(all[0].seconds_us_at_level.at("v_mps"), (std::vector<std::int64_t>{10, 7, 8}));
    EXPECT_EQ(all[0].half_cycles.at("FYZ_rr"), cells({{0 * 4 + 1, 10}, {1 * 4 + 1, 2}, {2 * 4 + 3, 4}}));
    EXPECT_EQ(all[1].profiles, 1);
  }
  EXPECT_EQ(store.profileCount(), 4);
}

// What a rolled-back run ingested is not in the store, and the store takes profiles of
// another layout after it.
TEST_P(FleetStoreTest, ARolledBackRunLeavesNothing) {
  FleetStore store(url_);
  store.begin();
  FleetProfile p = profile("e", 1000, 1000);
  p.time_at_level["v_mps"] = speedLevels({1, 2});
  ASSERT_TRUE(store.ingest(p, "V", {{"region", "EU"}}));
  store.rollback();
  EXPECT_EQ(store.profileCount(), 0);
  EXPECT_TRUE(store.vehicles(std::nullopt).empty());
  EXPECT_TRUE(store.layout().level_edges.empty());
  FleetProfile other = profile("f", 2000, 2000);
  other.time_at_level["v_mps"] = speedLevels({1, 2, 3});
  EXPECT_TRUE(store.ingest(other, "V", {{"region", "US"}}));
  const auto v = store.vehicles(std::nullopt);
  ASSERT_EQ(v.size(), 1U);
  EXPECT_EQ(v[0].seconds_us_at_level.at("v_mps"), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(v[0].fields.at("region"), "US");
}

// A group's rows go in as statements of 1000, 256, 64, 16, 4 and 1 rows: a matrix of 1 341
// cells takes every one of them (1000 + 256 + 64 + 16 + 4 + 1), and its cells come back
// summed, in order, whether the vehicle is of one group (read as stored) or of two (summed
// by GROUP BY), in the whole store and in a run of part of it.
TEST_P(FleetStoreTest, AMatrixOfEveryStatementSizeComesBackSummed) {
  FleetStore store(url_);
  auto big = [](const std::string& sha, std::int64_t scale) {
    FleetProfile p = profile(sha, 1'000'000, 1'000'000);
    FleetProfile::Rainflow rf;
    rf.bins = 40;
    rf.lower_N = 0.0;
    rf.upper_N = 24000.0;
    for (int c = 0; c < 1341; ++c) rf.cells.push_back({c / 40, c % 40, scale * (1 + c % 7)});
    p.rainflow["FYZ_rr"] = rf;
    return p;
  };
  store.begin();
  ASSERT_TRUE(store.ingest(big("1", 1), "one", {}));
  ASSERT_TRUE(store.ingest(big("2", 1), "two", {}));
  store.commit();
  store.begin();
  ASSERT_TRUE(store.ingest(big("3", 10), "two", {}));  // a second group of vehicle "two"
  store.commit();
  for (const auto& only : {std::optional<std::vector<std::string>>{},
                           std::optional<std::vector<std::string>>{{std::string(63, '0') + "1", std::string(63, '0') + "3"}}}) {
    const auto v = store.vehicles(only);
    ASSERT_EQ(v.size(), 2U);
    const std::vector<RainflowCellSum>& one = v[0].half_cycles.at("FYZ_rr");
    const std::vector<RainflowCellSum>& two = v[1].half_cycles.at("FYZ_rr");
    ASSERT_EQ(one.size(), 1341U);
    ASSERT_EQ(two.size(), 1341U);
    for (int c = 0; c < 1341; ++c) {
      ASSERT_EQ(one[static_cast<std::size_t>(c)], (RainflowCellSum{c, 1 + c % 7})) << c;
      // Both groups in the whole store (1 + 10 times), the second alone in the run.
      const std::int64_t times = only ? 10 : 11;
      ASSERT_EQ(two[static_cast<std::size_t>(c)], (RainflowCellSum{c, times * (1 + c % 7)})) << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Databases, FleetStoreTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return std::string(info.param); });

// Random profiles of 12 vehicles into both databases in two runs, a vehicle's profiles often
// one after the other: the same aggregates to the last unit, and those of every other
// profile the sums done here.
TEST(FleetStoreDatabases, SqliteAndPostgresqlGiveIdenticalAggregates) {
  QTemporaryDir dir;
  const QString pg = freshPostgresDatabase();
  ASSERT_FALSE(pg.isEmpty()) << "the fleet_postgres fixture's server is not running";
  FleetStore sqlite(QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("fleet.sqlite")));
  FleetStore postgres(pg);
  std::mt19937_64 rng(5);
  std::vector<std::string> run;
  std::map<std::string, std::map<std::int32_t, std::int64_t>> run_cells;  // by vehicle and cell, summed here
  std::map<std::string, std::int64_t> run_distance;
  std::string vehicle = "veh-0";
  for (int i = 0; i < 60; ++i) {
    if (i == 0 || i == 30) {
      sqlite.begin();
      postgres.begin();
    }
    char sha[65];
    std::snprintf(sha, sizeof sha, "%064x", i + 1);
    FleetProfile p;
    p.input_sha256 = sha;
    p.distance_mm = static_cast<std::int64_t>(rng() % 100'000'000);
    p.duration_us = static_cast<std::int64_t>(rng() % 10'000'000'000ULL);
    if (rng() % 3 != 0) p.mass_kg = 250.0 + static_cast<double>(rng() % 1000) / 10.0;
    if (rng() % 2 != 0) p.hp_mm = static_cast<std::int64_t>(rng() % 1'000'000);
    p.class_distance_mm["C"] = static_cast<std::int64_t>(rng() % 1'000'000);
    p.time_at_level["v_mps"] = speedLevels({static_cast<std::int64_t>(rng() % 1000), static_cast<std::int64_t>(rng() % 1000)});
    FleetProfile::Rainflow rf = matrix({});
    for (int c = 0; c < 6; ++c) rf.cells.push_back({static_cast<int>(rng() % 4), static_cast<int>(rng() % 4), static_cast<std::int64_t>(1 + rng() % 9)});
    std::sort(rf.cells.begin(), rf.cells.end(), [](const auto& x, const auto& y) { return std::pair(x.from, x.to) < std::pair(y.from, y.to); });
    rf.cells.erase(std::unique(rf.cells.begin(), rf.cells.end(), [](const auto& x, const auto& y) { return x.from == y.from && x.to == y.to; }), rf.cells.end());
    p.rainflow["FYZ_rr"] = rf;
    if (rng() % 3 == 0) vehicle = "veh-" + std::to_string(rng() % 12);
    ASSERT_TRUE(sqlite.ingest(p, vehicle, {{"region", vehicle.back() % 2 ? "EU" : "US"}}));
    ASSERT_TRUE(postgres.ingest(p, vehicle, {{"region", vehicle.back() % 2 ? "EU" : "US"}}));
    if (i % 2 == 0) {
      run.push_back(p.input_sha256);
      auto& m = run_cells[vehicle];
      for (const auto& c : rf.cells) m[c.from * 4 + c.to] += c.half_cycles;
      run_distance[vehicle] += p.distance_mm;
    }
    if (i == 29 || i == 59) {
      sqlite.commit();
      postgres.commit();
    }
  }
  for (const auto& only : {std::optional<std::vector<std::string>>{}, std::optional<std::vector<std::string>>{run}}) {
    const auto a = sqlite.vehicles(only);
    const auto b = postgres.vehicles(only);
    ASSERT_EQ(a.size(), b.size());
    if (only) {
      ASSERT_EQ(a.size(), run_cells.size());
      for (const VehicleAggregate& v : a) {
        std::vector<RainflowCellSum> expected;
        for (const auto& [cell, n] : run_cells.at(v.vehicle_id)) expected.push_back({cell, n});
        EXPECT_EQ(v.half_cycles.at("FYZ_rr"), expected) << v.vehicle_id;
        EXPECT_EQ(v.distance_mm, run_distance.at(v.vehicle_id)) << v.vehicle_id;
      }
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].vehicle_id, b[i].vehicle_id);
      EXPECT_EQ(a[i].profiles, b[i].profiles);
      EXPECT_EQ(a[i].distance_mm, b[i].distance_mm);
      EXPECT_EQ(a[i].duration_us, b[i].duration_us);
      EXPECT_EQ(a[i].converged_masses_kg, b[i].converged_masses_kg);
      EXPECT_EQ(a[i].hp_mm, b[i].hp_mm);
      EXPECT_EQ(a[i].class_distance_mm, b[i].class_distance_mm);
      EXPECT_EQ(a[i].seconds_us_at_level, b[i].seconds_us_at_level);
      EXPECT_EQ(a[i].half_cycles, b[i].half_cycles);
      EXPECT_EQ(a[i].fields, b[i].fields);
    }
  }
}

// A store of another schema version is refused with its file and version named: one made
// before the version was kept (one row per profile and rainflow cell) and one of a later
// version.
TEST(FleetStoreSchema, AStoreOfAnotherSchemaVersionIsRefusedNamingTheFileAndTheVersion) {
  QTemporaryDir dir;
  const QString old_path = dir.filePath(QStringLiteral("old.sqlite"));
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("fleet-test-old"));
    db.setDatabaseName(old_path);
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    for (const char* sql : {"CREATE TABLE fleet_meta (key VARCHAR(200) PRIMARY KEY, value TEXT NOT NULL)",
                            "CREATE TABLE vehicles (vehicle_id VARCHAR(200) PRIMARY KEY)",
                            "CREATE TABLE profiles (input_sha256 VARCHAR(64) PRIMARY KEY, profile_id BIGINT NOT NULL UNIQUE, "
                            "vehicle_id VARCHAR(200) NOT NULL, software_version TEXT NOT NULL, duration_us BIGINT NOT NULL, "
                            "distance_mm BIGINT NOT NULL, mass_kg DOUBLE PRECISION, hp_mm BIGINT, hn_mm BIGINT, "
                            "curviness_urad BIGINT, mild_events BIGINT, severe_events BIGINT)",
                            "CREATE TABLE profile_rainflow (profile_id BIGINT NOT NULL, component VARCHAR(64) NOT NULL, "
                            "from_bin INTEGER NOT NULL, to_bin INTEGER NOT NULL, half_cycles BIGINT NOT NULL)",
                            "INSERT INTO profiles VALUES ('" "0000000000000000000000000000000000000000000000000000000000000001"
                            "', 1, 'V', 'x', 1, 1, NULL, NULL, NULL, NULL, NULL, NULL)"}) {
      ASSERT_TRUE(q.exec(QString::fromLatin1(sql))) << sql;
    }
    db.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("fleet-test-old"));
  auto refusal = [](const QString& url) {
    try {
      FleetStore store(url);
    } catch (const FleetStoreError& e) {
      return std::string(e.what());
    }
    return std::string("opened");
  };
  const std::string old = refusal(QStringLiteral("sqlite:") + old_path);
  EXPECT_NE(old.find(old_path.toStdString()), std::string::npos) << old;
  EXPECT_NE(old.find("schema version 1;"), std::string::npos) << old;
  EXPECT_NE(old.find("reads version 2"), std::string::npos) << old;

  const QString newer_path = dir.filePath(QStringLiteral("newer.sqlite"));
  { FleetStore store(QStringLiteral("sqlite:") + newer_path); }
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("fleet-test-newer"));
    db.setDatabaseName(newer_path);
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    ASSERT_TRUE(q.exec(QStringLiteral("SELECT value FROM fleet_meta WHERE key = 'schema_version'")));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toString(), QStringLiteral("2"));
    q.finish();
    ASSERT_TRUE(q.exec(QStringLiteral("UPDATE fleet_meta SET value = '3' WHERE key = 'schema_version'")));
    db.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("fleet-test-newer"));
  const std::string newer = refusal(QStringLiteral("sqlite:") + newer_path);
  EXPECT_NE(newer.find(newer_path.toStdString() + ": a fleet store of schema version 3;"), std::string::npos) << newer;
}

TEST(FleetStoreUrl, AnUnknownSchemeOrAnUnreachableServerIsAnErrorNamingTheUrl) {
  try {
    FleetStore store(QStringLiteral("mysql://x@y/z"));
    ADD_FAILURE();
  } catch (const FleetStoreError& e) {
    EXPECT_NE(std::string(e.what()).find("mysql://x@y/z: expected sqlite:PATH"), std::string::npos) << e.what();
  }
  try {
    FleetStore store(QStringLiteral("postgresql://nobody@127.0.0.1:1/none"));
    ADD_FAILURE();
  } catch (const FleetStoreError& e) {
    EXPECT_NE(std::string(e.what()).find("postgresql://nobody@127.0.0.1:1/none: cannot open"), std::string::npos) << e.what();
  }
}

TEST(FleetStoreUrl, APasswordIsNeverShown) {
  EXPECT_EQ(fleetUrlWithoutPassword(QStringLiteral("postgresql://fleet:pa%40ss@db.example:5433/fleet")),
            QStringLiteral("postgresql://fleet@db.example:5433/fleet"));
  EXPECT_EQ(fleetUrlWithoutPassword(QStringLiteral("postgres://fleet:a@b@db/fleet")), QStringLiteral("postgres://fleet@db/fleet"));
  EXPECT_EQ(fleetUrlWithoutPassword(QStringLiteral("postgresql://fleet@db:5432/fleet")), QStringLiteral("postgresql://fleet@db:5432/fleet"));
  EXPECT_EQ(fleetUrlWithoutPassword(QStringLiteral("postgresql://db:5432/fleet")), QStringLiteral("postgresql://db:5432/fleet"));
  EXPECT_EQ(fleetUrlWithoutPassword(QStringLiteral("sqlite:a:b@c.sqlite")), QStringLiteral("sqlite:a:b@c.sqlite"));
  try {
    FleetStore store(QStringLiteral("postgresql://nobody:hunter2@127.0.0.1:1/none"));
    ADD_FAILURE();
  } catch (const FleetStoreError& e) {
    EXPECT_NE(std::string(e.what()).find("postgresql://nobody@127.0.0.1:1/none: cannot open"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("hunter2"), std::string::npos) << e.what();
  }
}

TEST(FleetStoreReadOnly, ReadsTheStoreAndRefusesAnIngestNamingTheFile) {
  QTemporaryDir dir;
  const QString url = QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("fleet.sqlite"));
  {
    FleetStore store(url);
    ASSERT_TRUE(store.ingest(profile("1", 10'000'000, 600'000'000), "veh-a", {}));
  }
  FleetStore store(url, FleetStoreMode::ReadOnly);
  EXPECT_TRUE(store.readOnly());
  EXPECT_EQ(store.profileCount(), 1);
  ASSERT_EQ(store.vehicles(std::nullopt).size(), 1u);
  EXPECT_EQ(store.vehicles(std::nullopt)[0].distance_mm, 10'000'000);
  try {
    store.ingest(profile("2", 1'000'000, 60'000'000), "veh-a", {});
    ADD_FAILURE();
  } catch (const FleetStoreError& e) {
    EXPECT_NE(std::string(e.what()).find(url.toStdString() + ": opened read-only, and adding profile"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.profileCount(), 1);
  // A file that is not there is not made.
  try {
    FleetStore missing(QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("none.sqlite")), FleetStoreMode::ReadOnly);
    ADD_FAILURE();
  } catch (const FleetStoreError& e) {
    EXPECT_NE(std::string(e.what()).find("none.sqlite: no such file"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("none.sqlite"))));
}

TEST(FleetProfileJson, ReadsTheMergeableAggregatesOfAProfile) {
  const std::string text = R"({"schema": "ridescope.profile/1",
    "software": {"version": "1.0", "input_sha256": ")" + std::string(64, 'a') + R"("},
    "ride": {"duration_s": 600.5, "distance_m": 10000.0004},
    "mass": {"estimate_kg": 301.2, "converged": true, "valid_event_time_s": 12},
    "hilliness": {"hp_m": 120.25, "hn_m": -118.5, "per_km": []},
    "curves": {"events": [{"curviness_rad": 1.5}, {"curviness_rad": -0.25}], "per_km": []},
    "roughness": {"distance_m": {"A": 7000, "unknown": 3000}, "segments": []},
    "impacts": {"events": [{"class": "mild"}, {"class": "severe"}, {"class": "mild"}]},
    "time_at_level": {"v_mps": {"edges": [0, 5, 10], "seconds": [100.25, 500.25]}},
    "loads": {"rainflow": {"FYZ_rr": {"bins": 2, "lower_N": 0, "upper_N": 24000, "from_to": [[0, 1.5], [0, 0]]}}}})";
  const FleetProfile p = parseFleetProfile(text, "p.json");
  EXPECT_EQ(p.input_sha256, std::string(64, 'a'));
  EXPECT_EQ(p.duration_us, 600'500'000);
  EXPECT_EQ(p.distance_mm, 10'000'000);
  EXPECT_EQ(p.mass_kg, 301.2);
  EXPECT_EQ(p.hp_mm, 120'250);
  EXPECT_EQ(p.hn_mm, -118'500);
  EXPECT_EQ(p.curviness_urad, 1'750'000);  // unsigned
  EXPECT_EQ(p.mild_events, 2);
  EXPECT_EQ(p.severe_events, 1);
  EXPECT_EQ(p.class_distance_mm.at("unknown"), 3'000'000);
  EXPECT_EQ(p.time_at_level.at("v_mps").seconds_us, (std::vector<std::int64_t>{100'250'000, 500'250'000}));
  ASSERT_EQ(p.rainflow.at("FYZ_rr").cells.size(), 1U);
  EXPECT_EQ(p.rainflow.at("FYZ_rr").cells[0].half_cycles, 3);
}

TEST(FleetProfileJson, NumbersAreTheNearestDoublesAsQtReadsThem) {
  // A whole number beyond 64 bits (a pseudo-damage sum is one, and Qt writes it without an
  // exponent) anywhere in the profile, and decimals that need every digit to round right.
  const std::string values[] = {"0.1", "301.20000000000005", "2.2250738585072014e-308", "9007199254740993",
                                "1.7976931348623157e308", "123456789.98765432123", "5e-324"};
  for (const std::string& v : values) {
    SCOPED_TRACE(v);
    const std::string text = R"({"schema": "ridescope.profile/1", "software": {"input_sha256": ")" + std::string(64, 'c') +
                             R"("}, "ride": {"duration_s": 1, "distance_m": 1, "pseudo_damage": 387735986256076800000},
      "mass": {"estimate_kg": )" + v + R"(, "converged": true}})";
    const FleetProfile p = parseFleetProfile(text, "p.json");
    ASSERT_TRUE(p.mass_kg.has_value());
    const QJsonObject qt = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
    EXPECT_EQ(*p.mass_kg, qt[QStringLiteral("mass")][QStringLiteral("estimate_kg")].toDouble());
  }
}

TEST(FleetProfileJson, TextThatIsNotJsonNamesTheLine) {
  try {
    parseFleetProfile("{\"schema\": \"ridescope.profile/1\",\n\"ride\": {\"duration_s\": 1,,}}", "p.json");
    ADD_FAILURE() << "read";
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), "p.json");
    EXPECT_NE(std::string(e.what()).find("p.json:2: not JSON"), std::string::npos) << e.what();
  }
  try {
    parseFleetProfile("[1, 2]", "p.json");
    ADD_FAILURE() << "read";
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a JSON object"), std::string::npos) << e.what();
  }
}

TEST(FleetProfileJson, ABadProfileNamesTheFileAndTheKey) {
  auto error = [](const std::string& text) {
    try {
      parseFleetProfile(text, "p.json");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string sha = std::string(64, 'b');
  EXPECT_EQ(error(R"({"schema": "other"})"), "p.json: schema: expected \"ridescope.profile/1\"");
  EXPECT_EQ(error(R"({"schema": "ridescope.profile/1", "software": {"input_sha256": ")" + sha +
                  R"("}, "ride": {"duration_s": "long", "distance_m": 1}})"),
            "p.json: ride.duration_s: expected a number");
  EXPECT_EQ(error(R"({"schema": "ridescope.profile/1", "software": {"input_sha256": ")" + sha +
                  R"("}, "ride": {"duration_s": 1, "distance_m": 1}, "impacts": {"events": [{"class": "big"}]}})"),
            "p.json: impacts.events[0].class: expected \"mild\" or \"severe\"");
  EXPECT_EQ(error(R"({"schema": "ridescope.profile/1", "software": {"input_sha256": "short"}})"),
            "p.json: software.input_sha256: expected 64 hexadecimal digits");
}

}  // namespace
