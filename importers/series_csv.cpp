#include "importers/series_csv.h"

#include "importers/atomic_file.h"
#include "ridescope/engine/channel_catalog.h"

#include <charconv>
#include <cmath>

namespace ridescope {

std::vector<std::string> seriesColumns(const AnalysisResult& result) {
  std::vector<std::string> out;
  for (const CanonicalChannel& c : canonicalChannels()) {
    if (c.group != ChannelGroup::Onboard || c.name == "t") continue;
    if (result.series.column(c.name)) out.emplace_back(c.name);
  }
  return out;
}

void writeSeriesCsv(QIODevice& out, const AnalysisResult& result) {
  const std::vector<std::string> names = seriesColumns(result);
  std::vector<const std::vector<double>*> columns;
  std::string buffer = "t";
  for (const std::string& n : names) {
    buffer += ',';
    buffer += n;
    columns.push_back(result.series.column(n));
  }
  buffer += '\n';
  auto flush = [&out, &buffer] {
    if (out.write(buffer.data(), static_cast<qint64>(buffer.size())) != static_cast<qint64>(buffer.size())) {
      throw WriteError("series.csv: " + out.errorString().toStdString());
    }
    buffer.clear();
  };
  char number[32];
  auto append = [&buffer, &number](double y) {
    if (!std::isfinite(y)) return;  // a gap stays an empty cell
    const auto r = std::to_chars(number, number + sizeof number, y);
    buffer.append(number, r.ptr);
  };
  const std::vector<double>& t = result.series.t_s;
  for (std::size_t k = 0; k < t.size(); ++k) {
    append(t[k]);
    for (const auto* column : columns) {
      buffer += ',';
      append((*column)[k]);
    }
    buffer += '\n';
    if (buffer.size() > (1u << 20)) flush();
  }
  flush();
}

}  // namespace ridescope
