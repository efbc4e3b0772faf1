// The load views on a 1 h ride at 100 Hz (360 000 samples per channel): the rainflow view
// drawing its 100 × 100 matrices (switching the component: colour maps, range–mean, level
// crossings, damage table and replot), recounting a selected 10 min range, and the slope and
// mass views rebuilding their graphs. The UI budget is a frame (16 ms) for a redraw.
//
// A custom main: the widgets need a QApplication, on the offscreen platform.

#include "widgets/estimator_views.h"
#include "widgets/plot_area.h"
#include "widgets/rainflow_view.h"
#include "widgets/ride_collection.h"

#include <benchmark/benchmark.h>

#include <QApplication>

#include <cmath>
#include <memory>
#include <string>

namespace {

using namespace ridescope;

constexpr std::size_t kSamples = 360'000;
constexpr double kRate_Hz = 100.0;

double force(double t, double phase) {
  return 1500.0 * std::sin(0.9 * t + phase) + 700.0 * std::sin(4.1 * t + 2.0 * phase) + 250.0 * std::sin(13.0 * t);
}

std::shared_ptr<Ride> hourRide() {
  auto t = std::make_shared<SampleVector>(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) (*t)[k] = static_cast<double>(k) / kRate_Hz;
  auto ride = std::make_shared<Ride>();
  auto add = [&](const std::string& name, const std::string& unit, ChannelGroup group, auto f) {
    SampleVector v(kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) v[k] = f((*t)[k]);
    ride->addChannel(Channel(name, unit, t, std::move(v), group, Interpolation::Linear));
  };
  add("v", "m/s", ChannelGroup::Onboard, [](double s) { return 15.0 + 5.0 * std::sin(0.01 * s); });
  add("FX_ft", "N", ChannelGroup::Derived, [](double s) { return force(s, 0.0); });
  add("FX_rr", "N", ChannelGroup::Derived, [](double s) { return force(s, 0.5); });
  add("FYZ_ft", "N", ChannelGroup::Derived, [](double s) { return 3000.0 + force(s, 1.0); });
  add("FYZ_rr", "N", ChannelGroup::Derived, [](double s) { return 4000.0 + force(s, 1.5); });
  add("true_Fx_ft", "N", ChannelGroup::Truth, [](double s) { return 1.02 * force(s, 0.0); });
  add("true_Fx_rr", "N", ChannelGroup::Truth, [](double s) { return 1.02 * force(s, 0.5); });
  for (const char* w : {"ft", "rr"}) {
    add(std::string("true_Fy_") + w, "N", ChannelGroup::Truth, [](double s) { return 300.0 * std::sin(0.2 * s); });
    add(std::string("true_Fz_") + w, "N", ChannelGroup::Truth, [](double s) { return 3500.0 + force(s, 1.0); });
  }
  add("slope_est", "rad", ChannelGroup::Derived, [](double s) { return 0.05 * std::sin(0.003 * s); });
  add("slope_est_sigma", "rad", ChannelGroup::Derived, [](double) { return 0.004; });
  add("mass_est", "kg", ChannelGroup::Derived, [](double s) { return 330.0 + 20.0 * std::exp(-s / 300.0); });
  add("true_mass", "kg", ChannelGroup::Truth, [](double s) { return s < 1800.0 ? 330.0 : 424.0; });
  add("mass_active", "", ChannelGroup::Derived, [](double s) { return std::fmod(s, 40.0) < 25.0 ? 1.0 : 0.0; });
  return ride;
}

struct Fixture {
  RideCollection rides;
  PlotArea plots{&rides};
  RainflowView rainflow{&plots, &rides};
  SlopeView slope{&plots, &rides};
  MassView mass{&plots, &rides};
  int id = 0;
  Fixture() {
    id = rides.add(hourRide(), QStringLiteral("one_hour"));
    for (QWidget* w : std::initializer_list<QWidget*>{&rainflow, &slope, &mass}) {
      w->resize(600, 500);
      w->show();
    }
    rainflow.setRide(id);
    rainflow.waitForCount();
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Switching the component redraws both 100 × 100 from-to matrices, both range–mean
// matrices, the level crossings and the damage table, and replots.
void BM_RainflowRedraw100x100(benchmark::State& state) {
  Fixture& f = fixture();
  int c = 0;
  for (auto _ : state) {
    f.rainflow.setComponent(static_cast<loads::LoadComponent>(c++ % 2 == 0 ? loads::kFxFt : loads::kFyzRr));
    f.rainflow.fromToPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
}
BENCHMARK(BM_RainflowRedraw100x100)->Unit(benchmark::kMillisecond);

// A 10 min selection recounted (4 components, estimate and truth: 480 000 samples) in the
// worker, until the matrices are shown.
void BM_RainflowRecountTenMinutes(benchmark::State& state) {
  Fixture& f = fixture();
  double start = 0.0;
  for (auto _ : state) {
    f.plots.setSelection(start, start + 600.0);
    f.rainflow.waitForCount();
    start = start > 2000.0 ? 0.0 : start + 1.0;
  }
}
BENCHMARK(BM_RainflowRecountTenMinutes)->Unit(benchmark::kMillisecond);

void BM_SlopeViewRebuild(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    f.slope.setRide(f.id);
    f.slope.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
}
BENCHMARK(BM_SlopeViewRebuild)->Unit(benchmark::kMillisecond);

void BM_MassViewRebuild(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    f.mass.setRide(f.id);
    f.mass.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
}
BENCHMARK(BM_MassViewRebuild)->Unit(benchmark::kMillisecond);

}  // namespace
