#include "widgets/load_view_support.h"

#include "widgets/ride_collection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope::loadview {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double xOf(const OpenRide& ride, XAxisMode mode, double t_s) {
  return mode == XAxisMode::Distance ? ride.distanceAt(t_s) : t_s;
}

double timeOf(const OpenRide& ride, XAxisMode mode, double x) {
  if (mode == XAxisMode::Time || !std::isfinite(x)) return x;
  const std::vector<double>& d = ride.distance_m;
  const std::vector<double>& t = ride.distance_t_s;
  if (d.empty()) return kNaN;
  const auto i = static_cast<std::size_t>(std::lower_bound(d.begin(), d.end(), x) - d.begin());
  if (i == 0) return t.front();
  if (i >= d.size()) return t.back();
  return d[i] > d[i - 1] ? t[i - 1] + (t[i] - t[i - 1]) * (x - d[i - 1]) / (d[i] - d[i - 1]) : t[i];
}

std::vector<double> xsOf(const OpenRide& ride, XAxisMode mode, std::span<const double> t_s) {
  if (mode == XAxisMode::Time) return {t_s.begin(), t_s.end()};
  std::vector<double> out(t_s.size(), kNaN);
  const std::vector<double>& d = ride.distance_m;
  const std::vector<double>& t = ride.distance_t_s;
  if (d.empty()) return out;
  std::size_t j = 0;  // both sorted: one pass
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const double tk = t_s[k];
    if (tk <= t.front()) {
      out[k] = d.front();
      continue;
    }
    while (j + 1 < t.size() && t[j + 1] < tk) ++j;
    if (j + 1 >= t.size()) {
      out[k] = d.back();
      continue;
    }
    out[k] = d[j] + (d[j + 1] - d[j]) * (tk - t[j]) / (t[j + 1] - t[j]);
  }
  return out;
}

std::pair<std::size_t, std::size_t> indexRange(std::span<const double> t_s, double t0, double t1) {
  if (t1 < t0) std::swap(t0, t1);
  const auto first = std::lower_bound(t_s.begin(), t_s.end(), t0);
  const auto last = std::upper_bound(first, t_s.end(), t1);
  return {static_cast<std::size_t>(first - t_s.begin()), static_cast<std::size_t>(last - t_s.begin())};
}

double valueAt(const Channel& channel, double t_s) {
  const auto t = channel.time_s();
  const auto v = channel.values();
  if (t.empty() || !std::isfinite(t_s) || t_s < t.front() || t_s > t.back()) return kNaN;
  const auto hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin());
  if (hi >= t.size()) return v.back();
  const std::size_t lo = hi - 1;
  if (channel.interpolation() == Interpolation::Step || t[hi] <= t[lo]) return v[lo];
  return v[lo] + (v[hi] - v[lo]) * (t_s - t[lo]) / (t[hi] - t[lo]);
}

std::vector<double> resampled(const Channel& channel, std::span<const double> t_s) {
  const auto t = channel.time_s();
  const auto v = channel.values();
  std::vector<double> out(t_s.size(), kNaN);
  if (t.empty()) return out;
  const bool step = channel.interpolation() == Interpolation::Step;
  std::size_t j = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const double tk = t_s[k];
    if (!(tk >= t.front() && tk <= t.back())) continue;
    while (j + 1 < t.size() && t[j + 1] <= tk) ++j;
    if (j + 1 >= t.size() || step || t[j + 1] <= t[j]) {
      out[k] = v[j];
    } else {
      out[k] = v[j] + (v[j + 1] - v[j]) * (tk - t[j]) / (t[j + 1] - t[j]);
    }
  }
  return out;
}

std::size_t strideFor(std::size_t samples, std::size_t max_points) {
  return std::max<std::size_t>(1, (samples + max_points - 1) / std::max<std::size_t>(1, max_points));
}

QCPItemStraightLine* makeCursorLine(QCustomPlot* plot, QCPAxisRect* rect) {
  auto* line = new QCPItemStraightLine(plot);
  line->setClipAxisRect(rect);
  for (QCPItemPosition* pos : {line->point1, line->point2}) {
    pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    pos->setAxisRect(rect);
    pos->setTypeX(QCPItemPosition::ptPlotCoords);
    pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  line->point1->setCoords(0.0, 0.0);
  line->point2->setCoords(0.0, 1.0);
  line->setPen(QPen(QColor(40, 40, 40), 1.0));
  line->setSelectable(false);
  line->setVisible(false);
  return line;
}

QCPItemRect* makeRangeBand(QCustomPlot* plot, QCPAxisRect* rect, const QColor& fill) {
  auto* band = new QCPItemRect(plot);
  band->setClipAxisRect(rect);
  for (QCPItemPosition* p : {band->topLeft, band->bottomRight}) {
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setAxisRect(rect);
    p->setTypeX(QCPItemPosition::ptPlotCoords);
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  band->setPen(Qt::NoPen);
  band->setBrush(fill);
  band->setSelectable(false);
  band->setVisible(false);
  return band;
}

QCPAxisRect* addLegendRect(QCustomPlot* plot, int row, const QString& y_label) {
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(row, 0, rect);
  rect->axis(QCPAxis::atLeft)->setLabel(y_label);
  rect->axis(QCPAxis::atLeft)->setNumberFormat(QStringLiteral("gb"));
  rect->axis(QCPAxis::atBottom)->setNumberFormat(QStringLiteral("gb"));
  rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(4);
  rect->setRangeDrag(Qt::Horizontal);
  rect->setRangeZoom(Qt::Horizontal);
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer(QStringLiteral("legend"));
  legend->setBrush(QColor(255, 255, 255, 210));
  legend->setBorderPen(QPen(QColor(180, 180, 180)));
  QFont f = plot->font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  legend->setFont(f);
  legend->setRowSpacing(0);
  return rect;
}

QCPLegend* legendOf(QCPAxisRect* rect) {
  return rect->insetLayout()->elementCount() > 0 ? qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(0))
                                                 : nullptr;
}

QCPLegend* legendInLayout(QCustomPlot* plot, QCPAxisRect* rect, int row, int column, int columns) {
  QCPLegend* legend = legendOf(rect);
  if (!legend) return nullptr;
  rect->insetLayout()->take(legend);
  if (columns > 0) {
    plot->plotLayout()->addElement(row, column, legend);
  } else {  // at the top of its cell, an empty element below takes the rest of the height
    auto* stack = new QCPLayoutGrid;
    plot->plotLayout()->addElement(row, column, stack);
    stack->addElement(0, 0, legend);
    stack->addElement(1, 0, new QCPLayoutElement(plot));
    stack->setRowStretchFactor(0, 0.001);
    stack->setRowSpacing(0);
  }
  legend->setWrap(columns);
  legend->setFillOrder(columns > 0 ? QCPLayoutGrid::foColumnsFirst : QCPLayoutGrid::foRowsFirst, true);
  legend->setColumnSpacing(12);
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setMargins(QMargins(4, 2, 4, 0));
  if (columns > 0) {
    plot->plotLayout()->setRowStretchFactor(row, 0.001);
  } else {
    plot->plotLayout()->setColumnStretchFactor(column, 0.001);
    legend->setLayer(QStringLiteral("legend"));
  }
  return legend;
}

QCPGraph* addLegendGraph(QCPAxisRect* rect, const QString& name, const QPen& pen) {
  auto* g = new QCPGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setName(name);
  g->setPen(pen);
  if (QCPLegend* legend = legendOf(rect)) g->addToLegend(legend);
  return g;
}

void placeCursorLine(QCPItemStraightLine* line, double x) {
  line->setVisible(std::isfinite(x));
  if (!std::isfinite(x)) return;
  line->point1->setCoords(x, 0.0);
  line->point2->setCoords(x, 1.0);
}

void placeRangeBand(QCPItemRect* band, const std::optional<QPair<double, double>>& range) {
  band->setVisible(range.has_value());
  if (!range) return;
  band->topLeft->setCoords(std::min(range->first, range->second), 0.0);
  band->bottomRight->setCoords(std::max(range->first, range->second), 1.0);
}

}  // namespace ridescope::loadview
