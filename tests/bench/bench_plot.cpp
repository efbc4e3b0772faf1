// Replot time of the review window's plots for a long ride: 10 h at 100 Hz (3.6 M samples)
// in one 1600 × 400 plot. The frame budget is 16 ms for a full view.
//
// A custom main: the widgets need a QApplication, on the offscreen platform.

#include "widgets/plot_area.h"
#include "widgets/ride_collection.h"

#include <benchmark/benchmark.h>

#include <QApplication>

#include <cmath>
#include <memory>
#include <vector>

namespace {

using namespace ridescope;

constexpr std::size_t kSamples = 3'600'000;
constexpr double kRate_Hz = 100.0;

// A suspension-travel-like signal with some spikes, so the reduction has work to do.
std::shared_ptr<Ride> longRide() {
  auto t = std::make_shared<SampleVector>(kSamples);
  SampleVector values(kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / kRate_Hz;
    (*t)[k] = s;
    values[k] = 0.02 * std::sin(0.7 * s) + 0.005 * std::sin(31.0 * s) + (k % 9973 == 0 ? 0.05 : 0.0);
  }
  auto ride = std::make_shared<Ride>();
  ride->addChannel(Channel("s_ft", "m", t, std::move(values), ChannelGroup::Onboard, Interpolation::Linear));
  return ride;
}

struct Fixture {
  RideCollection rides;
  PlotArea area{&rides};
  Fixture() {
    const int id = rides.add(longRide(), QStringLiteral("ten_hours"));
    area.resize(1600, 400);
    area.show();
    area.addTrace(0, {id, QStringLiteral("s_ft")});
    area.fitAll();
    area.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Full view, alternating between two slightly different full ranges so every iteration
// reduces the data again.
void BM_FullViewReplot(benchmark::State& state) {
  PlotArea& area = fixture().area;
  const double end = static_cast<double>(kSamples - 1) / kRate_Hz;
  bool toggle = false;
  for (auto _ : state) {
    toggle = !toggle;
    area.setXRange(0.0, toggle ? end : end - 0.5);
    area.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.counters["points_drawn"] = static_cast<double>(area.graph(0, 0)->data()->size());
}
BENCHMARK(BM_FullViewReplot)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// A 60 s window panned along the ride.
void BM_ZoomedPanReplot(benchmark::State& state) {
  PlotArea& area = fixture().area;
  double lo = 10'000.0;
  for (auto _ : state) {
    lo += 0.37;
    area.setXRange(lo, lo + 60.0);
    area.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.counters["points_drawn"] = static_cast<double>(area.graph(0, 0)->data()->size());
}
BENCHMARK(BM_ZoomedPanReplot)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The cursor alone: its layer is redrawn, not the plot.
void BM_CursorMove(benchmark::State& state) {
  PlotArea& area = fixture().area;
  area.fitAll();
  double x = 100.0;
  for (auto _ : state) {
    x += 3.3;
    area.setCursorX(x);
  }
}
BENCHMARK(BM_CursorMove)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace
