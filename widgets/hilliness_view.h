#pragma once
// The road slope classification of section 3.4 over the distance travelled (Figure 3.12):
//  * above, the elevation gained uphill and lost downhill so far, h_p(x) and h_n(x) of
//    eq. 3.8–3.9, and their sum, the elevation profile Δh(x) relative to the start, beside
//    the GPS altitude (also relative to its start) and, for a simulated ride, the same
//    counts of the true slope;
//  * below, H_p and H_n of every l = 1 km (eq. 3.10) as bars, the truth's as outlines.
// One legend beside both: the bars take the colours of the curves.
// The counts are the engine's own online counter (road/hilliness.h) fed the estimated slope
// slope_est over the analysis' distance steps, so the last values are the analysis'
// AnalysisResult::hilliness. The view is drawn over distance in km whatever the plots show;
// their cursor and selected range are carried over (from time when the plots are in time).

#include "ridescope/engine/road/hilliness.h"
#include "widgets/estimator_views.h"

#include <vector>

namespace ridescope {

class HillinessView : public EstimatorView {
  Q_OBJECT
 public:
  HillinessView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  QCPAxisRect* elevationRect() const { return elevation_rect_; }
  QCPAxisRect* barsRect() const { return bars_rect_; }
  // In the elevation rect (m over km): h_p, h_n, Δh = h_p + h_n from slope_est; the GPS
  // altitude minus its first value; h_p, h_n and Δh of true_slope (dashed).
  QCPGraph* hpGraph() const { return hp_; }
  QCPGraph* hnGraph() const { return hn_; }
  QCPGraph* elevationGraph() const { return elevation_; }
  QCPGraph* altitudeGraph() const { return altitude_; }
  QCPGraph* trueHpGraph() const { return true_hp_; }
  QCPGraph* trueHnGraph() const { return true_hn_; }
  QCPGraph* trueElevationGraph() const { return true_elevation_; }
  // In the bars rect (m per segment, keyed by the segment's middle in km).
  QCPBars* hpBars() const { return hp_bars_; }
  QCPBars* hnBars() const { return hn_bars_; }
  QCPBars* trueHpBars() const { return true_hp_bars_; }
  QCPBars* trueHnBars() const { return true_hn_bars_; }

  // What the counter found over the whole ride (eq. 3.9, 3.10); zero without a ride.
  double hp_m() const { return hp_m_; }
  double hn_m() const { return hn_m_; }
  const std::vector<road::HillinessSegment>& segments() const { return segments_; }
  const std::vector<road::HillinessSegment>& trueSegments() const { return true_segments_; }

 protected:
  void rebuild() override;
  double fromPlotsX(double plots_x) const override;
  QString xAxisLabel() const override;

 private:
  QCPAxisRect* elevation_rect_;
  QCPAxisRect* bars_rect_;
  QCPGraph* hp_;
  QCPGraph* hn_;
  QCPGraph* elevation_;
  QCPGraph* altitude_;
  QCPGraph* true_hp_;
  QCPGraph* true_hn_;
  QCPGraph* true_elevation_;
  QCPBars* hp_bars_;
  QCPBars* hn_bars_;
  QCPBars* true_hp_bars_;
  QCPBars* true_hn_bars_;
  QCPLegend* legend_;
  double hp_m_ = 0.0, hn_m_ = 0.0;
  std::vector<road::HillinessSegment> segments_, true_segments_;
  // The slope samples' times and distances (m): the plots' x is carried over through them.
  std::vector<double> t_s_, x_m_;
};

}  // namespace ridescope
