#include "widgets/road_psd_view.h"

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/road/road_psd.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/road_class_palette.h"

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNMin = 0.01, kNMax = 10.0;    // cycles/m drawn
constexpr double kGMin = 1e-9, kGMax = 1.0;     // m³ drawn
constexpr double kLetterN = 6.0;                // where the class letters sit

// The limit i of G_d(n0) in m³: 0 the lower limit of A, i ≥ 1 the upper limit of class i-1.
double limitN0(int i) {
  return i == 0 ? road::gdN0Lower_m3(road::RoadClass::A) : road::gdN0Upper_m3(road::kAllRoadClasses[static_cast<std::size_t>(i - 1)]);
}

// eq. 3.12: G_d(n) = G_d(n0) (n / n0)^-w, sampled at every decade (straight on log–log axes).
void fillLine(QCPGraph* g, double gd_n0) {
  QVector<double> keys, values;
  for (double n = 1e-3; n <= 1e2 * (1.0 + 1e-12); n *= 10.0) {
    keys.append(n);
    values.append(road::isoPsd_m3(gd_n0, n));
  }
  g->setData(keys, values, true);
}

QFont scaled(const QFont& f, double factor, bool bold = false) {
  QFont out = f;
  out.setPointSizeF(f.pointSizeF() * factor);
  out.setBold(bold);
  return out;
}

}  // namespace

RoadPsdView::RoadPsdView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides), placeholder_(new QLabel(this)), psd_(new QCustomPlot(this)),
      bars_plot_(new QCustomPlot(this)) {
  setObjectName(QStringLiteral("RoadPsdView"));
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  placeholder_->setEnabled(false);

  // --- the PSD over the ISO 8608 classes (Figure 3.8 / 4.4) ---
  psd_->setMinimumHeight(260);
  psd_->setAutoAddPlottableToLegend(false);
  psd_->plotLayout()->insertRow(0);
  title_ = new QCPTextElement(psd_, QString(), scaled(font(), 1.0, true));
  psd_->plotLayout()->addElement(0, 0, title_);
  QCPAxisRect* rect = psd_->axisRect();
  for (QCPAxis* axis : {psd_->xAxis, psd_->yAxis}) {
    axis->setScaleType(QCPAxis::stLogarithmic);
    auto ticker = QSharedPointer<QCPAxisTickerLog>::create();
    ticker->setLogBase(10);
    ticker->setSubTickCount(8);
    axis->setTicker(ticker);
    axis->setNumberFormat(QStringLiteral("eb"));
    axis->setNumberPrecision(0);
    axis->grid()->setSubGridVisible(false);
  }
  psd_->xAxis->setLabel(tr("Spatial frequency n [cycles/m]"));
  psd_->yAxis->setLabel(tr("Displacement PSD G_d(n) [m³]"));
  psd_->xAxis->setRange(kNMin, kNMax);
  psd_->yAxis->setRange(kGMin, kGMax);
  psd_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

  for (int i = 0; i < 9; ++i) {
    auto* g = psd_->addGraph();
    g->setPen(QPen(QColor(90, 90, 90), i == 0 || i == 8 ? 1.0 : 0.8));
    g->setSelectable(QCP::stNone);
    fillLine(g, limitN0(i));
    if (i > 0) {  // the band of class i-1 between its limits, tinted in the class' colour
      QColor tint = roadClassColour(static_cast<std::size_t>(i - 1));
      tint.setAlpha(55);
      g->setBrush(tint);
      g->setChannelFillGraph(limits_[static_cast<std::size_t>(i - 1)]);
    }
    limits_[static_cast<std::size_t>(i)] = g;
  }
  limits_[0]->setName(tr("ISO 8608 class limits (eq. 3.12, w = 2)"));
  for (std::size_t c = 0; c < road::kRoadClassCount; ++c) {
    auto* t = new QCPItemText(psd_);
    t->setClipToAxisRect(true);
    t->position->setCoords(kLetterN, road::classPsd_m3(road::kAllRoadClasses[c], kLetterN));
    t->setText(roadview::classLetter(static_cast<int>(c)));
    t->setFont(scaled(font(), 1.1, true));
    t->setColor(roadClassColour(c).darker(170));
    t->setSelectable(false);
    letters_[c] = t;
  }
  raw_ = psd_->addGraph();
  raw_->setName(tr("road PSD of the window, front and rear (eq. 4.1)"));
  raw_->setLineStyle(QCPGraph::lsNone);
  raw_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(60, 60, 60, 110), 3.5));
  class_mean_ = psd_->addGraph();
  class_mean_->setPen(QPen(QColor(30, 30, 30), 1.4, Qt::DashLine));
  unused_octaves_ = psd_->addGraph();
  unused_octaves_->setName(tr("octave beyond the window's reach"));
  unused_octaves_->setLineStyle(QCPGraph::lsNone);
  unused_octaves_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(31, 119, 180), 1.5), Qt::white, 8));
  octaves_ = psd_->addGraph();
  octaves_->setName(tr("octave values (Table 3.3), classified by eq. 3.33"));
  octaves_->setPen(QPen(QColor(31, 119, 180), 1.2));
  octaves_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(20, 70, 130), 1.2), QColor(31, 119, 180), 9));
  for (QCPGraph* g : {limits_[0], raw_, octaves_, unused_octaves_}) g->addToLegend();
  psd_->legend->setVisible(true);
  psd_->legend->setFont(scaled(font(), 0.85));
  psd_->legend->setBrush(QColor(255, 255, 255, 225));
  psd_->legend->setBorderPen(QPen(QColor(180, 180, 180)));
  psd_->legend->setRowSpacing(0);
  rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);  // above every class band

  // --- distance per class (Figure 4.11) ---
  bars_plot_->setMinimumHeight(170);
  bars_plot_->plotLayout()->insertRow(0);
  bar_title_ = new QCPTextElement(bars_plot_, QString(), scaled(font(), 0.95, true));
  bars_plot_->plotLayout()->addElement(0, 0, bar_title_);
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (int i = 0; i < 8; ++i) ticker->addTick(i, roadview::classLetter(i));
  ticker->addTick(8, tr("unknown"));
  bars_plot_->xAxis->setTicker(ticker);
  bars_plot_->xAxis->setRange(-0.6, 8.6);
  bars_plot_->xAxis->grid()->setVisible(false);
  bars_plot_->xAxis->setLabel(tr("ISO 8608 road class"));
  bars_plot_->yAxis->setLabel(tr("Distance [km]"));
  bars_plot_->yAxis->setNumberFormat(QStringLiteral("gb"));
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    auto* b = new QCPBars(bars_plot_->xAxis, bars_plot_->yAxis);
    b->setWidth(0.7);
    const QColor c = i < road::kRoadClassCount ? roadClassColour(i) : unknownRoadClassColour();
    b->setBrush(c);
    b->setPen(QPen(c.darker(140)));
    b->setSelectable(QCP::stNone);
    bars_[i] = b;
    auto* label = new QCPItemText(bars_plot_);
    label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
    label->setFont(scaled(font(), 0.8));
    label->setPadding(QMargins(0, 0, 0, 2));
    label->setSelectable(false);
    bar_labels_[i] = label;
  }

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(psd_);
  splitter->addWidget(bars_plot_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  splitter->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(placeholder_);
  layout->addWidget(splitter, 1);

  if (plots_) {
    connect(plots_, &PlotArea::cursorMoved, this, &RoadPsdView::followCursor);
    connect(plots_, &PlotArea::selectionChanged, this, &RoadPsdView::followRange);
    connect(plots_, &PlotArea::selectionCleared, this, &RoadPsdView::followRange);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id != ride_id_) return;
      followCursor();
      followRange();
    });
    connect(plots_, &PlotArea::xAxisModeChanged, this, [this] {
      followCursor();
      followRange();
    });
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
  setRide(0);
}

void RoadPsdView::setRide(int ride_id) {
  ride_id_ = ride_id;
  rebuild();
}

QString RoadPsdView::titleText() const { return title_->text(); }

QString RoadPsdView::placeholderText() const { return placeholder_->isVisible() ? placeholder_->text() : QString(); }

std::array<double, 9> RoadPsdView::barDistancesKm() const {
  std::array<double, 9> out{};
  for (std::size_t i = 0; i < bars_.size(); ++i) out[i] = bars_[i]->data()->isEmpty() ? 0.0 : bars_[i]->data()->at(0)->value;
  return out;
}

void RoadPsdView::rebuild() {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  windows_ = open ? roadview::Windows(*open) : roadview::Windows();
  QString text;
  if (!open || !open->analysis) {
    text = tr("Estimate the customer loads of a ride (Ride menu) to see its road PSD and ISO 8608 classes");
  } else if (!open->analysis->result.roughness) {
    text = tr("The road roughness of this ride was not estimated");
    for (const std::string& note : open->analysis->result.notes) {
      if (note.find("roughness") != std::string::npos) text = QString::fromStdString(note);
    }
  } else if (windows_.empty()) {
    text = tr("The ride is shorter than one roughness window");
  }
  placeholder_->setText(text);
  placeholder_->setVisible(!text.isEmpty());
  psd_->parentWidget()->setVisible(text.isEmpty());
  followCursor();
  followRange();
}

void RoadPsdView::followCursor() {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  shown_.reset();
  const double x = plots_ ? plots_->cursorX() : std::nan("");
  if (open && !windows_.empty() && std::isfinite(x)) {
    shown_ = windows_.at(plots_->rideTime(ride_id_, x));  // the ride's own time at the cursor
  }
  drawWindow();
  if (!shown_) {
    title_->setText(windows_.empty() || !std::isfinite(x) ? tr("Place the cursor in the plots to see the road PSD of its window")
                                                         : tr("No roughness window at the cursor"));
  }
  psd_->replot(QCustomPlot::rpQueuedReplot);
}

void RoadPsdView::drawWindow() {
  for (QCPGraph* g : {raw_, octaves_, unused_octaves_, class_mean_}) g->data()->clear();
  class_mean_->setVisible(false);
  class_mean_->removeFromLegend();
  if (!shown_ || !windows_.summary()) return;
  const roadview::Window& w = windows_[*shown_];
  const RoughnessSummary& summary = *windows_.summary();
  const road::RoughnessWindow& rw = summary.windows[w.index];
  if (w.index < summary.points.size()) {
    const auto& p = summary.points[w.index];
    QVector<double> keys, values;
    for (std::size_t j = 0; j < p.n_cpm.size() && j < p.gd_m3.size(); ++j) {
      if (!(p.n_cpm[j] > 0.0) || !(p.gd_m3[j] > 0.0)) continue;  // not drawable on log axes
      keys.append(p.n_cpm[j]);
      values.append(p.gd_m3[j]);
    }
    raw_->setData(keys, values);  // front then rear: not sorted by n
  }
  QVector<double> uk, uv, nk, nv;
  for (std::size_t b = 0; b < road::kOctaveCount; ++b) {
    const double g = rw.octaves.gd_m3[b];
    if (!(g > 0.0)) continue;
    (rw.octaves.used[b] ? uk : nk).append(rw.octaves.n_c_cpm[b]);
    (rw.octaves.used[b] ? uv : nv).append(g);
  }
  octaves_->setData(uk, uv, true);
  unused_octaves_->setData(nk, nv, true);

  const QString when = tr("t = %1–%2 s").arg(w.t0_s, 0, 'f', 1).arg(w.t1_s, 0, 'f', 1);
  if (w.road_class >= 0) {
    const auto c = road::kAllRoadClasses[static_cast<std::size_t>(w.road_class)];
    fillLine(class_mean_, road::gdN0Mean_m3(c));
    class_mean_->setName(tr("class %1 mean, G_d(n0) = %2 m³").arg(roadview::classLetter(w.road_class))
                             .arg(road::gdN0Mean_m3(c), 0, 'g', 3));
    class_mean_->setVisible(true);
    class_mean_->addToLegend();
    title_->setText(tr("Class %1 (confidence %2) at %3 km/h, %4")
                        .arg(roadview::classLetter(w.road_class))
                        .arg(w.confidence, 0, 'f', 2)
                        .arg(3.6 * w.mean_speed_mps, 0, 'f', 1)
                        .arg(when));
  } else {
    title_->setText(tr("Unknown class (%1), %2")
                        .arg(w.reason.isEmpty() ? tr("estimator off") : w.reason)
                        .arg(when));
  }
}

void RoadPsdView::followRange() {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  double ta = -kInf, tb = kInf;
  const auto range = plots_ ? plots_->selection() : std::nullopt;
  if (open && range) {
    ta = plots_->rideTime(ride_id_, std::min(range->first, range->second));
    tb = plots_->rideTime(ride_id_, std::max(range->first, range->second));
  }
  const auto d = windows_.distanceIn(ta, tb);
  double total = 0.0;
  for (const double m : d) total += m;
  double top = 0.0;
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    const double km = d[i] / 1000.0;
    bars_[i]->data()->clear();
    bars_[i]->addData(static_cast<double>(i), km);
    top = std::max(top, km);
  }
  const double y_max = top > 0.0 ? top * 1.22 : 1.0;
  bars_plot_->yAxis->setRange(0.0, y_max);
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    const double km = d[i] / 1000.0;
    bar_labels_[i]->position->setCoords(static_cast<double>(i), km);
    bar_labels_[i]->setText(km > 0.0 ? QString::number(km, 'f', km < 1.0 ? 3 : km < 10.0 ? 2 : 1) : QString());
  }
  if (windows_.empty()) {
    bar_range_ = {};
    bar_title_->setText(QString());
  } else {
    bar_range_ = {std::max(ta, windows_[0].t0_s), std::min(tb, windows_.all().back().t1_s)};
    const QString share = tr("%1 % unknown").arg(total > 0.0 ? 100.0 * d[road::kRoadClassCount] / total : 0.0, 0, 'f', 1);
    bar_title_->setText(range ? tr("Distance per class, selected %1–%2 s: %3 km, %4")
                                    .arg(bar_range_.first, 0, 'f', 1)
                                    .arg(bar_range_.second, 0, 'f', 1)
                                    .arg(total / 1000.0, 0, 'f', 2)
                                    .arg(share)
                              : tr("Distance per class, whole ride: %1 km, %2").arg(total / 1000.0, 0, 'f', 2).arg(share));
  }
  bars_plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace ridescope
