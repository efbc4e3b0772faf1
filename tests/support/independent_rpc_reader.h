#pragma once
// An RPC III file as tests/data/rpc/read_rpc.py reads it: a reader of its own, written from
// the format description in Python's standard library, that shares nothing with ridescope's
// reader. Needs RIDESCOPE_PYTHON3 (the path of python3, empty where there is none) and
// RIDESCOPE_TEST_DATA_DIR; a test calls independentRpcReaderMissing() first and skips.

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>

#include <map>
#include <string>
#include <vector>

namespace ridescope::test {

struct IndependentRpcChannel {
  std::string desc;
  std::string units;
  double scale = 1.0;
  std::vector<double> values;
};

struct IndependentRpc {
  std::map<std::string, std::string> header;
  std::vector<IndependentRpcChannel> channels;
};

// Why the reader cannot run here, or empty.
inline std::string independentRpcReaderMissing() {
  const std::string python = RIDESCOPE_PYTHON3;
  return python.empty() ? "no python3" : std::string();
}

// The file read by read_rpc.py; a failed read is a test failure (and an empty result).
inline IndependentRpc readRpcIndependently(const QString& path) {
  QProcess p;
  p.start(QStringLiteral(RIDESCOPE_PYTHON3), {QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rpc/read_rpc.py"), path});
  IndependentRpc out;
  if (!p.waitForFinished(120'000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    ADD_FAILURE() << "read_rpc.py " << path.toStdString() << ": " << p.readAllStandardError().toStdString();
    return out;
  }
  QJsonParseError error;
  const QJsonObject doc = QJsonDocument::fromJson(p.readAllStandardOutput(), &error).object();
  if (error.error != QJsonParseError::NoError) {
    ADD_FAILURE() << "read_rpc.py printed no JSON: " << error.errorString().toStdString();
    return out;
  }
  for (const QJsonValue& r : doc[QStringLiteral("header")].toArray()) {
    out.header[r.toArray()[0].toString().toStdString()] = r.toArray()[1].toString().toStdString();
  }
  for (const QJsonValue& c : doc[QStringLiteral("channels")].toArray()) {
    IndependentRpcChannel channel;
    channel.desc = c[QStringLiteral("desc")].toString().toStdString();
    channel.units = c[QStringLiteral("units")].toString().toStdString();
    channel.scale = c[QStringLiteral("scale")].toDouble();
    for (const QJsonValue& v : c[QStringLiteral("values")].toArray()) channel.values.push_back(v.toDouble());
    out.channels.push_back(std::move(channel));
  }
  return out;
}

}  // namespace ridescope::test
