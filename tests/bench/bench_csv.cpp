// Throughput of the CSV ride-log importer: a 1 h ride at 100 Hz (the thesis' CAN bus rate,
// section 2.2) with t and 20 channels of realistic values, about 6 significant digits each,
// parsed from memory. The figure to watch is bytes_per_second.
//
// BM_ParseCsvRide is the import as the application sees it: every parse writes its ~60 MB
// of channel values into memory fresh from the system, and on some virtual machines the
// page faults of that first touch cost as much as the parsing. BM_ParseCsvRideWarmHeap asks
// glibc to keep freed memory in the process (as a long-running session does once it has
// loaded a ride), which leaves the parser's own work.

#include "importers/csv_importer.h"

#include <benchmark/benchmark.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cmath>
#include <cstdio>
#include <string>

namespace {

constexpr int kRows = 360'000;  // 1 h at 100 Hz

std::string rideLog() {
  std::string text =
      "t,v[km/h],omega_ft,omega_rr,ax,ay,az,roll_rate,pitch_rate,yaw_rate,roll,s_ft[mm],s_rr[mm],"
      "p_ft[bar],p_rr[bar],Te,gear,n_engine,alt,true_slope,throttle[%]\n";
  text.reserve(std::size_t{kRows} * 150);
  char line[512];
  for (int i = 0; i < kRows; ++i) {
    const double t = 0.01 * i;
    const double v = 60.0 + 40.0 * std::sin(t / 97.0);  // km/h
    const double w = v / 3.6 / 0.3;
    const double ax = 1.8 * std::sin(t / 7.3);
    const double ay = 3.1 * std::sin(t / 11.1);
    const double az = 9.80665 + 0.7 * std::sin(t * 31.0);
    const double roll = 0.6 * std::sin(t / 11.1);
    const int n = std::snprintf(
        line, sizeof line,
        "%.2f,%.6g,%.6g,%.6g,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4g,%.4g,%.4f,%.4f,%.5g,%d,%.5g,%.6g,%.5f,%.3g\n",
        t, v, w, w * 1.02, ax, ay, az, 0.8 * std::cos(t / 11.1), 0.05 * std::sin(t * 3.0),
        0.3 * std::sin(t / 13.0), roll, 40.0 + 15.0 * std::sin(t * 17.0), 35.0 + 12.0 * std::sin(t * 13.0),
        std::fmax(0.0, 12.0 * std::sin(t / 5.0)), std::fmax(0.0, 6.0 * std::sin(t / 5.0)),
        80.0 + 60.0 * std::sin(t / 3.0), 1 + (i / 2000) % 6, 4000.0 + 3000.0 * std::sin(t / 9.0),
        500.0 + 100.0 * std::sin(t / 600.0), 0.04 * std::sin(t / 120.0), 50.0 + 40.0 * std::sin(t / 4.0));
    text.append(line, static_cast<std::size_t>(n));
  }
  return text;
}

const std::string& text() {
  static const std::string log = rideLog();
  return log;
}

void parseLoop(benchmark::State& state) {
  const std::string& text = ::text();
  ridescope::CsvParseConfig config;
  config.source_name = "bench.csv";
  for (auto _ : state) {
    ridescope::CsvParseResult result = ridescope::parseCsvRide(text, config);
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_ParseCsvRide(benchmark::State& state) { parseLoop(state); }
BENCHMARK(BM_ParseCsvRide)->Unit(benchmark::kMillisecond);

void BM_ParseCsvRideWarmHeap(benchmark::State& state) {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  ridescope::parseCsvRide(text(), {});  // one parse to grow the heap
  parseLoop(state);
}
BENCHMARK(BM_ParseCsvRideWarmHeap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
