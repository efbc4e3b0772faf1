// The German translation is built, embedded, loads, and is complete.

#include "app/translations.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTranslator>

TEST(Translations, GermanLoadsAndTranslatesTheMenus) {
  ASSERT_TRUE(QFile::exists(QStringLiteral(":/i18n/ridescope_de.qm")));
  QTranslator de;
  ASSERT_TRUE(de.load(QStringLiteral(":/i18n/ridescope_de.qm")));
  EXPECT_EQ(de.translate("ridescope::MainWindow", "&File"), QStringLiteral("&Datei"));
  EXPECT_EQ(de.translate("ridescope::MainWindow", "Channels"), QStringLiteral("Kanäle"));
  EXPECT_TRUE(ridescope::installTranslations(*QCoreApplication::instance(), QStringLiteral("de")));
  EXPECT_EQ(QCoreApplication::translate("ridescope::MainWindow", "&View"), QStringLiteral("&Ansicht"));
}

TEST(Translations, GermanIsComplete) {
  QFile ts(QStringLiteral(RIDESCOPE_SOURCE_DIR "/translations/ridescope_de.ts"));
  ASSERT_TRUE(ts.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(ts.readAll());
  const auto messages = text.count(QStringLiteral("<message"));
  EXPECT_GT(messages, 50);
  EXPECT_EQ(text.count(QStringLiteral("type=\"unfinished\"")), 0) << "untranslated messages in ridescope_de.ts";
  EXPECT_EQ(text.count(QStringLiteral("type=\"vanished\"")) + text.count(QStringLiteral("type=\"obsolete\"")), 0);
}
