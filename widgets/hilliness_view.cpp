#include "widgets/hilliness_view.h"

#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const QColor kUphill(214, 39, 40);
const QColor kDownhill(31, 119, 180);
const QColor kTruth(40, 40, 40);

// y(x) on a sorted x (linear, held beyond the ends); NaN when empty.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || !std::isfinite(at)) return kNaN;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double x0 = x[i - 1], x1 = x[i];
  return x1 > x0 ? y[i - 1] + (y[i] - y[i - 1]) * (at - x0) / (x1 - x0) : y[i];
}

// The online counter of eq. 3.8–3.10 run over the slope samples, with the running totals
// after every sample.
struct Counted {
  std::vector<double> hp, hn;
  road::HillinessCounter counter;
};

Counted count(const std::vector<double>& x_m, std::span<const double> slope_rad, const road::HillinessTuning& tuning) {
  Counted out{{}, {}, road::HillinessCounter(tuning)};
  out.hp.resize(x_m.size());
  out.hn.resize(x_m.size());
  for (std::size_t k = 0; k < x_m.size(); ++k) {
    // The step the analysis feeds (analysis.cpp): the distance since the last sample.
    const double dx = k == 0 ? 0.0 : x_m[k] - x_m[k - 1];
    out.counter.step(std::isfinite(dx) ? dx : 0.0, slope_rad[k]);
    out.hp[k] = out.counter.hp_m();
    out.hn[k] = out.counter.hn_m();
  }
  out.counter.finish();
  return out;
}

void fillKm(QCPGraph* graph, const std::vector<double>& x_m, const std::vector<double>& y, double offset = 0.0) {
  const std::size_t stride = loadview::strideFor(x_m.size());
  QVector<double> keys, values;
  for (std::size_t k = 0; k < x_m.size(); k += stride) {
    if (!std::isfinite(x_m[k])) continue;
    keys.append(x_m[k] / 1000.0);
    values.append(y[k] + offset);
  }
  if (!x_m.empty() && (x_m.size() - 1) % stride != 0 && std::isfinite(x_m.back())) {  // the end exactly
    keys.append(x_m.back() / 1000.0);
    values.append(y.back() + offset);
  }
  graph->setData(keys, values, true);
}

// One bar per segment, at the middle of its scoring length (a shorter last segment keeps
// its slot).
void fillBars(QCPBars* bars, const std::vector<road::HillinessSegment>& segments, double length_m, bool uphill) {
  QVector<double> keys, values;
  for (const road::HillinessSegment& s : segments) {
    keys.append((s.start_m + 0.5 * length_m) / 1000.0);
    values.append(uphill ? s.Hp_m : s.Hn_m);
  }
  bars->setData(keys, values, true);
  bars->setWidth(0.8 * length_m / 1000.0);
}

QCPBars* addBars(QCPAxisRect* rect, const QPen& pen, const QBrush& brush) {
  auto* bars = new QCPBars(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  bars->setPen(pen);
  bars->setBrush(brush);
  bars->setWidthType(QCPBars::wtPlotCoords);
  return bars;
}

// A graph listed in the legend only while it is drawn.
void listWhileShown(QCPGraph* g, QCPLegend* legend, bool shown) {
  g->setVisible(shown);
  if (shown) {
    g->addToLegend(legend);
  } else {
    g->removeFromLegend(legend);
  }
}

void fitY(QCPAxisRect* rect, bool symmetric) {
  bool first = true;
  QCPRange y;
  for (QCPAbstractPlottable* g : rect->plottables()) {
    bool ok = false;
    const QCPRange gy = g->getValueRange(ok);
    if (!ok || !g->visible()) continue;
    y = first ? gy : QCPRange(std::min(y.lower, gy.lower), std::max(y.upper, gy.upper));
    first = false;
  }
  if (first) return;
  if (symmetric) {
    const double m = std::max({std::abs(y.lower), std::abs(y.upper), 1.0});
    y = QCPRange(-m, m);
  }
  const double pad = std::max(0.08 * y.size(), 0.5);
  rect->axis(QCPAxis::atLeft)->setRange(y.lower - pad, y.upper + pad);
}

}  // namespace

HillinessView::HillinessView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : EstimatorView(plots, rides, parent) {
  setObjectName(QStringLiteral("HillinessView"));
  QCustomPlot* p = customPlot();
  p->setMinimumHeight(220);
  // One legend beside both rects: the bars take the colours of the curves.
  elevation_rect_ = loadview::addLegendRect(p, 0, tr("Elevation [m]"));
  bars_rect_ = loadview::addLegendRect(p, 1, tr("H per km [m]"));
  auto* margins = new QCPMarginGroup(p);
  for (QCPAxisRect* r : {elevation_rect_, bars_rect_}) r->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  p->plotLayout()->setRowStretchFactor(0, 1.3);
  elevation_rect_->axis(QCPAxis::atBottom)->setTickLabels(false);  // the bars' x below
  bars_rect_->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);
  hp_ = loadview::addLegendGraph(elevation_rect_, tr("uphill hₚ, Hₚ"), QPen(kUphill, 1.8));
  hn_ = loadview::addLegendGraph(elevation_rect_, tr("downhill hₙ, Hₙ"), QPen(kDownhill, 1.8));
  elevation_ = loadview::addLegendGraph(elevation_rect_, tr("Δh = hₚ + hₙ"), QPen(QColor(90, 90, 90), 1.5));
  altitude_ = loadview::addLegendGraph(elevation_rect_, tr("GPS altitude"), QPen(QColor(255, 127, 14), 1.2));
  // The truth is listed once: its lines and bars are all dashed.
  true_elevation_ = loadview::addLegendGraph(elevation_rect_, tr("from true slope"), QPen(kTruth, 1.2, Qt::DashLine));
  true_hp_ = loadview::addLegendGraph(elevation_rect_, QString(), QPen(kTruth, 1.2, Qt::DashLine));
  true_hn_ = loadview::addLegendGraph(elevation_rect_, QString(), QPen(kTruth, 1.2, Qt::DashLine));
  legend_ = loadview::legendOf(elevation_rect_);
  for (QCPGraph* g : {true_hp_, true_hn_}) g->removeFromLegend(legend_);
  loadview::legendInLayout(p, elevation_rect_, 0, 1, 0);
  legend_->setRowSpacing(0);
  if (QCPLegend* unused = loadview::legendOf(bars_rect_)) unused->setVisible(false);
  hp_bars_ = addBars(bars_rect_, QPen(kUphill.darker(120)), QColor(kUphill.red(), kUphill.green(), kUphill.blue(), 170));
  hn_bars_ = addBars(bars_rect_, QPen(kDownhill.darker(120)),
                     QColor(kDownhill.red(), kDownhill.green(), kDownhill.blue(), 170));
  true_hp_bars_ = addBars(bars_rect_, QPen(kTruth, 1.2, Qt::DashLine), Qt::NoBrush);
  true_hn_bars_ = addBars(bars_rect_, QPen(kTruth, 1.2, Qt::DashLine), Qt::NoBrush);
  bars_rect_->axis(QCPAxis::atLeft)->grid()->setZeroLinePen(QPen(QColor(120, 120, 120), 1.0));
  addCursorRect(elevation_rect_);
  addCursorRect(bars_rect_);
  setRide(0);
}

QString HillinessView::xAxisLabel() const { return tr("Distance [km]"); }

double HillinessView::fromPlotsX(double plots_x) const {
  const OpenRide* open = rides() ? rides()->find(ride()) : nullptr;
  if (!open || t_s_.empty() || !std::isfinite(plots_x)) return kNaN;
  const double t = plots() ? plots()->rideTime(ride(), plots_x) : loadview::timeOf(*open, xAxisMode(), plots_x);
  return interpolate(t_s_, x_m_, t) / 1000.0;
}

void HillinessView::rebuild() {
  for (QCPGraph* g : {hp_, hn_, elevation_, altitude_, true_hp_, true_hn_, true_elevation_}) g->data()->clear();
  for (QCPBars* b : {hp_bars_, hn_bars_, true_hp_bars_, true_hn_bars_}) b->data()->clear();
  hp_m_ = hn_m_ = 0.0;
  segments_.clear();
  true_segments_.clear();
  t_s_.clear();
  x_m_.clear();
  const OpenRide* open = rides() ? rides()->find(ride()) : nullptr;
  const Channel* est = open ? open->ride->find("slope_est") : nullptr;
  if (!est) {
    setPlaceholder(tr("Estimate the customer loads of a ride (Ride menu) to see how hilly its roads are"));
    return;
  }
  const auto t = est->time_s();
  // The distance of every slope sample: the analysis' own (its time base is the estimate's),
  // else the ride's distance along `v`.
  const RideAnalysis* analysis = open->analysis.get();
  if (analysis && analysis->result.distance_m.size() == t.size()) {
    x_m_ = analysis->result.distance_m;
  } else {
    x_m_ = loadview::xsOf(*open, XAxisMode::Distance, t);
  }
  if (x_m_.empty() || !std::all_of(x_m_.begin(), x_m_.end(), [](double x) { return std::isfinite(x); })) {
    x_m_.clear();
    setPlaceholder(tr("The hilliness is counted over the distance travelled: the ride needs the speed channel 'v'"));
    return;
  }
  setPlaceholder(QString());
  t_s_.assign(t.begin(), t.end());
  const road::HillinessTuning tuning = analysis ? analysis->config.hilliness : road::HillinessTuning{};

  const Counted estimated = count(x_m_, est->values(), tuning);
  hp_m_ = estimated.counter.hp_m();
  hn_m_ = estimated.counter.hn_m();
  segments_ = estimated.counter.segments();
  fillKm(hp_, x_m_, estimated.hp);
  fillKm(hn_, x_m_, estimated.hn);
  std::vector<double> profile(x_m_.size());
  for (std::size_t k = 0; k < profile.size(); ++k) profile[k] = estimated.hp[k] + estimated.hn[k];
  fillKm(elevation_, x_m_, profile);
  fillBars(hp_bars_, segments_, tuning.scoring_length_m, true);
  fillBars(hn_bars_, segments_, tuning.scoring_length_m, false);

  const Ride& ride = *open->ride;
  const Channel* truth = ride.find("true_slope");
  for (QCPAbstractPlottable* g : std::initializer_list<QCPAbstractPlottable*>{true_hp_, true_hn_, true_hp_bars_,
                                                                              true_hn_bars_}) {
    g->setVisible(truth != nullptr);
  }
  listWhileShown(true_elevation_, legend_, truth != nullptr);
  if (truth) {
    const std::vector<double> true_slope = loadview::resampled(*truth, t);
    const Counted exact = count(x_m_, true_slope, tuning);
    true_segments_ = exact.counter.segments();
    fillKm(true_hp_, x_m_, exact.hp);
    fillKm(true_hn_, x_m_, exact.hn);
    for (std::size_t k = 0; k < profile.size(); ++k) profile[k] = exact.hp[k] + exact.hn[k];
    fillKm(true_elevation_, x_m_, profile);
    fillBars(true_hp_bars_, true_segments_, tuning.scoring_length_m, true);
    fillBars(true_hn_bars_, true_segments_, tuning.scoring_length_m, false);
  }

  // The GPS altitude for orientation, relative to its value at the first slope sample.
  const Channel* alt = ride.find("alt");
  listWhileShown(altitude_, legend_, alt != nullptr);
  if (alt) {
    const auto at = alt->time_s();
    const auto av = alt->values();
    double a0 = loadview::valueAt(*alt, t_s_.front());
    if (!std::isfinite(a0)) {
      const auto first = std::find_if(av.begin(), av.end(), [](double y) { return std::isfinite(y); });
      a0 = first != av.end() ? *first : 0.0;
    }
    const std::size_t stride = loadview::strideFor(at.size());
    QVector<double> keys, values;
    for (std::size_t k = 0; k < at.size(); k += stride) {
      if (at[k] < t_s_.front() || at[k] > t_s_.back() || !std::isfinite(av[k])) continue;
      keys.append(interpolate(t_s_, x_m_, at[k]) / 1000.0);
      values.append(av[k] - a0);
    }
    altitude_->setData(keys, values, true);
  }
  fitY(elevation_rect_, false);
  fitY(bars_rect_, true);
}

}  // namespace ridescope
