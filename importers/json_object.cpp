#include "importers/json_object.h"

#include "importers/import_error.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>

namespace ridescope {

QJsonObject parseJsonObject(std::string_view text, const std::string& source, std::string_view what) {
  QJsonParseError error;
  const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray(text.data(), static_cast<qsizetype>(text.size())), &error);
  if (error.error != QJsonParseError::NoError) {
    const std::size_t offset = std::min(error.offset < 0 ? 0 : static_cast<std::size_t>(error.offset), text.size());
    const auto line = 1 + static_cast<std::size_t>(
                              std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    throw ImportError(source, line, "not JSON: " + error.errorString().toStdString());
  }
  if (!doc.isObject()) throw ImportError(source, "not " + std::string(what) + ": expected a JSON object");
  return doc.object();
}

}  // namespace ridescope
