#include "widgets/decision_surface_view.h"

#include "widgets/labelling_palette.h"
#include "widgets/load_view_support.h"

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ridescope {
namespace {

QCPColorGradient classFills() {
  QCPColorGradient g;
  g.clearColorStops();
  g.setColorStopAt(0.0, impactClassFill(impact::ImpactClass::Service));
  g.setColorStopAt(0.5, impactClassFill(impact::ImpactClass::Mild));
  g.setColorStopAt(1.0, impactClassFill(impact::ImpactClass::Severe));
  g.setLevelCount(3);
  g.setColorInterpolation(QCPColorGradient::ciRGB);
  return g;
}

QCPScatterStyle pointStyle(impact::ImpactClass c, bool compact) {
  const QColor colour = impactClassColour(c);
  QColor edge = colour.darker(130);
  QColor fill = colour;
  switch (c) {
    case impact::ImpactClass::Service:
      fill.setAlpha(110);
      edge.setAlpha(140);
      return QCPScatterStyle(QCPScatterStyle::ssDisc, edge, fill, compact ? 2.5 : 3.5);
    case impact::ImpactClass::Mild: return QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(edge, 1.4), fill, compact ? 4 : 6);
    case impact::ImpactClass::Severe:
      return QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(edge, 1.4), fill, compact ? 5 : 8);
  }
  return {};
}

}  // namespace

FeatureRange featureRange(const impact::TrainingSet& set) {
  FeatureRange r{-1.0, 4.0, -1.0, 4.0};
  for (const impact::Features& x : set.x) {
    if (!std::isfinite(x[0]) || !std::isfinite(x[1])) continue;
    r.x1_lo = std::min(r.x1_lo, x[0]);
    r.x1_hi = std::max(r.x1_hi, x[0]);
    r.x2_lo = std::min(r.x2_lo, x[1]);
    r.x2_hi = std::max(r.x2_hi, x[1]);
  }
  const double m1 = 0.05 * (r.x1_hi - r.x1_lo), m2 = 0.05 * (r.x2_hi - r.x2_lo);
  return {r.x1_lo - m1, r.x1_hi + m1, r.x2_lo - m2, r.x2_hi + m2};
}

DecisionGrid decisionGrid(const impact::Classifier& classifier, const FeatureRange& range, int n1, int n2) {
  DecisionGrid g;
  g.range = range;
  g.n1 = std::max(n1, 1);
  g.n2 = std::max(n2, 1);
  g.cls.resize(static_cast<std::size_t>(g.n1) * static_cast<std::size_t>(g.n2));
  for (int j = 0; j < g.n2; ++j) {
    for (int i = 0; i < g.n1; ++i) {
      g.cls[static_cast<std::size_t>(j * g.n1 + i)] =
          static_cast<std::uint8_t>(classifier.predict({g.x1(i), g.x2(j)}).label);
    }
  }
  return g;
}

DecisionSurfaceView::DecisionSurfaceView(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions({});
  plot_->xAxis->setLabel(tr("x1 (angular wheel acceleration, standardised)"));
  plot_->yAxis->setLabel(tr("x2 (suspension travel velocity, standardised)"));
  for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) a->grid()->setPen(QPen(QColor(0, 0, 0, 28), 1, Qt::DotLine));

  map_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
  map_->setGradient(classFills());
  map_->setDataRange(QCPRange(0.0, 2.0));
  map_->setInterpolate(false);
  map_->setTightBoundary(true);
  map_->setVisible(false);
  map_->setLayer(QStringLiteral("background"));  // beneath the grid and the points

  for (int c = 0; c < impact::kImpactClassCount; ++c) {
    const auto cls = static_cast<impact::ImpactClass>(c);
    QCPGraph* g = plot_->addGraph();
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(pointStyle(cls, false));
    g->setName(ImpactClassNames::plural(cls));
    g->setAdaptiveSampling(false);
    points_[c] = g;
  }
  ringed_ = plot_->addGraph();
  ringed_->setLineStyle(QCPGraph::lsNone);
  ringed_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(20, 20, 20), 1.2), Qt::NoBrush, 11));
  ringed_->setName(tr("Misclassified (cross-validation)"));
  // Severe on top, then mild, the many service loads beneath.
  points_[0]->setLayer(QStringLiteral("main"));
  // The legend in a line beneath the plot, where it covers no observation.
  plot_->legend->setVisible(true);
  loadview::legendInLayout(plot_, plot_->axisRect(), 1, 0, 4);
  ringed_->removeFromLegend();
  setRange({});
}

void DecisionSurfaceView::setTrainingSet(const impact::TrainingSet& set, const std::vector<bool>& misclassified) {
  QVector<double> x[impact::kImpactClassCount], y[impact::kImpactClassCount], rx, ry;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const auto c = static_cast<std::size_t>(set.y[k]);
    x[c].append(set.x[k][0]);
    y[c].append(set.x[k][1]);
    if (k < misclassified.size() && misclassified[k]) {
      rx.append(set.x[k][0]);
      ry.append(set.x[k][1]);
    }
  }
  for (int c = 0; c < impact::kImpactClassCount; ++c) points_[c]->setData(x[c], y[c], true);
  ringed_->setData(rx, ry, true);
  if (!rx.isEmpty() && !compact_) {
    ringed_->addToLegend();
  } else {
    ringed_->removeFromLegend();
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void DecisionSurfaceView::setGrid(const DecisionGrid& grid) {
  grid_ = grid;
  if (grid.empty()) {
    map_->setVisible(false);
  } else {
    map_->data()->setSize(grid.n1, grid.n2);
    map_->data()->setRange(QCPRange(grid.x1(0), grid.x1(grid.n1 - 1)), QCPRange(grid.x2(0), grid.x2(grid.n2 - 1)));
    for (int j = 0; j < grid.n2; ++j)
      for (int i = 0; i < grid.n1; ++i) map_->data()->setCell(i, j, static_cast<double>(grid.at(i, j)));
    map_->setVisible(true);
    setRange(grid.range);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void DecisionSurfaceView::setRange(const FeatureRange& range) {
  plot_->xAxis->setRange(range.x1_lo, range.x1_hi);
  plot_->yAxis->setRange(range.x2_lo, range.x2_hi);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void DecisionSurfaceView::setTitle(const QString& title) {
  title_text_ = title;
  if (!title_) {
    plot_->plotLayout()->insertRow(0);
    title_ = new QCPTextElement(plot_, title, QFont(font().family(), font().pointSize(), QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, title_);
  }
  title_->setText(title);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void DecisionSurfaceView::setLegendVisible(bool visible) {
  plot_->legend->setVisible(visible);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void DecisionSurfaceView::setCompact(bool compact) {
  compact_ = compact;
  for (int c = 0; c < impact::kImpactClassCount; ++c) points_[c]->setScatterStyle(pointStyle(static_cast<impact::ImpactClass>(c), compact));
  plot_->xAxis->setLabel(compact ? tr("x1") : tr("x1 (angular wheel acceleration, standardised)"));
  plot_->yAxis->setLabel(compact ? tr("x2") : tr("x2 (suspension travel velocity, standardised)"));
  if (compact) {
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) {
      a->setTickLabelFont(small);
      a->setLabelFont(small);
    }
  }
  if (compact && plot_->legend->layout() == plot_->plotLayout()) {
    // No legend, and no empty line where it was.
    plot_->plotLayout()->take(plot_->legend);
    plot_->plotLayout()->simplify();
  }
  plot_->legend->setVisible(!compact);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

int DecisionSurfaceView::pointCount(impact::ImpactClass c) const {
  return points_[static_cast<int>(c)]->data()->size();
}

int DecisionSurfaceView::ringedCount() const { return ringed_->data()->size(); }

bool DecisionSurfaceView::hasSurface() const { return map_->visible() && !grid_.empty(); }

impact::ImpactClass DecisionSurfaceView::shadedClassAt(double x1, double x2) const {
  if (grid_.empty()) return impact::ImpactClass::Service;
  const FeatureRange& r = grid_.range;
  const int i = std::clamp(static_cast<int>((x1 - r.x1_lo) / (r.x1_hi - r.x1_lo) * grid_.n1), 0, grid_.n1 - 1);
  const int j = std::clamp(static_cast<int>((x2 - r.x2_lo) / (r.x2_hi - r.x2_lo) * grid_.n2), 0, grid_.n2 - 1);
  return grid_.at(i, j);
}

}  // namespace ridescope
