#include "widgets/value_format.h"

#include <cmath>

namespace ridescope {

QString missingValueText() { return QStringLiteral("\u2014"); }

QString formatSignificant(double value, const QLocale& locale, int digits) {
  if (!std::isfinite(value)) return missingValueText();
  if (value == 0.0) return locale.toString(0.0, 'f', digits - 1);
  const double magnitude = std::abs(value);
  if (magnitude < 1e-3 || magnitude >= 1e7) return locale.toString(value, 'g', digits);
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const int decimals = std::max(0, digits - 1 - exponent);
  return locale.toString(value, 'f', decimals);
}

}  // namespace ridescope
