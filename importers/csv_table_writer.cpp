#include "importers/csv_table_writer.h"

#include "importers/atomic_file.h"

#include <charconv>
#include <cmath>

namespace ridescope {

void writeCsvTable(QIODevice& out, std::span<const double> t_s, std::span<const CsvColumn> columns) {
  std::string buffer = "t";
  for (const CsvColumn& c : columns) {
    buffer += ',';
    buffer += c.header;
  }
  buffer += '\n';
  auto flush = [&out, &buffer] {
    if (out.write(buffer.data(), static_cast<qint64>(buffer.size())) != static_cast<qint64>(buffer.size())) {
      throw WriteError(out.errorString().toStdString());
    }
    buffer.clear();
  };
  char number[32];
  auto append = [&buffer, &number](double y) {
    if (!std::isfinite(y)) return;  // a gap stays an empty cell
    const auto r = std::to_chars(number, number + sizeof number, y);
    buffer.append(number, r.ptr);
  };
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    append(t_s[k]);
    for (const CsvColumn& c : columns) {
      buffer += ',';
      const double y = k < c.values.size() ? c.values[k] : NAN;
      if (c.labels) {
        if (std::isfinite(y) && y >= 0.0 && static_cast<std::size_t>(y) < c.labels->size()) {
          buffer += (*c.labels)[static_cast<std::size_t>(y)];
        }
      } else {
        append(y);
      }
    }
    buffer += '\n';
    if (buffer.size() > (1u << 20)) flush();
  }
  flush();
}

}  // namespace ridescope
