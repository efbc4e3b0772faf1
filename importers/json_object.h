#pragma once
// The JSON files' first step: the text parsed into its top-level object, or an ImportError
// that names the file and the line of the syntax error ("FILE:LINE: not JSON: …") or says
// the document is not an object ("FILE: not <what>: expected a JSON object"). And the text
// of the files that hold matrices, readable and small.

#include <QByteArray>
#include <QJsonObject>

#include <string>
#include <string_view>

namespace ridescope {

QJsonObject parseJsonObject(std::string_view text, const std::string& source, std::string_view what);

// `object` as JSON text, indented like QJsonDocument::Indented, except that an array of
// numbers, strings, booleans or nulls stands on one line: a rainflow matrix is a line a row,
// not a line a cell (a ride's profile.json is about a tenth the size, and as quick to read).
// The values are written as QJsonDocument writes them, so the text parses to `object`.
QByteArray readableJson(const QJsonObject& object);

}  // namespace ridescope
