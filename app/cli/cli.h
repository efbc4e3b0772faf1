#pragma once
// The headless face of `ridescope` (cli.md): one subcommand, no window, the same code as the
// GUI. Exit statuses: 0 done, 1 any other failure, 2 usage error, 3 bad input.

#include <QStringList>

#include <atomic>
#include <iosfwd>

namespace ridescope::cli {

enum ExitStatus : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitBadInput = 3 };

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

// True when `word` names a subcommand (or is --help / --version), i.e. runs headless.
bool isCommandLine(const QString& word);

// Whether the subcommand draws figures and so needs a QApplication (offscreen).
bool needsWidgets(const QString& command);

// Runs the subcommand in args[0] with the rest of args. `interrupted` is set by SIGINT.
int run(const QStringList& args, Streams streams, const std::atomic<bool>& interrupted);

}  // namespace ridescope::cli
