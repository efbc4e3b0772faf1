// The load views of chapter 2 against numbers known without them: the ASTM E1049 history
// closes exactly one cycle −1 → 3, a doubled history has 2^β the pseudo-damage, a range
// recounts only the samples inside it, the mass band is ±5 % of the truth, the paused
// shading covers the intervals the ride was built with, the elevation of a constant slope
// at constant speed rises by v t sin α, and every view follows the plots' cursor.

#include "ridescope/engine/loads/damage.h"
#include "widget_test_rides.h"
#include "widgets/channel_browser.h"
#include "widgets/estimator_views.h"
#include "widgets/plot_area.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/rainflow_view.h"
#include "widgets/ride_collection.h"

#include <gtest/gtest.h>

#include <QAbstractItemModel>
#include <QComboBox>
#include <QTableWidget>

#include <cmath>
#include <numbers>

using namespace ridescope;

namespace {

// ASTM E1049-85 (2017), section 5.4.4 example: the history whose four-point count closes
// exactly the loop −1 → 3 and leaves the residue −2, 1, −3, 5, −4, 4, −2.
const std::vector<double> kAstm{-2, 1, -3, 5, -1, 3, -4, 4, -2};

Channel series(const std::string& name, const std::vector<double>& values, ChannelGroup group, double dt = 1.0) {
  const TimeBase t = test::timeBase(values.size(), dt);
  return Channel(name, "N", t, SampleVector(values.begin(), values.end()), group, Interpolation::Linear);
}

// Unit bins centred on the integers −k … k: bin of value v is v + k.
loads::LoadsConfig unitBins(int k, loads::ResidueMethod residue) {
  loads::LoadsConfig c;
  c.bins = static_cast<std::size_t>(2 * k + 1);
  c.fx_lower_N = -k - 0.5;
  c.fx_upper_N = k + 0.5;
  c.fyz_lower_N = -k - 0.5;
  c.fyz_upper_N = k + 0.5;
  c.residue = residue;
  return c;
}

// The colour map's cell at the from/to levels (N), NaN where it is empty.
double cellAt(QCPColorMap* map, double from, double to) {
  int key = 0, value = 0;
  map->data()->coordToCell(to, from, &key, &value);
  return map->data()->cell(key, value);
}

// A long signal: a sum of sines, to exercise the counter on many cycles.
double wavy(double t) { return 800.0 * std::sin(1.3 * t) + 450.0 * std::sin(3.7 * t + 0.4) + 200.0 * std::sin(11.0 * t); }

// The value of a step graph at x: its last point at or before x.
double valueBefore(QCPGraph* graph, double x) {
  auto it = graph->data()->findEnd(x, false);
  if (it == graph->data()->constBegin()) return std::nan("");
  --it;
  return it->value;
}

}  // namespace

TEST(RainflowView, HeatmapCellsAreTheAstmCycle) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  ride->addChannel(series("FX_ft", kAstm, ChannelGroup::Derived));
  const int id = rides.add(ride, QStringLiteral("astm"));
  RainflowView view(nullptr, &rides);
  view.setConfig(unitBins(5, loads::ResidueMethod::kIgnore));
  view.setRide(id);
  view.setComponent(loads::kFxFt);

  QCPColorMap* map = view.fromToMap(RainflowView::Estimate);
  ASSERT_EQ(map->data()->keySize(), 11);
  ASSERT_EQ(map->data()->valueSize(), 11);
  // Axes in newtons: cell (to, from) sits at the bins' levels.
  EXPECT_DOUBLE_EQ(map->data()->keyRange().lower, -5.0);
  EXPECT_DOUBLE_EQ(map->data()->keyRange().upper, 5.0);
  EXPECT_EQ(cellAt(map, -1.0, 3.0), 1.0);
  int filled = 0;
  for (int k = 0; k < 11; ++k) {
    for (int v = 0; v < 11; ++v) filled += std::isfinite(map->data()->cell(k, v)) ? 1 : 0;
  }
  EXPECT_EQ(filled, 1);  // nothing but the one closed loop; empty cells are transparent
  // The level crossings of the loop −1 → 3: one upward crossing of the levels 0, 1, 2, 3
  // between its bins (boundaries −0.5 … 2.5), none elsewhere.
  const auto crossings = view.levelCrossings(RainflowView::Estimate)->data();
  int crossed = 0;
  for (auto it = crossings->constBegin(); it != crossings->constEnd(); ++it) {
    if (!std::isfinite(it->value)) continue;
    ++crossed;
    EXPECT_EQ(it->value, 1.0);
    EXPECT_GT(it->key, -1.0);
    EXPECT_LT(it->key, 3.0);
  }
  EXPECT_EQ(crossed, 4);
  // Range–mean: range 4, mean 1.
  QCPColorMap* rm = view.rangeMeanMap(RainflowView::Estimate);
  int key = 0, value = 0;
  rm->data()->coordToCell(1.0, 4.0, &key, &value);
  EXPECT_EQ(rm->data()->cell(key, value), 1.0);
}

TEST(RainflowView, LogarithmicColourScaleSharedBySideBySideMatrices) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  ride->addChannel(series("FX_ft", kAstm, ChannelGroup::Derived));
  std::vector<double> doubled;
  for (double v : kAstm) doubled.push_back(2.0 * v);
  ride->addChannel(series("true_Fx_ft", doubled, ChannelGroup::Truth));
  const int id = rides.add(ride, QStringLiteral("astm"));
  RainflowView view(nullptr, &rides);
  view.setConfig(unitBins(10, loads::ResidueMethod::kIgnore));
  view.setRide(id);
  ASSERT_EQ(view.comparison(), RainflowView::kTruth);

  EXPECT_EQ(view.colorScale()->dataScaleType(), QCPAxis::stLogarithmic);
  for (auto side : {RainflowView::Estimate, RainflowView::Comparison}) {
    EXPECT_EQ(view.fromToMap(side)->dataScaleType(), QCPAxis::stLogarithmic);
    EXPECT_EQ(view.fromToMap(side)->colorScale(), view.colorScale());
    EXPECT_EQ(view.fromToMap(side)->dataRange(), view.colorScale()->dataRange());
  }
  EXPECT_EQ(view.crossingPlot()->xAxis->scaleType(), QCPAxis::stLogarithmic);
  // The truth, twice the estimate, closes the loop −2 → 6.
  EXPECT_EQ(cellAt(view.fromToMap(RainflowView::Comparison), -2.0, 6.0), 1.0);
  // Amplitudes 2 and 4 between the bins' midpoints: d = 2^β and 4^β, ratio 2^β (β = 5).
  const double beta = loads::kDefaultDamageExponent;
  EXPECT_DOUBLE_EQ(view.pseudoDamage(RainflowView::Estimate, loads::kFxFt), std::pow(2.0, beta));
  EXPECT_DOUBLE_EQ(view.pseudoDamage(RainflowView::Comparison, loads::kFxFt), std::pow(4.0, beta));
  const QString ratio = view.damageTable()->item(0, RainflowView::RatioColumn)->text();
  EXPECT_EQ(QLocale().toDouble(ratio), std::pow(2.0, beta)) << ratio.toStdString();
}

TEST(RainflowView, SelectedRangeIsRecountedOverItsSamplesOnly) {
  for (const std::size_t samples : {20'001UL, 300'001UL}) {  // at once, and in the worker
    RideCollection rides;
    auto ride = std::make_shared<Ride>();
    const TimeBase t = test::timeBase(samples, 0.01);
    ride->addChannel(test::channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
    ride->addChannel(test::channel("FX_ft", "N", t, wavy, ChannelGroup::Derived));
    ride->addChannel(test::channel("FYZ_rr", "N", t, [](double s) { return 3000.0 + wavy(0.7 * s); }, ChannelGroup::Derived));
    const int id = rides.add(ride, QStringLiteral("wavy"));
    PlotArea plots(&rides);
    RainflowView view(&plots, &rides);
    view.setRide(id);
    const double duration = static_cast<double>(samples - 1) * 0.01;
    const double t0 = 0.2 * duration, t1 = 0.7 * duration;
    plots.setSelection(t0, t1);
    view.waitForCount();
    ASSERT_TRUE(view.countedRange().has_value());

    for (auto component : {loads::kFxFt, loads::kFyzRr}) {
      // The slice by hand: every sample with t0 <= t <= t1.
      const Channel* ch = ride->find(loads::kLoadComponentNames[component]);
      std::vector<double> slice;
      for (std::size_t k = 0; k < ch->size(); ++k) {
        if (ch->time_s()[k] >= t0 && ch->time_s()[k] <= t1) slice.push_back(ch->values()[k]);
      }
      loads::RainflowConfig rc;
      const loads::LoadsConfig lc;
      rc.lower = component == loads::kFxFt ? lc.fx_lower_N : lc.fyz_lower_N;
      rc.upper = component == loads::kFxFt ? lc.fx_upper_N : lc.fyz_upper_N;
      const loads::FromToMatrix direct = loads::rainflow(slice, rc).matrix;
      const loads::FromToMatrix* shown = view.matrix(RainflowView::Estimate, component);
      ASSERT_NE(shown, nullptr);
      ASSERT_GT(direct.total(), 10.0);
      ASSERT_EQ(shown->bins(), direct.bins());
      for (std::size_t i = 0; i < direct.counts().size(); ++i) ASSERT_EQ(shown->counts()[i], direct.counts()[i]) << i;
    }
    // Clearing the selection counts the whole ride again: more cycles.
    const double in_range = view.matrix(RainflowView::Estimate, loads::kFxFt)->total();
    plots.clearSelection();
    view.waitForCount();
    EXPECT_FALSE(view.countedRange().has_value());
    EXPECT_GT(view.matrix(RainflowView::Estimate, loads::kFxFt)->total(), 1.5 * in_range);
  }
}

TEST(RainflowView, ComparesWithAnotherEstimatedRide) {
  RideCollection rides;
  auto a = std::make_shared<Ride>();
  a->addChannel(series("FX_ft", kAstm, ChannelGroup::Derived));
  auto b = std::make_shared<Ride>();
  std::vector<double> doubled;
  for (double v : kAstm) doubled.push_back(2.0 * v);
  b->addChannel(series("FX_ft", doubled, ChannelGroup::Derived));
  const int ia = rides.add(a, QStringLiteral("A"));
  const int ib = rides.add(b, QStringLiteral("B"));
  RainflowView view(nullptr, &rides);
  view.setConfig(unitBins(10, loads::ResidueMethod::kIgnore));
  view.setRide(ia);
  // No truth on these rides: the other ride is what there is to compare with.
  EXPECT_EQ(view.comparisonSelector()->findData(RainflowView::kTruth), -1);
  ASSERT_EQ(view.comparison(), ib);
  EXPECT_EQ(cellAt(view.fromToMap(RainflowView::Comparison), -2.0, 6.0), 1.0);
  EXPECT_EQ(cellAt(view.fromToMap(RainflowView::Estimate), -1.0, 3.0), 1.0);
}

TEST(MassView, BandIsFivePercentOfTheTruthAndPausesAreShaded) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(10'001, 0.01);  // 0 … 100 s
  auto truth = [](double s) { return s < 50.0 ? 330.0 : 424.0; };
  ride->addChannel(test::channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
  ride->addChannel(test::channel("true_mass", "kg", t, truth, ChannelGroup::Truth, Interpolation::Step));
  ride->addChannel(test::channel("mass_est", "kg", t, [](double s) { return 100.0 + 2.0 * s; }, ChannelGroup::Derived));
  // Paused on [10, 20) and [60, 70.5).
  auto active = [](double s) { return (s >= 9.995 && s < 19.995) || (s >= 59.995 && s < 70.495) ? 0.0 : 1.0; };
  ride->addChannel(test::channel("mass_active", "", t, active, ChannelGroup::Derived, Interpolation::Step));
  ride->addChannel(test::channel("mass_converged", "", t, [](double s) { return s >= 39.995 ? 1.0 : 0.0; },
                                 ChannelGroup::Derived, Interpolation::Step));
  const int id = rides.add(ride, QStringLiteral("mass"));
  PlotArea plots(&rides);
  MassView view(&plots, &rides);
  view.setRide(id);

  const auto hi = view.bandUpper()->data();
  const auto lo = view.bandLower()->data();
  ASSERT_GT(hi->size(), 3);
  ASSERT_EQ(hi->size(), lo->size());
  for (int i = 0; i < hi->size(); ++i) {
    const double key = hi->at(i)->key;
    EXPECT_NEAR(hi->at(i)->value, 1.05 * truth(key), 1e-9) << key;
    EXPECT_NEAR(lo->at(i)->value, 0.95 * truth(key), 1e-9) << key;
  }
  // The band steps where the passenger gets on: its edges are kept exactly.
  EXPECT_EQ(valueBefore(view.trueMassGraph(), 49.995), 330.0);
  EXPECT_EQ(valueBefore(view.trueMassGraph(), 50.001), 424.0);

  const auto paused = view.pausedIntervals();
  ASSERT_EQ(paused.size(), 2);
  EXPECT_NEAR(paused[0].first, 10.0, 1e-9);
  EXPECT_NEAR(paused[0].second, 20.0, 1e-9);
  EXPECT_NEAR(paused[1].first, 60.0, 1e-9);
  EXPECT_NEAR(paused[1].second, 70.5, 1e-9);
  // The shading (a step graph from 0 to 1 on a hidden 0…1 axis) covers exactly those.
  auto shaded = [&view](double x) { return valueBefore(view.pausedShading(), x); };
  EXPECT_EQ(shaded(5.0), 0.0);
  EXPECT_EQ(shaded(15.0), 1.0);
  EXPECT_EQ(shaded(30.0), 0.0);
  EXPECT_EQ(shaded(70.2), 1.0);
  EXPECT_EQ(shaded(71.0), 0.0);
  ASSERT_TRUE(view.convergedX().has_value());
  EXPECT_NEAR(*view.convergedX(), 40.0, 1e-9);

  // In distance mode at 10 m/s every x is ten times the time.
  plots.setXAxisMode(XAxisMode::Distance);
  ASSERT_EQ(view.xAxisMode(), XAxisMode::Distance);
  ASSERT_EQ(view.pausedIntervals().size(), 2);
  EXPECT_NEAR(view.pausedIntervals()[0].first, 100.0, 1e-6);
  EXPECT_NEAR(*view.convergedX(), 400.0, 1e-6);
}

TEST(SlopeView, TwoSigmaBandAndElevationOfAConstantGrade) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(10'001, 0.01);  // 100 s at 10 m/s: 1000 m
  const double alpha = 0.05, sigma = 0.01;
  ride->addChannel(test::channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
  ride->addChannel(test::channel("alt", "m", t, [](double s) { return 200.0 + 10.0 * s * std::sin(0.05); }, ChannelGroup::Onboard));
  ride->addChannel(test::channel("slope_est", "rad", t, [=](double) { return alpha; }, ChannelGroup::Derived));
  ride->addChannel(test::channel("slope_est_sigma", "rad", t, [=](double) { return sigma; }, ChannelGroup::Derived));
  const int id = rides.add(ride, QStringLiteral("grade"));
  PlotArea plots(&rides);
  SlopeView view(&plots, &rides);
  view.setRide(id);

  EXPECT_TRUE(view.placeholderText().isEmpty());
  EXPECT_NEAR(view.slopeGraph()->data()->at(0)->value, 100.0 * std::tan(alpha), 1e-12);
  EXPECT_NEAR(view.bandUpper()->data()->at(0)->value, 100.0 * std::tan(alpha + 2 * sigma), 1e-12);
  EXPECT_NEAR(view.bandLower()->data()->at(0)->value, 100.0 * std::tan(alpha - 2 * sigma), 1e-12);
  EXPECT_EQ(view.bandUpper()->channelFillGraph(), view.bandLower());
  // Started at the GPS altitude (no truth here), up by v t sin α.
  const auto h = view.elevationGraph()->data();
  EXPECT_NEAR(h->at(0)->value, 200.0, 1e-9);
  EXPECT_NEAR((h->constEnd() - 1)->value, 200.0 + 1000.0 * std::sin(alpha), 1e-6);
  EXPECT_FALSE(view.trueSlopeGraph()->visible());
}

TEST(LoadViews, FollowThePlotsCursorAndRange) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(10'001, 0.01);
  ride->addChannel(test::channel("v", "m/s", t, [](double) { return 10.0; }, ChannelGroup::Onboard));
  ride->addChannel(test::channel("slope_est", "rad", t, [](double) { return 0.02; }, ChannelGroup::Derived));
  ride->addChannel(test::channel("mass_est", "kg", t, [](double) { return 330.0; }, ChannelGroup::Derived));
  ride->addChannel(test::channel("FX_ft", "N", t, wavy, ChannelGroup::Derived));
  const int id = rides.add(ride, QStringLiteral("cursor"));
  PlotArea plots(&rides);
  RainflowView rainflow(&plots, &rides);
  SlopeView slope(&plots, &rides);
  MassView mass(&plots, &rides);
  rainflow.setRide(id);
  slope.setRide(id);
  mass.setRide(id);

  plots.setCursorX(12.34);
  for (EstimatorView* view : {static_cast<EstimatorView*>(&slope), static_cast<EstimatorView*>(&mass)}) {
    EXPECT_DOUBLE_EQ(view->cursorX(), 12.34);
    QCPItemStraightLine* line = view->cursorLine(0);
    ASSERT_NE(line, nullptr);
    EXPECT_TRUE(line->visible());
    EXPECT_DOUBLE_EQ(line->point1->coords().x(), 12.34);
  }
  // The rainflow view marks the force at the cursor: wavy(12.34) between its samples.
  EXPECT_NEAR(rainflow.cursorLevel(), wavy(12.34), 2.0);

  plots.setSelection(30.0, 50.0);
  const QCPRange x = slope.slopeRect()->axis(QCPAxis::atBottom)->range();
  EXPECT_LE(x.lower, 30.0);
  EXPECT_GE(x.upper, 50.0);
  EXPECT_LT(x.size(), 40.0);  // zoomed to the range, not the whole 100 s
  ASSERT_TRUE(rainflow.countedRange().has_value());
  EXPECT_DOUBLE_EQ(rainflow.countedRange()->first, 30.0);
}

TEST(ChannelBrowser, ForcePartsHaveTheirOwnGroup) {
  RideCollection rides;
  auto ride = std::make_shared<Ride>();
  const TimeBase t = test::timeBase(11, 0.1);
  for (const char* name : {"FZ_ft", "FYZ_ft", "FZ_ft_normal", "FX_rr_wheel_dynamics"}) {
    ride->addChannel(test::channel(name, "N", t, [](double) { return 1.0; }, ChannelGroup::Derived));
  }
  rides.add(ride, QStringLiteral("parts"));
  ChannelBrowser browser(&rides);
  QAbstractItemModel* model = browser.model();
  const QModelIndex ride_index = model->index(0, 0);
  QMap<QString, QStringList> groups;
  for (int g = 0; g < model->rowCount(ride_index); ++g) {
    const QModelIndex group = model->index(g, 0, ride_index);
    for (int c = 0; c < model->rowCount(group); ++c) {
      groups[group.data().toString()] << model->index(c, 0, group).data().toString();
    }
  }
  EXPECT_EQ(groups.value(QStringLiteral("Derived")), (QStringList{QStringLiteral("FZ_ft"), QStringLiteral("FYZ_ft")}));
  EXPECT_EQ(groups.value(QStringLiteral("Estimated force parts")), (QStringList{QStringLiteral("FZ_ft_normal"), QStringLiteral("FX_rr_wheel_dynamics")}));
}
