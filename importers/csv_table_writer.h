#pragma once
// Writing a table of channels as CSV: a header row, then one row per time stamp; numbers in
// their shortest exact form, a gap (NaN) as an empty cell, categorical channels as their
// labels. What series.csv, ride.csv and truth.csv have in common.

#include <QIODevice>

#include <span>
#include <string>
#include <vector>

namespace ridescope {

struct CsvColumn {
  std::string header;
  std::span<const double> values;                   // one per time stamp
  const std::vector<std::string>* labels = nullptr; // a categorical column: value k is labels[k]
};

// Throws WriteError when the device refuses the bytes.
void writeCsvTable(QIODevice& out, std::span<const double> t_s, std::span<const CsvColumn> columns);

}  // namespace ridescope
