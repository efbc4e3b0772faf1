#include "importers/json_object.h"

#include "importers/import_error.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>

namespace ridescope {
namespace {

constexpr int kIndent = 4;  // QJsonDocument::Indented's

// A value that is no array or object, as QJsonDocument writes it.
QByteArray scalarText(const QJsonValue& v) {
  const QByteArray in_array = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
  return in_array.mid(1, in_array.size() - 2);
}

bool onOneLine(const QJsonArray& a) {
  return std::none_of(a.begin(), a.end(), [](const QJsonValue& v) { return v.isArray() || v.isObject(); });
}

void writeValue(QByteArray& out, const QJsonValue& v, int depth) {
  const QByteArray inner(kIndent * (depth + 1), ' ');
  if (v.isObject()) {
    const QJsonObject o = v.toObject();
    if (o.isEmpty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (it != o.begin()) out += ",\n";
      out += inner;
      out += scalarText(it.key());
      out += ": ";
      writeValue(out, it.value(), depth + 1);
    }
    out += '\n';
    out += QByteArray(kIndent * depth, ' ');
    out += '}';
  } else if (v.isArray()) {
    const QJsonArray a = v.toArray();
    if (onOneLine(a)) {
      out += QJsonDocument(a).toJson(QJsonDocument::Compact);
      return;
    }
    out += "[\n";
    for (qsizetype i = 0; i < a.size(); ++i) {
      if (i > 0) out += ",\n";
      out += inner;
      writeValue(out, a[i], depth + 1);
    }
    out += '\n';
    out += QByteArray(kIndent * depth, ' ');
    out += ']';
  } else {
    out += scalarText(v);
  }
}

}  // namespace

QByteArray readableJson(const QJsonObject& object) {
  QByteArray out;
  writeValue(out, object, 0);
  out += '\n';
  return out;
}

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
