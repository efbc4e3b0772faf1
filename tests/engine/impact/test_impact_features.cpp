// The online features of section 4.5.2 against closed-form signals: the peak-to-peak of
// the backward differences of ω_ft (eq. 4.7) and s_ft over Δt_buf, every hop.

#include "ridescope/engine/impact/impact_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace ridescope::impact;

namespace {

constexpr double kRate = 100.0;
constexpr double kDt = 1.0 / kRate;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Signals {
  std::vector<double> t, omega, s;
  RideSignals view() const { return {kRate, t, omega, s}; }
};

template <class Omega, class Travel>
Signals sampled(std::size_t samples, Omega omega, Travel s) {
  Signals out;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    out.t.push_back(t);
    out.omega.push_back(omega(t));
    out.s.push_back(s(t));
  }
  return out;
}

std::vector<FeatureWindow> run(const Signals& sig, const ImpactTuning& tuning = {}) {
  return featureWindows(sig.view(), tuning);
}

}  // namespace

// ω = A sin(2π f (t − Δt/2)): the differences' midpoints fall on the sine's samples, so the
// sampled derivative's extremes are exactly ±A 2 sin(π f Δt) / Δt, which tends to the
// continuous α_pp = 2 A 2π f.
TEST(ImpactFeatures, SineGivesTwiceTheDerivativeAmplitude) {
  const double a = 3.0, f = 2.0, b = 0.02, g = 5.0;
  const double w = 2.0 * std::numbers::pi * f, w2 = 2.0 * std::numbers::pi * g;
  const Signals sig = sampled(
      600, [&](double t) { return 40.0 + a * std::sin(w * (t - 0.5 * kDt)); },
      [&](double t) { return 0.05 + b * std::sin(w2 * (t - 0.5 * kDt)); });
  const auto windows = run(sig);
  ASSERT_FALSE(windows.empty());
  const double alpha_exact = 2.0 * a * 2.0 * std::sin(w * kDt / 2.0) / kDt;
  const double sdot_exact = 2.0 * b * 2.0 * std::sin(w2 * kDt / 2.0) / kDt;
  for (const FeatureWindow& win : windows) {
    EXPECT_NEAR(win.raw.alpha_pp_radps2, alpha_exact, 1e-9 * alpha_exact);
    EXPECT_NEAR(win.raw.sdot_pp_mps, sdot_exact, 1e-9 * sdot_exact);
    // The continuous values 2Aω and 2Bω₂, within the difference's sinc (0.07 %, 0.4 %).
    EXPECT_NEAR(win.raw.alpha_pp_radps2, 2.0 * a * w, 1e-3 * 2.0 * a * w);
    EXPECT_NEAR(win.raw.sdot_pp_mps, 2.0 * b * w2, 5e-3 * 2.0 * b * w2);
  }
}

TEST(ImpactFeatures, RampsHaveNoPeakToPeak) {
  // A braking ramp of ω and a spring compressing at a constant rate: constant derivatives.
  const Signals sig = sampled(
      400, [](double t) { return 50.0 - 8.0 * t; }, [](double t) { return 0.01 + 0.03 * t; });
  const auto windows = run(sig);
  ASSERT_FALSE(windows.empty());
  for (const FeatureWindow& w : windows) {
    EXPECT_NEAR(w.raw.alpha_pp_radps2, 0.0, 1e-9);
    EXPECT_NEAR(w.raw.sdot_pp_mps, 0.0, 1e-9);
  }
}

TEST(ImpactFeatures, ARampStartingInTheWindowGivesItsSlope) {
  // s_ft starts compressing at 0.03 m/s at t0 = 2.055 s, between two hops: ṡ steps from 0
  // to 0.03 (one difference in between).
  const double t0 = 2.055;
  const Signals sig = sampled(
      500, [](double) { return 30.0; }, [&](double t) { return t < t0 ? 0.0 : 0.03 * (t - t0); });
  for (const FeatureWindow& w : run(sig)) {
    const bool holds_both = w.t_start_s < t0 - kDt && w.t_end_s > t0 + kDt;
    EXPECT_NEAR(w.raw.sdot_pp_mps, holds_both ? 0.03 : 0.0, 1e-9) << w.t_start_s << " … " << w.t_end_s;
  }
}

TEST(ImpactFeatures, AStepIsOneDifferenceAndItsPeak) {
  // s_ft steps by h between the samples at 3.00 s and 3.01 s, ω by Δω at the same time.
  const double h = 0.004, d_omega = 0.5;
  const Signals sig = sampled(
      700, [&](double t) { return t < 3.005 ? 20.0 : 20.0 + d_omega; }, [&](double t) { return t < 3.005 ? 0.0 : h; });
  int holding = 0;
  for (const FeatureWindow& w : run(sig)) {
    const bool holds = w.t_start_s < 3.005 && w.t_end_s > 3.005;
    if (holds) {
      ++holding;
      EXPECT_NEAR(w.raw.sdot_pp_mps, h / kDt, 1e-9);
      EXPECT_NEAR(w.raw.alpha_pp_radps2, d_omega / kDt, 1e-9);
      EXPECT_NEAR(w.t_peak_s, 3.005, 1e-9);  // the middle of the difference
      EXPECT_EQ(w.peak_sample, 301u);
    } else {
      EXPECT_EQ(w.raw.sdot_pp_mps, 0.0);
    }
  }
  // Windows of 100 differences every 10 samples: 10 of them hold one given difference.
  EXPECT_EQ(holding, 10);
}

TEST(ImpactFeatures, AWindowEveryHopOnceTheBufferIsFull) {
  const Signals sig = sampled(
      1000, [](double t) { return std::sin(t); }, [](double t) { return 0.01 * std::cos(3 * t); });
  ImpactTuning tuning;
  tuning.window_s = 0.5;
  tuning.hop_s = 0.07;
  ImpactFeatureExtractor x(kRate, tuning);
  EXPECT_EQ(x.windowSamples(), 50u);
  EXPECT_EQ(x.hopSamples(), 7u);
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < sig.t.size(); ++k) {
    if (x.step(sig.t[k], sig.omega[k], sig.s[k])) {
      at.push_back(k);
      EXPECT_EQ(x.window().last_sample, k);
      EXPECT_EQ(x.window().first_sample, k - 50);
      EXPECT_NEAR(x.window().t_end_s - x.window().t_start_s, 0.5, 1e-12);
    }
  }
  ASSERT_FALSE(at.empty());
  EXPECT_EQ(at.front(), 50u);  // the 51st sample completes 50 differences
  for (std::size_t i = 1; i < at.size(); ++i) EXPECT_EQ(at[i] - at[i - 1], 7u);
  EXPECT_EQ(at.size(), (999u - 50u) / 7u + 1u);
}

// The monotonic queues against the definition: max − min over each window, brute force.
TEST(ImpactFeatures, MonotonicQueuesAgreeWithBruteForce) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  Signals sig;
  double omega = 30.0, s = 0.0;
  for (std::size_t k = 0; k < 3000; ++k) {
    // Random walks with plateaus (ties in the queues) and occasional spikes.
    if (k % 50 < 40) omega += 0.1 * noise(gen);
    if (k % 17 != 0) s += 0.001 * noise(gen);
    if (k % 400 == 123) s += 0.01;
    sig.t.push_back(static_cast<double>(k) * kDt);
    sig.omega.push_back(omega);
    sig.s.push_back(s);
  }
  for (const double hop : {0.01, 0.07, 0.1}) {
    ImpactTuning tuning;
    tuning.hop_s = hop;
    const auto windows = run(sig, tuning);
    ASSERT_GT(windows.size(), 20u);
    for (const FeatureWindow& w : windows) {
      double amax = -1e300, amin = 1e300, smax = -1e300, smin = 1e300, sum = 0.0;
      for (std::size_t k = w.first_sample + 1; k <= w.last_sample; ++k) {
        const double a = (sig.omega[k] - sig.omega[k - 1]) / kDt;
        const double sd = (sig.s[k] - sig.s[k - 1]) / kDt;
        amax = std::max(amax, a), amin = std::min(amin, a);
        smax = std::max(smax, sd), smin = std::min(smin, sd);
        sum += sd;
      }
      EXPECT_DOUBLE_EQ(w.raw.alpha_pp_radps2, amax - amin);
      EXPECT_DOUBLE_EQ(w.raw.sdot_pp_mps, smax - smin);
      const double mean = sum / 100.0;
      const std::size_t p = w.peak_sample;
      const double at_peak = std::abs((sig.s[p] - sig.s[p - 1]) / kDt - mean);
      EXPECT_NEAR(at_peak, std::max(smax - mean, mean - smin), 1e-9);
    }
  }
}

TEST(ImpactFeatures, ANaNInvalidatesTheWindowsHoldingItOnly) {
  const auto omega = [](double t) { return 25.0 + 0.4 * std::sin(7.0 * t); };
  const auto travel = [](double t) { return 0.03 + 0.004 * std::sin(11.0 * t) + (t > 6.0 ? 0.002 : 0.0); };
  const Signals clean = sampled(1200, omega, travel);
  Signals gappy = clean;
  gappy.omega[400] = kNaN;  // differences 400 and 401
  gappy.s[700] = kNaN;      // differences 700 and 701
  gappy.s[701] = kNaN;      // and 702
  const auto a = run(clean), b = run(gappy);
  std::size_t j = 0;
  std::size_t skipped = 0;
  for (const FeatureWindow& w : a) {
    const auto holds = [&w](std::size_t first_bad, std::size_t last_bad) {
      return w.first_sample + 1 <= last_bad && w.last_sample >= first_bad;
    };
    if (holds(400, 401) || holds(700, 702)) {
      ++skipped;
      continue;
    }
    ASSERT_LT(j, b.size());
    EXPECT_EQ(b[j].last_sample, w.last_sample);
    EXPECT_DOUBLE_EQ(b[j].raw.alpha_pp_radps2, w.raw.alpha_pp_radps2);
    EXPECT_DOUBLE_EQ(b[j].raw.sdot_pp_mps, w.raw.sdot_pp_mps);
    EXPECT_DOUBLE_EQ(b[j].t_peak_s, w.t_peak_s);
    ++j;
  }
  EXPECT_EQ(j, b.size());
  // Windows ending every 10 samples: those ending in 400 … 500 hold difference 400 or 401
  // (11), those ending in 700 … 801 one of 700 … 702 (11).
  EXPECT_EQ(skipped, 22u);
}

TEST(ImpactFeatures, AFirstSampleNaNAndResetStartAfresh) {
  const Signals sig = sampled(
      300, [](double t) { return 10.0 + std::sin(5.0 * t); }, [](double t) { return 0.01 * t * t; });
  ImpactFeatureExtractor x(kRate);
  EXPECT_FALSE(x.step(0.0, kNaN, 0.0));
  std::size_t first = 0;
  for (std::size_t k = 1; k < sig.t.size() && first == 0; ++k) {
    if (x.step(sig.t[k], sig.omega[k], sig.s[k])) first = k;
  }
  EXPECT_EQ(first, 110u);  // difference 1 used the NaN: the first whole window ends at 101, hop 10
  x.reset();
  EXPECT_EQ(x.samples(), 0u);
  std::vector<FeatureWindow> again;
  for (std::size_t k = 0; k < sig.t.size(); ++k) {
    if (x.step(sig.t[k], sig.omega[k], sig.s[k])) again.push_back(x.window());
  }
  const auto fresh = run(sig);
  ASSERT_EQ(again.size(), fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    EXPECT_DOUBLE_EQ(again[i].raw.alpha_pp_radps2, fresh[i].raw.alpha_pp_radps2);
    EXPECT_DOUBLE_EQ(again[i].raw.sdot_pp_mps, fresh[i].raw.sdot_pp_mps);
  }
}

TEST(ImpactFeatures, RefusesUnusableSettings) {
  ImpactTuning t;
  EXPECT_THROW(ImpactFeatureExtractor(0.0, t), std::invalid_argument);
  t.window_s = 0.01;
  EXPECT_THROW(ImpactFeatureExtractor(kRate, t), std::invalid_argument);
  t = {};
  t.hop_s = 0.0;
  EXPECT_THROW(ImpactFeatureExtractor(kRate, t), std::invalid_argument);
  const std::vector<double> three{0, 1, 2}, two{0, 1};
  EXPECT_THROW(featureWindows({kRate, three, two, three}), std::invalid_argument);
}

// eq. 4.8 with MATLAB's zscore: mean and the n − 1 standard deviation.
TEST(ImpactStandardisation, FitsTheZScore) {
  const std::vector<RawFeatures> raw{{2.0, 0.1}, {4.0, 0.3}, {6.0, 0.2}, {8.0, 0.6}};
  const Standardisation s = Standardisation::fit(raw);
  EXPECT_DOUBLE_EQ(s.mean[0], 5.0);
  EXPECT_DOUBLE_EQ(s.mean[1], 0.3);
  EXPECT_NEAR(s.stddev[0], std::sqrt(20.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.stddev[1], std::sqrt(0.14 / 3.0), 1e-12);
  const Features x = s.apply({8.0, 0.6});
  EXPECT_NEAR(x[0], 3.0 / std::sqrt(20.0 / 3.0), 1e-12);
  const RawFeatures back = s.unapply(x);
  EXPECT_NEAR(back.alpha_pp_radps2, 8.0, 1e-12);
  EXPECT_NEAR(back.sdot_pp_mps, 0.6, 1e-12);
  EXPECT_THROW(Standardisation::fit({{1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(Standardisation::fit({{1.0, 1.0}, {1.0, 2.0}}), std::invalid_argument);
  EXPECT_THROW(Standardisation::fit({{1.0, 1.0}, {kNaN, 2.0}}), std::invalid_argument);
}

// The training observations of a ride: the window centred on the ṡ peak near each mark,
// and the non-overlapping windows away from every mark as service loads.
TEST(ImpactTrainingWindows, CentresOnThePeakNearTheMark) {
  // 30 s of a gentle road; steps of s_ft (impacts) at 8.005 s and 20.005 s, and one in the
  // ride's last 0.02 s.
  const Signals sig = sampled(
      3000, [](double t) { return 30.0 + 0.05 * std::sin(3.0 * t); },
      [](double t) {
        return 0.02 + 0.001 * std::sin(9.0 * t) + (t > 8.005 ? 0.01 : 0.0) + (t > 20.005 ? -0.02 : 0.0) +
               (t > 29.985 ? 0.005 : 0.0);
      });
  const std::vector<LabelledTime> marks{{8.3, ImpactClass::Mild}, {19.8, ImpactClass::Severe}, {29.9, ImpactClass::Mild}};
  const auto windows = trainingWindows(sig.view(), marks);
  std::vector<LabelledWindow> events, service;
  for (const LabelledWindow& w : windows) (w.source == kServiceWindow ? service : events).push_back(w);
  // The last mark is too close to the ride's end for a whole window.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].source, 0u);
  EXPECT_EQ(events[0].label, ImpactClass::Mild);
  EXPECT_NEAR(events[0].window.t_peak_s, 8.005, 1e-9);
  EXPECT_NEAR(events[0].window.raw.sdot_pp_mps, 0.01 / kDt, 0.01 / kDt * 0.02);
  EXPECT_NEAR(0.5 * (events[0].window.t_start_s + events[0].window.t_end_s), 8.005, 0.011);
  EXPECT_EQ(events[1].label, ImpactClass::Severe);
  EXPECT_NEAR(events[1].window.t_peak_s, 20.005, 1e-9);
  EXPECT_NEAR(events[1].window.raw.sdot_pp_mps, 0.02 / kDt, 0.02 / kDt * 0.02);
  // Service: the 29 whole windows [k, k + 1] s, less those within 1 s of a mark
  // (7.3–9.3 → 7…9, 18.8–20.8 → 18…20, 28.9–30.9 → 28): 29 − 3 − 3 − 1 = 22.
  EXPECT_EQ(service.size(), 22u);
  for (const LabelledWindow& w : service) {
    EXPECT_EQ(w.label, ImpactClass::Service);
    EXPECT_LT(w.window.raw.sdot_pp_mps, 0.019);  // the road's 2 · 0.009 m/s
    for (const LabelledTime& m : marks) EXPECT_FALSE(w.window.t_end_s >= m.t_s - 1.0 && w.window.t_start_s <= m.t_s + 1.0);
  }
  TrainingWindowOptions only_events;
  only_events.service_windows = false;
  EXPECT_EQ(trainingWindows(sig.view(), marks, only_events).size(), 2u);
}
