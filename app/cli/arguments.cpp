#include "app/cli/arguments.h"

namespace ridescope::cli {

std::optional<Arguments> parseArguments(const QStringList& args, const ArgumentSpec& spec, QString& error) {
  Arguments out;
  for (qsizetype i = 0; i < args.size(); ++i) {
    const QString& a = args[i];
    if (!a.startsWith(QLatin1String("--")) || a == QLatin1String("--")) {
      out.positionals.append(a);
      continue;
    }
    QString name = a;
    QString value;
    bool inline_value = false;
    if (const qsizetype eq = a.indexOf(QLatin1Char('=')); eq > 0) {
      name = a.left(eq);
      value = a.mid(eq + 1);
      inline_value = true;
    }
    if (spec.flags.contains(name) && !inline_value) {
      out.flags.insert(name);
    } else if (spec.options.contains(name)) {
      if (!inline_value) {
        if (i + 1 >= args.size()) {
          error = QStringLiteral("option %1 needs a value").arg(name);
          return std::nullopt;
        }
        value = args[++i];
      }
      out.options.insert(name, value);
    } else {
      error = QStringLiteral("unknown option %1").arg(name);
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace ridescope::cli
