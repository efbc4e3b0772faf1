#include "app/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace ridescope {

bool installTranslations(QCoreApplication& app, const QString& language) {
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  const bool english = locale.language() == QLocale::English || locale.language() == QLocale::C;
  auto* ours = new QTranslator(&app);
  // English is the source language; its file only carries the plural forms.
  if (!ours->load(english ? QLocale(QLocale::English) : locale, QStringLiteral("ridescope"), QStringLiteral("_"),
                  QStringLiteral(":/i18n"))) {
    delete ours;
    return english;
  }
  QCoreApplication::installTranslator(ours);
  if (english) return true;
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
  } else {
    delete qt;
  }
  return true;
}

}  // namespace ridescope
