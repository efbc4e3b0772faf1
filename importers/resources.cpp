#include "importers/resources.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <filesystem>

namespace ridescope {
namespace {

// The folder of the running executable, empty when it cannot be told.
QString executableDir() {
  if (QCoreApplication::instance() != nullptr) return QCoreApplication::applicationDirPath();
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return QFile::decodeName(QByteArray::fromStdString(exe.parent_path().string()));
}

}  // namespace

std::string resourceDirectory(std::string_view kind) {
  const QString sub = QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()));
  const QByteArray from_environment = qgetenv("RIDESCOPE_RESOURCES");
  if (!from_environment.isEmpty()) {
    return QFile::encodeName(QDir(QFile::decodeName(from_environment)).filePath(sub)).toStdString();
  }
  const QString exe_dir = executableDir();
  if (!exe_dir.isEmpty()) {
    const QString installed = QDir::cleanPath(exe_dir + QStringLiteral("/../share/ridescope/") + sub);
    if (QFileInfo(installed).isDir()) return QFile::encodeName(installed).toStdString();
  }
  return std::string(RIDESCOPE_RESOURCE_DIR) + "/" + std::string(kind);
}

std::string sampleScenarioPath() { return resourceDirectory("scenarios") + "/sample_ride.json"; }

}  // namespace ridescope
