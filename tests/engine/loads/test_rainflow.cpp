// Four-point rainflow counting (thesis section 2.3.5) against published cases: ASTM E1049
// Fig. 6, fatpack, a-ma72/rainflow, wafo (reference/README.md names each source), and
// against a brute-force four-point rule on random histories.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "rainflow_reference.h"
#include "ridescope/engine/loads/damage.h"
#include "ridescope/engine/loads/rainflow.h"

namespace {

using namespace ridescope::loads;
using ridescope::loads::test::csvColumn;
using ridescope::loads::test::jsonArray;
using ridescope::loads::test::readText;
using ridescope::loads::test::referencePath;

std::vector<double> values(const std::vector<TurningPoint>& points) {
  std::vector<double> out;
  for (const TurningPoint& p : points) out.push_back(p.value);
  return out;
}

RainflowConfig gridOf(std::span<const double> x, std::size_t bins) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return RainflowConfig{.bins = bins, .lower = *lo, .upper = *hi};
}

// ---------------------------------------------------------------------------------------
// ASTM E1049-85 Fig. 6: -2, 1, -3, 5, -1, 3, -4, 4, -2.

const std::vector<double> kAstm{-2, 1, -3, 5, -1, 3, -4, 4, -2};

TEST(RainflowAstm, FourPointClosesOnlyMinusOneToThreeAndLeavesTheRest) {
  const RainflowResult r = rainflow(kAstm, gridOf(kAstm, kDefaultBins));
  ASSERT_EQ(r.cycles.size(), 1u);
  EXPECT_EQ(r.cycles[0].from, -1.0);
  EXPECT_EQ(r.cycles[0].to, 3.0);
  // The published full cycle: range 4, mean 1 (astm_e1049_fig6.json).
  EXPECT_EQ(r.cycles[0].range(), 4.0);
  EXPECT_EQ(r.cycles[0].mean(), 1.0);
  EXPECT_EQ(r.cycles[0].count, 1.0);
  EXPECT_EQ(values(r.residue), (std::vector<double>{-2, 1, -3, 5, -4, 4, -2}));
}

TEST(RainflowAstm, ResidueAsHalfCyclesGivesThePublishedTable) {
  const std::string json = readText(referencePath("astm_e1049_fig6.json"));
  const std::vector<double> table = jsonArray(json, "cycles");  // count, range, mean, start, end
  RainflowConfig config = gridOf(kAstm, kDefaultBins);
  config.residue = ResidueMethod::kHalfCycles;
  const RainflowResult r = rainflow(kAstm, config);
  std::vector<std::tuple<double, double, double>> ours, published;
  for (const Cycle& c : r.cycles) ours.emplace_back(c.count, c.range(), c.mean());
  for (const Cycle& c : r.residue_cycles) ours.emplace_back(c.count, c.range(), c.mean());
  for (std::size_t k = 0; k + 4 < table.size(); k += 5) published.emplace_back(table[k], table[k + 1], table[k + 2]);
  std::sort(ours.begin(), ours.end());
  std::sort(published.begin(), published.end());
  EXPECT_EQ(ours, published);
  EXPECT_DOUBLE_EQ(r.matrix.total(), jsonArray(json, "total_count").at(0));

  // eq. 2.56 with the published ranges and counts: Σ count·(range/2)^β.
  double expected = 0.0;
  for (const auto& [count, range, mean] : published) expected += count * std::pow(range / 2.0, 5.0);
  std::vector<Cycle> all = r.cycles;
  all.insert(all.end(), r.residue_cycles.begin(), r.residue_cycles.end());
  EXPECT_DOUBLE_EQ(pseudoDamage(all), expected);
}

TEST(RainflowAstm, StreamingReportsTheCycleWhenItCloses) {
  RainflowCounter counter(gridOf(kAstm, kDefaultBins));
  std::vector<std::size_t> closed_at;
  for (std::size_t k = 0; k < kAstm.size(); ++k) {
    if (!counter.push(kAstm[k]).empty()) closed_at.push_back(k);
  }
  // -1 → 3 closes when -4 turns back at 4 (the sample after -4 confirms -4 as an extreme).
  EXPECT_EQ(closed_at, (std::vector<std::size_t>{7}));
  EXPECT_EQ(values(counter.finish()), (std::vector<double>{-2, 1, -3, 5, -4, 4, -2}));
  EXPECT_TRUE(counter.closed().empty());
  EXPECT_EQ(counter.matrix().total(), 1.0);
  EXPECT_THROW(counter.push(0.0), std::logic_error);
}

// ---------------------------------------------------------------------------------------
// fatpack (Gunnstein/fatpack test.py): the 4-point method on its reversals of 11 classes.

class RainflowFatpack : public ::testing::Test {
 protected:
  std::string json = readText(referencePath("fatpack_testdata.json"));
  // The reversals are class values 1..12: bins of width 1 centred on them.
  BinGrid grid{12, 0.5, 12.5};
  static std::vector<std::pair<double, double>> pairs(const std::vector<double>& flat) {
    std::vector<std::pair<double, double>> out;
    for (std::size_t k = 0; k + 1 < flat.size(); k += 2) out.emplace_back(flat[k], flat[k + 1]);
    return out;
  }
  static std::vector<std::pair<double, double>> pairs(const std::vector<Cycle>& cycles) {
    std::vector<std::pair<double, double>> out;
    for (const Cycle& c : cycles) out.emplace_back(c.from, c.to);
    return out;
  }
};

TEST_F(RainflowFatpack, CyclesAndResidueOfTheReversals) {
  const std::vector<double> reversals = jsonArray(json, "expected", "reversals_strict_k11");
  const RainflowResult r = rainflow(reversals, {.bins = 12, .lower = 0.5, .upper = 12.5, .hysteresis = 0.0});
  EXPECT_EQ(pairs(r.cycles), pairs(jsonArray(json, "cycles_start_end")));
  EXPECT_EQ(values(r.residue), jsonArray(json, "residue", "rainflow_cycles_from_reversals"));
  EXPECT_EQ(r.turning_points, reversals.size());
}

TEST_F(RainflowFatpack, ResidueConcatenatedWithItself) {
  const std::vector<double> reversals = jsonArray(json, "expected", "reversals_strict_k11");
  const RainflowResult r = rainflow(reversals, {.bins = 12, .lower = 0.5, .upper = 12.5, .hysteresis = 0.0});
  EXPECT_EQ(pairs(r.residue_cycles), pairs(jsonArray(json, "cycles_from_concatenated_residue")));
  std::vector<Cycle> total = r.cycles;
  total.insert(total.end(), r.residue_cycles.begin(), r.residue_cycles.end());
  EXPECT_EQ(pairs(total), pairs(jsonArray(json, "cycles_total")));
  EXPECT_DOUBLE_EQ(r.matrix.total(), 12.0);
}

TEST_F(RainflowFatpack, FromToMatrixOfTheClosedCycles) {
  const std::vector<double> reversals = jsonArray(json, "expected", "reversals_strict_k11");
  RainflowCounter counter(grid, 0.0);
  counter.push(reversals);
  counter.finish();
  const std::vector<double> expected = jsonArray(json, "matrix", "rainflow_matrix_start_destination");
  ASSERT_EQ(expected.size(), 144u);
  EXPECT_EQ(std::vector<double>(counter.matrix().counts().begin(), counter.matrix().counts().end()), expected);
}

// ---------------------------------------------------------------------------------------
// a-ma72/rainflow: the small 4-point cases and the long series.

struct AmaCase {
  const char* name;
  double class_count;
};

class RainflowAma72Small : public ::testing::TestWithParam<AmaCase> {};

TEST_P(RainflowAma72Small, MatrixAndResidue) {
  const std::string json = readText(referencePath("ama72_rfcnt_cases.json"));
  const AmaCase c = GetParam();
  const std::vector<double> data = jsonArray(json, "data", c.name);
  // The case file's class rule: width = ceil((max−min)/(count−1)·100)/100, offset =
  // floor((min − width/2)·1000)/1000; hysteresis 0.99·width.
  const auto [lo, hi] = std::minmax_element(data.begin(), data.end());
  const double width = std::ceil((*hi - *lo) / (c.class_count - 1) * 100.0) / 100.0;
  const double offset = std::floor((*lo - width / 2) * 1000.0) / 1000.0;
  const auto n = static_cast<std::size_t>(c.class_count);
  RainflowConfig config{.bins = n, .lower = offset, .upper = offset + width * c.class_count,
                        .hysteresis = 0.99 * width, .residue = ResidueMethod::kIgnore};
  const RainflowResult r = rainflow(data, config);
  const std::vector<double> cells = jsonArray(json, "rfm_from_to_1based", c.name);
  std::vector<double> expected(n * n, 0.0);
  for (std::size_t k = 0; k + 2 < cells.size(); k += 3) {
    expected[(static_cast<std::size_t>(cells[k]) - 1) * n + static_cast<std::size_t>(cells[k + 1]) - 1] = cells[k + 2];
  }
  EXPECT_EQ(std::vector<double>(r.matrix.counts().begin(), r.matrix.counts().end()), expected);
  EXPECT_DOUBLE_EQ(r.matrix.total(), jsonArray(json, "rfm_sum", c.name).at(0));
  EXPECT_EQ(values(r.residue), jsonArray(json, "residue_values", c.name));
}

INSTANTIATE_TEST_SUITE_P(Cases, RainflowAma72Small,
                         ::testing::Values(AmaCase{"cycle_up", 4}, AmaCase{"cycle_down", 4},
                                           AmaCase{"small_example", 6}, AmaCase{"residue_stress_test", 4}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RainflowAma72, LongSeriesMatrixResidueAndDamage) {
  const std::string json = readText(referencePath("ama72_rfcnt_cases.json"));
  const std::vector<double> x = csvColumn(referencePath("ama72_long_series.csv"), 0, 0);
  ASSERT_EQ(x.size(), 10001u);
  // 100 classes of width 50 from −2025, hysteresis 50, residue ignored.
  const RainflowConfig config{.bins = 100, .lower = -2025.0, .upper = -2025.0 + 100 * 50.0, .hysteresis = 50.0,
                              .residue = ResidueMethod::kIgnore};
  const RainflowResult r = rainflow(x, config);
  EXPECT_DOUBLE_EQ(r.matrix.total(), jsonArray(json, "rfm_sum_full_cycles", "long_series").at(0));  // 640
  EXPECT_EQ(values(r.residue), jsonArray(json, "residue_values", "long_series"));
  // Elementary Miner: S_a = 1000 at N = 1e7, k = 5, amplitudes from the class midpoints.
  const double damage = minerDamage(r.matrix, WoehlerCurve{1000.0, 1e7, 5.0});
  EXPECT_NEAR(damage, jsonArray(json, "damage", "long_series").at(0), jsonArray(json, "damage_tolerance").at(0));
  EXPECT_EQ(r.out_of_range, 0u);

  // The default hysteresis is one bin width: the same counts.
  RainflowConfig by_default = config;
  by_default.hysteresis = -1.0;
  EXPECT_EQ(rainflow(x, by_default).matrix.counts()[0], r.matrix.counts()[0]);
  EXPECT_DOUBLE_EQ(rainflow(x, by_default).matrix.total(), 640.0);
}

TEST(RainflowAma72, RepeatedAndHalfCycleResidue) {
  // res_repeated / res_halfcycles: 2, 5, 3, 7 in 10 classes of width 1 from −0.5.
  const std::vector<double> x{2, 5, 3, 7};
  RainflowConfig config{.bins = 10, .lower = -0.5, .upper = 9.5, .hysteresis = 1.0};
  const WoehlerCurve curve{1000.0, 1e7, 5.0};
  const double d53 = 1e-7 * std::pow(1.0 / 1000.0, 5), d72 = 1e-7 * std::pow(2.5 / 1000.0, 5);
  config.residue = ResidueMethod::kRepeated;
  EXPECT_NEAR(minerDamage(rainflow(x, config).matrix, curve), d53 + d72, 1e-12 * (d53 + d72));
  config.residue = ResidueMethod::kHalfCycles;
  EXPECT_NEAR(minerDamage(rainflow(x, config).matrix, curve), d53 + 0.5 * d72, 1e-12 * (d53 + d72));
  config.residue = ResidueMethod::kIgnore;
  EXPECT_NEAR(minerDamage(rainflow(x, config).matrix, curve), d53, 1e-12 * d53);
}

// ---------------------------------------------------------------------------------------
// wafo (pywafo test_misc.py): the hysteresis filter on the turning points of
// sin(t) + 0.1·sin(50t) with h = 0.3 is its rfcfilter(tp, 0.3).

TEST(RainflowWafo, HysteresisFilterOfTheTurningPoints) {
  const std::string json = readText(referencePath("wafo_testdata.json"));
  const std::vector<double> x = csvColumn(referencePath("wafo_sin_series.csv"), 2, 1);
  TurningPointDetector detector(0.3);
  std::vector<double> points;
  double p;
  for (double i : jsonArray(json, "findextrema_indices")) {
    if (detector.push(x.at(static_cast<std::size_t>(i)), p)) points.push_back(p);
  }
  ASSERT_TRUE(detector.pending(p));
  points.push_back(p);
  const std::vector<double> expected = jsonArray(json, "rfcfilter_h0.3_on_tp");
  ASSERT_EQ(points.size(), expected.size());
  // The series is rebuilt from the formula: agreement to rounding, not bit for bit.
  for (std::size_t k = 0; k < points.size(); ++k) EXPECT_NEAR(points[k], expected[k], 1e-12) << k;
}

// ---------------------------------------------------------------------------------------
// Random histories against a brute-force reference written here.

// Turning points of x with hysteresis h, offline: from each extreme, look ahead for the
// first sample that comes back from the running extreme by at least h.
std::vector<double> referenceTurningPoints(const std::vector<double>& x, double h) {
  std::vector<double> out;
  std::size_t i = 0;
  // Direction: the first sample that leaves the band [min, max] of those before it by h.
  double lo = x.empty() ? 0.0 : x[0], hi = lo;
  int dir = 0;
  for (i = 1; i < x.size() && dir == 0; ++i) {
    if (x[i] < lo) {
      lo = x[i];
      if (hi - lo >= h) { out.push_back(hi); dir = -1; }
    } else if (x[i] > hi) {
      hi = x[i];
      if (hi - lo >= h) { out.push_back(lo); dir = +1; }
    }
  }
  if (dir == 0) return out;
  std::size_t extreme = i - 1;
  while (true) {
    std::size_t j = extreme + 1;
    while (j < x.size()) {
      const double back = dir > 0 ? x[extreme] - x[j] : x[j] - x[extreme];
      if (back < 0) extreme = j;
      else if (back > 0 && back >= h) break;
      ++j;
    }
    out.push_back(x[extreme]);
    if (j >= x.size()) return out;
    extreme = j;
    dir = -dir;
  }
}

// The four-point rule applied anywhere in the whole list until nothing closes.
void referenceFourPoint(std::vector<TurningPoint>& points, std::vector<Cycle>& cycles) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t k = 0; k + 3 < points.size(); ++k) {
      const auto [a, d] = std::minmax(points[k].bin, points[k + 3].bin);
      const auto [b, c] = std::minmax(points[k + 1].bin, points[k + 2].bin);
      if (a <= b && c <= d) {
        cycles.push_back({points[k + 1].value, points[k + 2].value, points[k + 1].bin, points[k + 2].bin, 1.0});
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(k) + 1, points.begin() + static_cast<std::ptrdiff_t>(k) + 3);
        changed = true;
        break;
      }
    }
  }
}

auto key(const Cycle& c) { return std::make_tuple(c.from, c.to, c.from_bin, c.to_bin, c.count); }
std::vector<std::tuple<double, double, std::uint32_t, std::uint32_t, double>> sorted(const std::vector<Cycle>& cs) {
  std::vector<std::tuple<double, double, std::uint32_t, std::uint32_t, double>> out;
  for (const Cycle& c : cs) out.push_back(key(c));
  std::sort(out.begin(), out.end());
  return out;
}

struct RandomHistory {
  std::vector<double> x;
  RainflowConfig config;
};

RandomHistory randomHistory(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> length(0, 400), kind(0, 2);
  std::normal_distribution<double> noise(0.0, 1.0);
  RandomHistory h;
  const int n = length(rng), k = kind(rng);
  double walk = 0.0;
  for (int i = 0; i < n; ++i) {
    walk += noise(rng);
    const double v = k == 0 ? noise(rng) : k == 1 ? walk : std::round(noise(rng) * 3.0) / 3.0;  // ties
    h.x.push_back(v);
  }
  const std::size_t bins[] = {3, 10, 37, 100};
  h.config.bins = bins[std::uniform_int_distribution<int>(0, 3)(rng)];
  // Bins fixed in advance, the history sometimes outside them.
  h.config.lower = -3.0;
  h.config.upper = k == 1 ? 10.0 : 3.0;
  const double w = (h.config.upper - h.config.lower) / static_cast<double>(h.config.bins);
  const double hysteresis[] = {-1.0, 0.0, 0.5 * w, 2.5 * w};
  h.config.hysteresis = hysteresis[std::uniform_int_distribution<int>(0, 3)(rng)];
  return h;
}

TEST(RainflowRandom, AgreesWithTheBruteForceFourPointRule) {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 400; ++trial) {
    const RandomHistory h = randomHistory(rng);
    const BinGrid grid(h.config.bins, h.config.lower, h.config.upper);
    const double hyst = h.config.hysteresis < 0 ? grid.width() : h.config.hysteresis;
    std::vector<TurningPoint> points;
    for (double v : referenceTurningPoints(h.x, hyst)) points.push_back({v, grid.bin(v)});
    std::vector<Cycle> cycles;
    referenceFourPoint(points, cycles);

    const RainflowResult r = rainflow(h.x, h.config);
    ASSERT_EQ(sorted(r.cycles), sorted(cycles)) << "trial " << trial;
    ASSERT_EQ(r.residue, points) << "trial " << trial;

    // One sample at a time: the same loops in the same order, the same residue.
    RainflowCounter counter(h.config);
    std::vector<Cycle> streamed;
    for (double v : h.x) {
      const auto closed = counter.push(v);
      streamed.insert(streamed.end(), closed.begin(), closed.end());
    }
    const std::vector<TurningPoint> residue = counter.finish();
    streamed.insert(streamed.end(), counter.closed().begin(), counter.closed().end());
    ASSERT_EQ(streamed, r.cycles);
    ASSERT_EQ(residue, r.residue);
  }
}

TEST(RainflowRandom, RepeatedResidueIsTheBruteForceRuleOnTheResidueTwice) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const RandomHistory h = randomHistory(rng);
    const RainflowResult r = rainflow(h.x, h.config);
    if (r.residue.size() < 2) continue;
    // residue + residue, without the points at the junction where the history runs on.
    std::vector<TurningPoint> first(r.residue.begin(), r.residue.end()), second = first;
    const auto runsOn = [](const TurningPoint& a, const TurningPoint& b, const TurningPoint& c) {
      return (b.value - a.value) * (c.value - b.value) >= 0;
    };
    while (true) {
      if (first.size() >= 2 && !second.empty() && runsOn(first[first.size() - 2], first.back(), second.front())) {
        first.pop_back();
      } else if (!first.empty() && second.size() >= 2 && runsOn(first.back(), second[0], second[1])) {
        second.erase(second.begin());
      } else {
        break;
      }
    }
    std::vector<TurningPoint> twice = first;
    twice.insert(twice.end(), second.begin(), second.end());
    std::vector<Cycle> cycles;
    referenceFourPoint(twice, cycles);
    ASSERT_EQ(sorted(r.residue_cycles), sorted(cycles)) << "trial " << trial;
  }
}

TEST(RainflowRandom, LevelCrossingsAndRangeMeanFollowTheFromToMatrix) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomHistory h = randomHistory(rng);
    const BinGrid grid(h.config.bins, h.config.lower, h.config.upper);
    const RainflowResult r = rainflow(h.x, h.config);  // residue repeated: a periodic history
    const std::size_t n = grid.bins();
    // With a hysteresis below one bin, loops inside one bin break the identity below.
    if (h.config.hysteresis >= 0 && h.config.hysteresis < grid.width()) continue;

    // Upward crossings of the periodic turning-point history, counted on the bins.
    const double hyst = h.config.hysteresis < 0 ? grid.width() : h.config.hysteresis;
    std::vector<std::uint32_t> b;
    for (double v : referenceTurningPoints(h.x, hyst)) b.push_back(grid.bin(v));
    std::vector<double> upward(n - 1, 0.0);
    for (std::size_t k = 0; b.size() > 1 && k < b.size(); ++k) {
      const std::uint32_t p = b[k], q = b[(k + 1) % b.size()];
      for (std::uint32_t level = p; level < q; ++level) upward[level] += 1.0;
    }
    const LevelCrossings lc = levelCrossings(r.matrix);
    ASSERT_EQ(lc.upward, upward) << "trial " << trial;
    for (std::size_t k = 0; k + 1 < n; ++k) EXPECT_DOUBLE_EQ(lc.levels[k], grid.boundary(k + 1));

    // Range-mean: the same loops, by range |i − j| and mean (i + j)/2.
    const RangeMeanMatrix rm = rangeMeanMatrix(r.matrix);
    double total = 0.0, range_sum = 0.0, rm_range_sum = 0.0, mean_sum = 0.0, rm_mean_sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        range_sum += r.matrix(i, j) * std::abs(static_cast<double>(i) - static_cast<double>(j)) * grid.width();
        mean_sum += r.matrix(i, j) * 0.5 * (grid.midpoint(static_cast<std::uint32_t>(i)) + grid.midpoint(static_cast<std::uint32_t>(j)));
      }
    }
    for (std::size_t ri = 0; ri < rm.rangeClasses(); ++ri) {
      for (std::size_t m = 0; m < rm.meanClasses(); ++m) {
        total += rm(ri, m);
        rm_range_sum += rm(ri, m) * rm.range(ri);
        rm_mean_sum += rm(ri, m) * rm.mean(m);
      }
    }
    EXPECT_DOUBLE_EQ(total, r.matrix.total());
    EXPECT_NEAR(rm_range_sum, range_sum, 1e-9 * (1.0 + range_sum));
    EXPECT_NEAR(rm_mean_sum, mean_sum, 1e-9 * (1.0 + std::abs(mean_sum)));
  }
}

// ---------------------------------------------------------------------------------------
// Edges.

TEST(RainflowEdges, GapsAreSkippedAndOutOfRangeGoesToTheEdgeBins) {
  const double nan = std::nan("");
  const std::vector<double> with_gaps{-2, nan, 1, -3, nan, 5, -1, 3, -4, 4, -2};
  const RainflowResult a = rainflow(with_gaps, gridOf(kAstm, 100));
  const RainflowResult b = rainflow(kAstm, gridOf(kAstm, 100));
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.residue, b.residue);

  // Bins [−1, 1]: −3, 5, −4, 4 are outside and land in the edge bins.
  const RainflowResult c = rainflow(kAstm, {.bins = 4, .lower = -1.0, .upper = 1.0});
  EXPECT_EQ(c.out_of_range, 7u);  // all but 1 and −1
  for (const TurningPoint& p : c.residue) EXPECT_LT(p.bin, 4u);
}

TEST(RainflowEdges, SubBinReversalsAreDiscardedByDefault) {
  // A ramp with a ripple that turns back by 0.2 of a bin: no turning point but the ends.
  std::vector<double> x;
  for (int i = 0; i <= 100; ++i) x.push_back(0.1 * i + (i % 2 ? 0.3 : 0.0));
  const RainflowResult r = rainflow(x, {.bins = 10, .lower = 0.0, .upper = 10.2});
  EXPECT_EQ(r.turning_points, 2u);
  EXPECT_TRUE(r.cycles.empty());
}

TEST(RainflowEdges, FlatOrEmptyHistoryHasNoTurningPoints) {
  EXPECT_TRUE(rainflow(std::vector<double>{}, {}).residue.empty());
  EXPECT_TRUE(rainflow(std::vector<double>(50, 0.5), {}).residue.empty());
  EXPECT_THROW(BinGrid(0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(BinGrid(10, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(TurningPointDetector(std::nan("")), std::invalid_argument);
}

TEST(RainflowEdges, MatricesOfOneGridAddUp) {
  FromToMatrix a(BinGrid(4, 0.0, 4.0)), b(BinGrid(4, 0.0, 4.0)), other(BinGrid(5, 0.0, 4.0));
  a.add(1, 2, 1.0);
  b.add(1, 2, 0.5);
  a += b;
  EXPECT_EQ(a(1, 2), 1.5);
  EXPECT_THROW(a += other, std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// Pseudo-damage (eq. 2.56) and its ratio (Table 2.2).

TEST(PseudoDamage, MatrixUsesBinMidpointAmplitudes) {
  FromToMatrix m(BinGrid(10, 0.0, 10.0));  // width 1
  m.add(2, 6, 1.0);                        // amplitude 2
  m.add(7, 4, 0.5);                        // amplitude 1.5, half counted
  m.add(3, 3, 4.0);                        // the diagonal adds nothing
  EXPECT_DOUBLE_EQ(pseudoDamage(m, 5.0), std::pow(2.0, 5) + 0.5 * std::pow(1.5, 5));
  EXPECT_DOUBLE_EQ(pseudoDamage(m, 3.0), 8.0 + 0.5 * 3.375);
}

TEST(PseudoDamage, RatioOfScaledLoadsIsTheScaleToTheExponent) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x, scaled;
  for (int i = 0; i < 5000; ++i) {
    x.push_back(noise(rng));
    scaled.push_back(1.1 * x.back());
  }
  const std::vector<Cycle> a = rainflow(x, {.bins = 50, .lower = -6, .upper = 6, .hysteresis = 0.0}).cycles;
  const std::vector<Cycle> b = rainflow(scaled, {.bins = 50, .lower = -6.6, .upper = 6.6, .hysteresis = 0.0}).cycles;
  EXPECT_NEAR(damageRatio(pseudoDamage(b), pseudoDamage(a)), std::pow(1.1, kDefaultDamageExponent), 1e-9);
  EXPECT_TRUE(std::isnan(damageRatio(1.0, 0.0)));
  const FromToMatrix m = rainflow(x, {.bins = 50, .lower = -6, .upper = 6}).matrix;
  EXPECT_DOUBLE_EQ(damageRatio(m, m), 1.0);
}

}  // namespace
