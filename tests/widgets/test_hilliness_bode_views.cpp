// The hilliness view (section 3.4, Figure 3.12) and the Bode view of the linear full-vehicle
// model (section 3.5.3, Figure 3.6) against closed-form numbers:
//  * a ride over grades known piecewise in distance: h_p, h_n (eq. 3.9) and every 1 km bar
//    (eq. 3.10) are Σ sin α Δx of the grades in closed form; the view follows the plots'
//    cursor and range in km whether they show time or distance;
//  * a vehicle whose pitch inertia J_s = m_s a b decouples front and rear: each end is a
//    two-mass quarter car, whose natural frequencies are the roots of a quadratic in ω²;
//    the curves peak there, the marked lines are the model's eigenvalues, the wheel travel
//    tends to m ω² / k and the body to 1 as f → 0, and the rear wheel's phase moves with
//    the speed by exactly the delay −2π f p / v.

#include "importers/vehicle_file.h"
#include "ridescope/engine/model/linear_inplane.h"
#include "widget_test_rides.h"
#include "widgets/bode_view.h"
#include "widgets/hilliness_view.h"
#include "widgets/plot_area.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/ride_collection.h"

#include "../support/artifacts.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace ridescope;

namespace {

constexpr double kPi = std::numbers::pi;

// ---- hilliness ----

struct Grade {
  double from_m, to_m, percent;
};
// 3.05 km: up 6 %, down 3 %, up 10 %, flat, down 8 %; every change on a 0.1 m sample step.
const std::vector<Grade> kGrades{
    {0.0, 400.0, 6.0}, {400.0, 1250.0, -3.0}, {1250.0, 1800.0, 10.0}, {1800.0, 2600.0, 0.0}, {2600.0, 3050.0, -8.0}};
constexpr double kSpeed = 10.0;  // m/s, at 100 Hz: 0.1 m a sample

double gradeAt(double s) {
  for (const Grade& g : kGrades) {
    if (s >= g.from_m && s < g.to_m) return std::atan(g.percent / 100.0);
  }
  return 0.0;
}

// Σ sin α over the overlap of [lo, hi) with the grades, split by sign (eq. 3.8–3.10).
std::pair<double, double> closedForm(double lo, double hi) {
  double up = 0.0, down = 0.0;
  for (const Grade& g : kGrades) {
    const double len = std::max(0.0, std::min(hi, g.to_m) - std::max(lo, g.from_m));
    const double dh = std::sin(std::atan(g.percent / 100.0)) * len;
    (dh >= 0.0 ? up : down) += dh;
  }
  return {up, down};
}

// The ride: the slope at sample k is the grade of the step (s_{k−1}, s_k] it closes (the
// counter's step takes the slope of the sample it arrives at).
std::shared_ptr<Ride> gradedRide(bool with_truth) {
  auto ride = std::make_shared<Ride>();
  const double dt = 0.01;
  const auto n = static_cast<std::size_t>(std::lround(kGrades.back().to_m / kSpeed / dt)) + 1;
  const TimeBase t = test::timeBase(n, dt);
  ride->addChannel(test::channel("v", "m/s", t, [](double) { return kSpeed; }, ChannelGroup::Onboard));
  auto slope = [](double s) { return gradeAt(kSpeed * s - 0.5 * kSpeed * 0.01); };
  ride->addChannel(test::channel("slope_est", "rad", t, slope, ChannelGroup::Derived));
  if (with_truth) ride->addChannel(test::channel("true_slope", "rad", t, slope, ChannelGroup::Truth));
  return ride;
}

double lastValue(QCPGraph* g) { return g->data()->isEmpty() ? std::nan("") : (g->data()->constEnd() - 1)->value; }

double barAt(QCPBars* bars, double key_km) {
  for (auto it = bars->data()->constBegin(); it != bars->data()->constEnd(); ++it) {
    if (std::abs(it->key - key_km) < 1e-9) return it->value;
  }
  return std::nan("");
}

void expectRelative(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

// ---- Bode ----

// Front and rear ends decoupled: J_s = m_s a b with a = p − b (the sprung mass' inertia then
// splits into m_s b / p over the front spring and m_s a / p over the rear one).
VehicleParameters decoupledVehicle() {
  VehicleParameters v;
  v.name = "decoupled";
  v.sprung_mass_kg = 200.0;
  v.wheelbase_m = 1.5;
  v.cog_to_rear_axle_m = 0.7;
  v.pitch_inertia_kgm2 = 200.0 * 0.8 * 0.7;
  v.unsprung_mass_front_kg = 15.0;
  v.unsprung_mass_rear_kg = 22.0;
  v.stiffness_front_N_per_m = 20000.0;
  v.stiffness_rear_N_per_m = 32000.0;
  v.damping_front_Ns_per_m = 250.0;
  v.damping_rear_Ns_per_m = 350.0;
  v.tyre_stiffness_N_per_m = 180000.0;
  v.tyre_damping_Ns_per_m = 20.0;
  return v;
}

// The two natural frequencies (Hz) of a quarter car: sprung m over spring k on unsprung mu
// over tyre kt: m mu ω⁴ − (k mu + (k + kt) m) ω² + k kt = 0.
std::pair<double, double> quarterCar_hz(double m, double mu, double k, double kt) {
  const double a = m * mu, b = -(k * mu + (k + kt) * m), c = k * kt;
  const double d = std::sqrt(b * b - 4.0 * a * c);
  const double w2_lo = (-b - d) / (2.0 * a), w2_hi = (-b + d) / (2.0 * a);
  return {std::sqrt(w2_lo) / (2.0 * kPi), std::sqrt(w2_hi) / (2.0 * kPi)};
}

int addAnalysedRide(RideCollection& rides, const VehicleParameters& vehicle, double v_mps,
                    std::optional<road::RoughnessWindow> window = std::nullopt) {
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(6001, 0.01);
  ride->addChannel(test::channel("v", "m/s", t, [v_mps](double) { return v_mps; }, ChannelGroup::Onboard));
  auto analysis = std::make_shared<RideAnalysis>();
  analysis->vehicle = vehicle;
  if (window) {
    analysis->result.roughness.emplace();
    analysis->result.roughness->windows.push_back(*window);
  }
  return rides.add(ride, QStringLiteral("analysed"), analysis);
}

// Local maxima of a graph's values (keys where the value exceeds both neighbours).
std::vector<double> peaks(QCPGraph* g) {
  std::vector<double> out;
  const auto d = g->data();
  for (int i = 1; i + 1 < d->size(); ++i) {
    const double y = d->at(i)->value;
    if (y > d->at(i - 1)->value && y > d->at(i + 1)->value) out.push_back(d->at(i)->key);
  }
  return out;
}

// The graph's value at the key nearest f.
double valueNear(QCPGraph* g, double f) {
  auto it = g->data()->findBegin(f, true);
  double best = std::nan(""), dist = 1e300;
  for (int k = 0; k < 3 && it != g->data()->constEnd(); ++k, ++it) {
    if (std::abs(it->key - f) < dist && std::isfinite(it->value)) {
      dist = std::abs(it->key - f);
      best = it->value;
    }
  }
  return best;
}

double wrapped(double deg) {
  double r = std::fmod(deg + 180.0, 360.0);
  if (r < 0) r += 360.0;
  return r - 180.0;
}

}  // namespace

TEST(HillinessView, CountsAreTheClosedFormOfTheGrades) {
  RideCollection rides;
  const int id = rides.add(gradedRide(true), QStringLiteral("graded"));
  HillinessView view(nullptr, &rides);
  view.setRide(id);
  ASSERT_TRUE(view.placeholderText().isEmpty()) << view.placeholderText().toStdString();

  const auto [up, down] = closedForm(0.0, 1e9);
  expectRelative(view.hp_m(), up, 1e-6, "h_p");
  expectRelative(view.hn_m(), down, 1e-6, "h_n");
  EXPECT_GT(up, 70.0);
  EXPECT_LT(down, -50.0);
  // The graphs end on the totals; the profile ends on their sum.
  expectRelative(lastValue(view.hpGraph()), up, 1e-6, "h_p graph");
  expectRelative(lastValue(view.hnGraph()), down, 1e-6, "h_n graph");
  expectRelative(lastValue(view.elevationGraph()), up + down, 1e-6, "profile");
  EXPECT_NEAR((view.hpGraph()->data()->constEnd() - 1)->key, 3.05, 1e-9);
  // h_p never falls, h_n never rises.
  double last = -1.0;
  for (auto it = view.hpGraph()->data()->constBegin(); it != view.hpGraph()->data()->constEnd(); ++it) {
    ASSERT_GE(it->value, last);
    last = it->value;
  }

  // One bar per started km, at its middle, each the closed form of its km.
  ASSERT_EQ(view.segments().size(), 4u);
  EXPECT_EQ(view.hpBars()->data()->size(), 4);
  for (int km = 0; km < 4; ++km) {
    const auto [hp, hn] = closedForm(1000.0 * km, 1000.0 * (km + 1));
    const double key = km + 0.5;
    if (hp != 0.0) expectRelative(barAt(view.hpBars(), key), hp, 1e-6, "H_p bar");
    if (hn != 0.0) expectRelative(barAt(view.hnBars(), key), hn, 1e-6, "H_n bar");
    EXPECT_NEAR(barAt(view.hpBars(), key) + barAt(view.hnBars(), key), hp + hn, 1e-6) << km;
    // The truth (the same grades here) gives the same bars.
    EXPECT_NEAR(barAt(view.trueHpBars(), key), hp, 1e-6) << km;
    EXPECT_NEAR(barAt(view.trueHnBars(), key), hn, 1e-6) << km;
  }
  EXPECT_NEAR(view.segments().back().length_m, 50.0, 1e-6);
  EXPECT_TRUE(view.trueHpGraph()->visible());
  expectRelative(lastValue(view.trueHpGraph()), up, 1e-6, "true h_p");
  EXPECT_FALSE(view.altitudeGraph()->visible());  // no `alt`
}

TEST(HillinessView, NoTruthNoTruthCurves) {
  RideCollection rides;
  const int id = rides.add(gradedRide(false), QStringLiteral("graded"));
  HillinessView view(nullptr, &rides);
  view.show();
  view.setRide(id);
  EXPECT_FALSE(view.trueHpGraph()->visible());
  EXPECT_FALSE(view.trueHpBars()->visible());
  EXPECT_TRUE(view.trueSegments().empty());
  view.setRide(0);
  EXPECT_FALSE(view.placeholderText().isEmpty());
  EXPECT_EQ(view.hp_m(), 0.0);
}

TEST(HillinessView, FollowsThePlotsInKilometres) {
  RideCollection rides;
  const int id = rides.add(gradedRide(true), QStringLiteral("graded"));
  PlotArea plots(&rides);
  plots.resize(800, 400);
  HillinessView view(&plots, &rides);
  view.resize(700, 420);
  view.setRide(id);
  EXPECT_EQ(view.barsRect()->axis(QCPAxis::atBottom)->label(), QStringLiteral("Distance [km]"));

  // Time on the plots: 150 s at 10 m/s is 1.5 km.
  plots.setXAxisMode(XAxisMode::Time);
  plots.setCursorX(150.0);
  EXPECT_NEAR(view.cursorX(), 1.5, 1e-9);
  for (int r = 0; r < 2; ++r) {
    ASSERT_NE(view.cursorLine(r), nullptr);
    EXPECT_TRUE(view.cursorLine(r)->visible());
    EXPECT_NEAR(view.cursorLine(r)->point1->coords().x(), 1.5, 1e-9);
  }
  // A range of 100 … 200 s is 1 … 2 km, the view zoomed around it.
  plots.setSelection(100.0, 200.0);
  const QCPRange x = view.elevationRect()->axis(QCPAxis::atBottom)->range();
  EXPECT_NEAR(x.center(), 1.5, 1e-9);
  EXPECT_GT(x.lower, 0.8);
  EXPECT_LT(x.upper, 2.2);
  EXPECT_EQ(view.barsRect()->axis(QCPAxis::atBottom)->range(), x);

  // Distance on the plots (m): 2 450 m is 2.45 km.
  plots.clearSelection();
  plots.setXAxisMode(XAxisMode::Distance);
  plots.setCursorX(2450.0);
  EXPECT_NEAR(view.cursorX(), 2.45, 1e-6);
  EXPECT_EQ(view.barsRect()->axis(QCPAxis::atBottom)->label(), QStringLiteral("Distance [km]"));
  // The whole ride is in view again.
  const QCPRange all = view.elevationRect()->axis(QCPAxis::atBottom)->range();
  EXPECT_LE(all.lower, 0.0 + 1e-9);
  EXPECT_GE(all.upper, 3.05 - 1e-9);

  view.customPlot()->replot();
  EXPECT_TRUE(view.grab().save(testArtifact(QStringLiteral("hilliness_view.png"))));
}

TEST(BodeView, PeaksAtTheQuarterCarFrequencies) {
  const VehicleParameters vehicle = decoupledVehicle();
  RideCollection rides;
  const int id = addAnalysedRide(rides, vehicle, 15.0);
  BodeView view(nullptr, &rides);
  view.resize(700, 480);
  view.setRide(id);
  ASSERT_TRUE(view.model().has_value());
  EXPECT_TRUE(view.placeholderText().isEmpty());
  EXPECT_DOUBLE_EQ(view.sprungMass_kg(), vehicle.sprung_mass_kg);

  const double p = vehicle.wheelbase_m, b = vehicle.cog_to_rear_axle_m, a = p - b;
  const auto front = quarterCar_hz(vehicle.sprung_mass_kg * b / p, vehicle.unsprung_mass_front_kg,
                                   vehicle.stiffness_front_N_per_m, vehicle.tyre_stiffness_N_per_m);
  const auto rear = quarterCar_hz(vehicle.sprung_mass_kg * a / p, vehicle.unsprung_mass_rear_kg,
                                  vehicle.stiffness_rear_N_per_m, vehicle.tyre_stiffness_N_per_m);
  std::vector<double> expected{front.first, front.second, rear.first, rear.second};
  std::sort(expected.begin(), expected.end());

  // The marked lines: the model's eigenvalues, which are the closed-form roots.
  const auto engine = view.model()->naturalFrequencies_hz();
  ASSERT_EQ(view.markedFrequencies_hz().size(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(view.markedFrequencies_hz()[i], engine(i)) << i;
    EXPECT_NEAR(view.markedFrequencies_hz()[i], expected[static_cast<std::size_t>(i)], 1e-9 * expected[i]) << i;
  }
  const QStringList labels = view.markedLabels();
  const auto index = [&](double f) {
    return static_cast<int>(std::min_element(expected.begin(), expected.end(),
                                             [f](double x, double y) { return std::abs(x - f) < std::abs(y - f); }) -
                            expected.begin());
  };
  EXPECT_TRUE(labels[index(front.second)].startsWith(QStringLiteral("front wheel hop")))
      << labels[index(front.second)].toStdString();
  EXPECT_TRUE(labels[index(rear.second)].startsWith(QStringLiteral("rear wheel hop")))
      << labels[index(rear.second)].toStdString();

  // Each wheel's travel peaks at its own end's two frequencies, within 3 % (light damping).
  for (auto [curve, hz] : {std::pair{BodeView::FrontTravel, front}, std::pair{BodeView::RearTravel, rear}}) {
    const std::vector<double> found = peaks(view.magnitudeGraph(curve));
    ASSERT_EQ(found.size(), 2u) << curve;
    EXPECT_NEAR(found[0], hz.first, 0.03 * hz.first) << curve;
    EXPECT_NEAR(found[1], hz.second, 0.03 * hz.second) << curve;
  }
  EXPECT_NEAR(view.magnitudeRect()->axis(QCPAxis::atBottom)->range().lower, 0.5, 1e-12);
  EXPECT_NEAR(view.magnitudeRect()->axis(QCPAxis::atBottom)->range().upper, 50.0, 1e-12);
  view.customPlot()->replot();
  EXPECT_TRUE(view.grab().save(testArtifact(QStringLiteral("bode_view_decoupled.png"))));
}

TEST(BodeView, QuasiStaticLimit) {
  const VehicleParameters vehicle = decoupledVehicle();
  RideCollection rides;
  const int id = addAnalysedRide(rides, vehicle, 15.0);
  BodeView view(nullptr, &rides);
  view.setRide(id);
  const double f = 0.01;
  view.setFrequencyRange(f, 50.0, 400);
  const double first_key = view.magnitudeGraph(BodeView::SprungMass)->data()->constBegin()->key;
  ASSERT_NEAR(first_key, f, 1e-12);
  // The whole vehicle follows the road: the body moves as the road does …
  EXPECT_NEAR(view.magnitudeGraph(BodeView::SprungMass)->data()->constBegin()->value, 1.0, 1e-3);
  // … and the suspension only carries the body's inertia: travel = m ω² / k.
  const double w2 = std::pow(2.0 * kPi * f, 2);
  const double p = vehicle.wheelbase_m, b = vehicle.cog_to_rear_axle_m;
  const double front = vehicle.sprung_mass_kg * b / p * w2 / vehicle.stiffness_front_N_per_m;
  const double rear = vehicle.sprung_mass_kg * (p - b) / p * w2 / vehicle.stiffness_rear_N_per_m;
  EXPECT_NEAR(view.magnitudeGraph(BodeView::FrontTravel)->data()->constBegin()->value, front, 0.01 * front);
  EXPECT_NEAR(view.magnitudeGraph(BodeView::RearTravel)->data()->constBegin()->value, rear, 0.01 * rear);
}

TEST(BodeView, RearPhaseCarriesTheWheelbaseDelay) {
  const VehicleParameters vehicle = decoupledVehicle();
  RideCollection rides;
  const int id = addAnalysedRide(rides, vehicle, 15.0);
  BodeView view(nullptr, &rides);
  view.setRide(id);
  view.followCursorBox()->setChecked(false);
  QSignalSpy redrawn(&view, &BodeView::redrawn);

  const double v1 = 10.0, v2 = 20.0;  // m/s
  view.speedBox()->setValue(v1 * 3.6);
  ASSERT_EQ(redrawn.count(), 1);
  EXPECT_EQ(view.speedSlider()->value(), 36);
  const std::vector<double> f{0.8, 2.0, 5.0, 11.0, 27.0, 45.0};
  std::vector<double> rear1, front1;
  for (double x : f) {
    rear1.push_back(valueNear(view.phaseGraph(BodeView::RearTravel), x));
    front1.push_back(valueNear(view.phaseGraph(BodeView::FrontTravel), x));
  }
  const QCPGraph* g = view.phaseGraph(BodeView::RearTravel);
  const double before = g->data()->at(g->data()->size() / 2)->value;
  view.speedBox()->setValue(v2 * 3.6);  // the spin box redraws
  ASSERT_EQ(redrawn.count(), 2);
  EXPECT_NE(g->data()->at(g->data()->size() / 2)->value, before);
  for (std::size_t i = 0; i < f.size(); ++i) {
    // The key nearest f is the same on both grids; the difference is e^(−iω p (1/v2 − 1/v1)).
    auto it = view.phaseGraph(BodeView::RearTravel)->data()->findBegin(f[i], true);
    double key = it->key;
    for (int k = 0; k < 3; ++k, ++it) {
      if (std::abs(it->key - f[i]) < std::abs(key - f[i]) && std::isfinite(it->value)) key = it->key;
    }
    const double delay = -360.0 * key * vehicle.wheelbase_m * (1.0 / v2 - 1.0 / v1);
    const double rear2 = valueNear(view.phaseGraph(BodeView::RearTravel), f[i]);
    EXPECT_NEAR(wrapped(rear2 - rear1[i] - delay), 0.0, 1e-6) << f[i];
    // The front wheel is the road's first contact: its phase does not depend on v here.
    EXPECT_NEAR(wrapped(valueNear(view.phaseGraph(BodeView::FrontTravel), f[i]) - front1[i]), 0.0, 1e-9) << f[i];
  }
  // The slider moves the box too.
  view.speedSlider()->setValue(90);
  EXPECT_DOUBLE_EQ(view.speedBox()->value(), 90.0);
  EXPECT_EQ(redrawn.count(), 3);
}

TEST(BodeView, SpeedOfTheWindowUnderTheCursor) {
  const VehicleParameters vehicle = decoupledVehicle();
  RideCollection rides;
  road::RoughnessWindow w;
  w.t_start_s = 10.0;
  w.t_end_s = 11.0;
  w.mean_speed_mps = 20.0;
  const int id = addAnalysedRide(rides, vehicle, 15.0, w);
  PlotArea plots(&rides);
  BodeView view(&plots, &rides);
  EXPECT_DOUBLE_EQ(view.speed_kmh(), BodeView::kDefaultSpeed_kmh);
  // Without an analysed ride the reference vehicle is drawn.
  EXPECT_EQ(view.vehicle().name, loadVehicle("reference").name);
  EXPECT_TRUE(view.model().has_value());
  view.setRide(id);
  EXPECT_EQ(view.vehicle().name, "decoupled");
  plots.setXAxisMode(XAxisMode::Time);
  plots.setCursorX(10.5);  // in the window: its mean speed
  EXPECT_NEAR(view.speed_kmh(), 72.0, 1e-9);
  plots.setCursorX(30.0);  // no window: the mean of v around it
  EXPECT_NEAR(view.speed_kmh(), 54.0, 1e-9);
  // A speed set by hand stays.
  view.followCursorBox()->setChecked(false);
  view.speedBox()->setValue(100.0);
  plots.setCursorX(10.5);
  EXPECT_DOUBLE_EQ(view.speed_kmh(), 100.0);
  view.followCursorBox()->setChecked(true);
  EXPECT_NEAR(view.speed_kmh(), 72.0, 1e-9);
}
