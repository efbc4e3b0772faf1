#include "widgets/curve_map_view.h"

#include "ridescope/engine/analysis.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/road_class_palette.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace ridescope {
namespace curvemap {

double roundLength(double max_m) {
  if (!(max_m > 0.0) || !std::isfinite(max_m)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= max_m * (1.0 + 1e-12)) return m * decade;
  }
  return decade;
}

}  // namespace curvemap

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG = 9.80665;
const QColor kUnknown = unknownRoadClassColour();
const QColor kCasing(70, 70, 70);

// A numeric cell that sorts by its value, not its text.
class NumberItem : public QTableWidgetItem {
 public:
  NumberItem(const QString& text, double sort_key) : QTableWidgetItem(text) {
    setData(Qt::UserRole, sort_key);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setFlags(flags() & ~Qt::ItemIsEditable);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
  }
};

QCPColorGradient continuousGradient() {  // viridis-like, readable on white
  QCPColorGradient g;
  g.setColorStopAt(0.0, QColor(68, 1, 84));
  g.setColorStopAt(0.25, QColor(59, 82, 139));
  g.setColorStopAt(0.5, QColor(33, 145, 140));
  g.setColorStopAt(0.75, QColor(94, 201, 98));
  g.setColorStopAt(1.0, QColor(235, 215, 30));
  return g;
}

QCPColorGradient curvatureGradient() {  // grey straights, curves from yellow to dark red
  QCPColorGradient g;
  g.setColorStopAt(0.0, QColor(190, 190, 190));
  g.setColorStopAt(0.04, QColor(255, 210, 60));
  g.setColorStopAt(0.45, QColor(240, 110, 20));
  g.setColorStopAt(1.0, QColor(140, 0, 30));
  return g;
}

QCPColorGradient divergingGradient() {  // downhill blue, level grey, uphill red
  QCPColorGradient g;
  g.setColorStopAt(0.0, QColor(20, 60, 170));
  g.setColorStopAt(0.5, QColor(200, 200, 200));
  g.setColorStopAt(1.0, QColor(180, 20, 20));
  return g;
}

// One distinct colour per category: the road classes' own palette (road_class_palette.h),
// repeated beyond eight categories.
QCPColorGradient classGradient(int levels) {
  QCPColorGradient g;
  g.setLevelCount(std::max(2, levels));
  g.setColorInterpolation(QCPColorGradient::ciRGB);
  for (int k = 0; k < levels; ++k) {
    const double pos = levels > 1 ? static_cast<double>(k) / (levels - 1) : 0.0;
    g.setColorStopAt(pos, roadClassColour(static_cast<std::size_t>(k) % road::kRoadClassCount));
  }
  return g;
}

QString unitLabel(const Channel& c) {
  return c.unit().empty() || c.unit() == "-" ? QString::fromStdString(c.name())
                                             : QStringLiteral("%1 [%2]").arg(QString::fromStdString(c.name()),
                                                                             QString::fromStdString(c.unit()));
}

const road::CurveEvent* eventOf(const OpenRide& open, int id) {
  if (!open.analysis || !open.analysis->result.curves) return nullptr;
  for (const road::CurveEvent& e : open.analysis->result.curves->events) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

bool hasCurves(const OpenRide& open) {
  return open.analysis && open.analysis->result.curves && open.ride->has("curve_id");
}

// The distance of the analysis (the curve estimator's x, which C is scored on) at the
// times t: result.distance_m lies on the time base of the derived channels.
std::vector<double> analysisDistance(const OpenRide& open, std::span<const double> t) {
  const Channel* base = open.ride->find("curve_id");
  if (open.analysis && base && base->size() == open.analysis->result.distance_m.size() && base->size() > 1) {
    const std::vector<double>& d = open.analysis->result.distance_m;
    Channel distance("distance", "m", base->timeBase(), SampleVector(d.begin(), d.end()), ChannelGroup::Derived,
                     Interpolation::Linear);
    return loadview::resampled(distance, t);
  }
  return loadview::xsOf(open, XAxisMode::Distance, t);
}

}  // namespace

// --- the coloured track ----------------------------------------------------------------------

// The drawn points as one polyline over a dark casing, each piece in its colour.
class CurveMapView::TrackLine : public QCPAbstractPlottable {
 public:
  TrackLine(CurveMapView* view, QCPAxis* x, QCPAxis* y) : QCPAbstractPlottable(x, y), view_(view) {
    setName(CurveMapView::tr("GPS track"));
    setPen(QPen(QColor(33, 145, 140), 3.0));
    setSelectable(QCP::stNone);
  }
  std::vector<QRgb> colours;

  double selectTest(const QPointF&, bool, QVariant*) const override { return -1.0; }
  QCPRange getKeyRange(bool& found, QCP::SignDomain) const override { return range(found, true); }
  QCPRange getValueRange(bool& found, QCP::SignDomain, const QCPRange&) const override { return range(found, false); }

 protected:
  void draw(QCPPainter* painter) override {
    const auto& track = view_->track_;
    const auto& drawn = view_->drawn_;
    if (drawn.size() < 2 || colours.size() != drawn.size()) return;
    QPolygonF all;
    all.reserve(static_cast<qsizetype>(drawn.size()));
    for (std::size_t i : drawn) {
      all.append(QPointF(mKeyAxis->coordToPixel(track[i].east_m), mValueAxis->coordToPixel(track[i].north_m)));
    }
    applyDefaultAntialiasingHint(painter);
    QPen casing(kCasing, 5.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    painter->setPen(casing);
    painter->drawPolyline(all);
    QPen pen(QColor(colours.front()), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    qsizetype first = 0;
    for (qsizetype i = 1; i <= all.size(); ++i) {
      const bool end = i == all.size() - 1 || i == all.size();
      if (!end && colours[static_cast<std::size_t>(i)] == colours[static_cast<std::size_t>(first)]) continue;
      const qsizetype last = std::min(i, all.size() - 1);
      pen.setColor(QColor(colours[static_cast<std::size_t>(first)]));
      painter->setPen(pen);
      painter->drawPolyline(all.constData() + first, static_cast<int>(last - first + 1));
      first = last;
      if (i >= all.size() - 1) break;
    }
  }
  void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override {
    painter->setPen(QPen(kCasing, 5.0, Qt::SolidLine, Qt::FlatCap));
    painter->drawLine(QLineF(rect.left(), rect.center().y(), rect.right(), rect.center().y()));
    painter->setPen(QPen(QColor(240, 110, 20), 3.0, Qt::SolidLine, Qt::FlatCap));
    painter->drawLine(QLineF(rect.left(), rect.center().y(), rect.right(), rect.center().y()));
  }

 private:
  QCPRange range(bool& found, bool east) const {
    found = !view_->track_.empty();
    QCPRange r;
    if (!found) return r;
    r.lower = r.upper = east ? view_->track_.front().east_m : view_->track_.front().north_m;
    for (const TrackPoint& p : view_->track_) r.expand(east ? p.east_m : p.north_m);
    return r;
  }
  CurveMapView* view_;
};

// The scale bar (bottom left) and the north arrow (top left), in pixels of the axis rect.
class CurveMapView::Decorations : public QCPLayerable {
 public:
  explicit Decorations(QCustomPlot* plot) : QCPLayerable(plot, QStringLiteral("overlay")) {}
  QLineF arrow;
  double bar_px = 0.0;
  double bar_m = 0.0;

 protected:
  void applyDefaultAntialiasingHint(QCPPainter* painter) const override { painter->setAntialiasing(true); }
  void draw(QCPPainter* painter) override {
    QCPAxisRect* rect = mParentPlot->axisRect();
    const QRect r = rect->rect();
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    if (r.width() < 40 || r.height() < 40 || !(x->range().size() > 0.0)) return;
    painter->setAntialiasing(true);
    QFont font = mParentPlot->font();
    font.setPointSizeF(font.pointSizeF() * 0.9);
    painter->setFont(font);
    const QFontMetricsF fm(font);
    // Scale bar: a round length of at most a quarter of the width.
    const double m_per_px = x->range().size() / r.width();
    bar_m = curvemap::roundLength(0.25 * r.width() * m_per_px);
    bar_px = bar_m / m_per_px;
    const QString label = bar_m >= 1000.0 ? CurveMapView::tr("%1 km").arg(bar_m / 1000.0)
                                          : CurveMapView::tr("%1 m").arg(bar_m);
    const QPointF origin(r.left() + 14.0, r.bottom() - 14.0);
    const QRectF box(origin.x() - 6.0, origin.y() - fm.height() - 12.0, std::max(bar_px, fm.horizontalAdvance(label)) + 12.0,
                     fm.height() + 18.0);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 215));
    painter->drawRoundedRect(box, 3.0, 3.0);
    const QRectF bar(origin.x(), origin.y() - 5.0, bar_px, 5.0);
    painter->setPen(QPen(QColor(30, 30, 30), 1.0));
    painter->setBrush(QColor(30, 30, 30));
    painter->drawRect(QRectF(bar.left(), bar.top(), bar.width() / 2.0, bar.height()));
    painter->setBrush(Qt::white);
    painter->drawRect(QRectF(bar.center().x(), bar.top(), bar.width() / 2.0, bar.height()));
    painter->drawText(QRectF(origin.x(), box.top() + 2.0, bar_px, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                      label);
    // North arrow: the map's +north is up the screen.
    const QPointF tail(r.left() + 26.0, r.top() + 62.0);
    const QPointF tip(tail.x(), r.top() + 26.0);
    arrow = QLineF(tail, tip);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 215));
    painter->drawEllipse(QPointF(tail.x(), (tail.y() + tip.y()) / 2.0 - 4.0), 20.0, 26.0);
    QPolygonF head;
    head << tip << QPointF(tip.x() - 7.0, tip.y() + 16.0) << QPointF(tip.x(), tip.y() + 11.0)
         << QPointF(tip.x() + 7.0, tip.y() + 16.0);
    painter->setPen(QPen(QColor(30, 30, 30), 2.0));
    painter->drawLine(tail, QPointF(tip.x(), tip.y() + 11.0));
    painter->setBrush(QColor(30, 30, 30));
    painter->drawPolygon(head);
    QFont bold = font;
    bold.setBold(true);
    painter->setFont(bold);
    painter->drawText(QRectF(tip.x() - 10.0, tip.y() - fm.height() - 2.0, 20.0, fm.height()), Qt::AlignCenter,
                      CurveMapView::tr("N", "north"));
  }

 private:
};

// --- CurveMapView ----------------------------------------------------------------------------

CurveMapView::CurveMapView(PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides), colour_box_(new QComboBox(this)), placeholder_(new QLabel(this)),
      splitter_(new QSplitter(Qt::Vertical, this)), plot_(new QCustomPlot), table_(new QTableWidget) {
  setObjectName(QStringLiteral("CurveMapView"));
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Colour by:"), this));
  top->addWidget(colour_box_, 1);
  colour_box_->setObjectName(QStringLiteral("CurveMapColour"));
  colour_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  colour_box_->setMinimumContentsLength(18);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  placeholder_->setEnabled(false);
  splitter_->addWidget(plot_);
  splitter_->addWidget(table_);
  splitter_->setStretchFactor(0, 3);
  splitter_->setStretchFactor(1, 1);
  splitter_->setSizes({3000, 1000});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(top);
  layout->addWidget(placeholder_);
  layout->addWidget(splitter_, 1);

  // The map: east and north in metres at one scale.
  plot_->setMinimumSize(240, 200);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setAutoAddPlottableToLegend(false);
  plot_->xAxis->setLabel(tr("East [m]"));
  plot_->yAxis->setLabel(tr("North [m]"));
  plot_->xAxis->setNumberFormat(QStringLiteral("gb"));
  plot_->yAxis->setNumberFormat(QStringLiteral("gb"));
  QCPAxisRect* rect = plot_->axisRect();
  rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  scale_ = new QCPColorScale(plot_);
  plot_->plotLayout()->addElement(0, 1, scale_);
  scale_->setBarWidth(12);
  auto* margins = new QCPMarginGroup(plot_);
  rect->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
  scale_->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
  scale_->axis()->setNumberFormat(QStringLiteral("gb"));
  QFont small = plot_->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  plot_->legend->setFont(small);
  plot_->legend->setBrush(QColor(255, 255, 255, 215));
  plot_->legend->setBorderPen(QPen(QColor(180, 180, 180)));
  plot_->legend->setRowSpacing(0);
  rect->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);

  // Beneath the track the outline of the selected curve; above it the arcs and the marker.
  highlight_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  highlight_->setName(tr("Curve detection"));
  highlight_->setPen(QPen(QColor(20, 20, 20), 11.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  line_ = new TrackLine(this, plot_->xAxis, plot_->yAxis);
  // The labelling tool's selected candidate window (section 4.5.3), over the track.
  window_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  window_->setName(tr("Selected window"));
  window_->setPen(QPen(QColor(255, 140, 0, 170), 9.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  window_->setSelectable(QCP::stNone);
  window_->setVisible(false);
  arc_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  arc_->setName(tr("Classification result (r̄_c, γ̄)"));
  arc_->setPen(QPen(QColor(30, 90, 220), 2.5));
  fit_curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  fit_curve_->setName(tr("Circle fitted to the GPS track"));
  fit_curve_->setPen(QPen(QColor(30, 30, 30), 1.2, Qt::DashLine));
  for (QCPCurve* c : {highlight_, arc_, fit_curve_}) {
    c->setSelectable(QCP::stNone);
    c->setVisible(false);
  }
  marker_ = new QCPGraph(plot_->xAxis, plot_->yAxis);
  marker_->setName(tr("Cursor"));
  marker_->setLineStyle(QCPGraph::lsNone);
  marker_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 2.0), QColor(255, 255, 255), 12));
  marker_->setSelectable(QCP::stNone);
  marker_->setVisible(false);
  segment_marks_ = new QCPGraph(plot_->xAxis, plot_->yAxis);
  segment_marks_->setLineStyle(QCPGraph::lsNone);
  segment_marks_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(20, 20, 20), 2.0), QColor(255, 255, 255), 9));
  segment_marks_->setSelectable(QCP::stNone);
  for (QCPAbstractPlottable* p : std::initializer_list<QCPAbstractPlottable*>{line_, highlight_, arc_, fit_curve_}) {
    p->addToLegend();
  }
  plot_->legend->setVisible(false);
  curve_label_ = new QCPItemText(plot_);
  curve_label_->position->setType(QCPItemPosition::ptAxisRectRatio);
  curve_label_->position->setCoords(0.98, 0.02);
  curve_label_->setPositionAlignment(Qt::AlignTop | Qt::AlignRight);
  curve_label_->setTextAlignment(Qt::AlignLeft);
  curve_label_->setBrush(QColor(255, 255, 255, 225));
  curve_label_->setPen(QPen(QColor(180, 180, 180)));
  curve_label_->setPadding(QMargins(6, 4, 6, 4));
  curve_label_->setFont(small);
  curve_label_->setClipToAxisRect(true);
  curve_label_->setSelectable(false);
  curve_label_->setVisible(false);
  decorations_ = new Decorations(plot_);
  connect(plot_, &QCustomPlot::afterLayout, this, &CurveMapView::keepAspect);
  plot_->installEventFilter(this);

  // The curves of Table 3.4.
  table_->setObjectName(QStringLiteral("CurveTable"));
  table_->setColumnCount(8);
  table_->setHorizontalHeaderLabels({tr("No."), tr("Start [s]"), tr("End [s]"), tr("v̄ [km/h]"), tr("φ̄ [°]"),
                                     tr("r̄_c [m]"), tr("γ̄ [°]"), tr("c [rad]")});
  table_->horizontalHeaderItem(4)->setToolTip(tr("Mean roll angle and the side the curve turns to"));
  table_->horizontalHeaderItem(7)->setToolTip(tr("Curviness c = ∫ κ dx over the curve (eq. 3.5)"));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSortingEnabled(true);
  table_->setMinimumHeight(90);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &CurveMapView::onTableSelection);

  connect(colour_box_, &QComboBox::currentIndexChanged, this, [this] {
    recolour();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  });
  if (plots_) {
    connect(plots_, &PlotArea::cursorMoved, this, &CurveMapView::followCursor);
    connect(plots_, &PlotArea::xAxisModeChanged, this, &CurveMapView::followCursor);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id == ride_id_) followCursor();
    });
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
  rebuild();
}

CurveMapView::~CurveMapView() = default;

const OpenRide* CurveMapView::openRide() const { return rides_ && ride_id_ ? rides_->find(ride_id_) : nullptr; }

void CurveMapView::setRide(int ride_id) {
  ride_id_ = ride_id;
  rebuild();
}

QString CurveMapView::placeholderText() const { return placeholder_->isHidden() ? QString() : placeholder_->text(); }

void CurveMapView::rebuild() {
  selected_curve_ = 0;
  classification_.reset();
  fitted_.reset();
  track_.clear();
  drawn_.clear();
  drawn_values_.clear();
  const OpenRide* open = openRide();
  if (open) project(*open);
  QString placeholder;
  if (!open) {
    placeholder = tr("Open a ride to see its GPS track.");
  } else if (track_.size() < 2) {
    placeholder = tr("This ride has no GPS track (lat, lon)");
  }
  placeholder_->setText(placeholder);
  placeholder_->setVisible(!placeholder.isEmpty());
  splitter_->setVisible(placeholder.isEmpty());
  colour_box_->setEnabled(placeholder.isEmpty());
  {
    const QSignalBlocker block(colour_box_);
    if (open && placeholder.isEmpty()) {
      fillColourBox(*open);
    } else {
      colour_box_->clear();
    }
  }
  {
    const QSignalBlocker block(table_);
    if (open && placeholder.isEmpty()) {
      fillTable(*open);
    } else {
      table_->setRowCount(0);
    }
  }
  for (QCPCurve* c : {highlight_, arc_, fit_curve_}) {
    c->data()->clear();
    c->setVisible(false);
  }
  curve_label_->setVisible(false);
  plot_->legend->setVisible(false);
  window_span_.reset();
  window_->data()->clear();
  window_->setVisible(false);
  recolour();
  fitMap();
  followCursor();
}

void CurveMapView::project(const OpenRide& open) {
  const Channel* lat = open.ride->find("lat");
  const Channel* lon = open.ride->find("lon");
  if (!lat || !lon) return;
  const auto t = lat->time_s();
  const auto la = lat->values();
  std::vector<double> lo;
  const bool shared = lon->timeBase() == lat->timeBase() || (lon->size() == lat->size() && std::equal(t.begin(), t.end(), lon->time_s().begin()));
  if (shared) {
    lo.assign(lon->values().begin(), lon->values().end());
  } else {
    lo = loadview::resampled(*lon, t);
  }
  // The fixes; the origin is the centre of their bounding box.
  std::vector<std::size_t> fixes;
  double lat_min = 90.0, lat_max = -90.0, lon_min = 180.0, lon_max = -180.0;
  for (std::size_t k = 0; k < la.size(); ++k) {
    if (!std::isfinite(la[k]) || !std::isfinite(lo[k]) || std::abs(la[k]) > 90.0 || std::abs(lo[k]) > 180.0) continue;
    fixes.push_back(k);
    lat_min = std::min(lat_min, la[k]);
    lat_max = std::max(lat_max, la[k]);
    lon_min = std::min(lon_min, lo[k]);
    lon_max = std::max(lon_max, lo[k]);
  }
  if (fixes.size() < 2) return;
  origin_lat_ = 0.5 * (lat_min + lat_max);
  origin_lon_ = 0.5 * (lon_min + lon_max);
  const GeographicLib::LocalCartesian frame(origin_lat_, origin_lon_, 0.0);
  track_.reserve(fixes.size());
  for (std::size_t k : fixes) {
    double e = 0.0, n = 0.0, u = 0.0;
    frame.Forward(la[k], lo[k], 0.0, e, n, u);
    track_.push_back({t[k], e, n});
  }
  // Drawn: a point every `spacing` metres along the track (about 20 000 for any ride).
  const double length = trackLength_m();
  const double spacing = std::max(0.5, length / 20000.0);
  drawn_.push_back(0);
  double run = 0.0;
  for (std::size_t i = 1; i < track_.size(); ++i) {
    run += std::hypot(track_[i].east_m - track_[i - 1].east_m, track_[i].north_m - track_[i - 1].north_m);
    if (run >= spacing || i + 1 == track_.size()) {
      drawn_.push_back(i);
      run = 0.0;
    }
  }
}

double CurveMapView::trackLength_m() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < track_.size(); ++i) {
    sum += std::hypot(track_[i].east_m - track_[i - 1].east_m, track_[i].north_m - track_[i - 1].north_m);
  }
  return sum;
}

QStringList CurveMapView::colourKeys() const {
  QStringList keys;
  for (int i = 0; i < colour_box_->count(); ++i) keys << colour_box_->itemData(i).toString();
  return keys;
}

QString CurveMapView::colourBy() const { return colour_box_->currentData().toString(); }

void CurveMapView::setColourBy(const QString& key) {
  const int i = colour_box_->findData(key);
  if (i >= 0) colour_box_->setCurrentIndex(i);
}

void CurveMapView::fillColourBox(const OpenRide& open) {
  const QString previous = colour_box_->currentData().toString();
  colour_box_->clear();
  const Ride& ride = *open.ride;
  if (hasCurves(open)) {
    colour_box_->addItem(tr("Curvature 1/r̄_c of the curves"), kCurvature);
    colour_box_->addItem(tr("Curviness c of the curves"), kCurveCurviness);
    if (!open.analysis->result.curves->per_km.empty()) {
      colour_box_->addItem(tr("Road curviness C per km"), kRoadCurviness);
    }
  }
  if (ride.has("road_class")) colour_box_->addItem(tr("ISO 8608 road class"), kRoadClass);
  if (ride.has("slope_est")) colour_box_->addItem(tr("Slope (estimated)"), kSlope);
  if (ride.has("v")) colour_box_->addItem(tr("Speed"), kSpeed);
  colour_box_->insertSeparator(colour_box_->count());
  for (const Channel& c : ride.channels()) {
    const QString name = QString::fromStdString(c.name());
    if (name == QLatin1String("lat") || name == QLatin1String("lon")) continue;
    colour_box_->addItem(unitLabel(c), name);
  }
  const int keep = colour_box_->findData(previous);
  colour_box_->setCurrentIndex(keep >= 0 ? keep : 0);
}

void CurveMapView::fillTable(const OpenRide& open) {
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  if (!hasCurves(open)) {
    table_->setToolTip(tr("Estimate the customer loads of the ride (Ride menu) to detect its curves."));
    table_->setSortingEnabled(true);
    return;
  }
  table_->setToolTip(QString());
  const auto& events = open.analysis->result.curves->events;
  table_->setRowCount(static_cast<int>(events.size()));
  const double deg = 180.0 / std::numbers::pi;
  for (int row = 0; row < static_cast<int>(events.size()); ++row) {
    const road::CurveEvent& e = events[static_cast<std::size_t>(row)];
    const double roll = e.mean_roll_rad * deg;
    const QString side = e.mean_roll_rad >= 0.0 ? tr("left") : tr("right");
    auto* id = new NumberItem(QString::number(e.id), e.id);
    id->setToolTip(tr("%1 m … %2 m of the ride").arg(e.x_start_m, 0, 'f', 0).arg(e.x_end_m, 0, 'f', 0));
    table_->setItem(row, 0, id);
    table_->setItem(row, 1, new NumberItem(QString::number(e.t_start_s, 'f', 1), e.t_start_s));
    table_->setItem(row, 2, new NumberItem(QString::number(e.t_end_s, 'f', 1), e.t_end_s));
    table_->setItem(row, 3, new NumberItem(QString::number(e.mean_speed_mps * 3.6, 'f', 1), e.mean_speed_mps));
    table_->setItem(row, 4, new NumberItem(QStringLiteral("%1 %2").arg(std::abs(roll), 0, 'f', 1).arg(side), roll));
    table_->setItem(row, 5, new NumberItem(QString::number(e.mean_radius_m, 'f', 0), e.mean_radius_m));
    table_->setItem(row, 6, new NumberItem(QString::number(e.mean_angle_rad * deg, 'f', 0), e.mean_angle_rad));
    table_->setItem(row, 7, new NumberItem(QString::number(e.curviness_rad, 'f', 2), e.curviness_rad));
  }
  table_->setSortingEnabled(true);
  table_->sortByColumn(0, Qt::AscendingOrder);
}

QColor CurveMapView::drawnColour(std::size_t i) const {
  if (i >= line_->colours.size()) return {};
  return QColor(line_->colours[i]);
}

QStringList CurveMapView::segmentLabels() const {
  QStringList out;
  for (const QCPItemText* t : segment_labels_) out << t->text();
  return out;
}

void CurveMapView::recolour() {
  for (QCPItemText* t : std::as_const(segment_labels_)) plot_->removeItem(t);
  segment_labels_.clear();
  segment_marks_->data()->clear();
  drawn_values_.assign(drawn_.size(), kNaN);
  line_->colours.assign(drawn_.size(), kUnknown.rgb());
  const OpenRide* open = openRide();
  const QString key = colour_box_->currentData().toString();
  scale_->setVisible(open && !drawn_.empty() && !key.isEmpty());
  if (!open || drawn_.empty() || key.isEmpty()) return;
  std::vector<double> t(drawn_.size());
  for (std::size_t i = 0; i < drawn_.size(); ++i) t[i] = track_[drawn_[i]].t_s;
  const Ride& ride = *open->ride;
  std::vector<double>& v = drawn_values_;
  QCPColorGradient gradient = continuousGradient();
  QString label;
  QStringList categories;
  bool symmetric = false, from_zero = false;
  if (key == kCurvature || key == kCurveCurviness) {
    const std::vector<double> ids = loadview::resampled(*ride.find("curve_id"), t);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (!std::isfinite(ids[i])) continue;
      const road::CurveEvent* e = ids[i] > 0.5 ? eventOf(*open, static_cast<int>(std::lround(ids[i]))) : nullptr;
      v[i] = !e ? 0.0 : key == kCurvature ? 1000.0 / e->mean_radius_m : e->curviness_rad;
    }
    gradient = curvatureGradient();
    from_zero = true;
    label = key == kCurvature ? tr("Curvature 1/r̄_c [1/km]") : tr("Curviness c [rad]");
  } else if (key == kRoadCurviness) {
    const auto& segments = open->analysis->result.curves->per_km;
    const std::vector<double> d = analysisDistance(*open, t);
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(d[i])) continue;
      auto it = std::upper_bound(segments.begin(), segments.end(), d[i],
                                 [](double x, const road::CurvinessSegment& s) { return x < s.start_m; });
      if (it == segments.begin()) continue;
      --it;
      if (d[i] <= it->start_m + it->length_m + 1e-6 || std::next(it) == segments.end()) v[i] = it->curviness_rad;
    }
    // Figure 3.11: each segment's start marked, its number and C at its middle.
    QFont small = plot_->font();
    small.setPointSizeF(small.pointSizeF() * 0.8);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const auto at = [&](double x) {
        const auto k = std::lower_bound(d.begin(), d.end(), x) - d.begin();
        return std::min<std::size_t>(static_cast<std::size_t>(k), d.size() - 1);
      };
      const TrackPoint& start = track_[drawn_[at(segments[s].start_m)]];
      segment_marks_->addData(start.east_m, start.north_m);
      const TrackPoint& mid = track_[drawn_[at(segments[s].start_m + 0.5 * segments[s].length_m)]];
      auto* text = new QCPItemText(plot_);
      text->position->setCoords(mid.east_m, mid.north_m);
      text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
      text->setText(tr("%1: C = %2").arg(s + 1).arg(segments[s].curviness_rad, 0, 'f', 1));
      text->setFont(small);
      text->setBrush(QColor(255, 255, 255, 220));
      text->setPen(QPen(QColor(150, 150, 150)));
      text->setPadding(QMargins(3, 1, 3, 1));
      text->setClipToAxisRect(true);
      text->setSelectable(false);
      segment_labels_.append(text);
    }
    from_zero = true;  // the continuous scale: segments of close C stay apart
    label = tr("Road curviness C per %1 km [rad]").arg(open->analysis->config.curves.scoring_length_m / 1000.0);
  } else if (key == kRoadClass) {
    v = loadview::resampled(*ride.find("road_class"), t);
    for (std::string_view l : kRoadClassLabels) categories << QString::fromUtf8(l.data(), static_cast<qsizetype>(l.size()));
    label = tr("ISO 8608 road class (grey: unknown)");
  } else if (key == kSlope) {
    v = loadview::resampled(*ride.find("slope_est"), t);
    for (double& s : v) s = 100.0 * std::tan(s);
    gradient = divergingGradient();
    symmetric = true;
    label = tr("Slope [%]");
  } else if (key == kSpeed) {
    v = loadview::resampled(*ride.find("v"), t);
    for (double& s : v) s *= 3.6;
    label = tr("Speed [km/h]");
  } else if (const Channel* c = ride.find(key.toStdString())) {
    v = loadview::resampled(*c, t);
    label = unitLabel(*c);
    for (const std::string& s : c->categories()) categories << QString::fromStdString(s);
  }
  QCPRange range;
  if (!categories.isEmpty()) {
    gradient = classGradient(static_cast<int>(categories.size()));
    range = QCPRange(-0.5, categories.size() - 0.5);
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (int k = 0; k < categories.size(); ++k) ticker->addTick(k, categories.at(k));
    scale_->axis()->setTicker(ticker);
    for (double& s : v) {
      if (std::isfinite(s)) s = std::round(s);
      if (s < 0.0 || s > categories.size() - 1) s = kNaN;
    }
  } else {
    if (qSharedPointerDynamicCast<QCPAxisTickerText>(scale_->axis()->ticker())) {
      scale_->axis()->setTicker(QSharedPointer<QCPAxisTicker>::create());
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double s : v) {
      if (!std::isfinite(s)) continue;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    if (!std::isfinite(lo)) lo = hi = 0.0;
    if (from_zero) lo = std::min(0.0, lo);
    if (symmetric) {
      hi = std::max({std::abs(lo), std::abs(hi), 1e-9});
      lo = -hi;
    }
    if (!(hi > lo)) hi = lo + 1.0;
    range = QCPRange(lo, hi);
  }
  scale_->setGradient(gradient);
  scale_->setDataRange(range);
  scale_->axis()->setLabel(label);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) line_->colours[i] = gradient.color(v[i], range, false);
  }
}

void CurveMapView::fitMap() {
  fitting_ = true;
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CurveMapView::keepAspect() {
  QCPAxisRect* rect = plot_->axisRect();
  const QRect r = rect->rect();
  if (r.width() < 2 || r.height() < 2) return;
  if (fitting_ && !track_.empty()) {
    QCPRange ex, ny;
    bool found = false;
    ex = line_->getKeyRange(found, QCP::sdBoth);
    ny = line_->getValueRange(found, QCP::sdBoth, QCPRange());
    if (highlight_->visible()) {  // a selected curve: the map shows it and its arcs
      bool ok = false;
      ex = highlight_->getKeyRange(ok);
      ny = highlight_->getValueRange(ok);
      for (QCPCurve* c : {arc_, fit_curve_}) {
        if (!c->visible() || c->data()->isEmpty()) continue;
        ex.expand(c->getKeyRange(ok));
        ny.expand(c->getValueRange(ok));
      }
    }
    // Room around a selected curve for its label and the legend.
    const double m_per_px = (highlight_->visible() ? 1.8 : 1.1) *
                            std::max({ex.size() / r.width(), ny.size() / r.height(), 1e-3});
    plot_->xAxis->setRange(ex.center(), m_per_px * r.width(), Qt::AlignCenter);
    plot_->yAxis->setRange(ny.center(), m_per_px * r.height(), Qt::AlignCenter);
    fitting_ = false;
  }
  plot_->yAxis->setScaleRatio(plot_->xAxis, 1.0);
}

QPointF CurveMapView::pixelOf(double east_m, double north_m) const {
  return {plot_->xAxis->coordToPixel(east_m), plot_->yAxis->coordToPixel(north_m)};
}

std::optional<std::size_t> CurveMapView::fixNear(const QPointF& pos, double max_px) const {
  if (track_.empty()) return std::nullopt;
  const double e = plot_->xAxis->pixelToCoord(pos.x()), n = plot_->yAxis->pixelToCoord(pos.y());
  const double m_per_px = plot_->xAxis->range().size() / std::max(1, plot_->axisRect()->width());
  const double reach = max_px * m_per_px;
  double best = reach * reach;
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < track_.size(); ++i) {
    const double de = track_[i].east_m - e, dn = track_[i].north_m - n;
    const double d2 = de * de + dn * dn;
    if (d2 <= best) {
      best = d2;
      found = i;
    }
  }
  return found;
}

QLineF CurveMapView::northArrowPixels() const { return decorations_->arrow; }
double CurveMapView::scaleBarPixels() const { return decorations_->bar_px; }
double CurveMapView::scaleBarLength_m() const { return decorations_->bar_m; }

std::optional<QPointF> CurveMapView::markerPosition() const {
  if (!marker_->visible() || marker_->data()->isEmpty()) return std::nullopt;
  const auto it = marker_->data()->constBegin();
  return QPointF(it->key, it->value);
}

void CurveMapView::followCursor() {
  marker_->setVisible(false);
  const OpenRide* open = openRide();
  if (open && plots_ && track_.size() >= 2) {
    const double t = plots_->rideTime(ride_id_, plots_->cursorX());  // the ride's own time
    if (std::isfinite(t) && t >= track_.front().t_s && t <= track_.back().t_s) {
      const auto hi = std::lower_bound(track_.begin(), track_.end(), t,
                                       [](const TrackPoint& p, double x) { return p.t_s < x; });
      QPointF at(hi->east_m, hi->north_m);
      if (hi != track_.begin() && hi->t_s > t) {
        const TrackPoint& a = *std::prev(hi);
        const double f = (t - a.t_s) / (hi->t_s - a.t_s);
        at = QPointF(a.east_m + f * (hi->east_m - a.east_m), a.north_m + f * (hi->north_m - a.north_m));
      }
      marker_->setData({at.x()}, {at.y()}, true);
      marker_->setVisible(true);
    }
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

bool CurveMapView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == plot_) {
    if (event->type() == QEvent::MouseButtonPress) {
      auto* e = static_cast<QMouseEvent*>(event);
      pressed_ = e->button() == Qt::LeftButton;
      press_pos_ = e->position();
    } else if (event->type() == QEvent::MouseButtonRelease) {
      auto* e = static_cast<QMouseEvent*>(event);
      if (pressed_ && e->button() == Qt::LeftButton && (e->position() - press_pos_).manhattanLength() < 5.0) {
        clickedAt(e->position());
      }
      pressed_ = false;
    } else if (event->type() == QEvent::MouseButtonDblClick) {
      fitMap();
    }
  }
  return QWidget::eventFilter(watched, event);
}

void CurveMapView::clickedAt(const QPointF& pos) {
  const OpenRide* open = openRide();
  const std::optional<std::size_t> fix = fixNear(pos);
  if (!open || !fix || !plots_) return;
  plots_->setCursorX(plots_->plotX(ride_id_, track_[*fix].t_s));
}

std::vector<std::size_t> CurveMapView::fixesBetween(double t0_s, double t1_s) const {
  std::vector<std::size_t> out;
  auto first = std::lower_bound(track_.begin(), track_.end(), t0_s, [](const TrackPoint& p, double x) { return p.t_s < x; });
  for (auto it = first; it != track_.end() && it->t_s <= t1_s; ++it) out.push_back(static_cast<std::size_t>(it - track_.begin()));
  return out;
}

std::vector<std::size_t> CurveMapView::fixesOfCurve(int curve_id) const {
  const OpenRide* open = openRide();
  const road::CurveEvent* e = open ? eventOf(*open, curve_id) : nullptr;
  return e ? fixesBetween(e->t_start_s, e->t_end_s) : std::vector<std::size_t>{};
}

void CurveMapView::setWindow(std::optional<std::pair<double, double>> span_s) {
  window_span_ = span_s;
  window_->data()->clear();
  window_->setVisible(false);
  if (span_s) {
    QVector<double> e, n;
    for (std::size_t i : fixesBetween(span_s->first, span_s->second)) {
      e << track_[i].east_m;
      n << track_[i].north_m;
    }
    if (!e.isEmpty()) {
      window_->setData(e, n);
      window_->setVisible(true);
      // The map moves to a window out of its view, at the zoom it has.
      bool ok = false;
      const QCPRange we = window_->getKeyRange(ok), wn = window_->getValueRange(ok);
      if (!plot_->xAxis->range().contains(we.center()) || !plot_->yAxis->range().contains(wn.center())) {
        plot_->xAxis->setRange(we.center(), plot_->xAxis->range().size(), Qt::AlignCenter);
        plot_->yAxis->setRange(wn.center(), plot_->yAxis->range().size(), Qt::AlignCenter);
      }
    }
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CurveMapView::selectCurve(int curve_id) {
  if (curve_id <= 0) {
    table_->clearSelection();
    showCurve(0);
    return;
  }
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, 0) && table_->item(row, 0)->data(Qt::UserRole).toInt() == curve_id) {
      table_->selectRow(row);
      return;
    }
  }
}

void CurveMapView::onTableSelection() {
  const QList<QTableWidgetItem*> items = table_->selectedItems();
  int id = 0;
  if (!items.isEmpty()) {
    if (QTableWidgetItem* first = table_->item(items.front()->row(), 0)) id = first->data(Qt::UserRole).toInt();
  }
  showCurve(id);
}

void CurveMapView::showCurve(int curve_id) {
  const OpenRide* open = openRide();
  const road::CurveEvent* e = open ? eventOf(*open, curve_id) : nullptr;
  const std::vector<std::size_t> fixes = fixesOfCurve(curve_id);
  const bool had_curve = selected_curve_ != 0;
  selected_curve_ = e ? curve_id : 0;
  classification_.reset();
  fitted_.reset();
  for (QCPCurve* c : {highlight_, arc_, fit_curve_}) {
    c->data()->clear();
    c->setVisible(false);
  }
  curve_label_->setVisible(false);
  plot_->legend->setVisible(false);
  if (!e || fixes.size() < 3) {
    if (had_curve) fitMap();  // back to the whole track
    plot_->replot(QCustomPlot::rpQueuedReplot);
    if (e) Q_EMIT curveSelected(selected_curve_);
    return;
  }
  std::vector<double> x, y, t;
  for (std::size_t i : fixes) {
    x.push_back(track_[i].east_m);
    y.push_back(track_[i].north_m);
    t.push_back(track_[i].t_s);
  }
  QVector<double> hx(x.begin(), x.end()), hy(y.begin(), y.end());
  highlight_->setData(hx, hy);
  highlight_->setVisible(true);

  // The free fit on the steady part: where the banking curvature g tan|φ| / v² (eq. 3.1)
  // reaches the curve's mean 1/r̄_c, i.e. without the entry and exit clothoids.
  std::vector<double> sx, sy;
  const Channel* roll = open->ride->find("roll");
  const Channel* v = open->ride->find("v");
  if (roll && v) {
    const std::vector<double> phi = loadview::resampled(*roll, t), speed = loadview::resampled(*v, t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double kappa = kG * std::tan(std::abs(phi[i])) / (speed[i] * speed[i]);
      if (std::isfinite(kappa) && kappa * e->mean_radius_m >= 1.0) {
        sx.push_back(x[i]);
        sy.push_back(y[i]);
      }
    }
  }
  if (sx.size() < 5) {
    sx = x;
    sy = y;
  }
  fitted_ = road::fitCircle(sx, sy);
  // The estimate of Figure 3.10: radius r̄_c, centre nearest the curve's points, started
  // on the concave side at r̄_c from the curve's middle.
  const std::optional<road::Circle> all = road::fitCircle(x, y);
  const QPointF mid(x[x.size() / 2], y[y.size() / 2]);
  road::Circle start{mid.x(), mid.y(), e->mean_radius_m, 0.0};
  if (all) {
    const double dx = all->east_m - mid.x(), dy = all->north_m - mid.y(), d = std::hypot(dx, dy);
    if (d > 0.0) {
      start.east_m = mid.x() + dx / d * e->mean_radius_m;
      start.north_m = mid.y() + dy / d * e->mean_radius_m;
    }
  }
  classification_ = road::fitCircleOfRadius(x, y, e->mean_radius_m, start);
  if (classification_) {
    // The arc of γ̄ centred on the middle of the curve's own turn, turning to its side.
    const road::Circle& c = *classification_;
    const double side = e->mean_roll_rad >= 0.0 ? 1.0 : -1.0;  // left: counter-clockwise
    const double a0 = std::atan2(y.front() - c.north_m, x.front() - c.east_m);
    double turned = 0.0, previous = a0;
    for (std::size_t i = 1; i < x.size(); ++i) {
      const double a = std::atan2(y[i] - c.north_m, x[i] - c.east_m);
      turned += std::remainder(a - previous, 2.0 * std::numbers::pi);
      previous = a;
    }
    const double middle = a0 + 0.5 * turned;
    const double gamma = e->mean_angle_rad;
    QVector<double> ax, ay;
    const int steps = std::max(16, static_cast<int>(gamma / (std::numbers::pi / 90.0)));
    for (int k = 0; k <= steps; ++k) {
      const double a = middle + side * gamma * (static_cast<double>(k) / steps - 0.5);
      ax.append(c.east_m + c.radius_m * std::cos(a));
      ay.append(c.north_m + c.radius_m * std::sin(a));
    }
    arc_->setData(ax, ay);
    arc_->setVisible(true);
  }
  if (fitted_) {
    QVector<double> fx, fy;
    for (int k = 0; k <= 180; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 180.0;
      fx.append(fitted_->east_m + fitted_->radius_m * std::cos(a));
      fy.append(fitted_->north_m + fitted_->radius_m * std::sin(a));
    }
    fit_curve_->setData(fx, fy);
    fit_curve_->setVisible(true);
  }
  const double deg = 180.0 / std::numbers::pi;
  QString text = tr("Curve %1 (%2)\nr̄_c = %3 m   γ̄ = %4°   c = %5 rad")
                     .arg(e->id)
                     .arg(e->mean_roll_rad >= 0.0 ? tr("left") : tr("right"))
                     .arg(e->mean_radius_m, 0, 'f', 0)
                     .arg(e->mean_angle_rad * deg, 0, 'f', 0)
                     .arg(e->curviness_rad, 0, 'f', 2);
  if (fitted_) text += tr("\nCircle fitted to the GPS track: r = %1 m").arg(fitted_->radius_m, 0, 'f', 1);
  curve_label_->setText(text);
  curve_label_->setVisible(true);
  plot_->legend->setVisible(true);
  fitMap();

  // The plots select the curve's time span and zoom to it.
  if (plots_) {
    const double x0 = plots_->plotX(ride_id_, e->t_start_s), x1 = plots_->plotX(ride_id_, e->t_end_s);
    if (std::isfinite(x0) && std::isfinite(x1) && x1 > x0) {
      plots_->setSelection(x0, x1);
      const double margin = 0.5 * (x1 - x0);
      plots_->setXRange(x0 - margin, x1 + margin);
    }
  }
  Q_EMIT curveSelected(selected_curve_);
}

}  // namespace ridescope
