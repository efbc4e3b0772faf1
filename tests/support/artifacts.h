#pragma once
// Where the GUI tests leave their screenshots for a person to look at: <build>/artifacts.

#include <QDir>
#include <QString>

namespace ridescope {

// The path of `name` in the artifacts folder, which is made if it is missing.
inline QString testArtifact(const QString& name) {
  const QString dir = QStringLiteral(RIDESCOPE_BINARY_DIR "/artifacts");
  QDir().mkpath(dir);
  return dir + QLatin1Char('/') + name;
}

}  // namespace ridescope
