#include "widgets/road_class_strip.h"

#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/ride_collection.h"
#include "widgets/road_class_palette.h"

#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

#include <cmath>

namespace ridescope {

RoadClassStrip::RoadClassStrip(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides) {
  setObjectName(QStringLiteral("RoadClassStrip"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setMouseTracking(true);
  setToolTip(tr("ISO 8608 road class of each roughness window"));  // replaced per block in event()
  if (plots_) {
    auto repaint = [this] { update(); };
    connect(plots_, &PlotArea::xRangeChanged, this, repaint);
    connect(plots_, &PlotArea::cursorMoved, this, repaint);
    connect(plots_, &PlotArea::selectionChanged, this, repaint);
    connect(plots_, &PlotArea::selectionCleared, this, repaint);
    connect(plots_, &PlotArea::tracesChanged, this, repaint);
    connect(plots_, &PlotArea::xAxisModeChanged, this, &RoadClassStrip::rebuild);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id == ride_id_) rebuild();
    });
    // The axis rect's margins settle at the plots' layout: follow every replot.
    connect(plots_->customPlot(), &QCustomPlot::afterReplot, this, repaint);
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
  setRide(0);
}

void RoadClassStrip::setRide(int ride_id) {
  ride_id_ = ride_id;
  rebuild();
}

void RoadClassStrip::rebuild() {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  windows_ = open && open->ride->has("road_class") ? roadview::Windows(*open) : roadview::Windows();
  blocks_.clear();
  const XAxisMode mode = plots_ ? plots_->xAxisMode() : XAxisMode::Time;
  for (const roadview::Window& w : windows_.all()) {
    // Where the ride is drawn: at its comparison offset (PlotArea::plotX).
    blocks_.append({plots_ ? plots_->plotX(ride_id_, w.t0_s) : loadview::xOf(*open, mode, w.t0_s),
                    plots_ ? plots_->plotX(ride_id_, w.t1_s) : loadview::xOf(*open, mode, w.t1_s), w.road_class, w.index});
  }
  setVisible(!blocks_.isEmpty());
  update();
}

std::optional<QPair<double, double>> RoadClassStrip::span() const {
  QCPAxisRect* rect = plots_ && plots_->plotCount() > 0 ? plots_->axisRect(0) : nullptr;
  if (!rect) return std::nullopt;
  const double offset = mapFromGlobal(plots_->customPlot()->mapToGlobal(QPoint(0, 0))).x();
  return QPair<double, double>(offset + rect->left(), offset + rect->right() + 1);
}

double RoadClassStrip::pixelOf(double x) const {
  QCPAxisRect* rect = plots_ && plots_->plotCount() > 0 ? plots_->axisRect(0) : nullptr;
  if (!rect) return std::nan("");
  const double offset = mapFromGlobal(plots_->customPlot()->mapToGlobal(QPoint(0, 0))).x();
  return offset + rect->axis(QCPAxis::atBottom)->coordToPixel(x);
}

QRectF RoadClassStrip::blockRect(int block) const {
  if (block < 0 || block >= blocks_.size()) return {};
  const Block& b = blocks_.at(block);
  const double a = pixelOf(b.x0), c = pixelOf(b.x1);
  if (!std::isfinite(a) || !std::isfinite(c)) return {};
  return QRectF(QPointF(std::min(a, c), 1.0), QPointF(std::max(a, c), height() - 1.0));
}

std::optional<int> RoadClassStrip::blockAt(const QPoint& pos) const {
  const auto s = span();
  if (!s || pos.x() < s->first || pos.x() > s->second || blocks_.isEmpty()) return std::nullopt;
  QCPAxis* axis = plots_->axisRect(0)->axis(QCPAxis::atBottom);
  const double offset = mapFromGlobal(plots_->customPlot()->mapToGlobal(QPoint(0, 0))).x();
  const double x = axis->pixelToCoord(pos.x() + 0.5 - offset);
  // Blocks are sorted and do not overlap: the last one starting at or before x.
  const auto it = std::upper_bound(blocks_.begin(), blocks_.end(), x, [](double v, const Block& b) { return v < b.x0; });
  if (it == blocks_.begin()) return std::nullopt;
  const int i = static_cast<int>(it - blocks_.begin()) - 1;
  if (x >= blocks_.at(i).x1) return std::nullopt;
  return i;
}

QString RoadClassStrip::toolTipAt(const QPoint& pos) const {
  const auto i = blockAt(pos);
  if (!i) return {};
  const roadview::Window& w = windows_[blocks_.at(*i).window];
  return roadview::describe(w) + QLatin1Char('\n') + tr("t = %1–%2 s").arg(w.t0_s, 0, 'f', 1).arg(w.t1_s, 0, 'f', 1);
}

QSize RoadClassStrip::sizeHint() const { return {400, 20}; }
QSize RoadClassStrip::minimumSizeHint() const { return {100, 20}; }

bool RoadClassStrip::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const QString text = toolTipAt(help->pos());
    if (text.isEmpty()) {
      QToolTip::hideText();
      event->ignore();
    } else {
      QToolTip::showText(help->globalPos(), text, this);
    }
    return true;
  }
  return QWidget::event(event);
}

void RoadClassStrip::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const auto s = span();
  if (!s) return;
  const QRectF area(QPointF(s->first, 1.0), QPointF(s->second, height() - 1.0));
  p.fillRect(area, QColor(245, 245, 245));
  // The label in the plots' left margin.
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  p.setFont(f);
  p.setPen(palette().color(QPalette::WindowText));
  p.drawText(QRectF(0.0, 0.0, std::max(0.0, s->first - 6.0), height()), Qt::AlignRight | Qt::AlignVCenter,
             tr("Road class"));
  p.save();
  p.setClipRect(area);
  // Blocks, merged into runs of one class so that a letter fits where the run is wide enough.
  int run_start = 0;
  for (int i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_.at(i);
    const QRectF r = blockRect(i);
    if (!r.isNull()) {
      const QColor c = b.road_class >= 0 ? roadClassColour(static_cast<std::size_t>(b.road_class))
                                         : unknownRoadClassColour();
      // At least one pixel wide, so a window is never lost when zoomed out.
      QRectF drawn = r;
      if (drawn.width() < 1.0) drawn.setWidth(1.0);
      p.fillRect(drawn, c);
    }
    const bool run_ends = i + 1 == blocks_.size() || blocks_.at(i + 1).road_class != b.road_class ||
                          std::abs(blocks_.at(i + 1).x0 - b.x1) > 1e-9 * (1.0 + std::abs(b.x1));
    if (!run_ends) continue;
    const QRectF first = blockRect(run_start), last = blockRect(i);
    const QRectF run(QPointF(first.left(), area.top()), QPointF(last.right(), area.bottom()));
    const QString letter = roadview::classLetter(b.road_class);
    if (run.width() >= p.fontMetrics().horizontalAdvance(letter) + 6) {
      const QColor c = b.road_class >= 0 ? roadClassColour(static_cast<std::size_t>(b.road_class)) : unknownRoadClassColour();
      p.setPen(c.lightness() > 140 ? QColor(30, 30, 30) : Qt::white);
      p.drawText(run.intersected(area), Qt::AlignCenter, letter);
    }
    run_start = i + 1;
  }
  // The selected range and the cursor, as in the plots.
  if (const auto sel = plots_->selection()) {
    const double a = pixelOf(sel->first), c = pixelOf(sel->second);
    p.fillRect(QRectF(QPointF(std::min(a, c), area.top()), QPointF(std::max(a, c), area.bottom())),
               QColor(30, 120, 230, 50));
  }
  const double cx = pixelOf(plots_->cursorX());
  if (std::isfinite(cx)) {
    p.setPen(QPen(QColor(40, 40, 40), 1.0));
    p.drawLine(QPointF(cx, 0.0), QPointF(cx, height()));
  }
  p.restore();
  p.setPen(QColor(190, 190, 190));
  p.drawRect(area.adjusted(0, 0, -1, 0));
}

}  // namespace ridescope
