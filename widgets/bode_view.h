#pragma once
// The Bode plot of the linear in-plane full-vehicle model (section 3.5.3, eq. 3.15–3.29;
// Figure 3.6) at one speed: the magnitude (log–log) and phase (degrees, wrapped to
// (−180°, 180°], over log frequency) of
//   * H_ft, H_rr: front and rear wheel travel per metre of road under the front wheel,
//     compression positive (model::Output::TravelFt/TravelRr), the transfer functions the
//     road roughness estimator divides the response's PSD by (eq. 3.30–3.32); the rear
//     wheel meets the road τ = p / v later (eq. 3.20), so H_rr carries the delay e^(−iωτ);
//   * z_s / z_R: the sprung mass' bounce at the COG, for orientation (it tends to 1 as
//     f → 0, where the whole vehicle follows the road and the suspension does not move).
// Dotted lines mark the undamped natural frequencies of the model (√eig(M⁻¹K) / 2π), each
// named after the degree of freedom that carries most of the mode's kinetic energy
// (bounce, pitch, front or rear wheel hop).
//
// The vehicle is that of the ride's analysis (RideAnalysis::vehicle, with the roughness
// estimator's model sprung mass), or the `reference` preset when no analysed ride is shown.
// The speed is set with the spin box or slider (km/h); while "follow the cursor" is checked
// it is the mean speed of the roughness window under the plots' cursor (else of the
// window's length of `v` around it), or 50 km/h without one.

#include "ridescope/engine/model/linear_inplane.h"
#include "ridescope/engine/vehicle.h"
#include "widgets/qcustomplot_include.h"

#include <QList>
#include <QWidget>

#include <array>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace ridescope {

class PlotArea;
class RideCollection;

class BodeView : public QWidget {
  Q_OBJECT
 public:
  enum Curve { FrontTravel = 0, RearTravel = 1, SprungMass = 2 };
  static constexpr int kCurves = 3;
  static constexpr double kDefaultSpeed_kmh = 50.0;

  BodeView(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  void setRide(int ride_id);
  int ride() const { return ride_id_; }
  double speed_kmh() const;
  void setSpeed_kmh(double v);
  // Frequency grid of the curves (log-spaced, `points` of them); 0.5 … 50 Hz by default.
  void setFrequencyRange(double f_min_hz, double f_max_hz, int points = 600);

  // The model the curves are drawn from (nullopt: no vehicle could be had).
  const std::optional<model::LinearInPlaneModel>& model() const { return model_; }
  const VehicleParameters& vehicle() const { return vehicle_; }
  double sprungMass_kg() const { return sprung_mass_kg_; }

  QCustomPlot* customPlot() const { return plot_; }
  QCPAxisRect* magnitudeRect() const { return magnitude_rect_; }
  QCPAxisRect* phaseRect() const { return phase_rect_; }
  QCPGraph* magnitudeGraph(Curve c) const { return magnitude_[c]; }
  // Phase in degrees; NaN at the wraps so the line breaks there.
  QCPGraph* phaseGraph(Curve c) const { return phase_[c]; }
  // The natural frequencies marked (Hz, ascending) and their labels.
  const QList<double>& markedFrequencies_hz() const { return marked_hz_; }
  QStringList markedLabels() const;
  QDoubleSpinBox* speedBox() const { return speed_box_; }
  QSlider* speedSlider() const { return speed_slider_; }
  QCheckBox* followCursorBox() const { return follow_; }
  QString placeholderText() const;
  QString captionText() const;

 Q_SIGNALS:
  void redrawn();

 private:
  void reloadVehicle();
  void followCursor();
  void redraw();
  void placeModes();

  const PlotArea* plots_;
  const RideCollection* rides_;
  int ride_id_ = 0;
  double f_min_hz_ = 0.5, f_max_hz_ = 50.0;
  int points_ = 600;
  VehicleParameters vehicle_;
  double sprung_mass_kg_ = 0.0;
  std::optional<model::LinearInPlaneModel> model_;
  QDoubleSpinBox* speed_box_;
  QSlider* speed_slider_;
  QCheckBox* follow_;
  QLabel* caption_;
  QString caption_base_;
  QLabel* placeholder_;
  QCustomPlot* plot_;
  QCPAxisRect* magnitude_rect_;
  QCPAxisRect* phase_rect_;
  QSharedPointer<QCPAxisTickerText> frequency_ticks_;
  std::array<QCPGraph*, kCurves> magnitude_{};
  std::array<QCPGraph*, kCurves> phase_{};
  QList<QCPItemStraightLine*> mode_lines_;
  QList<QCPItemText*> mode_labels_;
  QList<double> marked_hz_;
};

}  // namespace ridescope
