#pragma once
// How the views write a number: a fixed count of significant digits in plain decimals
// (so a value read at a moving cursor keeps its width), scientific only far from unity.

#include <QLocale>
#include <QString>

namespace ridescope {

// "—" for NaN and infinities.
QString formatSignificant(double value, const QLocale& locale, int digits = 4);

// The text shown for a missing value.
QString missingValueText();

}  // namespace ridescope
