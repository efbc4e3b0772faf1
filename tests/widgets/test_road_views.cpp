// The road roughness views (sections 3.5.4, 4.4; Figures 3.8, 4.4, 4.11, 3.13) on a ride of
// known classes: the linear model of eq. 3.15 ridden at 15 m/s over an ISO 8608 class B
// profile, slowed to 2 m/s for 3 s (windows the on/off logic switches off), then over a
// class D profile (eq. 3.13–3.14), analysed by the engine. The views must draw what the
// analysis found, the class limits of ISO 8608, and distances that add up to ∫v dt.

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/model/linear_ride.h"
#include "ridescope/engine/road/profile_generator.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/road_class_strip.h"
#include "widgets/road_psd_view.h"

#include "../engine/model/test_vehicle.h"

#include "../support/artifacts.h"

#include <gtest/gtest.h>

#include <QFileInfo>
#include <QTest>
#include <QVBoxLayout>

#include <cmath>

using namespace ridescope;

namespace {

constexpr double kRate = 100.0;
constexpr double kT0 = 5.0;        // the ride's first sample
constexpr double kFast = 15.0;     // m/s
constexpr double kSlow = 2.0;      // below the 3 m/s of section 4.4.2
constexpr std::size_t kFastSamples = 2000, kSlowSamples = 300;
constexpr std::size_t kSamples = 2 * kFastSamples + kSlowSamples;  // 43 windows of 1 s

struct RoadRide {
  std::shared_ptr<Ride> ride;
  std::shared_ptr<RideAnalysis> analysis;
};

RoadRide makeRoadRide() {
  const VehicleParameters vehicle = ridescope::testing::table32Vehicle();
  std::vector<double> speed;
  for (std::size_t k = 0; k < kSamples; ++k) {
    speed.push_back(k >= kFastSamples && k < kFastSamples + kSlowSamples ? kSlow : kFast);
  }
  // Class B up to where the slow part ends, class D after it.
  const double dx = 0.02;
  const double switch_m = kFast * kFastSamples / kRate + kSlow * kSlowSamples / kRate;
  std::vector<double> z(static_cast<std::size_t>(switch_m / dx));
  road::ProfileGenerator(road::RoadClass::B, 11).sample(0.0, dx, z);
  std::vector<double> rest(static_cast<std::size_t>(kFast * kFastSamples / kRate / dx) + 1000);
  road::ProfileGenerator(road::RoadClass::D, 12).sample(switch_m, dx, rest);
  z.insert(z.end(), rest.begin(), rest.end());
  const model::LinearRide lin =
      model::rideLinearModel(model::LinearInPlaneModel(vehicle, vehicle.sprung_mass_kg), speed, z, dx);

  RoadRide out;
  out.ride = std::make_shared<Ride>();
  auto t = std::make_shared<SampleVector>(lin.t_s.size());
  for (std::size_t k = 0; k < t->size(); ++k) (*t)[k] = kT0 + static_cast<double>(k) / kRate;
  auto add = [&](const char* name, const char* unit, const std::vector<double>& v) {
    out.ride->addChannel(Channel(name, unit, t, toSamples(v), ChannelGroup::Onboard, Interpolation::Linear));
  };
  add("v", "m/s", lin.v_mps);
  add("s_ft", "m", lin.s_ft_m);
  add("s_rr", "m", lin.s_rr_m);
  add("yaw_rate", "rad/s", std::vector<double>(lin.t_s.size(), 0.0));

  AnalysisOptions options;
  options.vehicle = vehicle;
  options.details = true;
  AnalysisResult result = analyzeRide(*out.ride, options);
  // The ride as the application opens it: road_class on the analysis time base, held.
  const auto base = std::make_shared<const SampleVector>(toSamples(result.series.t_s));
  const EstimatedSeries* cls = result.estimate("road_class");
  if (cls) {
    out.ride->addChannel(Channel("road_class", "", base, toSamples(cls->values), ChannelGroup::Derived,
                                 Interpolation::Step));
  }
  result.series = {};
  result.estimates = {};
  result.details = {};
  out.analysis = std::make_shared<RideAnalysis>();
  out.analysis->result = std::move(result);
  out.analysis->vehicle = vehicle;
  out.analysis->config = options.loads;
  return out;
}

const RoadRide& roadRide() {
  static const RoadRide ride = makeRoadRide();
  return ride;
}

// The plots with the ride's speed, the PSD view and the strip under the plots.
struct Views {
  RideCollection rides;
  QWidget window;
  PlotArea* plots;
  RoadClassStrip* strip;
  RoadPsdView* psd;
  int id = 0;

  Views() {
    plots = new PlotArea(&rides, &window);
    strip = new RoadClassStrip(plots, &rides, &window);
    auto* layout = new QVBoxLayout(&window);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(plots, 1);
    layout->addWidget(strip);
    psd = new RoadPsdView(plots, &rides);
    id = rides.add(roadRide().ride, QStringLiteral("road"), roadRide().analysis);
    plots->addTrace(0, {id, QStringLiteral("v")});
    plots->fitAll();
    psd->setRide(id);
    strip->setRide(id);
    window.resize(1000, 420);
    window.show();
    psd->resize(640, 760);
    psd->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
    plots->customPlot()->replot();
    QCoreApplication::processEvents();
  }
  ~Views() { delete psd; }
  const RoughnessSummary& summary() const { return *roadRide().analysis->result.roughness; }
};

QString letterOf(const road::RoughnessWindow& w) {
  return w.road_class ? QString(QLatin1Char(road::letter(*w.road_class))) : QStringLiteral("?");
}

}  // namespace

TEST(RoadViews, TheAnalysisFindsTheWindowsOfTheRide) {
  const RoughnessSummary& r = *roadRide().analysis->result.roughness;
  ASSERT_EQ(r.windows.size(), kSamples / 100);
  ASSERT_EQ(r.points.size(), r.windows.size());
  // Most windows on the generated class (the estimator's own tests bound how many).
  int on_b = 0, on_d = 0;
  for (std::size_t i = 0; i < 20; ++i) on_b += r.windows[i].road_class == road::RoadClass::B;
  for (std::size_t i = 23; i < 43; ++i) on_d += r.windows[i].road_class == road::RoadClass::D;
  EXPECT_GE(on_b, 15);
  EXPECT_GE(on_d, 15);
  for (std::size_t i = 20; i < 23; ++i) EXPECT_FALSE(r.windows[i].road_class.has_value()) << i;
}

TEST(RoadViews, ClassBandsAreTheIso8608Limits) {
  Views v;
  // ISO 8608: the upper limit of A is G_d(n0) = 32e-6 m³ at n0 = 0.1 cycles/m, each class
  // four times the one before; A's lower limit 8e-6 m³; eq. 3.12 with w = 2 elsewhere.
  for (int i = 0; i < 9; ++i) {
    const double limit_n0 = 8e-6 * std::pow(4.0, i);
    QCPGraph* g = v.psd->classLimitGraph(i);
    ASSERT_GE(g->data()->size(), 3) << i;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
      const double expected = limit_n0 * std::pow(it->key / 0.1, -2.0);
      EXPECT_NEAR(it->value, expected, 1e-12 * expected) << "limit " << i << " at n = " << it->key;
    }
    const auto at_n0 = g->data()->findBegin(0.1, false);
    ASSERT_NE(at_n0, g->data()->constEnd());
    EXPECT_NEAR(at_n0->key, 0.1, 1e-15);
    EXPECT_NEAR(at_n0->value, limit_n0, 1e-18) << i;
  }
  EXPECT_NEAR(v.psd->classLimitGraph(1)->data()->findBegin(0.1, false)->value, 32e-6, 1e-18);
}

TEST(RoadViews, TheWindowUnderTheCursorIsDrawnWithItsClass) {
  Views v;
  const RoughnessSummary& r = v.summary();
  EXPECT_TRUE(v.psd->placeholderText().isEmpty());
  for (const std::size_t i : {0u, 7u, 19u, 21u, 30u, 42u}) {
    const road::RoughnessWindow& w = r.windows[i];
    v.plots->setCursorX(kT0 + static_cast<double>(i) + 0.5);  // the middle of window i: 1 s each
    ASSERT_EQ(v.psd->shownWindow(), std::optional<std::size_t>(i));
    const QString title = v.psd->titleText();
    if (w.road_class) {
      EXPECT_TRUE(title.startsWith(QStringLiteral("Class %1 (confidence %2)").arg(letterOf(w)).arg(w.confidence, 0, 'f', 2)))
          << title.toStdString();
      EXPECT_TRUE(title.contains(QStringLiteral("%1 km/h").arg(3.6 * w.mean_speed_mps, 0, 'f', 1))) << title.toStdString();
      EXPECT_TRUE(v.psd->classMeanGraph()->visible());
      EXPECT_NEAR(v.psd->classMeanGraph()->data()->findBegin(0.1, false)->value, road::gdN0Mean_m3(*w.road_class),
                  1e-15);
      // The raw points are the window's (all positive here), the markers its used octaves.
      EXPECT_EQ(v.psd->rawPointsGraph()->data()->size(), static_cast<int>(r.points[i].n_cpm.size()));
      std::size_t used = 0;
      for (std::size_t b = 0; b < road::kOctaveCount; ++b) {
        if (!w.octaves.used[b]) continue;
        ++used;
        const auto it = v.psd->octaveGraph()->data()->findBegin(w.octaves.n_c_cpm[b], false);
        ASSERT_NE(it, v.psd->octaveGraph()->data()->constEnd());
        EXPECT_DOUBLE_EQ(it->key, w.octaves.n_c_cpm[b]);
        EXPECT_DOUBLE_EQ(it->value, w.octaves.gd_m3[b]);
      }
      EXPECT_EQ(used, w.octaves.bands_used);
      EXPECT_EQ(v.psd->octaveGraph()->data()->size(), static_cast<int>(used));
    } else {
      EXPECT_TRUE(title.startsWith(QStringLiteral("Unknown class (speed below 3.0 m/s)"))) << title.toStdString();
      EXPECT_FALSE(v.psd->classMeanGraph()->visible());
      EXPECT_EQ(v.psd->rawPointsGraph()->data()->size(), 0);
    }
    EXPECT_TRUE(title.contains(QStringLiteral("t = %1–%2 s").arg(kT0 + i, 0, 'f', 1).arg(kT0 + i + 1, 0, 'f', 1)))
        << title.toStdString();
  }
  v.plots->setCursorX(kT0 - 1.0);
  EXPECT_FALSE(v.psd->shownWindow().has_value());
  v.plots->setCursorX(kT0 + 43.5);  // past the last window
  EXPECT_FALSE(v.psd->shownWindow().has_value());
}

TEST(RoadViews, CursorOnAWindowBoundaryShowsTheLaterWindow) {
  Views v;
  const roadview::Windows& w = v.psd->windows();
  ASSERT_EQ(w.size(), 43u);
  for (std::size_t i = 0; i < w.size(); ++i) {  // 1 s windows from the ride's first sample
    EXPECT_NEAR(w[i].t0_s, kT0 + static_cast<double>(i), 1e-9) << i;
    EXPECT_NEAR(w[i].t1_s, kT0 + static_cast<double>(i + 1), 1e-9) << i;
  }
  for (const std::size_t i : {1u, 10u, 20u, 23u, 42u}) {
    v.plots->setCursorX(w[i].t0_s);
    EXPECT_EQ(v.psd->shownWindow(), std::optional<std::size_t>(i));
    v.plots->setCursorX(std::nextafter(w[i].t0_s, -1e9));
    EXPECT_EQ(v.psd->shownWindow(), std::optional<std::size_t>(i - 1));
  }
  v.plots->setCursorX(w[0].t0_s);
  EXPECT_EQ(v.psd->shownWindow(), std::optional<std::size_t>(0));
  v.plots->setCursorX(w[42].t1_s);
  EXPECT_FALSE(v.psd->shownWindow().has_value());
}

TEST(RoadViews, BarsOfTheWholeRideAddUpToItsDistance) {
  Views v;
  const RoughnessSummary& r = v.summary();
  const auto km = v.psd->barDistancesKm();
  double sum = 0.0;
  for (std::size_t c = 0; c < 9; ++c) {
    EXPECT_NEAR(km[c], r.distance_m[c] / 1000.0, 1e-12) << c;
    sum += km[c];
  }
  // ∫v dt of the ride: 20 s at 15 m/s, 3 s at 2 m/s, 20 s at 15 m/s = 606 m; the ride's
  // own trapezoidal distance ends one sample step (v dt = 0.15 m) short of the windows'.
  EXPECT_NEAR(sum * 1000.0, 606.0, 1e-6);
  const OpenRide* open = v.rides.find(v.id);
  EXPECT_NEAR(sum * 1000.0, open->distance_m.back(), kFast / kRate + 1e-9);
  EXPECT_NEAR(km[8], 3.0 * kSlow / 1000.0, 1e-12);  // the slow windows are the unknown share
  EXPECT_TRUE(v.psd->barPlot()->plottableCount() >= 9);
}

TEST(RoadViews, BarsOfASelectedRangeAreItsWindowsDistances) {
  Views v;
  const RoughnessSummary& r = v.summary();
  const roadview::Windows& w = v.psd->windows();
  // A range covering windows 18 … 24 exactly: two fast B windows, three slow, two fast.
  v.plots->setSelection(w[18].t0_s, w[24].t1_s);
  std::array<double, 9> expected{};
  for (std::size_t i = 18; i <= 24; ++i) {
    const auto& rw = r.windows[i];
    expected[rw.road_class ? road::index(*rw.road_class) : 8] += (rw.x_end_m - rw.x_start_m) / 1000.0;
  }
  auto km = v.psd->barDistancesKm();
  double sum = 0.0;
  for (std::size_t c = 0; c < 9; ++c) {
    EXPECT_NEAR(km[c], expected[c], 1e-12) << c;
    sum += km[c];
  }
  EXPECT_NEAR(sum, (4 * kFast + 3 * kSlow) / 1000.0, 1e-9);  // 66 m
  EXPECT_NEAR(km[8], 3 * kSlow / 1000.0, 1e-12);
  // Half of window 30 only: half its distance, prorated by time.
  v.plots->setSelection(w[30].t0_s + 0.5, w[30].t1_s);
  km = v.psd->barDistancesKm();
  sum = 0.0;
  for (const double d : km) sum += d;
  EXPECT_NEAR(sum, 0.5 * kFast / 1000.0, 1e-9);
  v.plots->clearSelection();
  km = v.psd->barDistancesKm();
  EXPECT_NEAR(km[8], r.distance_m[8] / 1000.0, 1e-12);
}

TEST(RoadViews, StripBlocksFollowTheWindowsAndThePlotsAxis) {
  Views v;
  RoadClassStrip* s = v.strip;
  EXPECT_TRUE(s->isVisible());
  const RoughnessSummary& r = v.summary();
  ASSERT_EQ(s->blocks().size(), 43);
  for (int i = 0; i < s->blocks().size(); ++i) {
    const auto& b = s->blocks().at(i);
    EXPECT_NEAR(b.x0, kT0 + i, 1e-9);
    EXPECT_NEAR(b.x1, kT0 + i + 1, 1e-9);
    const auto& rw = r.windows[static_cast<std::size_t>(i)];
    EXPECT_EQ(b.road_class, rw.road_class ? static_cast<int>(road::index(*rw.road_class)) : -1);
  }
  // Aligned with the plots' axis rect: same left and right edge on screen, same x mapping.
  QCPAxisRect* rect = v.plots->axisRect(0);
  const QPoint rect_left = v.plots->customPlot()->mapToGlobal(QPoint(rect->left(), 0));
  const auto span = s->span();
  ASSERT_TRUE(span.has_value());
  EXPECT_NEAR(span->first, s->mapFromGlobal(rect_left).x(), 0.5);
  EXPECT_NEAR(span->second - span->first, rect->width(), 1.0);
  v.plots->setXRange(kT0 + 10.0, kT0 + 30.0);
  QCoreApplication::processEvents();
  const QRectF b12 = s->blockRect(12);
  const double px = v.plots->customPlot()->mapToGlobal(
                        QPoint(static_cast<int>(std::lround(rect->axis(QCPAxis::atBottom)->coordToPixel(kT0 + 12.0))), 0))
                        .x();
  EXPECT_NEAR(b12.left(), s->mapFromGlobal(QPoint(static_cast<int>(px), 0)).x(), 1.0);
  EXPECT_NEAR(b12.width(), rect->width() / 20.0, 1.0);  // 1 s of a 20 s range
  // The tooltip of the block under the mouse.
  const auto& w12 = r.windows[12];
  const QString tip = s->toolTipAt(b12.center().toPoint());
  ASSERT_TRUE(w12.road_class.has_value());
  EXPECT_TRUE(tip.startsWith(QStringLiteral("class %1 (confidence %2), %3 km/h")
                                 .arg(letterOf(w12))
                                 .arg(w12.confidence, 0, 'f', 2)
                                 .arg(3.6 * kFast, 0, 'f', 1)))
      << tip.toStdString();
  EXPECT_TRUE(s->toolTipAt(s->blockRect(21).center().toPoint()).startsWith(QStringLiteral("unknown: speed below 3.0 m/s")));
  // Distance mode: blocks at the ride's distance of the window times.
  v.plots->setXAxisMode(XAxisMode::Distance);
  const OpenRide* open = v.rides.find(v.id);
  for (const int i : {0, 20, 42}) {
    EXPECT_NEAR(s->blocks().at(i).x0, open->distanceAt(kT0 + i), 1e-6) << i;
  }
  EXPECT_NEAR(s->blocks().at(30).x0, 20 * kFast + 3 * kSlow + 7 * kFast, kFast / kRate);
  v.plots->setXAxisMode(XAxisMode::Time);
  // A ride without a road class hides the strip.
  auto plain = std::make_shared<Ride>();
  plain->addChannel(roadRide().ride->channels().front());
  const int plain_id = v.rides.add(plain, QStringLiteral("plain"));
  s->setRide(plain_id);
  EXPECT_TRUE(s->isHidden());
  s->setRide(v.id);
  EXPECT_FALSE(s->isHidden());
}

TEST(RoadViews, ScreenshotsOfTheViews) {
  Views v;
  const roadview::Windows& w = v.psd->windows();
  v.plots->setCursorX(w[7].t0_s + 0.4);
  v.plots->setSelection(w[15].t0_s, w[30].t1_s);
  QTest::qWait(200);
  v.psd->psdPlot()->replot();
  v.psd->barPlot()->replot();
  const QString view = testArtifact(QStringLiteral("road_psd_view.png"));
  ASSERT_TRUE(v.psd->grab().save(view));
  ASSERT_TRUE(v.window.grab().save(testArtifact(QStringLiteral("road_class_strip.png"))));
  v.plots->setCursorX(w[21].t0_s + 0.4);
  QTest::qWait(100);
  v.psd->psdPlot()->replot();
  ASSERT_TRUE(v.psd->grab().save(testArtifact(QStringLiteral("road_psd_view_unknown.png"))));
  EXPECT_GT(QFileInfo(view).size(), 20'000);
}
