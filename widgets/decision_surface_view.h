#pragma once
// The impact classifier's feature space (section 4.6.2): the training set as a scatter in
// the x1–x2 plane coloured by label (Figure 4.10), and, with a trained classifier, its
// decision surface, the class it predicts over a grid of the plane, shaded beneath
// (Figure 4.13). Observations the cross-validation misclassified can be ringed.
//
// decisionGrid() only predicts and may run in a worker thread; the view draws.

#include "ridescope/engine/impact/classifier.h"
#include "widgets/qcustomplot_include.h"

#include <QString>
#include <QWidget>

#include <cstdint>
#include <vector>

namespace ridescope {

// The part of the x1–x2 plane drawn.
struct FeatureRange {
  double x1_lo = -1.0, x1_hi = 5.0, x2_lo = -1.0, x2_hi = 5.0;
};
// The set's extent with a margin of 5 %, holding at least [−1, 4] on both axes.
FeatureRange featureRange(const impact::TrainingSet& set);

// The predicted class at the centres of n1 × n2 cells over `range` (cell (i, j) at index
// j * n1 + i, x1 along i).
struct DecisionGrid {
  FeatureRange range;
  int n1 = 0, n2 = 0;
  std::vector<std::uint8_t> cls;
  bool empty() const { return cls.empty(); }
  impact::ImpactClass at(int i, int j) const { return static_cast<impact::ImpactClass>(cls[static_cast<std::size_t>(j * n1 + i)]); }
  double x1(int i) const { return range.x1_lo + (i + 0.5) * (range.x1_hi - range.x1_lo) / n1; }
  double x2(int j) const { return range.x2_lo + (j + 0.5) * (range.x2_hi - range.x2_lo) / n2; }
};
DecisionGrid decisionGrid(const impact::Classifier& classifier, const FeatureRange& range, int n1 = 200, int n2 = 200);

class DecisionSurfaceView : public QWidget {
  Q_OBJECT
 public:
  explicit DecisionSurfaceView(QWidget* parent = nullptr);

  // `misclassified`: per observation, ringed when true (may be empty).
  void setTrainingSet(const impact::TrainingSet& set, const std::vector<bool>& misclassified = {});
  // An empty grid shows the scatter alone (Figure 4.10).
  void setGrid(const DecisionGrid& grid);
  void setRange(const FeatureRange& range);
  void setTitle(const QString& title);
  void setLegendVisible(bool visible);
  void setCompact(bool compact);  // small panels of Figure 4.13: no axis labels, small points

  QString title() const { return title_text_; }
  int pointCount(impact::ImpactClass c) const;
  int ringedCount() const;
  bool hasSurface() const;
  // The class shaded at (x1, x2), as the grid holds it; Service without a surface.
  impact::ImpactClass shadedClassAt(double x1, double x2) const;
  QCustomPlot* customPlot() const { return plot_; }
  QCPColorMap* colorMap() const { return map_; }

  QSize sizeHint() const override { return {460, 400}; }
  QSize minimumSizeHint() const override { return {160, 140}; }

 private:
  QCustomPlot* plot_;
  QCPTextElement* title_ = nullptr;
  QCPColorMap* map_;
  QCPGraph* points_[impact::kImpactClassCount]{};
  QCPGraph* ringed_;
  QString title_text_;
  DecisionGrid grid_;
  bool compact_ = false;
};

}  // namespace ridescope
