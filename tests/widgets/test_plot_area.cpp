// The plots of the review window: traces, the shared cursor, linked zoom, interaction,
// drag and drop, the distance axis and image export.

#include "widgets/channel_browser.h"
#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/trace_legend_item.h"
#include "widgets/trace_series.h"
#include "widget_test_rides.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

namespace ridescope {
namespace {

class PlotAreaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QLocale::setDefault(QLocale::c());
    ride_id = rides.add(test::basicRide(), QStringLiteral("ride_a"));
    area.resize(1000, 600);
    area.show();
  }
  // Lays the plots out (axis rect geometry is known only after a replot).
  void layOut() { area.customPlot()->replot(QCustomPlot::rpImmediateRefresh); }
  QPoint centreOf(int plot) const { return area.axisRect(plot)->rect().center(); }
  void sendMouse(QEvent::Type type, Qt::MouseButton button, Qt::MouseButtons buttons, QPoint pos,
                 Qt::KeyboardModifiers modifiers = {}) {
    QMouseEvent event(type, QPointF(pos), area.customPlot()->mapToGlobal(QPointF(pos)), button, buttons, modifiers);
    QApplication::sendEvent(area.customPlot(), &event);
  }

  // Drags the traces in and drops them at `pos`, as a drag from the channel browser does.
  void dropAt(const QList<TraceRef>& traces, QPoint pos) {
    std::unique_ptr<QMimeData> mime(ChannelBrowser::mimeDataFor(traces));
    QDragEnterEvent enter(pos, Qt::CopyAction, mime.get(), Qt::LeftButton, {});
    QApplication::sendEvent(&area, &enter);
    QDropEvent drop(QPointF(pos), Qt::CopyAction, mime.get(), Qt::LeftButton, {});
    QApplication::sendEvent(&area, &drop);
  }

  RideCollection rides;
  PlotArea area{&rides};
  int ride_id = 0;
};

TEST_F(PlotAreaTest, TracesFillThePlotsWithNamedGraphs) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("v")}));
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ax")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp")}));
  EXPECT_EQ(area.plotCount(), 2);
  EXPECT_EQ(area.traces(0), (QList<TraceRef>{{ride_id, QStringLiteral("v")}, {ride_id, QStringLiteral("ax")}}));
  EXPECT_GT(area.graph(0, 0)->data()->size(), 0);
  EXPECT_GT(area.graph(1, 0)->data()->size(), 0);
  EXPECT_EQ(area.graph(0, 0)->name(), QStringLiteral("v [m/s]"));
  EXPECT_EQ(area.graph(1, 0)->name(), QStringLiteral("ramp [m]"));
  EXPECT_NE(area.graph(0, 0)->pen().color(), area.graph(0, 1)->pen().color());
  EXPECT_EQ(area.customPlot()->axisRectCount(), 2);
  // Only the bottom plot labels the x-axis.
  EXPECT_FALSE(area.axisRect(0)->axis(QCPAxis::atBottom)->tickLabels());
  EXPECT_TRUE(area.axisRect(1)->axis(QCPAxis::atBottom)->tickLabels());
  EXPECT_EQ(area.axisRect(1)->axis(QCPAxis::atBottom)->label(), QStringLiteral("Time [s]"));
}

TEST_F(PlotAreaTest, UnknownRideOrChannelIsRefused) {
  EXPECT_FALSE(area.addTrace(0, {ride_id, QStringLiteral("no_such_channel")}));
  EXPECT_FALSE(area.addTrace(0, {ride_id + 100, QStringLiteral("v")}));
  EXPECT_FALSE(area.addTrace(5, {ride_id, QStringLiteral("v")}));
  EXPECT_EQ(area.plotCount(), 0);
}

TEST_F(PlotAreaTest, GraphNamesCarryTheRideWhenSeveralAreOpen) {
  const int second = rides.add(test::basicRide(), QStringLiteral("ride_b"));
  ASSERT_TRUE(area.addTrace(0, {second, QStringLiteral("v")}));
  EXPECT_EQ(area.graph(0, 0)->name(), QStringLiteral("ride_b: v [m/s]"));
}

TEST_F(PlotAreaTest, TruthIsDashedAndStepChannelsAreSteps) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("true_slope")}));
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("gear")}));
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("v")}));
  EXPECT_EQ(area.graph(0, 0)->pen().style(), Qt::DashLine);
  EXPECT_EQ(area.graph(0, 1)->lineStyle(), QCPGraph::lsStepLeft);
  EXPECT_EQ(area.graph(0, 2)->pen().style(), Qt::SolidLine);
  EXPECT_EQ(area.graph(0, 2)->lineStyle(), QCPGraph::lsLine);
}

TEST_F(PlotAreaTest, CursorUpdatesTheLegendOfEveryPlot) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ramp")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp3")}));
  ASSERT_TRUE(area.addTrace(2, {ride_id, QStringLiteral("v")}));
  QSignalSpy moved(&area, &PlotArea::cursorMoved);
  area.setCursorX(3.25);  // on a sample
  ASSERT_EQ(moved.count(), 1);
  EXPECT_DOUBLE_EQ(moved.at(0).at(0).toDouble(), 3.25);
  EXPECT_NEAR(test::numberIn(area.legendItem(0, 0)->text()), 2.0 * 3.25, 1e-9);
  EXPECT_NEAR(test::numberIn(area.legendItem(1, 0)->text()), 3.0 * 3.25, 1e-9);
  EXPECT_NEAR(test::numberIn(area.legendItem(2, 0)->text()), 10.0, 1e-9);
  EXPECT_EQ(area.legendItem(0, 0)->text(), QStringLiteral("ramp  6.500 m"));
  EXPECT_EQ(area.cursorValueText(0, 0), area.legendItem(0, 0)->text());
  EXPECT_EQ(area.legendItem(2, 0)->text(), QStringLiteral("v  10.00 m/s"));

  area.setCursorX(3.2549);  // between samples: linear interpolation of 2 t
  EXPECT_NEAR(test::numberIn(area.legendItem(0, 0)->text()), 6.510, 1e-9);  // 6.5098 to 4 digits

  area.setCursorX(-5.0);  // before the data
  EXPECT_EQ(area.legendItem(0, 0)->text(), QStringLiteral("ramp  \u2014 m"));
}

TEST_F(PlotAreaTest, LeftClickPlacesTheCursorAndArrowKeysStepIt) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ramp")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("v")}));
  layOut();
  QSignalSpy moved(&area, &PlotArea::cursorMoved);
  const QPoint at = centreOf(1);
  QTest::mouseClick(area.customPlot(), Qt::LeftButton, {}, at);
  ASSERT_GE(moved.count(), 1);
  const double x = area.axisRect(0)->axis(QCPAxis::atBottom)->pixelToCoord(at.x());
  EXPECT_NEAR(area.cursorX(), x, 1e-9);
  EXPECT_NEAR(test::numberIn(area.legendItem(0, 0)->text()), 2.0 * x, 2e-3 * x);

  area.setCursorX(3.0);
  QTest::keyClick(&area, Qt::Key_Right);
  EXPECT_NEAR(area.cursorX(), 3.01, 1e-9);  // the next sample at 100 Hz
  QTest::keyClick(&area, Qt::Key_Left);
  QTest::keyClick(&area, Qt::Key_Left);
  EXPECT_NEAR(area.cursorX(), 2.99, 1e-9);
}

TEST_F(PlotAreaTest, XRangeIsLinkedAcrossPlots) {
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(area.addTrace(i, {ride_id, QStringLiteral("ramp")}));
  QSignalSpy changed(&area, &PlotArea::xRangeChanged);
  area.axisRect(1)->axis(QCPAxis::atBottom)->setRange(4.0, 6.0);
  for (int i = 0; i < 3; ++i) {
    const QCPRange r = area.axisRect(i)->axis(QCPAxis::atBottom)->range();
    EXPECT_DOUBLE_EQ(r.lower, 4.0) << i;
    EXPECT_DOUBLE_EQ(r.upper, 6.0) << i;
  }
  EXPECT_EQ(area.xRange(), (QPair<double, double>(4.0, 6.0)));
  ASSERT_GE(changed.count(), 1);
  area.setXRange(1.0, 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(area.axisRect(i)->axis(QCPAxis::atBottom)->range().upper, 2.0);
}

TEST_F(PlotAreaTest, WheelZoomsAllPlotsAboutTheMouse) {
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(area.addTrace(i, {ride_id, QStringLiteral("ramp")}));
  area.setXRange(0.0, 20.0);
  layOut();
  const QPoint at = centreOf(0);
  const double x_at = area.axisRect(0)->axis(QCPAxis::atBottom)->pixelToCoord(at.x());
  QWheelEvent wheel(QPointF(at), area.customPlot()->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(area.customPlot(), &wheel);
  const QCPRange top = area.axisRect(0)->axis(QCPAxis::atBottom)->range();
  const QCPRange bottom = area.axisRect(1)->axis(QCPAxis::atBottom)->range();
  EXPECT_LT(top.size(), 20.0);
  EXPECT_NEAR(top.size(), 20.0 * 0.85, 1e-9);
  EXPECT_DOUBLE_EQ(top.lower, bottom.lower);
  EXPECT_DOUBLE_EQ(top.upper, bottom.upper);
  // The coordinate under the mouse stays where it was.
  EXPECT_NEAR(area.axisRect(1)->axis(QCPAxis::atBottom)->pixelToCoord(at.x()), x_at, 1e-6);

  // Ctrl+wheel zooms y of the plot under the mouse only.
  const QCPRange y0 = area.axisRect(0)->axis(QCPAxis::atLeft)->range();
  const QCPRange y1 = area.axisRect(1)->axis(QCPAxis::atLeft)->range();
  QWheelEvent ctrl_wheel(QPointF(at), area.customPlot()->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120),
                         Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(area.customPlot(), &ctrl_wheel);
  EXPECT_NEAR(area.axisRect(0)->axis(QCPAxis::atLeft)->range().size(), y0.size() * 0.85, 1e-9);
  EXPECT_DOUBLE_EQ(area.axisRect(1)->axis(QCPAxis::atLeft)->range().size(), y1.size());
}

TEST_F(PlotAreaTest, KeysZoomPanAndFit) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ramp")}));
  area.setXRange(0.0, 10.0);
  QTest::keyClick(&area, Qt::Key_Plus);
  EXPECT_NEAR(area.xRange().second - area.xRange().first, 8.0, 1e-9);
  QTest::keyClick(&area, Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_NEAR(area.xRange().first, 1.0 + 0.8, 1e-9);
  QTest::keyClick(&area, Qt::Key_Home);
  EXPECT_DOUBLE_EQ(area.xRange().first, 0.0);
  EXPECT_DOUBLE_EQ(area.xRange().second, 20.0);
}

TEST_F(PlotAreaTest, RightDragPansAndCtrlDragZoomsToTheBand) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ramp")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("v")}));
  area.setXRange(0.0, 10.0);
  layOut();
  QCPAxis* x = area.axisRect(0)->axis(QCPAxis::atBottom);
  const QPoint a = centreOf(0);
  const QPoint b = a + QPoint(100, 0);
  const double dx = x->pixelToCoord(b.x()) - x->pixelToCoord(a.x());
  sendMouse(QEvent::MouseButtonPress, Qt::RightButton, Qt::RightButton, a);
  sendMouse(QEvent::MouseMove, Qt::NoButton, Qt::RightButton, b);
  sendMouse(QEvent::MouseButtonRelease, Qt::RightButton, Qt::NoButton, b);
  EXPECT_NEAR(area.xRange().first, -dx, 1e-9);
  EXPECT_NEAR(area.xRange().second, 10.0 - dx, 1e-9);

  area.setXRange(0.0, 10.0);
  const double x0 = x->pixelToCoord(a.x());
  const double x1 = x->pixelToCoord(b.x());
  sendMouse(QEvent::MouseButtonPress, Qt::LeftButton, Qt::LeftButton, a, Qt::ControlModifier);
  sendMouse(QEvent::MouseMove, Qt::NoButton, Qt::LeftButton, b, Qt::ControlModifier);
  sendMouse(QEvent::MouseButtonRelease, Qt::LeftButton, Qt::NoButton, b, Qt::ControlModifier);
  EXPECT_NEAR(area.xRange().first, x0, 1e-9);
  EXPECT_NEAR(area.xRange().second, x1, 1e-9);
  EXPECT_NEAR(area.axisRect(1)->axis(QCPAxis::atBottom)->range().lower, x0, 1e-9);
}

TEST_F(PlotAreaTest, ShiftDragSelectsARangeAndEscClearsIt) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ramp")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("v")}));
  layOut();
  QSignalSpy selected(&area, &PlotArea::selectionChanged);
  QSignalSpy cleared(&area, &PlotArea::selectionCleared);
  QCPAxis* x = area.axisRect(0)->axis(QCPAxis::atBottom);
  const QPoint a = centreOf(1);
  const QPoint b = a + QPoint(150, 0);
  sendMouse(QEvent::MouseButtonPress, Qt::LeftButton, Qt::LeftButton, a, Qt::ShiftModifier);
  sendMouse(QEvent::MouseMove, Qt::NoButton, Qt::LeftButton, b, Qt::ShiftModifier);
  sendMouse(QEvent::MouseButtonRelease, Qt::LeftButton, Qt::NoButton, b, Qt::ShiftModifier);
  ASSERT_EQ(selected.count(), 1);
  ASSERT_TRUE(area.selection().has_value());
  EXPECT_NEAR(area.selection()->first, x->pixelToCoord(a.x()), 1e-9);
  EXPECT_NEAR(area.selection()->second, x->pixelToCoord(b.x()), 1e-9);
  QTest::keyClick(&area, Qt::Key_Escape);
  EXPECT_EQ(cleared.count(), 1);
  EXPECT_FALSE(area.selection().has_value());
}

TEST_F(PlotAreaTest, DropOntoAPlotAddsTracesAndBelowAddsAPlot) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("v")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp")}));
  layOut();
  QSignalSpy changed(&area, &PlotArea::tracesChanged);
  dropAt({{ride_id, QStringLiteral("ax")}}, centreOf(0));
  EXPECT_EQ(area.traces(0), (QList<TraceRef>{{ride_id, QStringLiteral("v")}, {ride_id, QStringLiteral("ax")}}));
  EXPECT_GE(changed.count(), 1);
  const QPoint below(centreOf(1).x(), area.height() - 2);
  EXPECT_EQ(area.dropTargetAt(below), 2);
  dropAt({{ride_id, QStringLiteral("gear")}, {ride_id, QStringLiteral("ramp3")}}, below);
  ASSERT_EQ(area.plotCount(), 3);
  EXPECT_EQ(area.traces(2),
            (QList<TraceRef>{{ride_id, QStringLiteral("gear")}, {ride_id, QStringLiteral("ramp3")}}));
}

TEST_F(PlotAreaTest, DistanceAxisUsesDistanceTravelled) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("v")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp")}));
  area.setXAxisMode(XAxisMode::Distance);
  EXPECT_EQ(area.xAxisMode(), XAxisMode::Distance);
  EXPECT_EQ(area.axisRect(1)->axis(QCPAxis::atBottom)->label(), QStringLiteral("Distance [m]"));
  // v = 10 m/s from t = 0: at t = 5 s the ride is 50 m along, at the end (20 s) 200 m.
  const TraceSeries* ramp = area.traceSeries(1, 0);
  ASSERT_NE(ramp, nullptr);
  EXPECT_NEAR(ramp->x(XAxisMode::Distance)[500], 50.0, 1e-9);
  EXPECT_NEAR(area.xRange().first, 0.0, 1e-9);
  EXPECT_NEAR(area.xRange().second, 200.0, 1e-9);
  const auto data = area.graph(1, 0)->data();
  EXPECT_NEAR((data->constEnd() - 1)->key, 200.0, 1e-9);
  // At x = 50 m the ramp 2 t reads 2 · 5 s = 10.
  area.setCursorX(50.0);
  EXPECT_NEAR(test::numberIn(area.cursorValueText(1, 0)), 10.0, 1e-9);
  area.setXAxisMode(XAxisMode::Time);
  EXPECT_NEAR(area.cursorX(), 5.0, 1e-9);  // the cursor stays at the same place of the ride
}

TEST_F(PlotAreaTest, RemovingAPlotOrTheRideRemovesItsTraces) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("v")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp")}));
  ASSERT_TRUE(area.addTrace(2, {ride_id, QStringLiteral("ax")}));
  area.removePlot(1);
  ASSERT_EQ(area.plotCount(), 2);
  EXPECT_EQ(area.traces(1), (QList<TraceRef>{{ride_id, QStringLiteral("ax")}}));
  EXPECT_EQ(area.customPlot()->graphCount(), 2);
  EXPECT_TRUE(area.axisRect(1)->axis(QCPAxis::atBottom)->tickLabels());
  layOut();
  rides.remove(ride_id);
  EXPECT_EQ(area.customPlot()->graphCount(), 0);
  EXPECT_EQ(area.plotCount(), 2);
  area.clear();
  EXPECT_EQ(area.plotCount(), 0);
  layOut();
}

TEST_F(PlotAreaTest, ExportWritesANonEmptyPng) {
  ASSERT_TRUE(area.addTrace(0, {ride_id, QStringLiteral("ax")}));
  ASSERT_TRUE(area.addTrace(1, {ride_id, QStringLiteral("ramp")}));
  area.setCursorX(4.0);
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString png = dir.filePath(QStringLiteral("plots.png"));
  ASSERT_TRUE(area.exportImage(png, 800, 500));
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(800, 500));
  const QString svg = dir.filePath(QStringLiteral("plots.svg"));
  ASSERT_TRUE(area.exportImage(svg, 800, 500));
  EXPECT_GT(QFileInfo(svg).size(), 0);
  EXPECT_FALSE(area.exportImage(dir.filePath(QStringLiteral("plots.xyz")), 800, 500));
}

}  // namespace
}  // namespace ridescope
