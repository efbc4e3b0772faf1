#pragma once
// The JSON files' first step: the text parsed into its top-level object, or an ImportError
// that names the file and the line of the syntax error ("FILE:LINE: not JSON: …") or says
// the document is not an object ("FILE: not <what>: expected a JSON object").

#include <QJsonObject>

#include <string>
#include <string_view>

namespace ridescope {

QJsonObject parseJsonObject(std::string_view text, const std::string& source, std::string_view what);

}  // namespace ridescope
