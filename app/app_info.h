#pragma once
// Name and version of the product, as written into every profile and report.

#include <QString>

namespace ridescope {

QString softwareVersion();  // "0.1.0" from the project version

}  // namespace ridescope
