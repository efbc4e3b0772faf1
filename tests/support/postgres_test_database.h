#pragma once
// Databases on the private PostgreSQL server of the CTest fixture fleet_postgres
// (tests/support/postgres_server.sh). A test target that includes this defines
// RIDESCOPE_TEST_POSTGRES_DIR, the directory where the fixture leaves the server's URL.

#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QUrl>
#include <QUuid>

namespace ridescope::test {

// The URL of the fixture's server; empty when the fixture has not run.
inline QString postgresServer() {
  QFile f(QStringLiteral(RIDESCOPE_TEST_POSTGRES_DIR "/url"));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll()).trimmed();
}

// A fresh, empty database on the fixture's server, named `prefix` and a random suffix;
// its URL (empty when the fixture has not run).
inline QString freshPostgresDatabase(const QString& prefix) {
  const QString server = postgresServer();
  if (server.isEmpty()) return {};
  const QString name = prefix + QUuid::createUuid().toString(QUuid::Id128);
  const QString admin = QStringLiteral("postgres-test-admin");
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), admin);
    const QUrl u(server);
    db.setHostName(u.host());
    db.setPort(u.port());
    db.setUserName(u.userName());
    db.setDatabaseName(QStringLiteral("postgres"));
    EXPECT_TRUE(db.open());
    QSqlQuery q(db);
    EXPECT_TRUE(q.exec(QStringLiteral("CREATE DATABASE ") + name));
    db.close();
  }
  QSqlDatabase::removeDatabase(admin);
  QString url = server;
  url.replace(QRegularExpression(QStringLiteral("/[^/]*$")), QStringLiteral("/") + name);
  return url;
}

}  // namespace ridescope::test
