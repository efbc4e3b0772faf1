#include "importers/series_csv.h"

#include "importers/csv_table_writer.h"
#include "ridescope/engine/channel_catalog.h"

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
  std::vector<CsvColumn> columns;
  for (const std::string& n : seriesColumns(result)) columns.push_back({n, *result.series.column(n)});
  // road_class is categorical: its values 0 … 7 are written as the class letters A … H, a
  // sample of an unknown window or of no window as an empty cell (profile.md).
  // impact likewise: 0, 1, 2 as none, mild, severe.
  static const std::vector<std::string> kClassLabels(kRoadClassLabels.begin(), kRoadClassLabels.end());
  static const std::vector<std::string> kImpacts(kImpactLabels.begin(), kImpactLabels.end());
  for (const EstimatedSeries& e : result.estimates) {
    columns.push_back({e.name, e.values,
                       e.name == "road_class" ? &kClassLabels : e.name == "impact" ? &kImpacts : nullptr});
  }
  writeCsvTable(out, result.series.t_s, columns);
}

}  // namespace ridescope
