#pragma once
// QCustomPlot's header spells `signals` and `slots` as keywords, which the house turns off
// (QT_NO_SIGNALS_SLOTS_KEYWORDS). Include it through here only.

#ifndef signals
#define signals Q_SIGNALS
#define RIDESCOPE_QCP_UNDEF_SIGNALS
#endif
#ifndef slots
#define slots Q_SLOTS
#define RIDESCOPE_QCP_UNDEF_SLOTS
#endif

#include <qcustomplot.h>

#ifdef RIDESCOPE_QCP_UNDEF_SIGNALS
#undef signals
#undef RIDESCOPE_QCP_UNDEF_SIGNALS
#endif
#ifdef RIDESCOPE_QCP_UNDEF_SLOTS
#undef slots
#undef RIDESCOPE_QCP_UNDEF_SLOTS
#endif
