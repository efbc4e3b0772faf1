#include "widgets/bode_view.h"

#include "importers/import_error.h"
#include "importers/vehicle_file.h"
#include "widgets/load_view_support.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinSpeed_kmh = 5.0;
constexpr double kMaxSpeed_kmh = 250.0;

const std::array<QColor, BodeView::kCurves> kColours{QColor(31, 119, 180), QColor(214, 39, 40), QColor(90, 90, 90)};

constexpr model::Output kOutputs[BodeView::kCurves] = {model::Output::TravelFt, model::Output::TravelRr,
                                                       model::Output::Zs};

// The degree of freedom carrying most of each mode's kinetic energy (M_ii φ_i², M diagonal),
// modes ascending in frequency as naturalFrequencies_hz() lists them.
std::array<int, model::Dof::N> dominantDofs(const model::LinearInPlaneModel& m) {
  const model::LinearInPlaneModel::Modes modes = m.modes();
  std::array<int, model::Dof::N> out{};
  if (!modes.solved) {
    out = {model::Dof::ZS, model::Dof::THETA, model::Dof::ZFT, model::Dof::ZRR};
    return out;
  }
  for (int mode = 0; mode < model::Dof::N; ++mode) {
    int best = 0;
    double best_energy = -1.0;
    for (int i = 0; i < model::Dof::N; ++i) {
      const double phi = modes.shapes(i, mode);
      const double energy = m.M()(i, i) * phi * phi;
      if (energy > best_energy) {
        best_energy = energy;
        best = i;
      }
    }
    out[static_cast<std::size_t>(mode)] = best;
  }
  return out;
}

// The phase in degrees wrapped to (−180°, 180°].
double degrees(std::complex<double> h) { return std::arg(h) * 180.0 / std::numbers::pi; }

}  // namespace

BodeView::BodeView(const PlotArea* plots, const RideCollection* rides, QWidget* parent)
    : QWidget(parent), plots_(plots), rides_(rides), speed_box_(new QDoubleSpinBox(this)),
      speed_slider_(new QSlider(Qt::Horizontal, this)), follow_(new QCheckBox(tr("follow the cursor"), this)),
      caption_(new QLabel(this)), placeholder_(new QLabel(this)), plot_(new QCustomPlot(this)) {
  setObjectName(QStringLiteral("BodeView"));
  speed_box_->setObjectName(QStringLiteral("BodeSpeed"));
  speed_box_->setRange(kMinSpeed_kmh, kMaxSpeed_kmh);
  speed_box_->setDecimals(1);
  speed_box_->setSingleStep(1.0);
  speed_box_->setSuffix(tr(" km/h"));
  speed_box_->setValue(kDefaultSpeed_kmh);
  speed_slider_->setRange(static_cast<int>(kMinSpeed_kmh), static_cast<int>(kMaxSpeed_kmh));
  speed_slider_->setValue(static_cast<int>(kDefaultSpeed_kmh));
  follow_->setChecked(true);
  follow_->setToolTip(tr("The speed is the mean speed of the road roughness window under the plots' cursor"));
  caption_->setEnabled(false);
  caption_->setWordWrap(true);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setWordWrap(true);
  placeholder_->setEnabled(false);
  placeholder_->setVisible(false);

  auto* controls = new QHBoxLayout;
  auto* speed_label = new QLabel(tr("Speed"), this);
  controls->addWidget(speed_label);
  controls->addWidget(speed_slider_, 1);
  controls->addWidget(speed_box_);
  controls->addWidget(follow_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(controls);
  layout->addWidget(caption_);
  layout->addWidget(placeholder_);
  layout->addWidget(plot_, 1);

  // A change by hand stops following the cursor; the slider and box move together.
  connect(speed_box_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    const QSignalBlocker block(speed_slider_);
    speed_slider_->setValue(static_cast<int>(std::lround(v)));
    redraw();
  });
  connect(speed_slider_, &QSlider::valueChanged, this, [this](int v) {
    if (static_cast<int>(std::lround(speed_box_->value())) != v) speed_box_->setValue(v);
  });
  connect(speed_box_, &QAbstractSpinBox::editingFinished, this, [this] { follow_->setChecked(false); });
  connect(speed_slider_, &QSlider::sliderMoved, this, [this] { follow_->setChecked(false); });
  connect(follow_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) followCursor();
  });

  plot_->plotLayout()->clear();
  plot_->setAutoAddPlottableToLegend(false);
  plot_->setMinimumHeight(220);
  frequency_ticks_ = QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText);
  magnitude_rect_ = loadview::addLegendRect(plot_, 1, tr("Magnitude [–]"));
  phase_rect_ = loadview::addLegendRect(plot_, 2, tr("Phase [°]"));
  if (QCPLegend* legend = loadview::legendOf(phase_rect_)) legend->setVisible(false);
  auto* margins = new QCPMarginGroup(plot_);
  for (QCPAxisRect* r : {magnitude_rect_, phase_rect_}) {
    r->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    r->setRangeDrag(Qt::Orientations());
    r->setRangeZoom(Qt::Orientations());
    QCPAxis* x = r->axis(QCPAxis::atBottom);
    x->setScaleType(QCPAxis::stLogarithmic);
    x->setTicker(frequency_ticks_);
    x->grid()->setSubGridVisible(false);
  }
  magnitude_rect_->axis(QCPAxis::atBottom)->setTickLabels(false);
  phase_rect_->axis(QCPAxis::atBottom)->setLabel(tr("Frequency [Hz]"));
  QCPAxis* mag = magnitude_rect_->axis(QCPAxis::atLeft);
  mag->setScaleType(QCPAxis::stLogarithmic);
  mag->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  mag->setNumberFormat(QStringLiteral("eb"));
  mag->setNumberPrecision(0);
  mag->grid()->setSubGridVisible(true);
  QCPAxis* phase = phase_rect_->axis(QCPAxis::atLeft);
  auto fixed = QSharedPointer<QCPAxisTickerFixed>(new QCPAxisTickerFixed);
  fixed->setTickStep(90.0);
  fixed->setScaleStrategy(QCPAxisTickerFixed::ssNone);
  phase->setTicker(fixed);
  phase->setRange(-200.0, 200.0);
  plot_->plotLayout()->setRowStretchFactor(1, 1.6);

  const QString names[kCurves] = {tr("H_ft: front wheel travel"), tr("H_rr: rear wheel travel"),
                                  tr("z_s: sprung mass at the COG")};
  for (int c = 0; c < kCurves; ++c) {
    const QPen pen(kColours[static_cast<std::size_t>(c)], c == SprungMass ? 1.2 : 1.8,
                   c == SprungMass ? Qt::DashLine : Qt::SolidLine);
    magnitude_[static_cast<std::size_t>(c)] = loadview::addLegendGraph(magnitude_rect_, names[c], pen);
    phase_[static_cast<std::size_t>(c)] = loadview::addLegendGraph(phase_rect_, names[c], pen);
  }
  // The body's phase (it carries both wheels' inputs) only clutters the wheels' phases.
  phase_[SprungMass]->setVisible(false);
  loadview::legendInLayout(plot_, magnitude_rect_, 0, 0, 3);
  for (int i = 0; i < model::Dof::N; ++i) {
    for (QCPAxisRect* r : {magnitude_rect_, phase_rect_}) {
      QCPItemStraightLine* line = loadview::makeCursorLine(plot_, r);
      line->setPen(QPen(QColor(44, 140, 44), 1.0, Qt::DotLine));
      mode_lines_.append(line);
    }
    auto* label = new QCPItemText(plot_);
    label->setClipAxisRect(magnitude_rect_);
    label->setClipToAxisRect(true);
    label->position->setAxes(magnitude_rect_->axis(QCPAxis::atBottom), magnitude_rect_->axis(QCPAxis::atLeft));
    label->position->setAxisRect(magnitude_rect_);
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    // Upright along its line, from the bottom of the magnitude rect (where the curves
    // rarely are).
    label->setRotation(-90.0);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    label->setColor(QColor(30, 110, 30));
    QFont f = plot_->font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    label->setFont(f);
    label->setPadding(QMargins(0, 0, 2, 2));
    label->setVisible(false);
    mode_labels_.append(label);
  }

  if (plots_) {
    connect(plots_, &PlotArea::cursorMoved, this, &BodeView::followCursor);
    connect(plots_, &PlotArea::rideOffsetChanged, this, [this](int id) {
      if (id == ride_id_) followCursor();
    });
  }
  if (rides_) {
    connect(rides_, &RideCollection::rideRemoved, this, [this](int id) {
      if (id == ride_id_) setRide(0);
    });
  }
  setRide(0);
}

double BodeView::speed_kmh() const { return speed_box_->value(); }

void BodeView::setSpeed_kmh(double v) {
  if (speed_box_->value() == v) {
    redraw();
    return;
  }
  speed_box_->setValue(v);  // redraws
}

void BodeView::setFrequencyRange(double f_min_hz, double f_max_hz, int points) {
  f_min_hz_ = f_min_hz;
  f_max_hz_ = f_max_hz;
  points_ = std::max(points, 2);
  redraw();
}

void BodeView::setRide(int ride_id) {
  ride_id_ = ride_id;
  reloadVehicle();
  followCursor();
  redraw();
}

QStringList BodeView::markedLabels() const {
  QStringList out;
  for (int i = 0; i < marked_hz_.size(); ++i) out.append(mode_labels_.at(i)->text());
  return out;
}

QString BodeView::placeholderText() const { return placeholder_->isVisible() ? placeholder_->text() : QString(); }

QString BodeView::captionText() const { return caption_->text(); }

void BodeView::reloadVehicle() {
  model_.reset();
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  const RideAnalysis* analysis = open ? open->analysis.get() : nullptr;
  QString source;
  try {
    if (analysis) {
      vehicle_ = analysis->vehicle;
      // The roughness estimator's model mass (roughness_estimator.h): the file's m_s unless
      // the tuning names another.
      const double m = analysis->config.roughness.model_sprung_mass_kg;
      sprung_mass_kg_ = m > 0.0 ? m : vehicle_.sprung_mass_kg;
      source = tr("The vehicle %1 was analysed with").arg(open->name);
    } else {
      vehicle_ = ridescope::loadVehicle("reference");
      sprung_mass_kg_ = vehicle_.sprung_mass_kg;
      source = tr("The reference vehicle: no analysed ride is shown");
    }
    model_.emplace(vehicle_, sprung_mass_kg_);
  } catch (const std::exception& e) {  // ImportError: no preset, a bad file
    placeholder_->setText(tr("No vehicle to draw the transfer functions of: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  caption_base_ = tr("%1: sprung mass %2 kg, wheelbase p = %3 m")
                      .arg(QString::fromStdString(vehicle_.name))
                      .arg(sprung_mass_kg_, 0, 'f', 0)
                      .arg(vehicle_.wheelbase_m, 0, 'f', 3);
  caption_->setToolTip(source);
}

void BodeView::followCursor() {
  if (!follow_->isChecked()) return;
  const OpenRide* open = rides_ ? rides_->find(ride_id_) : nullptr;
  const double x = plots_ ? plots_->cursorX() : kNaN;
  double v_mps = kNaN;
  if (open && std::isfinite(x)) {
    const double t = plots_->rideTime(ride_id_, x);  // the ride's own time at the cursor
    const RideAnalysis* analysis = open->analysis.get();
    if (analysis && analysis->result.roughness) {
      for (const road::RoughnessWindow& w : analysis->result.roughness->windows) {
        if (t >= w.t_start_s && t <= w.t_end_s) {
          v_mps = w.mean_speed_mps;
          break;
        }
      }
    }
    const Channel* v = open->ride->find("v");
    if (!std::isfinite(v_mps) && v && std::isfinite(t)) {
      const double half = 0.5 * (analysis ? analysis->config.roughness.window_s : road::RoughnessTuning{}.window_s);
      const auto [first, last] = loadview::indexRange(v->time_s(), t - half, t + half);
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t k = first; k < last; ++k) {
        if (!std::isfinite(v->values()[k])) continue;
        sum += v->values()[k];
        ++n;
      }
      if (n > 0) v_mps = sum / static_cast<double>(n);
    }
  }
  const double kmh = std::isfinite(v_mps) ? v_mps * 3.6 : kDefaultSpeed_kmh;
  const double clamped = std::clamp(kmh, kMinSpeed_kmh, kMaxSpeed_kmh);
  if (std::abs(clamped - speed_box_->value()) > 0.049) {
    const QSignalBlocker block(follow_);
    speed_box_->setValue(clamped);
  }
}

void BodeView::redraw() {
  for (QCPGraph* g : magnitude_) g->data()->clear();
  for (QCPGraph* g : phase_) g->data()->clear();
  marked_hz_.clear();
  placeholder_->setVisible(!model_);
  plot_->setVisible(model_.has_value());
  caption_->setVisible(model_.has_value());
  if (!model_) {
    for (QCPItemStraightLine* l : std::as_const(mode_lines_)) l->setVisible(false);
    for (QCPItemText* t : std::as_const(mode_labels_)) t->setVisible(false);
    plot_->replot(QCustomPlot::rpQueuedReplot);
    Q_EMIT redrawn();
    return;
  }
  const double v = speed_kmh() / 3.6;
  const int n = points_;
  std::array<QVector<double>, kCurves> mk, mv, pk, pv;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  std::complex<double> out[model::kOutputCount];
  for (int i = 0; i < n; ++i) {
    const double f = f_min_hz_ * std::pow(f_max_hz_ / f_min_hz_, static_cast<double>(i) / (n - 1));
    model_->responses(f, v, out);
    for (std::size_t c = 0; c < kCurves; ++c) {
      const std::complex<double> h = out[static_cast<int>(kOutputs[c])];
      const double a = std::abs(h);
      mk[c].append(f);
      mv[c].append(a);
      if (a > 0.0) {
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
      const double deg = degrees(h);
      // A wrap of the phase breaks the line instead of drawing a vertical stroke.
      if (!pv[c].isEmpty() && std::isfinite(pv[c].back()) && std::abs(deg - pv[c].back()) > 180.0) {
        pk[c].append(std::sqrt(pk[c].back() * f));
        pv[c].append(kNaN);
      }
      pk[c].append(f);
      pv[c].append(deg);
    }
  }
  for (std::size_t c = 0; c < kCurves; ++c) {
    magnitude_[c]->setData(mk[c], mv[c], true);
    phase_[c]->setData(pk[c], pv[c], true);
  }
  for (QCPAxisRect* r : {magnitude_rect_, phase_rect_}) r->axis(QCPAxis::atBottom)->setRange(f_min_hz_, f_max_hz_);
  // Labelled 1–2–5 ticks over the range.
  frequency_ticks_->clear();
  for (double decade = std::pow(10.0, std::floor(std::log10(f_min_hz_))); decade <= f_max_hz_; decade *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double f = m * decade;
      if (f >= f_min_hz_ * (1.0 - 1e-9) && f <= f_max_hz_ * (1.0 + 1e-9)) frequency_ticks_->addTick(f, QLocale().toString(f, 'g', 3));
    }
  }
  caption_->setText(caption_base_ + tr(", rear delay τ = p / v = %1 s").arg(vehicle_.wheelbase_m / v, 0, 'f', 3));
  if (hi > 0.0) {
    lo = std::max(lo, hi * 1e-4);
    // Room above the curves for the legend and the mode labels.
    magnitude_rect_->axis(QCPAxis::atLeft)->setRange(lo / 1.5, hi * 12.0);
  }
  placeModes();
  plot_->replot(QCustomPlot::rpQueuedReplot);
  Q_EMIT redrawn();
}

void BodeView::placeModes() {
  const model::LinearInPlaneModel::Vec4 f = model_->naturalFrequencies_hz();
  const std::array<int, model::Dof::N> dof = dominantDofs(*model_);
  const QString names[model::Dof::N] = {tr("bounce"), tr("pitch"), tr("front wheel hop"), tr("rear wheel hop")};
  for (int i = 0; i < model::Dof::N; ++i) {
    const bool shown = std::isfinite(f(i)) && f(i) > 0.0;
    for (int r = 0; r < 2; ++r) loadview::placeCursorLine(mode_lines_.at(2 * i + r), shown ? f(i) : kNaN);
    QCPItemText* label = mode_labels_.at(i);
    label->setVisible(shown && f(i) >= f_min_hz_ && f(i) <= f_max_hz_);
    label->position->setCoords(f(i), 0.985);
    label->setText(tr("%1 %2 Hz").arg(names[dof[static_cast<std::size_t>(i)]]).arg(f(i), 0, 'f', 2));
    if (shown) marked_hz_.append(f(i));
  }
}

}  // namespace ridescope
