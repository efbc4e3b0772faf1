#pragma once
// `series.csv` (profile.md): one row per sample of the analysis time base, `t` first, then
// the canonical input channels the analysis used, in SI units, then the estimates
// (slope_est, mass_est, the wheel forces, curve_id) and road_class as its letter A … H.
// A gap (or a window of unknown class) is an empty cell.

#include "ridescope/engine/analysis.h"

#include <QIODevice>

#include <string>
#include <vector>

namespace ridescope {

// The columns after `t`, in order: the canonical onboard channels of the series.
std::vector<std::string> seriesColumns(const AnalysisResult& result);

// Writes the whole table; numbers in their shortest exact form. Throws WriteError on a
// failed write.
void writeSeriesCsv(QIODevice& out, const AnalysisResult& result);

}  // namespace ridescope
