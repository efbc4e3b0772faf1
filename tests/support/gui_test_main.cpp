// The shared main of every GUI test: a QApplication on the offscreen platform, Qt's test
// mode for standard paths, and settings in a temporary folder, so a test never touches the
// user's configuration or needs a display.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", QByteArrayLiteral("offscreen"));
  QStandardPaths::setTestModeEnabled(true);
  QTemporaryDir settings_dir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("ridescope-tests"));
  QApplication::setApplicationName(QStringLiteral("ridescope-tests"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
