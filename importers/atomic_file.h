#pragma once
// Writing a file so that it is either whole or not there: into a temporary file beside it,
// renamed over the target only when everything was written.

#include <QByteArray>
#include <QIODevice>
#include <QString>

#include <functional>
#include <stdexcept>

namespace ridescope {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Calls `write` with the open temporary file, then commits it to `path`. Throws WriteError
// naming the path (and leaves nothing behind) if the file cannot be written or `write`
// throws.
void writeFileAtomically(const QString& path, const std::function<void(QIODevice&)>& write);
void writeFileAtomically(const QString& path, const QByteArray& bytes);

}  // namespace ridescope
