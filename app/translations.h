#pragma once
// The user interface's languages: English (the source strings) and German, built from
// translations/*.ts and embedded under :/i18n.

#include <QString>

class QCoreApplication;

namespace ridescope {

// Installs the translation for `language` ("de", "en"; empty = the system's locale), with
// Qt's own strings for that language where Qt ships them. False when no translation of
// ours exists for it (English, the source language, is always there).
bool installTranslations(QCoreApplication& app, const QString& language);

}  // namespace ridescope
