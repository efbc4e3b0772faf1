#pragma once
// A small parser for the subcommands' arguments: positionals, `--name value` options and
// `--flag` switches. Anything else is a usage error that names the argument.

#include <QMap>
#include <QSet>
#include <QString>
#include <QStringList>

#include <optional>

namespace ridescope::cli {

struct ArgumentSpec {
  QSet<QString> options;  // take a value: "--out"
  QSet<QString> flags;    // take none: "--json"
};

struct Arguments {
  QStringList positionals;
  QMap<QString, QString> options;
  QSet<QString> flags;

  bool has(const QString& name) const { return flags.contains(name) || options.contains(name); }
  QString value(const QString& name, const QString& fallback = {}) const { return options.value(name, fallback); }
};

// nullopt with `error` set when an argument is unknown or an option lacks its value.
std::optional<Arguments> parseArguments(const QStringList& args, const ArgumentSpec& spec, QString& error);

}  // namespace ridescope::cli
