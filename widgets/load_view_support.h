#pragma once
// What the load views (rainflow, slope, mass) share: the plots' x (time or distance) of a
// ride's samples and back, slices of a channel by time, and the cursor and range they follow.

#include "ridescope/engine/ride.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/trace.h"

#include <QColor>
#include <QPair>

#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace ridescope {

struct OpenRide;

namespace loadview {

// The x of time t in `mode`: t itself, or the distance travelled (NaN without `v`).
double xOf(const OpenRide& ride, XAxisMode mode, double t_s);
// The time at x: x itself, or the first time the ride has travelled x metres.
double timeOf(const OpenRide& ride, XAxisMode mode, double x);
// The x of every time in `t`.
std::vector<double> xsOf(const OpenRide& ride, XAxisMode mode, std::span<const double> t_s);

// The samples [first, last) of a sorted time base that lie in [t0, t1].
std::pair<std::size_t, std::size_t> indexRange(std::span<const double> t_s, double t0, double t1);

// A channel's value at time t (linear, or held for step channels); NaN outside it.
double valueAt(const Channel& channel, double t_s);
// The channel carried onto the times `t` (sorted), as valueAt does, in one pass.
std::vector<double> resampled(const Channel& channel, std::span<const double> t_s);

// Every k-th index so that about `max_points` remain (k >= 1).
std::size_t strideFor(std::size_t samples, std::size_t max_points = 8000);

// A vertical line across `rect` at x (the plots' cursor), hidden until placed.
QCPItemStraightLine* makeCursorLine(QCustomPlot* plot, QCPAxisRect* rect);
// A shaded band across the full height of `rect` between two x (the selected range).
QCPItemRect* makeRangeBand(QCustomPlot* plot, QCPAxisRect* rect, const QColor& fill);
void placeCursorLine(QCPItemStraightLine* line, double x);
void placeRangeBand(QCPItemRect* band, const std::optional<QPair<double, double>>& range);
// An axis rect in row `row` of the plot's layout with its own legend in its top right
// corner (x dragged and zoomed only), and a graph on it listed in that legend.
QCPAxisRect* addLegendRect(QCustomPlot* plot, int row, const QString& y_label);
QCPGraph* addLegendGraph(QCPAxisRect* rect, const QString& name, const QPen& pen);
QCPLegend* legendOf(QCPAxisRect* rect);
// Moves the rect's legend out of it into cell (row, column) of the plot's layout (above or
// beside the rect): a legend that never covers a curve. `columns` items to a line, or one
// item a line for 0. The cell takes no more room than the legend needs.
QCPLegend* legendInLayout(QCustomPlot* plot, QCPAxisRect* rect, int row, int column, int columns);

}  // namespace loadview
}  // namespace ridescope
