// File → Open fleet database… on the stores of five vehicles of 10 … 50 km (vehicle i rides
// 10·i km in two profiles of 4·i and 6·i km): a PostgreSQL store on the fleet_postgres
// fixture's server (tests/support/postgres_server.sh) shows the same vehicles as the SQLite
// store of the same profiles; errors name the URL without its password; and a store file of
// mode 0444 is read without a write, a split it would need refused naming the file.

#include "app/fleet_window.h"
#include "importers/fleet_profile.h"
#include "importers/fleet_store.h"

#include "../support/postgres_test_database.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>
#include <QUuid>

#include <map>

namespace {

using namespace ridescope;

QString freshPostgresDatabase() { return test::freshPostgresDatabase(QStringLiteral("fleetgui_")); }

// A profile of `km` km, numbered `n` (its input_sha256).
FleetProfile profile(int n, double km) {
  const QJsonObject p{
      {QStringLiteral("schema"), QStringLiteral("ridescope.profile/1")},
      {QStringLiteral("software"), QJsonObject{{QStringLiteral("version"), QStringLiteral("t")},
                                              {QStringLiteral("input_sha256"), QStringLiteral("%1").arg(n, 64, 10, QLatin1Char('0'))}}},
      {QStringLiteral("ride"), QJsonObject{{QStringLiteral("duration_s"), km * 36.0}, {QStringLiteral("distance_m"), km * 1000.0}}},
      {QStringLiteral("hilliness"), QJsonObject{{QStringLiteral("hp_m"), 10.0 * km}, {QStringLiteral("hn_m"), -10.0 * km}}},
  };
  const QByteArray bytes = QJsonDocument(p).toJson();
  return parseFleetProfile(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), "p");
}

// Vehicle veh-i's two profiles (numbers 2i-1 and 2i), ingested in one run: one group each.
void fill(const QString& url) {
  FleetStore store(url);
  store.begin();
  for (int i = 1; i <= 5; ++i) {
    ASSERT_TRUE(store.ingest(profile(2 * i - 1, 4.0 * i), "veh-" + std::to_string(i), {{"region", i <= 3 ? "EU" : "US"}}));
    ASSERT_TRUE(store.ingest(profile(2 * i, 6.0 * i), "veh-" + std::to_string(i), {{"region", i <= 3 ? "EU" : "US"}}));
  }
  store.commit();
}

// The table's rows: vehicle id → (region, distance_km).
std::map<QString, std::pair<QString, double>> rows(const FleetWindow& window) {
  const QTableWidget* table = window.vehicleTable();
  int distance = -1, region = -1;
  for (int c = 0; c < table->columnCount(); ++c) {
    if (table->horizontalHeaderItem(c)->text() == QLatin1String("distance_km")) distance = c;
    if (table->horizontalHeaderItem(c)->text() == QLatin1String("region")) region = c;
  }
  std::map<QString, std::pair<QString, double>> out;
  if (distance < 0 || region < 0) return out;
  for (int r = 0; r < table->rowCount(); ++r) {
    out[table->item(r, 0)->text()] = {table->item(r, region)->text(), table->item(r, distance)->data(Qt::DisplayRole).toDouble()};
  }
  return out;
}

void expectTheFiveVehicles(const std::map<QString, std::pair<QString, double>>& table) {
  ASSERT_EQ(table.size(), 5u);
  for (int i = 1; i <= 5; ++i) {
    const auto it = table.find(QStringLiteral("veh-%1").arg(i));
    ASSERT_NE(it, table.end()) << i;
    EXPECT_EQ(it->second.first, i <= 3 ? QStringLiteral("EU") : QStringLiteral("US"));
    EXPECT_NEAR(it->second.second, 10.0 * i, 1e-9);  // 4·i + 6·i km
  }
}

// Opens File → Open fleet database… of `window`, types `url` and `password` and accepts.
bool openThroughTheMenu(FleetWindow& window, const QString& url, const QString& password) {
  auto* action = window.findChild<QAction*>(QStringLiteral("openFleetDatabase"));
  if (!action) return false;
  bool typed = false;
  QTimer::singleShot(0, &window, [&] {
    auto* dialog = qobject_cast<FleetDatabaseDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    EXPECT_EQ(dialog->passwordEdit()->echoMode(), QLineEdit::Password);
    dialog->urlEdit()->setText(url);
    dialog->passwordEdit()->setText(password);
    typed = true;
    dialog->accept();
  });
  action->trigger();
  return typed;
}

TEST(FleetWindowStores, APostgresqlStoreShowsTheVehiclesOfTheSqliteStoreOfTheSameProfiles) {
  const QString pg = freshPostgresDatabase();
  ASSERT_FALSE(pg.isEmpty()) << "the fleet_postgres fixture's server is not running";
  QTemporaryDir dir;
  const QString sqlite = QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("fleet.sqlite"));
  fill(pg);
  fill(sqlite);

  FleetWindow from_postgres;
  ASSERT_TRUE(openThroughTheMenu(from_postgres, pg, {}));
  FleetWindow from_sqlite;
  ASSERT_EQ(from_sqlite.openDatabase(sqlite), QString());
  const auto a = rows(from_postgres), b = rows(from_sqlite);
  expectTheFiveVehicles(a);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(from_postgres.windowTitle().contains(pg)) << from_postgres.windowTitle().toStdString();
  // The views have the store's grouping field and features to choose.
  EXPECT_EQ(from_postgres.fieldChoice()->currentText(), QStringLiteral("region"));
  EXPECT_EQ(from_postgres.featureChoice()->currentText(), QStringLiteral("distance_km"));
}

TEST(FleetWindowStores, ThePasswordGoesIntoTheUrlAndNeverIntoAMessage) {
  FleetDatabaseDialog dialog;
  dialog.urlEdit()->setText(QStringLiteral("postgresql://nobody@127.0.0.1:1/none"));
  dialog.passwordEdit()->setText(QStringLiteral("s3cr/t@x"));
  const QString url = dialog.url();
  EXPECT_EQ(QUrl(url).password(), QStringLiteral("s3cr/t@x"));
  EXPECT_EQ(fleetUrlWithoutPassword(url), QStringLiteral("postgresql://nobody@127.0.0.1:1/none"));
  // The server unreachable.
  FleetWindow window;
  const QString error = window.openDatabase(url);
  EXPECT_TRUE(error.startsWith(QStringLiteral("postgresql://nobody@127.0.0.1:1/none: cannot open"))) << error.toStdString();
  EXPECT_FALSE(error.contains(QStringLiteral("s3cr"))) << error.toStdString();
  EXPECT_FALSE(error.contains(QStringLiteral("%2F"))) << error.toStdString();
}

TEST(FleetWindowStores, AStoreOfAnotherSchemaVersionIsNamedWithoutItsPassword) {
  const QString pg = freshPostgresDatabase();
  ASSERT_FALSE(pg.isEmpty()) << "the fleet_postgres fixture's server is not running";
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("fleet-window-test-old"));
    const QUrl u(pg);
    db.setHostName(u.host());
    db.setPort(u.port());
    db.setUserName(u.userName());
    db.setDatabaseName(u.path().mid(1));
    ASSERT_TRUE(db.open());
    QSqlQuery q(db);
    ASSERT_TRUE(q.exec(QStringLiteral("CREATE TABLE fleet_meta (key VARCHAR(200) PRIMARY KEY, value TEXT NOT NULL)")));
    ASSERT_TRUE(q.exec(QStringLiteral("INSERT INTO fleet_meta VALUES ('schema_version', '7')")));
    db.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("fleet-window-test-old"));
  FleetDatabaseDialog dialog;
  dialog.urlEdit()->setText(pg);
  dialog.passwordEdit()->setText(QStringLiteral("unused-secret"));  // trust authentication
  FleetWindow window;
  const QString error = window.openDatabase(dialog.url());
  EXPECT_TRUE(error.startsWith(pg + QStringLiteral(": a fleet store of schema version 7"))) << error.toStdString();
  EXPECT_FALSE(error.contains(QStringLiteral("unused-secret"))) << error.toStdString();
  EXPECT_EQ(window.vehicleTable()->rowCount(), 0);
}

TEST(FleetWindowStores, AnEmptyDatabaseIsNotMadeAStore) {
  const QString pg = freshPostgresDatabase();
  ASSERT_FALSE(pg.isEmpty()) << "the fleet_postgres fixture's server is not running";
  FleetWindow window;
  const QString error = window.openDatabase(pg);
  EXPECT_TRUE(error.startsWith(pg + QStringLiteral(": not a fleet store"))) << error.toStdString();
  // Nothing was created: a writable open still finds no profiles and makes the schema.
  FleetStore store(pg);
  EXPECT_EQ(store.profileCount(), 0);
}

TEST(FleetWindowStores, AReadOnlyStoreFileShowsTheWholeStoreAndRefusesASplit) {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("fleet.sqlite"));
  fill(QStringLiteral("sqlite:") + file);
  ASSERT_TRUE(QFile::setPermissions(file, QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther));
  const QByteArray before = [&] {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex() : QByteArray();
  }();
  ASSERT_FALSE(before.isEmpty());

  // The whole store (--all, "scope": "store") from a fleet.json, and from the URL.
  const QString store_url = QStringLiteral("sqlite:") + file;
  const QString json = dir.filePath(QStringLiteral("fleet.json"));
  {
    QFile out(json);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    const QJsonObject fleet{{QStringLiteral("schema"), QStringLiteral("ridescope.fleet/1")},
                            {QStringLiteral("scope"), QStringLiteral("store")},
                            {QStringLiteral("store"), store_url}};
    out.write(QJsonDocument(fleet).toJson());
  }
  FleetWindow window;
  ASSERT_EQ(window.open(json), QString());
  expectTheFiveVehicles(rows(window));
  FleetWindow by_url;
  ASSERT_EQ(by_url.openDatabase(QStringLiteral("sqlite:") + file), QString());
  expectTheFiveVehicles(rows(by_url));

  // A run of one of veh-1's two profiles: its group must be split, a write.
  {
    QFile out(json);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    const QJsonObject fleet{{QStringLiteral("schema"), QStringLiteral("ridescope.fleet/1")},
                            {QStringLiteral("scope"), QStringLiteral("run")},
                            {QStringLiteral("inputs_sha256"), QJsonArray{QStringLiteral("%1").arg(1, 64, 10, QLatin1Char('0'))}},
                            {QStringLiteral("store"), store_url}};
    out.write(QJsonDocument(fleet).toJson());
  }
  FleetWindow run;
  const QString error = run.open(json);
  EXPECT_TRUE(error.startsWith(QStringLiteral("sqlite:") + file + QStringLiteral(": opened read-only"))) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("split"))) << error.toStdString();

  // Not a byte of the file changed (as root the mode alone would not have stopped a write).
  QFile f(file);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex(), before);
  QFile::setPermissions(file, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

TEST(FleetWindowStores, ARunWhoseGroupsAreWholeNeedsNoWrite) {
  QTemporaryDir dir;
  const QString url = QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("fleet.sqlite"));
  fill(url);
  // Both of veh-2's profiles: one whole group, nothing to split.
  const FleetStore store(url, FleetStoreMode::ReadOnly);
  EXPECT_TRUE(store.readOnly());
  const auto v = store.vehicles(std::vector<std::string>{QStringLiteral("%1").arg(3, 64, 10, QLatin1Char('0')).toStdString(),
                                                        QStringLiteral("%1").arg(4, 64, 10, QLatin1Char('0')).toStdString()});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].vehicle_id, "veh-2");
  EXPECT_EQ(v[0].distance_mm, 20'000'000);
}

}  // namespace
