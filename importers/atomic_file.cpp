#include "importers/atomic_file.h"

#include <QSaveFile>

namespace ridescope {

void writeFileAtomically(const QString& path, const std::function<void(QIODevice&)>& write) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throw WriteError(path.toStdString() + ": cannot write: " + file.errorString().toStdString());
  }
  try {
    write(file);
  } catch (...) {
    file.cancelWriting();
    throw;
  }
  if (!file.commit()) {
    throw WriteError(path.toStdString() + ": cannot write: " + file.errorString().toStdString());
  }
}

void writeFileAtomically(const QString& path, const QByteArray& bytes) {
  writeFileAtomically(path, [&bytes, &path](QIODevice& out) {
    if (out.write(bytes) != bytes.size()) throw WriteError(path.toStdString() + ": short write");
  });
}

}  // namespace ridescope
