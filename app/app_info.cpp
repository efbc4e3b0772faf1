#include "app/app_info.h"

namespace ridescope {

QString softwareVersion() { return QStringLiteral(RIDESCOPE_VERSION); }

}  // namespace ridescope
