#pragma once
// The road roughness view of sections 3.5.4 and 4.4 (Figures 3.8, 4.4, 4.11):
//  * top: the road's displacement PSD of the roughness window under the plots' cursor on
//    log–log axes, n [cycles/m] against G_d [m³], over the ISO 8608 classes A–H — the
//    lines of eq. 3.12 (w = 2) at the class limits of G_d(n0), n0 = 0.1 cycles/m, each
//    class's band tinted in its colour and lettered; the window's raw PSD points of both
//    wheels (eq. 4.1, faint), its smoothed octave values (Table 3.3, markers; hollow where
//    the band lies outside the window's reach), the class chosen by eq. 3.33 with its
//    confidence, the mean speed and the time of the window in the title, or why the window
//    is unknown;
//  * bottom: the distance ridden on each class in km (Figure 4.11) over the range selected
//    in the plots (the whole ride when none), from the windows overlapping it (each
//    prorated by its share of time inside the range), with the unknown share.

#include "widgets/qcustomplot_include.h"
#include "widgets/road_windows.h"
#include "widgets/trace.h"

#include <QWidget>

#include <array>
#include <optional>

class QLabel;

namespace ridescope {

class PlotArea;
class RideCollection;

class RoadPsdView : public QWidget {
  Q_OBJECT
 public:
  RoadPsdView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  void setRide(int ride_id);
  int ride() const { return ride_id_; }
  const roadview::Windows& windows() const { return windows_; }

  // The window drawn (under the plots' cursor); nullopt: none.
  std::optional<std::size_t> shownWindow() const { return shown_; }
  QString titleText() const;
  QString placeholderText() const;

  QCustomPlot* psdPlot() const { return psd_; }
  QCustomPlot* barPlot() const { return bars_plot_; }
  // The eq. 3.12 line at limit i of G_d(n0): 0 the lower limit of A, i = 1 … 8 the upper
  // limit of class i-1 (A … H).
  QCPGraph* classLimitGraph(int i) const { return limits_.at(static_cast<std::size_t>(i)); }
  QCPGraph* rawPointsGraph() const { return raw_; }
  QCPGraph* octaveGraph() const { return octaves_; }           // bands used by eq. 3.33
  QCPGraph* unusedOctaveGraph() const { return unused_octaves_; }
  QCPGraph* classMeanGraph() const { return class_mean_; }     // eq. 3.12 at the chosen class' mean
  // The bars in km: A … H, then unknown (index 8), and the range they count (seconds).
  std::array<double, 9> barDistancesKm() const;
  QCPBars* bars(int i) const { return bars_.at(static_cast<std::size_t>(i)); }
  QPair<double, double> barRange() const { return bar_range_; }

 private:
  void rebuild();
  void followCursor();
  void followRange();
  void drawWindow();

  const PlotArea* plots_;
  const RideCollection* rides_;
  int ride_id_ = 0;
  roadview::Windows windows_;
  std::optional<std::size_t> shown_;
  QLabel* placeholder_;
  QCustomPlot* psd_;
  QCPTextElement* title_;
  std::array<QCPGraph*, 9> limits_{};
  std::array<QCPItemText*, 8> letters_{};
  QCPGraph* raw_;
  QCPGraph* octaves_;
  QCPGraph* unused_octaves_;
  QCPGraph* class_mean_;
  QCustomPlot* bars_plot_;
  QCPTextElement* bar_title_;
  std::array<QCPBars*, 9> bars_{};
  std::array<QCPItemText*, 9> bar_labels_{};
  QPair<double, double> bar_range_;
};

}  // namespace ridescope
