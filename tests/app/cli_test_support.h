#pragma once
// The command-line tests run the real `ridescope` executable as a user would; these are the
// few things each of them needs.

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

namespace ridescope::test {

struct CommandRun {
  int status = -1;  // exit status; -1 when the process crashed or did not finish
  QString out;
  QString err;
};

// `ridescope ARGS...`, waited for at most timeout_ms.
inline CommandRun runRidescope(const QStringList& args, int timeout_ms = 120'000) {
  QProcess p;
  p.start(QStringLiteral(RIDESCOPE_EXECUTABLE), args);
  EXPECT_TRUE(p.waitForFinished(timeout_ms));
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

inline QJsonObject readJson(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  return QJsonDocument::fromJson(f.readAll()).object();
}

inline QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(text);
  return path;
}

}  // namespace ridescope::test
