#pragma once
// The parts of a PlotArea shared by its two source files (structure and input).

#include "widgets/plot_area.h"
#include "widgets/trace_legend_item.h"
#include "widgets/trace_series.h"

#include <memory>
#include <vector>

namespace ridescope {

struct PlotArea::Trace {
  std::unique_ptr<TraceSeries> series;
  QCPGraph* graph = nullptr;
  TraceLegendItem* legend_item = nullptr;
};

struct PlotArea::Pane {
  QCPAxisRect* rect = nullptr;
  QCPLegend* legend = nullptr;
  QCPItemStraightLine* cursor = nullptr;
  QCPItemRect* selection_band = nullptr;
  QCPItemRect* zoom_band = nullptr;
  std::vector<Trace> traces;
  int decimated_width = 0;  // pixel columns the graphs' data was reduced for

  QCPAxis* x() const { return rect->axis(QCPAxis::atBottom); }
  QCPAxis* y() const { return rect->axis(QCPAxis::atLeft); }
};

}  // namespace ridescope
