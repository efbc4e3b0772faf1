#pragma once
// The views of the slope and mass estimators of chapter 2, beside the synchronized plots:
//  * SlopeView (Figures 2.9, 2.10): the estimated road slope with its ±2σ band of the
//    Kalman filter's variance and the true slope of a simulated ride; below, the elevation
//    integrated from the estimate, Δh = ∫ sin α ds, against the GPS altitude `alt` and the
//    elevation integrated the same way from the true slope of a simulated ride.
//  * MassView (Figure 2.11): the mass estimate over the ride with the ±5 % band around the
//    true mass when the ride has one, shaded where the estimator was paused (its on/off
//    logic, mass_active = 0), and the time it first reported convergence marked.
// Both draw over time or distance as the plots do, mark the plots' cursor, and zoom to and
// shade the range selected in the plots.

#include "widgets/qcustomplot_include.h"
#include "widgets/trace.h"

#include <QList>
#include <QPair>
#include <QWidget>

#include <array>
#include <optional>

class QLabel;

namespace ridescope {

class PlotArea;
class RideCollection;

// What both views share: the ride, the plots they follow, one QCustomPlot.
class EstimatorView : public QWidget {
  Q_OBJECT
 public:
  EstimatorView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  void setRide(int ride_id);
  int ride() const { return ride_id_; }
  XAxisMode xAxisMode() const { return mode_; }
  QCustomPlot* customPlot() const { return plot_; }
  // The cursor line of the view's axis rect `rect` (0 on top), and where it is (NaN: hidden).
  double cursorX() const { return cursor_x_; }
  QCPItemStraightLine* cursorLine(int rect) const;
  QString placeholderText() const;

 protected:
  // Rebuild the graphs for the ride (nullptr: none) in x-axis mode xAxisMode().
  virtual void rebuild() = 0;
  void addCursorRect(QCPAxisRect* rect);
  const RideCollection* rides() const { return rides_; }
  void setPlaceholder(const QString& text);  // empty: the plot is shown
  void fitX();
  // A view drawn over another x than the plots' (e.g. distance in km whatever the plots
  // show) maps the plots' x (cursor, selected range) to its own, and names its x axis. By
  // default the ride's own x (PlotArea::rideX: plot x − the ride's comparison offset).
  virtual double fromPlotsX(double plots_x) const;
  const PlotArea* plots() const { return plots_; }
  virtual QString xAxisLabel() const;

 private:
  void refresh();
  void followCursor();
  void followRange();

  const PlotArea* plots_;
  const RideCollection* rides_;
  int ride_id_ = 0;
  XAxisMode mode_ = XAxisMode::Time;
  double cursor_x_;
  QCustomPlot* plot_;
  QLabel* placeholder_;
  QList<QCPAxisRect*> rects_;
  QList<QCPItemStraightLine*> cursors_;
  QList<QCPItemRect*> bands_;
};

class SlopeView : public EstimatorView {
  Q_OBJECT
 public:
  SlopeView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  QCPAxisRect* slopeRect() const { return slope_rect_; }
  QCPAxisRect* elevationRect() const { return elevation_rect_; }
  // In the slope rect (%, 100 tan α): estimate, its band's edges, truth.
  QCPGraph* slopeGraph() const { return slope_; }
  QCPGraph* bandUpper() const { return band_hi_; }
  QCPGraph* bandLower() const { return band_lo_; }
  QCPGraph* trueSlopeGraph() const { return true_slope_; }
  // In the elevation rect (m): integrated estimate, GPS altitude, integrated true slope.
  QCPGraph* elevationGraph() const { return elevation_; }
  QCPGraph* altitudeGraph() const { return altitude_; }
  QCPGraph* trueElevationGraph() const { return true_elevation_; }

 protected:
  void rebuild() override;

 private:
  QCPAxisRect* slope_rect_;
  QCPAxisRect* elevation_rect_;
  QCPGraph* band_hi_;
  QCPGraph* band_lo_;
  QCPGraph* slope_;
  QCPGraph* true_slope_;
  QCPGraph* elevation_;
  QCPGraph* altitude_;
  QCPGraph* true_elevation_;
};

class MassView : public EstimatorView {
  Q_OBJECT
 public:
  MassView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  QCPGraph* massGraph() const { return mass_; }
  QCPGraph* trueMassGraph() const { return true_mass_; }
  QCPGraph* bandUpper() const { return band_hi_; }  // 1.05 true_mass
  QCPGraph* bandLower() const { return band_lo_; }  // 0.95 true_mass
  QCPGraph* pausedShading() const { return paused_; }  // 1 over paused intervals, 0 elsewhere
  // The intervals [x0, x1) where the estimator was paused, in the view's x.
  const QList<QPair<double, double>>& pausedIntervals() const { return paused_intervals_; }
  // The x where the estimator first reported convergence; nullopt if it never did.
  std::optional<double> convergedX() const { return converged_x_; }

 protected:
  void rebuild() override;

 private:
  QCPGraph* band_hi_;
  QCPGraph* band_lo_;
  QCPGraph* mass_;
  QCPGraph* true_mass_;
  QCPGraph* paused_;
  QCPItemStraightLine* converged_line_;
  QCPItemText* converged_label_;
  QList<QPair<double, double>> paused_intervals_;
  std::optional<double> converged_x_;
};

}  // namespace ridescope
