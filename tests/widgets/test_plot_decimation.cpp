// What the plots draw of long traces: the min-max reduction keeps every spike and every
// gap, and stays at a few points per pixel column.

#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"
#include "widgets/trace_series.h"
#include "widget_test_rides.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

double maxValue(const QCPGraph& graph) {
  double hi = -std::numeric_limits<double>::infinity();
  for (auto it = graph.data()->constBegin(); it != graph.data()->constEnd(); ++it)
    if (std::isfinite(it->value)) hi = std::max(hi, it->value);
  return hi;
}

bool hasNaN(const QCPGraph& graph) {
  for (auto it = graph.data()->constBegin(); it != graph.data()->constEnd(); ++it)
    if (std::isnan(it->value)) return true;
  return false;
}

// 10 h at 100 Hz of zeros with a single sample of 100.
std::shared_ptr<Ride> spikeRide(std::size_t spike_at) {
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(3'600'000, 0.01);
  SampleVector values(t->size(), 0.0);
  values[spike_at] = 100.0;
  ride->addChannel(Channel("az", "m/s²", t, std::move(values), ChannelGroup::Onboard, Interpolation::Linear));
  return ride;
}

TEST(PlotDecimation, ASingleSampleSpikeSurvivesTheFullView) {
  RideCollection rides;
  const int id = rides.add(spikeRide(1'234'567), QStringLiteral("long"));
  PlotArea area(&rides);
  area.resize(1600, 400);
  ASSERT_TRUE(area.addTrace(0, {id, QStringLiteral("az")}));
  area.fitAll();
  const QCPGraph& graph = *area.graph(0, 0);
  EXPECT_EQ(maxValue(graph), 100.0);
  EXPECT_LT(graph.data()->size(), 8 * 1600);  // reduced, not 3.6 M points
  // Also once laid out at its real width.
  area.show();
  area.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  EXPECT_EQ(maxValue(graph), 100.0);
  EXPECT_LE(graph.data()->size(), 4 * area.axisRect(0)->width() + 4);
  // And at every zoom that contains it.
  area.setXRange(12'000.0, 12'500.0);
  EXPECT_EQ(maxValue(graph), 100.0);
  area.setXRange(12'345.0, 12'346.0);
  EXPECT_EQ(maxValue(graph), 100.0);
}

TEST(PlotDecimation, AGapStaysAGap) {
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(200'000, 0.01);
  SampleVector values(t->size());
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = std::sin(0.001 * static_cast<double>(k));
  for (std::size_t k = 80'000; k < 80'300; ++k) values[k] = std::numeric_limits<double>::quiet_NaN();
  ride->addChannel(Channel("s_ft", "m", t, std::move(values), ChannelGroup::Onboard, Interpolation::Linear));
  RideCollection rides;
  const int id = rides.add(ride, QStringLiteral("gap"));
  PlotArea area(&rides);
  area.resize(1600, 400);
  ASSERT_TRUE(area.addTrace(0, {id, QStringLiteral("s_ft")}));
  area.fitAll();
  EXPECT_TRUE(hasNaN(*area.graph(0, 0)));  // full view: reduced
  area.setXRange(799.0, 804.0);           // zoomed in: raw samples around the gap
  EXPECT_TRUE(hasNaN(*area.graph(0, 0)));
  area.setXRange(100.0, 200.0);  // no gap in view
  EXPECT_FALSE(hasNaN(*area.graph(0, 0)));
}

TEST(PlotDecimation, ZoomedInViewsDrawRawSamplesAndRunOffTheEdges) {
  RideCollection rides;
  const int id = rides.add(test::basicRide(), QStringLiteral("ride"));
  PlotArea area(&rides);
  area.resize(1600, 400);
  ASSERT_TRUE(area.addTrace(0, {id, QStringLiteral("ramp")}));
  area.setXRange(2.005, 3.005);  // samples 2.01 … 3.00, plus 2.00 and 3.01 at the edges
  const auto data = area.graph(0, 0)->data();
  ASSERT_EQ(data->size(), 102);
  EXPECT_NEAR(data->constBegin()->key, 2.00, 1e-12);
  EXPECT_NEAR((data->constEnd() - 1)->key, 3.01, 1e-12);
  EXPECT_NEAR(data->constBegin()->value, 4.00, 1e-12);
}

}  // namespace
}  // namespace ridescope
