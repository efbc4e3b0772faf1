#include "widgets/estimator_views.h"

#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <QLabel>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QCPAxisRect* addRect(QCustomPlot* plot, int row, const QString& y_label) {
  return loadview::addLegendRect(plot, row, y_label);
}

QCPGraph* addGraph(QCPAxisRect* rect, const QString& name, const QPen& pen) {
  return loadview::addLegendGraph(rect, name, pen);
}

void removeFromLegend(QCPGraph* g) {
  if (auto* legend = qobject_cast<QCPLegend*>(g->keyAxis()->axisRect()->insetLayout()->elementAt(0))) {
    g->removeFromLegend(legend);
  }
}

// Every stride-th sample of x and f(k), NaN keys left out.
template <typename F>
void fill(QCPGraph* graph, const std::vector<double>& x, std::size_t stride, F f) {
  QVector<double> keys, values;
  keys.reserve(static_cast<qsizetype>(x.size() / stride + 1));
  values.reserve(keys.capacity());
  for (std::size_t k = 0; k < x.size(); k += stride) {
    if (!std::isfinite(x[k])) continue;
    keys.append(x[k]);
    values.append(f(k));
  }
  graph->setData(keys, values, true);
}

// A channel drawn as it is, on the view's x.
void fillChannel(QCPGraph* graph, const OpenRide& open, XAxisMode mode, const Channel* ch, double scale = 1.0) {
  graph->data()->clear();
  graph->setVisible(ch != nullptr);
  if (!ch) return;
  const std::vector<double> x = loadview::xsOf(open, mode, ch->time_s());
  const auto v = ch->values();
  fill(graph, x, loadview::strideFor(x.size()), [&v, scale](std::size_t k) { return scale * v[k]; });
}

double percentOf(double slope_rad) { return 100.0 * std::tan(slope_rad); }

}  // namespace

// --- EstimatorView ---------------------------------------------------------------------------

EstimatorView::EstimatorView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides), cursor_x_(kNaN), plot_(new QCustomPlot(this)),
      placeholder_(new QLabel(this)) {
  plot_->plotLayout()->clear();
  plot_->setAutoAddPlottableToLegend(false);  // each rect has its own legend
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setMinimumHeight(160);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  placeholder_->setEnabled(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(placeholder_);
  layout->addWidget(plot_, 1);
  if (plots_) {
    mode_ = plots_->xAxisMode();
    connect(plots_, &PlotArea::cursorMoved, this, &EstimatorView::followCursor);
    connect(plots_, &PlotArea::selectionChanged, this, &EstimatorView::followRange);
    connect(plots_, &PlotArea::selectionCleared, this, &EstimatorView::followRange);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id != ride_id_) return;
      followRange();
      followCursor();
    });
    connect(plots_, &PlotArea::xAxisModeChanged, this, [this](XAxisMode mode) {
      mode_ = mode;
      refresh();
    });
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
}

void EstimatorView::setRide(int ride_id) {
  ride_id_ = ride_id;
  refresh();
}

QCPItemStraightLine* EstimatorView::cursorLine(int rect) const { return cursors_.value(rect, nullptr); }

QString EstimatorView::placeholderText() const { return placeholder_->isVisible() ? placeholder_->text() : QString(); }

void EstimatorView::setPlaceholder(const QString& text) {
  placeholder_->setText(text);
  placeholder_->setVisible(!text.isEmpty());
  plot_->setVisible(text.isEmpty());
}

void EstimatorView::addCursorRect(QCPAxisRect* rect) {
  rects_.append(rect);
  bands_.append(loadview::makeRangeBand(plot_, rect, QColor(30, 120, 230, 28)));
  cursors_.append(loadview::makeCursorLine(plot_, rect));
  // The rects share x: zooming or panning one moves the others.
  connect(rect->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
          [this, rect](const QCPRange& range) {
            for (QCPAxisRect* other : std::as_const(rects_)) {
              if (other != rect && other->axis(QCPAxis::atBottom)->range() != range) {
                other->axis(QCPAxis::atBottom)->setRange(range);
              }
            }
          });
}

void EstimatorView::fitX() {
  bool found = false;
  QCPRange all;
  for (int i = 0; i < plot_->plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot_->plottable(i);
    bool ok = false;
    const QCPRange r = p->getKeyRange(ok);
    if (!ok || !p->visible()) continue;
    all = found ? QCPRange(std::min(all.lower, r.lower), std::max(all.upper, r.upper)) : r;
    found = true;
  }
  if (!found || rects_.isEmpty()) return;
  rects_.front()->axis(QCPAxis::atBottom)->setRange(all);
}

double EstimatorView::fromPlotsX(double plots_x) const { return plots_ ? plots_->rideX(ride_id_, plots_x) : plots_x; }

QString EstimatorView::xAxisLabel() const {
  return mode_ == XAxisMode::Distance ? tr("Distance [m]") : tr("Time [s]");
}

void EstimatorView::refresh() {
  rebuild();
  // A rect whose x tick labels are hidden shares the x of the one below: no label either.
  for (QCPAxisRect* rect : std::as_const(rects_)) {
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    x->setLabel(x->tickLabels() ? xAxisLabel() : QString());
  }
  fitX();
  followRange();
  followCursor();
}

void EstimatorView::followCursor() {
  cursor_x_ = plots_ ? fromPlotsX(plots_->cursorX()) : kNaN;
  for (QCPItemStraightLine* line : std::as_const(cursors_)) loadview::placeCursorLine(line, cursor_x_);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void EstimatorView::followRange() {
  auto range = plots_ ? plots_->selection() : std::nullopt;
  if (range) range = QPair<double, double>(fromPlotsX(range->first), fromPlotsX(range->second));
  if (range && !(std::isfinite(range->first) && std::isfinite(range->second))) range.reset();
  for (QCPItemRect* band : std::as_const(bands_)) loadview::placeRangeBand(band, range);
  if (range && !rects_.isEmpty()) {
    const double lo = std::min(range->first, range->second), hi = std::max(range->first, range->second);
    const double margin = 0.1 * (hi - lo);
    rects_.front()->axis(QCPAxis::atBottom)->setRange(lo - margin, hi + margin);
  } else {
    fitX();
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

// --- SlopeView -------------------------------------------------------------------------------

SlopeView::SlopeView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : EstimatorView(plots, rides, parent) {
  setObjectName(QStringLiteral("SlopeView"));
  QCustomPlot* p = customPlot();
  slope_rect_ = addRect(p, 0, tr("Slope [%]"));
  elevation_rect_ = addRect(p, 1, tr("Elevation [m]"));
  auto* margins = new QCPMarginGroup(p);
  for (QCPAxisRect* r : {slope_rect_, elevation_rect_}) r->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  band_hi_ = addGraph(slope_rect_, tr("±2σ"), Qt::NoPen);
  band_lo_ = addGraph(slope_rect_, QString(), Qt::NoPen);
  removeFromLegend(band_lo_);
  band_hi_->setBrush(QColor(31, 119, 180, 60));
  band_hi_->setChannelFillGraph(band_lo_);
  true_slope_ = addGraph(slope_rect_, tr("true slope"), QPen(QColor(40, 40, 40), 1.2, Qt::DashLine));
  slope_ = addGraph(slope_rect_, tr("estimated slope"), QPen(QColor(31, 119, 180), 1.5));
  altitude_ = addGraph(elevation_rect_, tr("GPS altitude"), QPen(QColor(255, 127, 14), 1.2));
  true_elevation_ = addGraph(elevation_rect_, tr("from true slope"), QPen(QColor(40, 40, 40), 1.2, Qt::DashLine));
  elevation_ = addGraph(elevation_rect_, tr("from estimated slope"), QPen(QColor(31, 119, 180), 1.5));
  addCursorRect(slope_rect_);
  addCursorRect(elevation_rect_);
  setRide(0);
}

void SlopeView::rebuild() {
  for (QCPGraph* g : {band_hi_, band_lo_, slope_, true_slope_, elevation_, altitude_, true_elevation_}) {
    g->data()->clear();
  }
  const OpenRide* open = rides() ? rides()->find(ride()) : nullptr;
  const Channel* est = open ? open->ride->find("slope_est") : nullptr;
  if (!est) {
    setPlaceholder(tr("Estimate the customer loads of a ride (Ride menu) to see its road slope and elevation"));
    return;
  }
  setPlaceholder(QString());
  const Ride& ride = *open->ride;
  const auto t = est->time_s();
  const auto a = est->values();
  const std::vector<double> x = loadview::xsOf(*open, xAxisMode(), t);
  const std::size_t stride = loadview::strideFor(x.size());
  fill(slope_, x, stride, [&a](std::size_t k) { return percentOf(a[k]); });
  const Channel* sigma = ride.find("slope_est_sigma");
  band_hi_->setVisible(sigma != nullptr);
  band_lo_->setVisible(sigma != nullptr);
  if (sigma && sigma->size() == est->size()) {
    const auto s = sigma->values();
    fill(band_hi_, x, stride, [&](std::size_t k) { return percentOf(a[k] + 2.0 * s[k]); });
    fill(band_lo_, x, stride, [&](std::size_t k) { return percentOf(a[k] - 2.0 * s[k]); });
  }
  const Channel* truth = ride.find("true_slope");
  fillChannel(true_slope_, *open, xAxisMode(), truth, 1.0);
  if (truth) {  // as a grade in %
    for (auto it = true_slope_->data()->begin(); it != true_slope_->data()->end(); ++it) it->value = percentOf(it->value);
  }

  // Δh = ∫ sin α ds with ds = v dt (trapezoids), of the estimate and, on a simulated ride,
  // of the true slope, both started at the GPS altitude of the first sample (Figure 2.10).
  // (true_zr is the road's unevenness under the wheel, not the terrain: it is not used.)
  const Channel* alt = ride.find("alt");
  fillChannel(altitude_, *open, xAxisMode(), alt);
  true_elevation_->setVisible(truth != nullptr);
  if (const Channel* v = ride.find("v")) {
    const std::vector<double> speed = loadview::resampled(*v, t);
    double h0 = 0.0;
    if (alt) {
      const auto values = alt->values();
      const auto first = std::find_if(values.begin(), values.end(), [](double y) { return std::isfinite(y); });
      const double at_start = loadview::valueAt(*alt, t.front());
      h0 = std::isfinite(at_start) ? at_start : (first != values.end() ? *first : 0.0);
    }
    auto integrate = [&](const std::vector<double>& slope) {
      std::vector<double> h(t.size(), kNaN);
      double z = h0;
      if (!t.empty()) h[0] = z;
      for (std::size_t k = 1; k < t.size(); ++k) {
        const double ds = 0.5 * (speed[k] + speed[k - 1]) * (t[k] - t[k - 1]);
        const double dh = 0.5 * (std::sin(slope[k]) + std::sin(slope[k - 1])) * ds;
        if (std::isfinite(dh)) z += dh;
        h[k] = z;
      }
      return h;
    };
    const std::vector<double> elevation = integrate(std::vector<double>(a.begin(), a.end()));
    fill(elevation_, x, stride, [&elevation](std::size_t k) { return elevation[k]; });
    if (truth) {
      const std::vector<double> true_h = integrate(loadview::resampled(*truth, t));
      fill(true_elevation_, x, stride, [&true_h](std::size_t k) { return true_h[k]; });
    }
  }
  for (QCPAxisRect* r : {slope_rect_, elevation_rect_}) {
    bool first = true;
    QCPRange y;
    for (QCPAbstractPlottable* g : r->plottables()) {
      bool ok = false;
      const QCPRange gy = g->getValueRange(ok);
      if (!ok) continue;
      y = first ? gy : QCPRange(std::min(y.lower, gy.lower), std::max(y.upper, gy.upper));
      first = false;
    }
    if (!first) r->axis(QCPAxis::atLeft)->setRange(y.lower - 0.05 * y.size(), y.upper + 0.05 * y.size());
  }
}

// --- MassView --------------------------------------------------------------------------------

MassView::MassView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : EstimatorView(plots, rides, parent) {
  setObjectName(QStringLiteral("MassView"));
  QCustomPlot* p = customPlot();
  QCPAxisRect* rect = addRect(p, 0, tr("Mass [kg]"));
  rect->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);  // the estimate runs high
  QCPAxis* shade_axis = rect->axis(QCPAxis::atRight);
  shade_axis->setRange(0.0, 1.0);
  shade_axis->setVisible(false);
  paused_ = new QCPGraph(rect->axis(QCPAxis::atBottom), shade_axis);
  paused_->setName(tr("estimator paused"));
  paused_->setLineStyle(QCPGraph::lsStepLeft);
  paused_->setPen(Qt::NoPen);
  paused_->setBrush(QColor(150, 150, 150, 50));
  if (auto* legend = qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(0))) paused_->addToLegend(legend);
  band_hi_ = addGraph(rect, tr("±5 % of true mass"), Qt::NoPen);
  band_lo_ = addGraph(rect, QString(), Qt::NoPen);
  removeFromLegend(band_lo_);
  band_hi_->setBrush(QColor(44, 160, 44, 60));
  band_hi_->setChannelFillGraph(band_lo_);
  true_mass_ = addGraph(rect, tr("true mass"), QPen(QColor(40, 40, 40), 1.2, Qt::DashLine));
  mass_ = addGraph(rect, tr("estimated mass"), QPen(QColor(31, 119, 180), 1.5));
  converged_line_ = loadview::makeCursorLine(p, rect);
  converged_line_->setPen(QPen(QColor(44, 160, 44), 1.5, Qt::DashDotLine));
  converged_label_ = new QCPItemText(p);
  converged_label_->setClipAxisRect(rect);
  converged_label_->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  converged_label_->position->setAxisRect(rect);
  converged_label_->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  converged_label_->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  converged_label_->setColor(QColor(30, 110, 30));
  converged_label_->setPadding(QMargins(4, 0, 0, 2));
  converged_label_->setVisible(false);
  addCursorRect(rect);
  setRide(0);
}

void MassView::rebuild() {
  for (QCPGraph* g : {band_hi_, band_lo_, mass_, true_mass_, paused_}) g->data()->clear();
  paused_intervals_.clear();
  converged_x_.reset();
  converged_line_->setVisible(false);
  converged_label_->setVisible(false);
  const OpenRide* open = rides() ? rides()->find(ride()) : nullptr;
  const Channel* est = open ? open->ride->find("mass_est") : nullptr;
  if (!est) {
    setPlaceholder(tr("Estimate the customer loads of a ride (Ride menu) to see how its mass estimate converges"));
    return;
  }
  setPlaceholder(QString());
  const Ride& ride = *open->ride;
  const std::vector<double> x = loadview::xsOf(*open, xAxisMode(), est->time_s());
  const auto m = est->values();
  fill(mass_, x, loadview::strideFor(x.size()), [&m](std::size_t k) { return m[k]; });

  // The truth and its ±5 % band, kept exact at every change of the true mass (it is
  // piecewise constant: a passenger gets on).
  const Channel* truth = ride.find("true_mass");
  true_mass_->setVisible(truth != nullptr);
  band_hi_->setVisible(truth != nullptr);
  band_lo_->setVisible(truth != nullptr);
  if (truth) {
    const auto tv = truth->values();
    const std::vector<double> tx = loadview::xsOf(*open, xAxisMode(), truth->time_s());
    const std::size_t stride = loadview::strideFor(tx.size());
    QVector<double> keys, mid, hi, lo;
    for (std::size_t k = 0; k < tx.size(); ++k) {
      const bool change = k == 0 || k + 1 == tx.size() || tv[k] != tv[k - 1] || tv[k] != tv[k + 1];
      if (!std::isfinite(tx[k]) || (!change && k % stride != 0)) continue;
      keys.append(tx[k]);
      mid.append(tv[k]);
      hi.append(1.05 * tv[k]);
      lo.append(0.95 * tv[k]);
    }
    true_mass_->setData(keys, mid, true);
    band_hi_->setData(keys, hi, true);
    band_lo_->setData(keys, lo, true);
  }

  // Shading where mass_active is 0: exact intervals, drawn as a step from 0 to 1.
  if (const Channel* active = ride.find("mass_active")) {
    const auto av = active->values();
    const std::vector<double> ax = loadview::xsOf(*open, xAxisMode(), active->time_s());
    std::optional<double> start;
    for (std::size_t k = 0; k < av.size(); ++k) {
      const bool paused = av[k] == 0.0;
      if (paused && !start) start = ax[k];
      if (!paused && start) {
        paused_intervals_.append({*start, ax[k]});
        start.reset();
      }
    }
    if (start && !ax.empty()) paused_intervals_.append({*start, ax.back()});
    QVector<double> keys, values;
    if (!ax.empty()) {
      keys.append(ax.front());
      values.append(0.0);
    }
    for (const auto& [x0, x1] : std::as_const(paused_intervals_)) {
      keys.append(x0);
      values.append(1.0);
      keys.append(x1);
      values.append(0.0);
    }
    paused_->setData(keys, values, true);
  }
  if (const Channel* converged = ride.find("mass_converged")) {
    const auto cv = converged->values();
    for (std::size_t k = 0; k < cv.size(); ++k) {
      if (cv[k] != 1.0) continue;
      const double t = converged->time_s()[k];
      converged_x_ = loadview::xOf(*open, xAxisMode(), t);
      loadview::placeCursorLine(converged_line_, *converged_x_);
      converged_label_->position->setCoords(*converged_x_, 0.0);
      converged_label_->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
      converged_label_->position->setCoords(*converged_x_, 1.0);
      converged_label_->setText(tr("converged after %1 min").arg((t - est->time_s().front()) / 60.0, 0, 'f', 1));
      converged_label_->setVisible(true);
      break;
    }
  }
  bool ok = false;
  QCPRange y = mass_->getValueRange(ok);
  if (truth) {
    bool ok_b = false;
    const QCPRange b = band_hi_->getValueRange(ok_b);
    const QCPRange c = band_lo_->getValueRange(ok_b);
    if (ok_b) y = QCPRange(std::min({y.lower, b.lower, c.lower}), std::max({y.upper, b.upper, c.upper}));
  }
  if (ok) mass_->valueAxis()->setRange(y.lower - 0.05 * y.size(), y.upper + 0.08 * y.size());
}

}  // namespace ridescope
