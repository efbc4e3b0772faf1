// Comparing rides (Ride → Compare rides…) moves a ride's traces along the plots' x by its
// offset; the docks beside the plots must then read that ride at its own time, plot x −
// offset (PlotArea::rideTime). The reference each check compares with is the same dock on
// the same ride at offset 0 with the cursor and the range at the ride's own x: a ride's
// numbers must not change by moving it. Checked on the estimated sample ride for the curve
// map, the rainflow and the road PSD docks (time and distance axis), and on a ride file
// of three bumps at known times (tests/support/bumpy_ride.h) for the labels.

#include "app/labelling_controller.h"
#include "app/main_window.h"
#include "app/ride_controller.h"
#include "widgets/curve_map_view.h"
#include "widgets/labelling_markers.h"
#include "widgets/plot_area.h"
#include "widgets/rainflow_view.h"
#include "widgets/ride_collection.h"
#include "widgets/road_psd_view.h"

#include "../support/bumpy_ride.h"
#include "window_test_support.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <optional>

using namespace ridescope;

namespace {

// What the docks show with the cursor at one plot x and a range selected.
struct DockReadings {
  std::optional<QPointF> marker;            // the curve map's cursor marker
  std::optional<std::size_t> psd_window;    // the road PSD of the window at the cursor
  double cursor_level = std::nan("");       // the rainflow view's force level at the cursor
  std::optional<QPair<double, double>> counted;  // the rainflow's counted time range
  double cycles = std::nan("");             // cycles of the shown component over the range
  double damage = std::nan("");
  std::array<double, 9> psd_km{};           // the road PSD dock's distance per ISO class
};

DockReadings read(MainWindow& window, double cursor_x, double range_lo, double range_hi) {
  PlotArea* plots = window.plotArea();
  plots->setCursorX(cursor_x);
  plots->setSelection(range_lo, range_hi);
  window.rainflowView()->waitForCount();
  QApplication::processEvents();
  DockReadings r;
  r.marker = window.curveMapView()->markerPosition();
  r.psd_window = window.roadPsdView()->shownWindow();
  r.cursor_level = window.rainflowView()->cursorLevel();
  r.counted = window.rainflowView()->countedRange();
  r.cycles = r.damage = 0.0;  // over every component
  for (std::size_t i = 0; i < loads::kLoadComponents; ++i) {
    const auto c = static_cast<loads::LoadComponent>(i);
    if (const loads::FromToMatrix* m = window.rainflowView()->matrix(RainflowView::Estimate, c)) r.cycles += m->total();
    const double d = window.rainflowView()->pseudoDamage(RainflowView::Estimate, c);
    if (std::isfinite(d)) r.damage += d;
  }
  r.psd_km = window.roadPsdView()->barDistancesKm();
  return r;
}

void expectSame(const DockReadings& moved, const DockReadings& own, const char* where) {
  SCOPED_TRACE(where);
  ASSERT_TRUE(own.marker && moved.marker);
  EXPECT_NEAR(moved.marker->x(), own.marker->x(), 1e-6);
  EXPECT_NEAR(moved.marker->y(), own.marker->y(), 1e-6);
  EXPECT_EQ(moved.psd_window, own.psd_window);
  EXPECT_DOUBLE_EQ(moved.cursor_level, own.cursor_level);
  ASSERT_TRUE(own.counted && moved.counted);
  EXPECT_NEAR(moved.counted->first, own.counted->first, 1e-9);
  EXPECT_NEAR(moved.counted->second, own.counted->second, 1e-9);
  EXPECT_DOUBLE_EQ(moved.cycles, own.cycles);
  EXPECT_DOUBLE_EQ(moved.damage, own.damage);
  for (std::size_t i = 0; i < own.psd_km.size(); ++i) EXPECT_NEAR(moved.psd_km[i], own.psd_km[i], 1e-9) << i;
}

}  // namespace

TEST(CompareDocksWindow, TheDocksReadARideDrawnAtAnOffsetAtItsOwnTime) {
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  const int id = test::simulateAndEstimateSample(window).estimated;
  ASSERT_NE(id, 0);
  ASSERT_EQ(window.curveMapView()->ride(), id);
  ASSERT_EQ(window.rainflowView()->ride(), id);
  ASSERT_EQ(window.roadPsdView()->ride(), id);
  const OpenRide* open = window.rides()->find(id);
  ASSERT_NE(open, nullptr);
  const Channel* v = open->ride->find("v");
  ASSERT_NE(v, nullptr);
  const double t_end = v->time_s().back();
  PlotArea* plots = window.plotArea();

  // Time axis: a cursor 40 % into the ride and a 60 s range after it, then the ride drawn
  // 25 s later with the cursor and the range 25 s later too.
  const double t = 0.4 * t_end, shift_s = 25.0;
  ASSERT_LT(t + 60.0 + shift_s, t_end);
  const DockReadings own = read(window, t, t, t + 60.0);
  ASSERT_TRUE(own.psd_window.has_value());
  ASSERT_GT(own.cycles, 0.0);
  // The test tells the two apart: at plot x t + 25 the ride's own samples differ.
  const DockReadings later = read(window, t + shift_s, t + shift_s, t + 60.0 + shift_s);
  ASSERT_TRUE(later.marker.has_value());
  ASSERT_GT(std::hypot(later.marker->x() - own.marker->x(), later.marker->y() - own.marker->y()), 10.0);
  ASSERT_NE(later.cycles, own.cycles);

  plots->setRideOffset(id, {shift_s, 0.0});
  expectSame(read(window, t + shift_s, t + shift_s, t + 60.0 + shift_s), own, "time axis, offset 25 s");
  EXPECT_NEAR(plots->rideTime(id, t + shift_s), t, 1e-12);
  EXPECT_NEAR(plots->plotX(id, t), t + shift_s, 1e-12);

  // Moving the ride while the cursor stays: the docks follow the ride's own time at once.
  plots->setRideOffset(id, {0.0, 0.0});
  QApplication::processEvents();
  ASSERT_TRUE(window.curveMapView()->markerPosition().has_value());
  EXPECT_NEAR(window.curveMapView()->markerPosition()->x(), later.marker->x(), 1e-6);

  // Distance axis: the distance offset (the time offset left as it is) moves the ride along x.
  plots->setRideOffset(id, {shift_s, 0.0});
  plots->setXAxisMode(XAxisMode::Distance);
  const double d = open->distanceAt(t), d_hi = open->distanceAt(t + 60.0), shift_m = 300.0;
  const DockReadings own_d = read(window, d, d, d_hi);
  plots->setRideOffset(id, {shift_s, shift_m});
  expectSame(read(window, d + shift_m, d + shift_m, d_hi + shift_m), own_d, "distance axis, offset 300 m");
  EXPECT_NEAR(plots->rideTime(id, d + shift_m), t, 1e-6);
}

TEST(CompareDocksWindow, ALabelPlacedOnARideAtAnOffsetIsStoredInItsOwnTime) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString ride_path = dir.filePath(QStringLiteral("bumpy.csv"));
  {
    QFile f(ride_path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    const std::string csv = test::bumpyRideCsv();
    f.write(csv.data(), static_cast<qint64>(csv.size()));
  }
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  QApplication::setActiveWindow(&window);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  LabellingController* labelling = window.labellingController();
  labelling->setAuthor(QStringLiteral("tester"));
  labelling->setModel(nullptr);
  labelling->setThreshold(50.0);  // no candidate: the label goes to the window at the cursor
  ASSERT_TRUE(labelling->openLabels(dir.filePath(QStringLiteral("labels.json"))));
  const int id = test::openAndWait(window, ride_path);
  ASSERT_NE(id, 0);
  ASSERT_EQ(labelling->ride(), id);

  // The ride drawn 7 s later; the cursor half a second after its second bump as drawn.
  const double shift_s = 7.0;
  window.plotArea()->setRideOffset(id, {shift_s, 0.0});
  window.plotArea()->setCursorX(test::kBumps_s[1] + 0.5 + shift_s);
  QTest::keyClick(window.plotArea(), Qt::Key_2);
  QApplication::processEvents();
  ASSERT_EQ(labelling->labels().rides.size(), 1u);
  ASSERT_EQ(labelling->labels().rides[0].events.size(), 1u);
  const double t_label = labelling->labels().rides[0].events[0].t_s;
  // Stored at the bump in the ride's own time (as at offset 0, test_labelling.cpp) …
  EXPECT_GE(t_label, test::kBumps_s[1] - test::kBumpRise_s - 1e-9);
  EXPECT_LE(t_label, test::kBumps_s[1] + 1e-9);
  // … and drawn where the ride is drawn.
  ASSERT_EQ(labelling->markers()->lines(0).size(), 1);
  EXPECT_NEAR(labelling->markers()->lines(0)[0]->point1->coords().x(), t_label + shift_s, 1e-9);
  // Moving the ride moves its label with it.
  window.plotArea()->setRideOffset(id, {-3.0, 0.0});
  QApplication::processEvents();
  ASSERT_EQ(labelling->markers()->lines(0).size(), 1);
  EXPECT_NEAR(labelling->markers()->lines(0)[0]->point1->coords().x(), t_label - 3.0, 1e-9);
}
