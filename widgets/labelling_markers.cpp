#include "widgets/labelling_markers.h"

#include "widgets/labelling_palette.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <cmath>

namespace ridescope {

LabellingMarkers::LabellingMarkers(PlotArea* plots, const RideCollection* rides, QObject* parent)
    : QObject(parent), plots_(plots), rides_(rides) {
  connect(plots_, &PlotArea::tracesChanged, this, &LabellingMarkers::rebuild);
  connect(plots_, &PlotArea::xAxisModeChanged, this, &LabellingMarkers::rebuild);
  connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
    if (id == ride_id_) rebuild();
  });
  // A plot removed without a signal (PlotArea::clear of empty plots) takes its axis rect
  // with it: draw nothing on a rect that is gone.
  connect(plots_->customPlot(), &QCustomPlot::beforeReplot, this, [this] {
    if (stale()) rebuild();
  });
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
}

LabellingMarkers::~LabellingMarkers() {
  if (plots_ && plots_->customPlot()) clearItems();
}

void LabellingMarkers::setRide(int ride_id) {
  ride_id_ = ride_id;
  rebuild();
}

void LabellingMarkers::setLabels(std::vector<ImpactLabel> labels, bool read_only) {
  labels_ = std::move(labels);
  read_only_ = read_only;
  rebuild();
}

void LabellingMarkers::setWindow(std::optional<std::pair<double, double>> window) {
  window_ = window;
  rebuild();
  Q_EMIT windowChanged(window_);
}

namespace {

template <typename T>
QList<T*> alive(const QList<QPointer<T>>& items) {
  QList<T*> out;
  for (const QPointer<T>& i : items)
    if (i) out.append(i.data());
  return out;
}

}  // namespace

QList<QCPItemStraightLine*> LabellingMarkers::lines(int plot) const {
  return plot >= 0 && plot < plotCount() ? alive(panes_[static_cast<std::size_t>(plot)].lines) : QList<QCPItemStraightLine*>{};
}

QList<QCPItemText*> LabellingMarkers::tags() const { return panes_.empty() ? QList<QCPItemText*>{} : alive(panes_.front().tags); }

QCPItemRect* LabellingMarkers::windowBand(int plot) const {
  return plot >= 0 && plot < plotCount() ? panes_[static_cast<std::size_t>(plot)].band : nullptr;
}

bool LabellingMarkers::stale() const {
  if (static_cast<int>(panes_.size()) != plots_->plotCount()) return true;
  for (std::size_t i = 0; i < panes_.size(); ++i) {
    if (panes_[i].rect.isNull() || panes_[i].rect != plots_->axisRect(static_cast<int>(i))) return true;
  }
  return false;
}

double LabellingMarkers::xOf(double t_s) const {
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  if (!open) return plots_->xAxisMode() == XAxisMode::Time ? t_s : std::nan("");
  return plots_->plotX(ride_id_, t_s);  // drawn where the ride is drawn, at its offset
}

void LabellingMarkers::clearItems() {
  QCustomPlot* plot = plots_->customPlot();
  for (Pane& p : panes_) {
    for (const auto& l : std::as_const(p.lines))
      if (l && plot->hasItem(l.data())) plot->removeItem(l.data());
    for (const auto& t : std::as_const(p.tags))
      if (t && plot->hasItem(t.data())) plot->removeItem(t.data());
    if (p.band && plot->hasItem(p.band.data())) plot->removeItem(p.band.data());
  }
  panes_.clear();
}

void LabellingMarkers::rebuild() {
  clearItems();
  QCustomPlot* plot = plots_->customPlot();
  const bool shown = ride_id_ != 0 && rides_ && rides_->find(ride_id_);
  for (int i = 0; i < plots_->plotCount(); ++i) {
    QCPAxisRect* rect = plots_->axisRect(i);
    Pane pane;
    pane.rect = rect;
    if (shown) {
      QCPAxis* x = rect->axis(QCPAxis::atBottom);
      QCPAxis* y = rect->axis(QCPAxis::atLeft);
      const auto place = [&](QCPItemPosition* pos) {
        pos->setAxes(x, y);
        pos->setAxisRect(rect);
        pos->setTypeX(QCPItemPosition::ptPlotCoords);
        pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
      };
      if (window_) {
        pane.band = new QCPItemRect(plot);
        pane.band->setLayer(QStringLiteral("bands"));
        pane.band->setClipAxisRect(rect);
        place(pane.band->topLeft);
        place(pane.band->bottomRight);
        pane.band->topLeft->setCoords(xOf(window_->first), 0.0);
        pane.band->bottomRight->setCoords(xOf(window_->second), 1.0);
        pane.band->setPen(QPen(QColor(210, 160, 0, 160)));
        pane.band->setBrush(QColor(255, 200, 0, 55));
        pane.band->setSelectable(false);
      }
      for (const ImpactLabel& label : labels_) {
        const double lx = xOf(label.t_s);
        QColor colour = read_only_ ? QColor(120, 120, 120) : impactClassColour(label.label);
        QPen pen(colour, 1.5);
        pen.setCosmetic(true);
        if (read_only_) pen.setStyle(Qt::DashLine);
        auto* line = new QCPItemStraightLine(plot);
        line->setClipAxisRect(rect);
        place(line->point1);
        place(line->point2);
        line->point1->setCoords(lx, 0.0);
        line->point2->setCoords(lx, 1.0);
        line->setPen(pen);
        line->setSelectable(false);
        pane.lines.append(line);
        if (i != 0) continue;
        auto* tag = new QCPItemText(plot);
        tag->setClipAxisRect(rect);
        place(tag->position);
        tag->position->setCoords(lx, 0.0);
        tag->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);  // a flag to the right of its line
        tag->setText(ImpactClassNames::tag(label.label));
        QFont font = plot->font();
        font.setPointSizeF(font.pointSizeF() * 0.85);
        font.setBold(true);
        tag->setFont(font);
        tag->setColor(Qt::white);
        tag->setBrush(colour);
        tag->setPen(Qt::NoPen);
        tag->setPadding(QMargins(3, 1, 3, 1));
        tag->setSelectable(false);
        pane.tags.append(tag);
      }
    }
    panes_.push_back(std::move(pane));
  }
  plot->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace ridescope
