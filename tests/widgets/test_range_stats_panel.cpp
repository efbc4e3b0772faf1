// Statistics over the selected range, against closed-form values.

#include "widgets/plot_area.h"
#include "widgets/range_stats_panel.h"
#include "widgets/ride_collection.h"
#include "widget_test_rides.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ridescope {
namespace {

constexpr double kAmplitude = 3.0;
constexpr double kFrequency_Hz = 0.5;  // period 2 s

double cellNumber(const RangeStatsPanel& panel, int row, int column) {
  bool ok = false;
  const double value = QLocale::c().toDouble(panel.cellText(row, column), &ok);
  return ok ? value : std::nan("");
}

class RangeStatsPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QLocale::setDefault(QLocale::c());
    auto ride = std::make_shared<Ride>();
    const TimeBase t = test::timeBase(10'001, 0.001);  // 0 … 10 s at 1 kHz
    ride->addChannel(test::channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
    ride->addChannel(test::channel("az", "m/s²", t, [](double s) {
      return kAmplitude * std::sin(2.0 * std::numbers::pi * kFrequency_Hz * s);
    }, ChannelGroup::Onboard));
    id = rides.add(ride, QStringLiteral("sine"));
    ASSERT_TRUE(area.addTrace(0, {id, QStringLiteral("az")}));
    ASSERT_TRUE(area.addTrace(1, {id, QStringLiteral("v")}));
  }

  RideCollection rides;
  PlotArea area{&rides};
  RangeStatsPanel panel{&area, &rides};
  int id = 0;
};

TEST_F(RangeStatsPanelTest, NothingSelectedShowsThePlaceholder) {
  EXPECT_EQ(panel.rowCount(), 0);
  EXPECT_EQ(panel.placeholderText(), QStringLiteral("Select a range with Shift+drag"));
}

TEST_F(RangeStatsPanelTest, SineOverWholePeriods) {
  area.setSelection(2.0, 6.0);  // two whole periods
  ASSERT_EQ(panel.rowCount(), 2);
  EXPECT_EQ(panel.cellText(0, RangeStatsPanel::TraceColumn), QStringLiteral("az"));
  EXPECT_EQ(panel.cellText(0, RangeStatsPanel::UnitColumn), QStringLiteral("m/s²"));
  const double rms = cellNumber(panel, 0, RangeStatsPanel::RmsColumn);
  EXPECT_NEAR(rms, kAmplitude / std::numbers::sqrt2, 1e-3 * kAmplitude / std::numbers::sqrt2);
  EXPECT_NEAR(cellNumber(panel, 0, RangeStatsPanel::MeanColumn), 0.0, 1e-3 * kAmplitude);
  EXPECT_NEAR(cellNumber(panel, 0, RangeStatsPanel::PeakToPeakColumn), 2.0 * kAmplitude, 1e-3 * 2.0 * kAmplitude);
  EXPECT_NEAR(cellNumber(panel, 0, RangeStatsPanel::MinColumn), -kAmplitude, 1e-3 * kAmplitude);
  EXPECT_NEAR(cellNumber(panel, 0, RangeStatsPanel::MaxColumn), kAmplitude, 1e-3 * kAmplitude);
  EXPECT_EQ(panel.cellText(0, RangeStatsPanel::RmsColumn), QStringLiteral("2.121"));  // 4 significant digits
  EXPECT_NEAR(cellNumber(panel, 1, RangeStatsPanel::MeanColumn), 10.0, 1e-12);

  area.clearSelection();
  EXPECT_EQ(panel.rowCount(), 0);
}

TEST_F(RangeStatsPanelTest, DistanceSelectionUsesTheDistanceOfEachSample) {
  area.setXAxisMode(XAxisMode::Distance);
  area.setSelection(20.0, 60.0);  // v = 10 m/s: 2 s … 6 s, two whole periods again
  ASSERT_EQ(panel.rowCount(), 2);
  EXPECT_NEAR(cellNumber(panel, 0, RangeStatsPanel::RmsColumn), kAmplitude / std::numbers::sqrt2,
              1e-3 * kAmplitude / std::numbers::sqrt2);
  area.setXAxisMode(XAxisMode::Time);  // a change of axis drops the selection
  EXPECT_EQ(panel.rowCount(), 0);
}

TEST_F(RangeStatsPanelTest, TracesAddedWhileSelectedJoinTheTable) {
  area.setSelection(2.0, 6.0);
  area.removePlot(1);
  EXPECT_EQ(panel.rowCount(), 1);
}

}  // namespace
}  // namespace ridescope
