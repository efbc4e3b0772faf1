#include "widgets/plot_area.h"

#include "widgets/figure_export.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area_private.h"
#include "widgets/ride_collection.h"

#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Distinct on white, in the order traces receive them.
constexpr std::array<QRgb, 10> kPalette{0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd,
                                        0x8c564b, 0xe377c2, 0x17becf, 0xbcbd22, 0x7f7f7f};

const QString kCursorLayer = QStringLiteral("cursor");
const QString kBandLayer = QStringLiteral("bands");

void setBandX(QCPItemRect* band, double x0, double x1) {
  band->topLeft->setCoords(x0, 0.0);
  band->bottomRight->setCoords(x1, 1.0);
}

QCPItemRect* makeBand(QCustomPlot* plot, QCPAxisRect* rect, const QColor& fill) {
  auto* band = new QCPItemRect(plot);
  band->setLayer(kBandLayer);
  band->setClipAxisRect(rect);
  for (QCPItemPosition* p : {band->topLeft, band->bottomRight}) {
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setAxisRect(rect);
    p->setTypeX(QCPItemPosition::ptPlotCoords);
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  QColor edge = fill;
  edge.setAlpha(160);
  band->setPen(QPen(edge));
  band->setBrush(fill);
  band->setSelectable(false);
  band->setVisible(false);
  return band;
}

}  // namespace

PlotArea::PlotArea(const RideCollection* rides, QWidget* parent)
    : QWidget(parent), rides_(rides), plot_(new QCustomPlot(this)), hint_(new QLabel(this)),
      cursor_x_(kNaN) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  setFocusPolicy(Qt::StrongFocus);
  setAcceptDrops(true);

  plot_->setFocusPolicy(Qt::NoFocus);
  plot_->setInteractions({});
  plot_->setAutoAddPlottableToLegend(false);
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  plot_->plotLayout()->clear();  // no default axis rect and legend; panes come with addPlot
  plot_->plotLayout()->setRowSpacing(0);
  plot_->addLayer(kBandLayer, plot_->layer(QStringLiteral("main")), QCustomPlot::limBelow);
  plot_->addLayer(kCursorLayer, plot_->layer(QStringLiteral("overlay")), QCustomPlot::limAbove);
  cursor_layer_ = plot_->layer(kCursorLayer);
  cursor_layer_->setMode(QCPLayer::lmBuffered);
  margin_group_ = new QCPMarginGroup(plot_);
  plot_->installEventFilter(this);
  connect(plot_, &QCustomPlot::afterLayout, this, &PlotArea::onAfterLayout);

  hint_->setText(tr("Drag channels here from the channel browser"));
  hint_->setAlignment(Qt::AlignCenter);
  hint_->setAttribute(Qt::WA_TransparentForMouseEvents);
  hint_->setEnabled(false);

  if (rides_) {
    connect(rides_, &RideCollection::rideAdded, this, [this](int) { updateTraceNames(); });
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      offsets_.erase(id);
      removeTracesOfRide(id);
      updateTraceNames();
    });
  }
}

PlotArea::~PlotArea() = default;

int PlotArea::plotCount() const { return static_cast<int>(panes_.size()); }

PlotArea::Pane* PlotArea::pane(int index) const {
  if (index < 0 || index >= plotCount()) return nullptr;
  return panes_[static_cast<std::size_t>(index)].get();
}

const PlotArea::Trace* PlotArea::trace(int plot_index, int trace_index) const {
  const Pane* p = pane(plot_index);
  if (!p || trace_index < 0 || trace_index >= static_cast<int>(p->traces.size())) return nullptr;
  return &p->traces[static_cast<std::size_t>(trace_index)];
}

QCPAxisRect* PlotArea::axisRect(int plot_index) const {
  const Pane* p = pane(plot_index);
  return p ? p->rect : nullptr;
}

QCPGraph* PlotArea::graph(int plot_index, int trace_index) const {
  const Trace* t = trace(plot_index, trace_index);
  return t ? t->graph : nullptr;
}

const TraceSeries* PlotArea::traceSeries(int plot_index, int trace_index) const {
  const Trace* t = trace(plot_index, trace_index);
  return t ? t->series.get() : nullptr;
}

TraceLegendItem* PlotArea::legendItem(int plot_index, int trace_index) const {
  const Trace* t = trace(plot_index, trace_index);
  return t ? t->legend_item : nullptr;
}

int PlotArea::traceCount(int plot_index) const {
  const Pane* p = pane(plot_index);
  return p ? static_cast<int>(p->traces.size()) : 0;
}

int PlotArea::addPlot() {
  auto p = std::make_unique<Pane>();
  p->rect = new QCPAxisRect(plot_, true);
  plot_->plotLayout()->addElement(plotCount(), 0, p->rect);
  p->rect->setMarginGroup(QCP::msLeft | QCP::msRight, margin_group_);
  p->rect->setRangeDrag({});
  p->rect->setRangeZoom({});
  p->x()->setRange(x_range_);
  p->y()->setRange(-1.0, 1.0);
  QCPAxis* x_axis = p->x();
  connect(x_axis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
          [this, x_axis](const QCPRange& range) { onAxisXRangeChanged(x_axis, range); });

  p->legend = new QCPLegend;
  p->rect->insetLayout()->addElement(p->legend, Qt::AlignTop | Qt::AlignRight);
  p->legend->setLayer(cursor_layer_);
  p->legend->setBrush(QColor(255, 255, 255, 210));
  p->legend->setBorderPen(QPen(QColor(180, 180, 180)));
  p->legend->setIconSize(18, 10);
  p->legend->setVisible(false);

  p->cursor = new QCPItemStraightLine(plot_);
  p->cursor->setLayer(cursor_layer_);
  p->cursor->setClipAxisRect(p->rect);
  for (QCPItemPosition* pos : {p->cursor->point1, p->cursor->point2}) {
    pos->setAxes(p->x(), p->y());
    pos->setAxisRect(p->rect);
    pos->setTypeX(QCPItemPosition::ptPlotCoords);
    pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  p->cursor->setPen(QPen(QColor(40, 40, 40), 1.0));
  p->cursor->setSelectable(false);
  p->selection_band = makeBand(plot_, p->rect, QColor(30, 120, 230, 45));
  p->zoom_band = makeBand(plot_, p->rect, QColor(120, 120, 120, 60));

  panes_.push_back(std::move(p));
  Pane& added = *panes_.back();
  updateCursorItems();
  if (selection_) {
    added.selection_band->setVisible(true);
    setBandX(added.selection_band, selection_->first, selection_->second);
  }
  updateAxisDecorations();
  hint_->setVisible(false);
  requestReplot();
  return plotCount() - 1;
}

void PlotArea::removeTraceAt(Pane& p, std::size_t index) {
  Trace& t = p.traces[index];
  p.legend->removeItem(t.legend_item);
  plot_->removeGraph(t.graph);
  p.traces.erase(p.traces.begin() + static_cast<std::ptrdiff_t>(index));
  p.legend->setVisible(!p.traces.empty());
}

void PlotArea::removePlot(int index) {
  Pane* p = pane(index);
  if (!p) return;
  while (!p->traces.empty()) removeTraceAt(*p, p->traces.size() - 1);
  plot_->removeItem(p->cursor);
  plot_->removeItem(p->selection_band);
  plot_->removeItem(p->zoom_band);
  plot_->plotLayout()->remove(p->rect);  // deletes the rect, its axes and its legend
  plot_->plotLayout()->simplify();
  panes_.erase(panes_.begin() + index);
  updateAxisDecorations();
  hint_->setVisible(panes_.empty());
  requestReplot();
  Q_EMIT tracesChanged();
}

void PlotArea::clear() {
  const bool had_traces =
      std::any_of(panes_.begin(), panes_.end(), [](const auto& p) { return !p->traces.empty(); });
  {
    const QSignalBlocker blocker(this);
    while (!panes_.empty()) removePlot(plotCount() - 1);
  }
  next_colour_ = 0;
  clearSelection();
  if (had_traces) Q_EMIT tracesChanged();
}

QString PlotArea::traceLabel(const TraceSeries& series) const {
  if (rides_ && rides_->count() > 1) {
    if (const OpenRide* open = rides_->find(series.ref().ride_id)) return open->name % u": " % series.ref().channel;
  }
  return series.ref().channel;
}

bool PlotArea::addTrace(int plot_index, const TraceRef& ref) {
  if (!rides_ || plot_index < 0 || plot_index > plotCount()) return false;
  const OpenRide* open = rides_->find(ref.ride_id);
  if (!open || !open->ride) return false;
  const Channel* channel = open->ride->find(ref.channel.toStdString());
  if (!channel) return false;
  if (plot_index < plotCount()) {
    const Pane& existing = *pane(plot_index);
    if (std::any_of(existing.traces.begin(), existing.traces.end(),
                    [&](const Trace& t) { return t.series->ref() == ref; }))
      return true;
  }
  const bool first_trace =
      std::all_of(panes_.begin(), panes_.end(), [](const auto& p) { return p->traces.empty(); });
  if (plot_index == plotCount()) addPlot();
  Pane& p = *pane(plot_index);

  Trace t;
  t.series = std::make_unique<TraceSeries>(ref, open->ride, *channel);
  if (mode_ == XAxisMode::Distance) t.series->computeDistance(*open);
  t.graph = plot_->addGraph(p.x(), p.y());
  QPen pen(QColor::fromRgb(kPalette[static_cast<std::size_t>(next_colour_++) % kPalette.size()]));
  pen.setWidthF(1.0);
  pen.setCosmetic(true);
  if (t.series->drawnDashed()) pen.setStyle(Qt::DashLine);
  t.graph->setPen(pen);
  t.graph->setLineStyle(t.series->drawnAsSteps() ? QCPGraph::lsStepLeft : QCPGraph::lsLine);
  // The data is reduced to the pixel columns already; QCustomPlot's own sampling would
  // only cost time and drop the NaN points that keep gaps visible.
  t.graph->setAdaptiveSampling(false);
  t.graph->setName(traceLabel(*t.series) % u" [" % t.series->unit() % u']');
  t.legend_item = new TraceLegendItem(p.legend, t.graph);
  p.legend->addItem(t.legend_item);
  t.legend_item->setLayer(cursor_layer_);
  p.legend->setVisible(true);
  p.traces.push_back(std::move(t));

  if (first_trace) {
    fitAll();
  } else {
    fitY(p);
    refreshData(p);
  }
  updateAxisDecorations();
  updateLegendTexts();
  requestReplot();
  Q_EMIT tracesChanged();
  return true;
}

bool PlotArea::removeTrace(int plot_index, int trace_index) {
  Pane* p = pane(plot_index);
  if (!p || !trace(plot_index, trace_index)) return false;
  removeTraceAt(*p, static_cast<std::size_t>(trace_index));
  updateAxisDecorations();
  requestReplot();
  Q_EMIT tracesChanged();
  return true;
}

void PlotArea::removeTracesOfRide(int ride_id) {
  bool removed = false;
  for (auto& p : panes_) {
    for (std::size_t i = p->traces.size(); i-- > 0;) {
      if (p->traces[i].series->ref().ride_id != ride_id) continue;
      removeTraceAt(*p, i);
      removed = true;
    }
  }
  if (!removed) return;
  updateAxisDecorations();
  requestReplot();
  Q_EMIT tracesChanged();
}

QList<TraceRef> PlotArea::traces(int plot_index) const {
  QList<TraceRef> out;
  if (const Pane* p = pane(plot_index))
    for (const Trace& t : p->traces) out.append(t.series->ref());
  return out;
}

void PlotArea::updateTraceNames() {
  for (auto& p : panes_)
    for (Trace& t : p->traces) t.graph->setName(traceLabel(*t.series) % u" [" % t.series->unit() % u']');
  updateLegendTexts();
  requestReplot();
}

void PlotArea::updateAxisDecorations() {
  const QString x_label = mode_ == XAxisMode::Time ? tr("Time [s]") : tr("Distance [m]");
  for (std::size_t i = 0; i < panes_.size(); ++i) {
    Pane& p = *panes_[i];
    const bool bottom = i + 1 == panes_.size();
    p.x()->setTickLabels(bottom);
    p.x()->setLabel(bottom ? x_label : QString());
    QStringList units;
    for (const Trace& t : p.traces) {
      const QString unit = t.series->displayUnit();
      if (!unit.isEmpty() && !units.contains(unit)) units.append(unit);
    }
    p.y()->setLabel(units.join(QStringLiteral(", ")));
  }
}

// --- x range and decimation ------------------------------------------------------------

int PlotArea::pixelColumns(const Pane& p) const {
  const int laid_out = p.rect->width();
  if (laid_out > 8) return laid_out;
  return std::max(plot_->width() - 80, 400);  // before the first layout
}

void PlotArea::refreshData(Pane& p) {
  p.decimated_width = pixelColumns(p);
  const QCPRange range = p.x()->range();
  for (Trace& t : p.traces) {
    // A shifted ride: its own samples in the range moved back, drawn moved forth.
    const double shift = xOffset(t.series->ref().ride_id);
    QVector<QCPGraphData> data = t.series->reduced(mode_, range.lower - shift, range.upper - shift, p.decimated_width);
    if (shift != 0.0)
      for (QCPGraphData& d : data) d.key += shift;
    t.graph->data()->set(data, true);
  }
}

void PlotArea::refreshAllData() {
  for (auto& p : panes_) refreshData(*p);
}

void PlotArea::onAfterLayout() {
  // The widths are known only now; redo the reduction where a plot changed its width.
  for (auto& p : panes_)
    if (p->rect->width() > 8 && p->rect->width() != p->decimated_width) refreshData(*p);
}

void PlotArea::onAxisXRangeChanged(QCPAxis* axis, const QCPRange& range) {
  if (syncing_x_) return;
  syncing_x_ = true;
  x_range_ = range;
  for (auto& p : panes_)
    if (p->x() != axis) p->x()->setRange(range);
  syncing_x_ = false;
  refreshAllData();
  requestReplot();
  Q_EMIT xRangeChanged(range.lower, range.upper);
}

QPair<double, double> PlotArea::xRange() const { return {x_range_.lower, x_range_.upper}; }

void PlotArea::setXRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 0.0) {
    const double half = std::max(std::abs(lo) * 1e-9, 1e-9);
    lo -= half;
    hi += half;
  }
  if (panes_.empty()) {
    x_range_ = QCPRange(lo, hi);
    Q_EMIT xRangeChanged(lo, hi);
    return;
  }
  panes_.front()->x()->setRange(lo, hi);  // onAxisXRangeChanged links the others
}

void PlotArea::zoomX(double factor, double center) {
  if (!std::isfinite(factor) || factor <= 0.0 || !std::isfinite(center)) return;
  setXRange(center - (center - x_range_.lower) * factor, center + (x_range_.upper - center) * factor);
}

void PlotArea::fitY(Pane& p) {
  std::optional<QCPRange> extent;
  for (const Trace& t : p.traces) {
    const auto e = t.series->valueExtent();
    if (!e) continue;
    extent = extent ? QCPRange(std::min(extent->lower, e->lower), std::max(extent->upper, e->upper)) : *e;
  }
  if (!extent) {
    p.y()->setRange(-1.0, 1.0);
    return;
  }
  double pad = 0.05 * extent->size();
  if (pad <= 0.0) pad = std::max(0.5 * std::abs(extent->lower), 0.5);
  p.y()->setRange(extent->lower - pad, extent->upper + pad);
}

void PlotArea::fitAll() {
  std::optional<QCPRange> extent;
  for (auto& p : panes_) {
    fitY(*p);
    for (const Trace& t : p->traces) {
      auto e = t.series->xExtent(mode_);
      if (!e) continue;
      *e += xOffset(t.series->ref().ride_id);
      extent = extent ? QCPRange(std::min(extent->lower, e->lower), std::max(extent->upper, e->upper)) : *e;
    }
  }
  if (extent) {
    setXRange(extent->lower, extent->upper);
  } else {
    refreshAllData();
  }
  requestReplot();
}

void PlotArea::setXAxisMode(XAxisMode mode) {
  if (mode == mode_) return;
  // Carry the cursor over through the ride of the first trace.
  double cursor = kNaN;
  for (auto& p : panes_) {
    if (p->traces.empty() || !rides_ || !std::isfinite(cursor_x_)) continue;
    const int ride_id = p->traces.front().series->ref().ride_id;
    const OpenRide* open = rides_->find(ride_id);
    if (!open || open->distance_m.empty()) break;
    const RideOffset offset = rideOffset(ride_id);
    const double own_x = cursor_x_ - (mode == XAxisMode::Distance ? offset.time_s : offset.distance_m);
    if (mode == XAxisMode::Distance) {
      cursor = open->distanceAt(own_x) + offset.distance_m;
    } else {
      // The first time the ride is that far along, linear between samples.
      const std::vector<double>& d = open->distance_m;
      const std::vector<double>& t = open->distance_t_s;
      const auto i = static_cast<std::size_t>(std::lower_bound(d.begin(), d.end(), own_x) - d.begin());
      if (i == 0) {
        cursor = t.front();
      } else if (i == d.size()) {
        cursor = t.back();
      } else {
        cursor = d[i] > d[i - 1] ? t[i - 1] + (t[i] - t[i - 1]) * (own_x - d[i - 1]) / (d[i] - d[i - 1]) : t[i];
      }
      cursor += offset.time_s;
    }
    break;
  }
  mode_ = mode;
  if (mode_ == XAxisMode::Distance && rides_) {
    for (auto& p : panes_)
      for (Trace& t : p->traces)
        if (const OpenRide* open = rides_->find(t.series->ref().ride_id)) t.series->computeDistance(*open);
  }
  clearSelection();
  updateAxisDecorations();
  fitAll();
  setCursorX(cursor);
  Q_EMIT xAxisModeChanged(mode_);
}

// --- cursor, selection ---------------------------------------------------------------------

void PlotArea::updateCursorItems() {
  const bool visible = std::isfinite(cursor_x_);
  for (auto& p : panes_) {
    p->cursor->setVisible(visible);
    if (!visible) continue;
    p->cursor->point1->setCoords(cursor_x_, 0.0);
    p->cursor->point2->setCoords(cursor_x_, 1.0);
  }
}

QString PlotArea::cursorValueText(int plot_index, int trace_index) const {
  const Trace* t = trace(plot_index, trace_index);
  if (!t) return {};
  const double value = t->series->valueAt(mode_, cursor_x_ - xOffset(t->series->ref().ride_id));
  return traceLabel(*t->series) % u"  " % t->series->valueText(value, plot_->locale());
}

void PlotArea::updateLegendTexts() {
  bool relayout = false;
  for (std::size_t i = 0; i < panes_.size(); ++i) {
    Pane& p = *panes_[i];
    for (std::size_t j = 0; j < p.traces.size(); ++j)
      relayout |= p.traces[j].legend_item->setText(cursorValueText(static_cast<int>(i), static_cast<int>(j)));
  }
  redrawCursorLayer(relayout);
}

void PlotArea::redrawCursorLayer(bool relayout) {
  if (relayout || !plot_->isVisible()) {
    requestReplot();
  } else {
    cursor_layer_->replot();
  }
}

void PlotArea::setCursorX(double x) {
  cursor_x_ = x;
  updateCursorItems();
  updateLegendTexts();
  Q_EMIT cursorMoved(x);
}

void PlotArea::updateBands(QCPItemRect* Pane::*band, std::optional<QPair<double, double>> range) {
  for (auto& p : panes_) {
    QCPItemRect* item = (*p).*band;
    item->setVisible(range.has_value());
    if (range) setBandX(item, range->first, range->second);
  }
}

void PlotArea::setSelection(double x0, double x1) {
  if (!std::isfinite(x0) || !std::isfinite(x1)) return;
  if (x1 < x0) std::swap(x0, x1);
  selection_ = QPair<double, double>(x0, x1);
  updateBands(&Pane::selection_band, selection_);
  requestReplot();
  Q_EMIT selectionChanged(x0, x1);
}

void PlotArea::clearSelection() {
  if (!selection_) return;
  selection_.reset();
  updateBands(&Pane::selection_band, std::nullopt);
  requestReplot();
  Q_EMIT selectionCleared();
}

// --- comparing rides ---------------------------------------------------------------------

void PlotArea::setRideOffset(int ride_id, RideOffset offset) {
  if (rideOffset(ride_id) == offset) return;
  if (offset == RideOffset{}) {
    offsets_.erase(ride_id);
  } else {
    offsets_[ride_id] = offset;
  }
  refreshAllData();
  updateLegendTexts();
  requestReplot();
  Q_EMIT rideOffsetChanged(ride_id);
  Q_EMIT tracesChanged();  // what is read off the traces in a range changed
}

PlotArea::RideOffset PlotArea::rideOffset(int ride_id) const {
  const auto it = offsets_.find(ride_id);
  return it == offsets_.end() ? RideOffset{} : it->second;
}

double PlotArea::xOffset(int ride_id) const {
  const RideOffset offset = rideOffset(ride_id);
  return mode_ == XAxisMode::Time ? offset.time_s : offset.distance_m;
}

double PlotArea::rideX(int ride_id, double plot_x) const { return plot_x - xOffset(ride_id); }

double PlotArea::rideTime(int ride_id, double plot_x) const {
  const OpenRide* open = rides_ ? rides_->find(ride_id) : nullptr;
  if (!open) return kNaN;
  return loadview::timeOf(*open, mode_, rideX(ride_id, plot_x));
}

double PlotArea::plotX(int ride_id, double t_s) const {
  const OpenRide* open = rides_ ? rides_->find(ride_id) : nullptr;
  if (!open) return kNaN;
  return loadview::xOf(*open, mode_, t_s) + xOffset(ride_id);
}

QStringList PlotArea::replaceRide(int old_id, int new_id, const QHash<QString, QString>& renamed) {
  QList<QList<TraceRef>> plots;
  for (int p = 0; p < plotCount(); ++p) {
    QList<TraceRef> refs = traces(p);
    for (TraceRef& r : refs)
      if (r.ride_id == old_id) r = TraceRef{new_id, renamed.value(r.channel, r.channel)};
    plots.append(refs);
  }
  setRideOffset(new_id, rideOffset(old_id));
  clear();
  QStringList missing;
  for (const QList<TraceRef>& refs : std::as_const(plots)) {
    const int index = addPlot();
    for (const TraceRef& r : refs)
      if (!addTrace(index, r) && r.ride_id == new_id && !missing.contains(r.channel)) missing.append(r.channel);
  }
  fitAll();
  return missing;
}

// --- layout, export ------------------------------------------------------------------------

PlotLayout PlotArea::layout() const {
  PlotLayout out;
  out.x_axis = mode_;
  for (const auto& p : panes_) {
    QStringList channels;
    for (const Trace& t : p->traces) channels.append(t.series->ref().channel);
    out.plots.append(channels);
  }
  return out;
}

QStringList PlotArea::applyLayout(const PlotLayout& layout, int ride_id) {
  clear();
  setXAxisMode(layout.x_axis);
  QStringList missing;
  for (const QStringList& channels : layout.plots) {
    const int index = addPlot();
    for (const QString& channel : channels)
      if (!addTrace(index, TraceRef{ride_id, channel}) && !missing.contains(channel)) missing.append(channel);
  }
  fitAll();
  return missing;
}

bool PlotArea::exportImage(const QString& path, int width, int height) const {
  return exportFigure(plot_, path, QSize(width, height), tr("Ride plots")).isEmpty();
}

void PlotArea::requestReplot() { plot_->replot(QCustomPlot::rpQueuedReplot); }

void PlotArea::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  hint_->setGeometry(rect());
}

}  // namespace ridescope
