#pragma once
// The rainflow view of the estimated wheel forces (thesis section 2.3.5, Figure 2.15,
// Table 2.2): the from-to matrix of one component as a heatmap on a logarithmic colour
// scale with its axes in newtons, beside a second matrix to compare with (the true forces
// of a simulated ride, counted by the same engine code, or another open ride with
// estimates) on the same colour scale; their range–mean matrices and level crossings; and
// the pseudo-damage table (eq. 2.56) with the ratios d_truth / d_est.
//
// The matrices count the whole ride, or the range selected in the plots (Shift+drag):
// a selection is recounted with the engine's RainflowCounter over that slice, in a worker
// thread when the slice is long. The force level at the plots' cursor is marked.

#include "ridescope/engine/loads/loads_chain.h"
#include "widgets/qcustomplot_include.h"

#include <QPair>
#include <QThreadPool>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QTableWidget;
class QTabWidget;

namespace ridescope {

class PlotArea;
class Ride;
class RideCollection;

class RainflowView : public QWidget {
  Q_OBJECT
 public:
  // Which matrix: the ride's estimates, or what it is compared with.
  enum Side { Estimate = 0, Comparison = 1 };
  static constexpr int kTruth = -1;  // comparison(): the ride's own true forces
  enum DamageColumn { ComponentColumn, EstimateColumn, ComparisonColumn, RatioColumn, DamageColumnCount };

  // Follows the plots' cursor, selection and x-axis mode, and the open rides.
  RainflowView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);
  ~RainflowView() override;

  // The ride whose estimates (FX_ft … FYZ_rr) are counted; 0 for none.
  void setRide(int ride_id);
  int ride() const { return ride_id_; }
  // Bins, bounds, residue and damage exponent, as the analysis counted (LoadsConfig).
  void setConfig(const loads::LoadsConfig& config);
  void setComponent(loads::LoadComponent component);
  loads::LoadComponent component() const { return component_; }
  // kTruth or the id of another open ride with estimates; what is available is in the
  // selector. False when it is not available.
  bool setComparison(int source);
  int comparison() const { return comparison_; }

  // The matrices of the last count (nullptr where a source lacks the component).
  const loads::FromToMatrix* matrix(Side side, loads::LoadComponent component) const;
  double pseudoDamage(Side side, loads::LoadComponent component) const;  // NaN without matrix
  // The time range the matrices count; nullopt for the whole ride.
  std::optional<QPair<double, double>> countedRange() const { return counted_range_; }
  bool counting() const { return pending_ > 0; }
  void waitForCount();  // until the worker's count has arrived (for tests)
  // The force level at the cursor (of the estimate of the shown component); NaN if none.
  double cursorLevel() const { return cursor_level_; }

  QCustomPlot* fromToPlot() const { return from_to_plot_; }
  QCPColorMap* fromToMap(Side side) const { return from_to_[side]; }
  QCPColorScale* colorScale() const { return scale_; }
  QCPColorMap* rangeMeanMap(Side side) const { return range_mean_[side]; }
  QCPGraph* levelCrossings(Side side) const { return crossings_[side]; }
  QCustomPlot* crossingPlot() const { return crossing_plot_; }
  QTableWidget* damageTable() const { return damage_; }
  QComboBox* componentSelector() const { return component_box_; }
  QComboBox* comparisonSelector() const { return comparison_box_; }
  QString rangeText() const;

 Q_SIGNALS:
  void counted();  // new matrices are shown

 private:
  struct Counts;
  void rebuildComparisons();
  void recount();
  void show(std::shared_ptr<const Counts> counts);
  void redraw();
  void updateCursor();
  void fillMap(QCPColorMap* map, const loads::FromToMatrix* matrix, bool range_mean);

  const PlotArea* plots_;
  const RideCollection* rides_;
  int ride_id_ = 0;
  int comparison_ = kTruth;
  loads::LoadsConfig config_;
  loads::LoadComponent component_ = loads::kFxFt;
  std::shared_ptr<const Counts> counts_;
  std::optional<QPair<double, double>> counted_range_;
  int generation_ = 0;
  int pending_ = 0;
  double cursor_level_;
  QThreadPool pool_;

  QComboBox* component_box_;
  QComboBox* comparison_box_;
  QLabel* range_label_;
  QTabWidget* tabs_;
  QCustomPlot* from_to_plot_;
  QCustomPlot* range_mean_plot_;
  QCustomPlot* crossing_plot_;
  std::array<QCPAxisRect*, 2> from_to_rects_{};
  std::array<QCPColorMap*, 2> from_to_{};
  std::array<QCPAxisRect*, 2> range_mean_rects_{};
  std::array<QCPColorMap*, 2> range_mean_{};
  std::array<QCPTextElement*, 2> titles_{};
  std::array<QCPTextElement*, 2> range_mean_titles_{};
  QCPColorScale* scale_;
  QCPColorScale* range_mean_scale_;
  std::array<QCPGraph*, 2> crossings_{};
  std::array<QCPItemStraightLine*, 4> level_lines_{};  // from-to: horizontal and vertical, per side
  QCPItemStraightLine* crossing_level_ = nullptr;
  QTableWidget* damage_;
};

}  // namespace ridescope
