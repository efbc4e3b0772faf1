// The fleet store (issue target: 10 000 profiles ingested and summarised in at most 10 s
// with SQLite): profiles of the size a 25-minute ride's has (about 800 non-zero rainflow
// cells over the four components, 52 time-at-level bins, 9 road classes), 10 to a vehicle
// or each a vehicle of its own (the command's case without --meta), ingested into an SQLite
// file in one transaction, merged by the store's GROUP BY and summarised into fleet.json
// with 2000 bootstrap resamples — the whole store's, and the run's own profiles as the
// command selects them by default.

#include "importers/fleet_store.h"
#include "importers/fleet_summary.h"

#include <benchmark/benchmark.h>

#include <QTemporaryDir>

#include <cstdio>
#include <random>

namespace {

using namespace ridescope;

FleetProfile syntheticProfile(int i, std::mt19937_64& rng) {
  FleetProfile p;
  char sha[65];
  std::snprintf(sha, sizeof sha, "%064x", i + 1);
  p.input_sha256 = sha;
  p.software_version = "bench";
  p.distance_mm = 10'000'000 + static_cast<std::int64_t>(rng() % 30'000'000);
  p.duration_us = 600'000'000 + static_cast<std::int64_t>(rng() % 3'000'000'000ULL);
  p.mass_kg = 260.0 + static_cast<double>(rng() % 800) / 10.0;
  p.hp_mm = static_cast<std::int64_t>(rng() % 500'000);
  p.hn_mm = -*p.hp_mm;
  p.curviness_urad = static_cast<std::int64_t>(rng() % 50'000'000);
  p.mild_events = static_cast<std::int64_t>(rng() % 5);
  p.severe_events = static_cast<std::int64_t>(rng() % 2);
  for (const char* c : {"A", "B", "C", "D", "E", "F", "G", "H", "unknown"}) p.class_distance_mm[c] = static_cast<std::int64_t>(rng() % 5'000'000);
  const std::pair<const char*, int> levels[] = {{"v_mps", 16}, {"n_engine_rpm", 28}, {"gear", 7}};
  for (const auto& [name, bins] : levels) {
    FleetProfile::Levels l;
    for (int b = 0; b <= bins; ++b) l.edges.push_back(b);
    for (int b = 0; b < bins; ++b) l.seconds_us.push_back(static_cast<std::int64_t>(rng() % 100'000'000));
    p.time_at_level[name] = l;
  }
  const std::pair<const char*, int> components[] = {{"FX_ft", 15}, {"FX_rr", 50}, {"FYZ_ft", 360}, {"FYZ_rr", 390}};
  for (const auto& [name, cells] : components) {
    FleetProfile::Rainflow rf;
    rf.bins = 100;
    rf.upper_N = 24000.0;
    for (int c = 0; c < cells; ++c) {
      // Distinct cells about the diagonal, as a ride's from–to matrix has them.
      const int from = 20 + c / 20, to = std::min(99, from + c % 20);
      rf.cells.push_back({from, to, 1 + static_cast<std::int64_t>(rng() % 40)});
    }
    p.rainflow[name] = rf;
  }
  return p;
}

// state.range(0) profiles, state.range(1) to a vehicle. `run`: the run's own profiles
// selected, as ridescope fleet does by default; else the whole store, as with --all.
void ingestAndSummarise(benchmark::State& state, bool run) {
  const int profiles = static_cast<int>(state.range(0));
  const int per_vehicle = static_cast<int>(state.range(1));
  std::mt19937_64 rng(1);
  std::vector<FleetProfile> all;
  for (int i = 0; i < profiles; ++i) all.push_back(syntheticProfile(i, rng));
  for (auto _ : state) {
    QTemporaryDir dir;
    FleetStore store(QStringLiteral("sqlite:") + dir.filePath(QStringLiteral("fleet.sqlite")));
    store.begin();
    for (int i = 0; i < profiles; ++i) {
      const int vehicle = i / per_vehicle;
      store.ingest(all[static_cast<std::size_t>(i)], "veh-" + std::to_string(vehicle), {{"region", vehicle % 3 ? "EU" : "US"}});
    }
    store.commit();
    std::optional<std::vector<std::string>> only;
    if (run) {
      only.emplace();
      for (const FleetProfile& p : all) only->push_back(p.input_sha256);
    }
    const QJsonObject fleet = fleetJson(store.vehicles(only), store.layout(), FleetSummaryOptions{});
    benchmark::DoNotOptimize(fleet);
  }
  state.counters["profiles_per_s"] = benchmark::Counter(static_cast<double>(profiles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FleetIngestAndSummarise(benchmark::State& state) { ingestAndSummarise(state, false); }
BENCHMARK(BM_FleetIngestAndSummarise)
    ->Args({1000, 10})
    ->Args({10000, 10})
    ->Args({10000, 1})
    ->ArgNames({"profiles", "per_vehicle"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_FleetIngestAndSummariseTheRun(benchmark::State& state) { ingestAndSummarise(state, true); }
BENCHMARK(BM_FleetIngestAndSummariseTheRun)
    ->Args({10000, 10})
    ->Args({10000, 1})
    ->ArgNames({"profiles", "per_vehicle"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
