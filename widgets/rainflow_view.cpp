#include "widgets/rainflow_view.h"

#include "ridescope/engine/loads/damage.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/value_format.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kSidesCount = 2;
// A slice longer than this (samples over all counts) is counted in the worker; shorter
// ones take a few milliseconds and are counted at once.
constexpr std::size_t kWorkerSamples = 400'000;

// The true force of a component on a simulated ride, as the chain estimates it: F_X, and
// F_YZ = √(F_Y² + F_Z²) of section 2.4.3.
struct Series {
  std::vector<double> t;
  std::vector<double> values;
};

std::string trueName(loads::LoadComponent c, char axis) {
  const bool front = c == loads::kFxFt || c == loads::kFyzFt;
  return std::string("true_F") + axis + (front ? "_ft" : "_rr");
}

bool isFx(loads::LoadComponent c) { return c == loads::kFxFt || c == loads::kFxRr; }

// The samples of `ride`'s series of component c in [t0, t1] (all without a range).
std::optional<Series> slice(const Ride& ride, loads::LoadComponent c, bool truth,
                            const std::optional<QPair<double, double>>& range) {
  auto cut = [&range](const Channel& ch, std::span<const double> values) {
    const auto t = ch.time_s();
    auto [first, last] = range ? loadview::indexRange(t, range->first, range->second)
                               : std::pair<std::size_t, std::size_t>{0, t.size()};
    Series s;
    s.t.assign(t.begin() + static_cast<std::ptrdiff_t>(first), t.begin() + static_cast<std::ptrdiff_t>(last));
    s.values.assign(values.begin() + static_cast<std::ptrdiff_t>(first),
                    values.begin() + static_cast<std::ptrdiff_t>(last));
    return s;
  };
  if (!truth) {
    const Channel* ch = ride.find(loads::kLoadComponentNames[c]);
    if (!ch) return std::nullopt;
    return cut(*ch, ch->values());
  }
  if (isFx(c)) {
    const Channel* ch = ride.find(trueName(c, 'x'));
    if (!ch) return std::nullopt;
    return cut(*ch, ch->values());
  }
  const Channel* fy = ride.find(trueName(c, 'y'));
  const Channel* fz = ride.find(trueName(c, 'z'));
  if (!fy || !fz) return std::nullopt;
  const std::vector<double> y = fy->size() == fz->size() ? std::vector<double>(fy->values().begin(), fy->values().end())
                                                          : loadview::resampled(*fy, fz->time_s());
  const auto z = fz->values();
  std::vector<double> yz(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) yz[k] = std::hypot(y[k], z[k]);
  return cut(*fz, yz);
}

loads::RainflowConfig rainflowConfig(const loads::LoadsConfig& config, loads::LoadComponent c) {
  loads::RainflowConfig rc;
  rc.bins = config.bins;
  rc.lower = isFx(c) ? config.fx_lower_N : config.fyz_lower_N;
  rc.upper = isFx(c) ? config.fx_upper_N : config.fyz_upper_N;
  rc.residue = config.residue;
  return rc;
}

// A perceptual gradient (dark violet → blue → green → yellow) that stays readable in print;
// empty cells are left transparent.
QCPColorGradient countGradient() {
  QCPColorGradient g;
  g.clearColorStops();
  g.setColorStopAt(0.0, QColor(68, 1, 84));
  g.setColorStopAt(0.25, QColor(59, 82, 139));
  g.setColorStopAt(0.5, QColor(33, 145, 140));
  g.setColorStopAt(0.75, QColor(94, 201, 98));
  g.setColorStopAt(1.0, QColor(253, 231, 37));
  g.setLevelCount(256);
  g.setNanHandling(QCPColorGradient::nhTransparent);
  return g;
}

QCPAxisRect* matrixRect(QCustomPlot* plot, const QString& x_label, const QString& y_label) {
  auto* rect = new QCPAxisRect(plot);
  rect->axis(QCPAxis::atBottom)->setLabel(x_label);
  rect->axis(QCPAxis::atLeft)->setLabel(y_label);
  for (QCPAxis* a : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)}) {
    a->grid()->setLayer(QStringLiteral("overlay"));
    a->grid()->setPen(QPen(QColor(0, 0, 0, 25), 0, Qt::DotLine));
    a->setNumberFormat(QStringLiteral("gb"));
    a->ticker()->setTickCount(3);
  }
  rect->setupFullAxesBox(true);
  return rect;
}

QCPColorMap* makeMap(QCPAxisRect* rect, QCPColorScale* scale) {
  auto* map = new QCPColorMap(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  map->setInterpolate(false);
  map->setTightBoundary(false);
  map->setGradient(countGradient());
  map->setDataScaleType(QCPAxis::stLogarithmic);
  map->setColorScale(scale);
  return map;
}

QCPColorScale* makeScale(QCustomPlot* plot, const QString& label) {
  auto* scale = new QCPColorScale(plot);
  scale->setType(QCPAxis::atRight);
  scale->setDataScaleType(QCPAxis::stLogarithmic);
  scale->setGradient(countGradient());
  scale->setLabel(label);
  scale->setBarWidth(12);
  scale->axis()->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  scale->axis()->setNumberFormat(QStringLiteral("gb"));  // 1, 10, 100, then 10^3 …
  scale->axis()->setNumberPrecision(3);
  return scale;
}

QCPItemStraightLine* makeLevelLine(QCustomPlot* plot, QCPAxisRect* rect) {
  auto* line = new QCPItemStraightLine(plot);
  line->setClipAxisRect(rect);
  for (QCPItemPosition* pos : {line->point1, line->point2}) {
    pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    pos->setAxisRect(rect);
  }
  line->setPen(QPen(QColor(220, 30, 30, 200), 1.0, Qt::DashLine));
  line->setSelectable(false);
  line->setVisible(false);
  return line;
}

}  // namespace

struct RainflowView::Counts {
  std::array<std::array<std::optional<loads::FromToMatrix>, loads::kLoadComponents>, kSidesCount> matrices;
};

RainflowView::RainflowView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides), cursor_level_(kNaN), component_box_(new QComboBox(this)),
      comparison_box_(new QComboBox(this)), range_label_(new QLabel(this)), tabs_(new QTabWidget(this)),
      from_to_plot_(new QCustomPlot(this)), range_mean_plot_(new QCustomPlot(this)),
      crossing_plot_(new QCustomPlot(this)), damage_(new QTableWidget(0, DamageColumnCount, this)) {
  setObjectName(QStringLiteral("RainflowView"));
  pool_.setMaxThreadCount(1);
  for (std::size_t c = 0; c < loads::kLoadComponents; ++c) {
    const auto& name = loads::kLoadComponentNames[c];
    component_box_->addItem(QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())), static_cast<int>(c));
  }
  component_box_->setToolTip(tr("The wheel-force component whose rainflow matrices are shown"));
  comparison_box_->setToolTip(tr("What the estimate is compared with: the true forces of a simulated ride, "
                                 "or another ride with estimates"));
  range_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Component"), this));
  top->addWidget(component_box_);
  top->addSpacing(8);
  top->addWidget(new QLabel(tr("Compare with"), this));
  top->addWidget(comparison_box_, 1);

  // From-to matrices side by side on one colour scale (Figure 2.15).
  for (QCustomPlot* p : {from_to_plot_, range_mean_plot_, crossing_plot_}) {
    p->setNoAntialiasingOnDrag(true);
    p->setMinimumHeight(180);
  }
  {
    QCPLayoutGrid* grid = from_to_plot_->plotLayout();
    grid->clear();
    scale_ = makeScale(from_to_plot_, tr("Cycles"));
    auto* margins = new QCPMarginGroup(from_to_plot_);
    for (std::size_t s = 0; s < kSidesCount; ++s) {
      titles_[s] = new QCPTextElement(from_to_plot_, QString(), QFont(font().family(), font().pointSize(), QFont::Bold));
      from_to_rects_[s] = matrixRect(from_to_plot_, tr("To [N]"), tr("From [N]"));
      grid->addElement(0, static_cast<int>(s), titles_[s]);
      grid->addElement(1, static_cast<int>(s), from_to_rects_[s]);
      from_to_rects_[s]->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
      from_to_[s] = makeMap(from_to_rects_[s], scale_);
      level_lines_[2 * s] = makeLevelLine(from_to_plot_, from_to_rects_[s]);
      level_lines_[2 * s + 1] = makeLevelLine(from_to_plot_, from_to_rects_[s]);
    }
    grid->addElement(1, 2, scale_);
    scale_->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
    grid->setRowStretchFactor(0, 0.01);
  }
  // Range–mean matrices (section 2.3.5), the same way.
  {
    QCPLayoutGrid* grid = range_mean_plot_->plotLayout();
    grid->clear();
    range_mean_scale_ = makeScale(range_mean_plot_, tr("Cycles"));
    auto* margins = new QCPMarginGroup(range_mean_plot_);
    for (std::size_t s = 0; s < kSidesCount; ++s) {
      range_mean_titles_[s] =
          new QCPTextElement(range_mean_plot_, QString(), QFont(font().family(), font().pointSize(), QFont::Bold));
      range_mean_rects_[s] = matrixRect(range_mean_plot_, tr("Mean [N]"), tr("Range [N]"));
      grid->addElement(0, static_cast<int>(s), range_mean_titles_[s]);
      grid->addElement(1, static_cast<int>(s), range_mean_rects_[s]);
      range_mean_rects_[s]->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
      range_mean_[s] = makeMap(range_mean_rects_[s], range_mean_scale_);
    }
    grid->addElement(1, 2, range_mean_scale_);
    range_mean_scale_->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
    grid->setRowStretchFactor(0, 0.01);
  }
  // Level crossings: the level up, the count along a logarithmic axis.
  {
    QCPAxisRect* rect = crossing_plot_->axisRect();
    QCPAxis* count = rect->axis(QCPAxis::atBottom);
    QCPAxis* level = rect->axis(QCPAxis::atLeft);
    count->setScaleType(QCPAxis::stLogarithmic);
    count->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    count->setNumberFormat(QStringLiteral("eb"));
    count->setNumberPrecision(0);
    count->setLabel(tr("Upward crossings"));
    level->setLabel(tr("Level [N]"));
    level->setNumberFormat(QStringLiteral("gb"));
    const std::array<QColor, 2> colours{QColor(31, 119, 180), QColor(214, 39, 40)};
    for (std::size_t s = 0; s < kSidesCount; ++s) {
      crossings_[s] = new QCPGraph(level, count);
      crossings_[s]->setLineStyle(QCPGraph::lsStepCenter);
      crossings_[s]->setPen(QPen(colours[s], s == 0 ? 2.0 : 1.5, s == 0 ? Qt::SolidLine : Qt::DashLine));
    }
    crossing_plot_->legend->setVisible(true);
    crossing_plot_->legend->setBrush(QColor(255, 255, 255, 210));
    rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    crossing_level_ = new QCPItemStraightLine(crossing_plot_);
    crossing_level_->setPen(QPen(QColor(220, 30, 30, 200), 1.0, Qt::DashLine));
    crossing_level_->setVisible(false);
  }

  tabs_->addTab(from_to_plot_, tr("From-to"));
  tabs_->addTab(range_mean_plot_, tr("Range-mean"));
  tabs_->addTab(crossing_plot_, tr("Level crossings"));

  damage_->setHorizontalHeaderLabels({tr("Component"), tr("d estimate"), tr("d truth"), tr("Ratio")});
  damage_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  damage_->verticalHeader()->setVisible(false);
  damage_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  damage_->setRowCount(static_cast<int>(loads::kLoadComponents));
  damage_->setToolTip(tr("Pseudo-damage d = Σ S^β of the counted amplitudes (eq. 2.56) and the ratio of the "
                         "comparison to the estimate (Table 2.2)"));
  damage_->setMaximumHeight(damage_->horizontalHeader()->sizeHint().height() +
                            static_cast<int>(loads::kLoadComponents) * damage_->verticalHeader()->defaultSectionSize() + 4);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(tabs_);
  splitter->addWidget(damage_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 0);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(top);
  layout->addWidget(range_label_);
  layout->addWidget(splitter, 1);

  connect(component_box_, &QComboBox::currentIndexChanged, this, [this](int index) {
    component_ = static_cast<loads::LoadComponent>(component_box_->itemData(index).toInt());
    redraw();
    updateCursor();
  });
  connect(comparison_box_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0) return;
    const int source = comparison_box_->itemData(index).toInt();
    if (source == comparison_) return;
    comparison_ = source;
    recount();
  });
  if (plots_) {
    connect(plots_, &PlotArea::selectionChanged, this, &RainflowView::recount);
    connect(plots_, &PlotArea::selectionCleared, this, &RainflowView::recount);
    connect(plots_, &PlotArea::cursorMoved, this, &RainflowView::updateCursor);
    connect(plots_, &PlotArea::xAxisModeChanged, this, &RainflowView::recount);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id == ride_id_ || id == comparison_) recount();
    });
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideAdded, this, &RainflowView::rebuildComparisons);
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) ride_id_ = 0;
      rebuildComparisons();
      recount();
    });
  }
  rebuildComparisons();
  redraw();
}

RainflowView::~RainflowView() {
  pool_.clear();
  pool_.waitForDone();
}

void RainflowView::setRide(int ride_id) {
  ride_id_ = ride_id;
  rebuildComparisons();
  recount();
}

void RainflowView::setConfig(const loads::LoadsConfig& config) {
  config_ = config;
  recount();
}

void RainflowView::setComponent(loads::LoadComponent component) {
  component_box_->setCurrentIndex(component_box_->findData(static_cast<int>(component)));
}

bool RainflowView::setComparison(int source) {
  const int index = comparison_box_->findData(source);
  if (index < 0) return false;
  comparison_box_->setCurrentIndex(index);
  return true;
}

const loads::FromToMatrix* RainflowView::matrix(Side side, loads::LoadComponent component) const {
  if (!counts_) return nullptr;
  const auto& m = counts_->matrices[side][component];
  return m ? &*m : nullptr;
}

double RainflowView::pseudoDamage(Side side, loads::LoadComponent component) const {
  const loads::FromToMatrix* m = matrix(side, component);
  return m ? loads::pseudoDamage(*m, config_.damage_exponent) : kNaN;
}

QString RainflowView::rangeText() const { return range_label_->text(); }

void RainflowView::waitForCount() {
  while (pending_ > 0) {
    pool_.waitForDone();
    QCoreApplication::sendPostedEvents(this);
  }
}

void RainflowView::rebuildComparisons() {
  const QSignalBlocker block(comparison_box_);
  comparison_box_->clear();
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  if (open && open->ride->has("true_Fx_ft")) comparison_box_->addItem(tr("True forces (simulation)"), kTruth);
  if (rides_) {
    for (int id : rides_->ids()) {
      const OpenRide* other = rides_->find(id);
      if (id == ride_id_ || !other || !other->ride->has("FX_ft")) continue;
      comparison_box_->addItem(other->name, id);
    }
  }
  int index = comparison_box_->findData(comparison_);
  if (index < 0) index = 0;
  comparison_box_->setCurrentIndex(index);
  comparison_ = index < comparison_box_->count() && index >= 0 ? comparison_box_->itemData(index).toInt() : kTruth;
  comparison_box_->setEnabled(comparison_box_->count() > 0);
}

void RainflowView::recount() {
  const int generation = ++generation_;
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  if (!open) {
    counts_.reset();
    counted_range_.reset();
    range_label_->setText(tr("Estimate the customer loads of a ride (Ride menu) to see its rainflow matrices"));
    redraw();
    return;
  }
  const std::shared_ptr<const Ride> ride_a = open->ride;
  const OpenRide* other = comparison_ == kTruth ? nullptr : rides_->find(comparison_);
  const std::shared_ptr<const Ride> ride_b = comparison_ == kTruth ? ride_a : (other ? other->ride : nullptr);
  const bool truth = comparison_ == kTruth;
  std::optional<QPair<double, double>> range_a, range_b;
  if (const auto sel = plots_ ? plots_->selection() : std::nullopt) {
    // Each ride's own time over the range (a ride compared at an offset: PlotArea::rideTime).
    range_a = QPair<double, double>(plots_->rideTime(ride_id_, sel->first), plots_->rideTime(ride_id_, sel->second));
    if (other) {
      range_b = QPair<double, double>(plots_->rideTime(comparison_, sel->first),
                                      plots_->rideTime(comparison_, sel->second));
    } else {
      range_b = range_a;
    }
  }
  counted_range_ = range_a;
  if (range_a) {
    range_label_->setText(tr("Counted over %1 … %2 s (the selected range)")
                              .arg(std::min(range_a->first, range_a->second), 0, 'f', 1)
                              .arg(std::max(range_a->first, range_a->second), 0, 'f', 1));
  } else {
    range_label_->setText(tr("Counted over the whole ride; Shift+drag in the plots to count a range"));
  }

  const loads::LoadsConfig config = config_;
  auto count = [ride_a, ride_b, truth, range_a, range_b, config]() {
    auto counts = std::make_shared<Counts>();
    for (std::size_t c = 0; c < loads::kLoadComponents; ++c) {
      const auto component = static_cast<loads::LoadComponent>(c);
      const loads::RainflowConfig rc = rainflowConfig(config, component);
      if (auto s = slice(*ride_a, component, false, range_a)) {
        counts->matrices[Estimate][c] = loads::rainflow(s->values, rc).matrix;
      }
      if (ride_b) {
        if (auto s = slice(*ride_b, component, truth, range_b)) {
          counts->matrices[Comparison][c] = loads::rainflow(s->values, rc).matrix;
        }
      }
    }
    return std::shared_ptr<const Counts>(std::move(counts));
  };

  std::size_t samples = 0;
  if (const Channel* ch = ride_a->find("FX_ft")) {
    const auto [first, last] = range_a ? loadview::indexRange(ch->time_s(), range_a->first, range_a->second)
                                       : std::pair<std::size_t, std::size_t>{0, ch->size()};
    samples = (last - first) * 2 * loads::kLoadComponents;
  }
  if (samples < kWorkerSamples) {
    show(count());
    return;
  }
  ++pending_;
  pool_.start([this, count, generation] {
    std::shared_ptr<const Counts> counts = count();
    // Delivered in the view's thread; the destructor waits for this job, so `this` lives.
    QMetaObject::invokeMethod(
        this,
        [this, counts, generation] {
          --pending_;
          if (generation == generation_) show(counts);
        },
        Qt::QueuedConnection);
  });
}

void RainflowView::show(std::shared_ptr<const Counts> counts) {
  counts_ = std::move(counts);
  redraw();
  updateCursor();
  Q_EMIT counted();
}

void RainflowView::fillMap(QCPColorMap* map, const loads::FromToMatrix* matrix, bool range_mean) {
  map->data()->clear();
  map->setVisible(matrix != nullptr);
  if (!matrix) return;
  const loads::BinGrid& g = matrix->grid();
  const int n = static_cast<int>(g.bins());
  if (!range_mean) {
    // Key (x): the "to" level; value (y): the "from" level, at the bins' midpoints.
    map->data()->setSize(n, n);
    map->data()->setRange(QCPRange(g.midpoint(0), g.midpoint(static_cast<std::uint32_t>(n - 1))),
                          QCPRange(g.midpoint(0), g.midpoint(static_cast<std::uint32_t>(n - 1))));
    for (int from = 0; from < n; ++from) {
      for (int to = 0; to < n; ++to) {
        const double c = (*matrix)(static_cast<std::size_t>(from), static_cast<std::size_t>(to));
        map->data()->setCell(to, from, c > 0.0 ? c : kNaN);
      }
    }
    return;
  }
  const loads::RangeMeanMatrix rm = loads::rangeMeanMatrix(*matrix);
  const int means = static_cast<int>(rm.meanClasses());
  const int ranges = static_cast<int>(rm.rangeClasses());
  map->data()->setSize(means, ranges);
  map->data()->setRange(QCPRange(rm.mean(0), rm.mean(static_cast<std::size_t>(means - 1))),
                        QCPRange(rm.range(0), rm.range(static_cast<std::size_t>(ranges - 1))));
  for (int r = 0; r < ranges; ++r) {
    for (int m = 0; m < means; ++m) {
      const double c = rm(static_cast<std::size_t>(r), static_cast<std::size_t>(m));
      map->data()->setCell(m, r, c > 0.0 ? c : kNaN);
    }
  }
}

void RainflowView::redraw() {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  const QString own = open ? open->name : tr("Estimate");
  const QString other = comparison_box_->count() > 0 ? comparison_box_->currentText() : tr("Comparison");
  const std::array<QString, 2> names{own, other};
  const std::array<const loads::FromToMatrix*, 2> m{matrix(Estimate, component_), matrix(Comparison, component_)};

  // One colour scale for both sides: from the smallest count (a half cycle) to the largest.
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  double level_lo = std::numeric_limits<double>::infinity(), level_hi = -level_lo;
  double rm_hi = 0.0;
  double range_hi = 0.0, mean_lo = level_lo, mean_hi = -level_lo;
  for (std::size_t s = 0; s < kSidesCount; ++s) {
    titles_[s]->setText(names[s]);
    range_mean_titles_[s]->setText(names[s]);
    fillMap(from_to_[s], m[s], false);
    fillMap(range_mean_[s], m[s], true);
    if (!m[s]) continue;
    const loads::BinGrid& g = m[s]->grid();
    for (std::size_t i = 0; i < g.bins(); ++i) {
      for (std::size_t j = 0; j < g.bins(); ++j) {
        const double c = (*m[s])(i, j);
        if (c <= 0.0) continue;
        lo = std::min(lo, c);
        hi = std::max(hi, c);
        level_lo = std::min({level_lo, g.midpoint(static_cast<std::uint32_t>(i)), g.midpoint(static_cast<std::uint32_t>(j))});
        level_hi = std::max({level_hi, g.midpoint(static_cast<std::uint32_t>(i)), g.midpoint(static_cast<std::uint32_t>(j))});
      }
    }
    const loads::RangeMeanMatrix rm = loads::rangeMeanMatrix(*m[s]);
    for (std::size_t r = 0; r < rm.rangeClasses(); ++r) {
      for (std::size_t k = 0; k < rm.meanClasses(); ++k) {
        const double c = rm(r, k);
        if (c <= 0.0) continue;
        rm_hi = std::max(rm_hi, c);
        range_hi = std::max(range_hi, rm.range(r));
        mean_lo = std::min(mean_lo, rm.mean(k));
        mean_hi = std::max(mean_hi, rm.mean(k));
      }
    }
  }
  const bool any = hi > 0.0;
  const QCPRange counts(any ? std::min(lo, 0.5) : 0.5, any ? std::max(hi, 10.0) : 10.0);
  scale_->setDataRange(counts);
  range_mean_scale_->setDataRange(QCPRange(counts.lower, std::max(rm_hi, 10.0)));
  for (std::size_t s = 0; s < kSidesCount; ++s) {
    from_to_[s]->setDataRange(scale_->dataRange());
    range_mean_[s]->setDataRange(range_mean_scale_->dataRange());
  }
  // Both matrices show the populated region with the same axes, a bin of margin round it.
  const double w = m[0] ? m[0]->grid().width() : (m[1] ? m[1]->grid().width() : 1.0);
  const QCPRange levels = any ? QCPRange(level_lo - 1.5 * w, level_hi + 1.5 * w) : QCPRange(0.0, 1.0);
  for (QCPAxisRect* rect : from_to_rects_) {
    rect->axis(QCPAxis::atBottom)->setRange(levels);
    rect->axis(QCPAxis::atLeft)->setRange(levels);
  }
  for (QCPAxisRect* rect : range_mean_rects_) {
    rect->axis(QCPAxis::atBottom)->setRange(any ? QCPRange(mean_lo - w, mean_hi + w) : QCPRange(0.0, 1.0));
    rect->axis(QCPAxis::atLeft)->setRange(any ? QCPRange(-0.5 * w, range_hi + w) : QCPRange(0.0, 1.0));
  }

  // Level crossings of both, on a log count axis (zero counts are left out of the line).
  double crossing_hi = 1.0;
  for (std::size_t s = 0; s < kSidesCount; ++s) {
    crossings_[s]->data()->clear();
    crossings_[s]->setName(names[s]);
    crossings_[s]->setVisible(m[s] != nullptr);
    if (!m[s]) continue;
    const loads::LevelCrossings lc = loads::levelCrossings(*m[s]);
    QVector<double> keys, values;
    for (std::size_t k = 0; k < lc.levels.size(); ++k) {
      keys.append(lc.levels[k]);
      values.append(lc.upward[k] > 0.0 ? lc.upward[k] : kNaN);
      if (lc.upward[k] > 0.0) crossing_hi = std::max(crossing_hi, lc.upward[k]);
    }
    crossings_[s]->setData(keys, values, true);
  }
  crossing_plot_->xAxis->setRange(0.5, crossing_hi * 2.0);
  crossing_plot_->yAxis->setRange(levels);

  // Pseudo-damage of every component (eq. 2.56) and the ratio of Table 2.2.
  const bool truth = comparison_ == kTruth;
  damage_->setHorizontalHeaderLabels({tr("Component"), tr("d estimate"), truth ? tr("d truth") : tr("d %1").arg(other),
                                      truth ? tr("d truth / d est") : tr("Ratio")});
  const QLocale locale;
  for (std::size_t c = 0; c < loads::kLoadComponents; ++c) {
    const auto component = static_cast<loads::LoadComponent>(c);
    const double d_est = pseudoDamage(Estimate, component);
    const double d_cmp = pseudoDamage(Comparison, component);
    const auto& name = loads::kLoadComponentNames[c];
    const std::array<QString, DamageColumnCount> cells{
        QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())), formatSignificant(d_est, locale, 3),
        formatSignificant(d_cmp, locale, 3),
        formatSignificant(std::isfinite(d_est) && std::isfinite(d_cmp) ? loads::damageRatio(d_cmp, d_est) : kNaN,
                          locale, 3)};
    for (int col = 0; col < DamageColumnCount; ++col) {
      auto* item = new QTableWidgetItem(cells[static_cast<std::size_t>(col)]);
      item->setTextAlignment(col == ComponentColumn ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
      if (c == component_) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      damage_->setItem(static_cast<int>(c), col, item);
    }
  }
  for (QCustomPlot* p : {from_to_plot_, range_mean_plot_, crossing_plot_}) p->replot(QCustomPlot::rpQueuedReplot);
}

void RainflowView::updateCursor() {
  cursor_level_ = kNaN;
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  if (open && plots_ && std::isfinite(plots_->cursorX())) {
    if (const Channel* ch = open->ride->find(loads::kLoadComponentNames[component_])) {
      cursor_level_ = loadview::valueAt(*ch, plots_->rideTime(ride_id_, plots_->cursorX()));
    }
  }
  const bool visible = std::isfinite(cursor_level_);
  for (std::size_t s = 0; s < kSidesCount; ++s) {
    QCPItemStraightLine* h = level_lines_[2 * s];
    QCPItemStraightLine* v = level_lines_[2 * s + 1];
    h->setVisible(visible);
    v->setVisible(visible);
    if (!visible) continue;
    h->point1->setCoords(0.0, cursor_level_);
    h->point2->setCoords(1.0, cursor_level_);
    v->point1->setCoords(cursor_level_, 0.0);
    v->point2->setCoords(cursor_level_, 1.0);
  }
  crossing_level_->setVisible(visible);
  if (visible) {
    crossing_level_->point1->setCoords(1.0, cursor_level_);
    crossing_level_->point2->setCoords(10.0, cursor_level_);
  }
  from_to_plot_->replot(QCustomPlot::rpQueuedReplot);
  crossing_plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace ridescope
