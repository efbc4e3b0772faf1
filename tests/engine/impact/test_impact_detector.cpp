// The online detector of section 4.5: standardised features classified every hop, the
// special windows of one impact merged into one event at its peak. The classifier here is
// Figure 4.14's tree written out by hand (x2 < 2.21: x1 < 3.11 service, else mild; x2 ≥
// 2.21: x1 < 9.32 mild, else severe) with an identity standardisation, so each step of the
// synthetic signals lands in a known leaf: a step Δω of ω_ft gives α_pp = Δω / Δt, a step
// Δs of s_ft gives ṡ_pp = Δs / Δt.

#include "ridescope/engine/impact/impact_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace ridescope::impact;

namespace {

constexpr double kRate = 100.0;
constexpr double kDt = 1.0 / kRate;

class Figure414Rule : public Classifier {
 public:
  ClassifierKind kind() const override { return ClassifierKind::DecisionTree; }
  void fit(const TrainingSet&) override {}
  Prediction predict(const Features& x) const override {
    Prediction p;
    p.label = x[1] < 2.21 ? (x[0] < 3.11 ? ImpactClass::Service : ImpactClass::Mild)
                          : (x[0] < 9.32 ? ImpactClass::Mild : ImpactClass::Severe);
    p.score[static_cast<std::size_t>(p.label)] = 1.0;
    return p;
  }
  ClassifierParameters parameters() const override { return {}; }
};

ImpactModel figure414Model(double merge_gap_s = ImpactTuning{}.merge_gap_s) {
  ImpactModel m;
  m.tuning.merge_gap_s = merge_gap_s;
  m.classifier = std::make_shared<Figure414Rule>();
  return m;  // Standardisation: mean 0, σ 1
}

struct Step {
  double t_s;        // between two samples
  double d_omega;    // rad/s
  double d_s;        // m
};
constexpr Step kMild(double t) { return {t, 0.05, 0.03}; }    // x1 = 5, x2 = 3
constexpr Step kSevere(double t) { return {t, 0.12, 0.05}; }  // x1 = 12, x2 = 5

struct Signals {
  std::vector<double> t, omega, s;
  RideSignals view() const { return {kRate, t, omega, s}; }
};

Signals ride(double seconds, const std::vector<Step>& steps) {
  Signals out;
  const auto n = static_cast<std::size_t>(std::lround(seconds * kRate));
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    double omega = 30.0, s = 0.02;
    for (const Step& st : steps) {
      if (t > st.t_s) omega += st.d_omega, s += st.d_s;
    }
    out.t.push_back(t);
    out.omega.push_back(omega);
    out.s.push_back(s);
  }
  return out;
}

}  // namespace

TEST(ImpactDetector, OneImpactIsOneEventAtItsPeak) {
  const Signals sig = ride(12.0, {kMild(5.005)});
  const ImpactDetection d = detectImpacts(figure414Model(), sig.view());
  ASSERT_EQ(d.events.size(), 1u);
  const ImpactEvent& e = d.events.front();
  EXPECT_EQ(e.label, ImpactClass::Mild);
  EXPECT_NEAR(e.t_s, 5.005, 1e-9);
  EXPECT_NEAR(e.x[0], 5.0, 1e-9);
  EXPECT_NEAR(e.x[1], 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.confidence, 1.0);
  // The ten windows [4.1, 5.1] … [5.0, 6.0] hold the step; all of them share [5.0, 5.1].
  EXPECT_EQ(e.windows, 10u);
  EXPECT_NEAR(e.t_start_s, 4.1, 1e-9);
  EXPECT_NEAR(e.t_end_s, 6.0, 1e-9);
  EXPECT_NEAR(e.core_start_s, 5.0, 1e-9);
  EXPECT_NEAR(e.core_end_s, 5.1, 1e-9);
  // Every window was classified, the special ones as such.
  EXPECT_EQ(d.windows.size(), (1199u - 100u) / 10u + 1u);
  std::size_t special = 0;
  for (const ImpactWindowResult& w : d.windows) special += w.prediction.label != ImpactClass::Service;
  EXPECT_EQ(special, 10u);
}

TEST(ImpactDetector, NeighbouringImpactsMergeIntoTheMostSevere) {
  // 0.4 s apart: windows holding one overlap windows holding the other.
  const Signals sig = ride(12.0, {kMild(5.005), kSevere(5.405)});
  const ImpactDetection d = detectImpacts(figure414Model(), sig.view());
  ASSERT_EQ(d.events.size(), 1u);
  const ImpactEvent& e = d.events.front();
  EXPECT_EQ(e.label, ImpactClass::Severe);
  EXPECT_NEAR(e.t_s, 5.405, 1e-9);  // the severe window's ṡ peak, not the first window's
  EXPECT_NEAR(e.t_start_s, 4.1, 1e-9);
  EXPECT_NEAR(e.t_end_s, 6.4, 1e-9);
  EXPECT_EQ(e.windows, 14u);
}

TEST(ImpactDetector, SeparateImpactsAreSeparateEventsInTimeOrder) {
  const Signals sig = ride(15.0, {kSevere(3.005), kMild(8.005), kMild(10.305)});
  const ImpactDetection d = detectImpacts(figure414Model(), sig.view());
  ASSERT_EQ(d.events.size(), 3u);
  EXPECT_EQ(d.events[0].label, ImpactClass::Severe);
  EXPECT_NEAR(d.events[0].t_s, 3.005, 1e-9);
  EXPECT_EQ(d.events[1].label, ImpactClass::Mild);
  EXPECT_NEAR(d.events[1].t_s, 8.005, 1e-9);
  // 2.3 s after the previous one: the last window holding that one ends at 9.0 s, the first
  // holding this one begins at 9.4 s, more than the merge gap of 0.2 s later.
  EXPECT_NEAR(d.events[2].t_s, 10.305, 1e-9);
}

TEST(ImpactDetector, ServiceLoadsGiveNoEvent) {
  Signals sig;
  for (std::size_t k = 0; k < 2000; ++k) {
    const double t = static_cast<double>(k) * kDt;
    sig.t.push_back(t);
    sig.omega.push_back(30.0 + 0.01 * std::sin(5.0 * t));  // α_pp ≈ 0.1
    sig.s.push_back(0.02 + 0.001 * std::sin(10.0 * t));    // ṡ_pp ≈ 0.02
  }
  ImpactDetector detector(figure414Model(), kRate);
  std::size_t classified = 0;
  for (std::size_t k = 0; k < sig.t.size(); ++k) {
    if (auto r = detector.step(sig.t[k], sig.omega[k], sig.s[k])) {
      ++classified;
      EXPECT_EQ(r->prediction.label, ImpactClass::Service);
      EXPECT_DOUBLE_EQ(r->x[0], r->window.raw.alpha_pp_radps2);  // identity standardisation
      EXPECT_DOUBLE_EQ(r->x[1], r->window.raw.sdot_pp_mps);
    }
  }
  detector.finish();
  EXPECT_TRUE(detector.events().empty());
  EXPECT_EQ(classified, (1999u - 100u) / 10u + 1u);
}

TEST(ImpactDetector, FinishClosesTheEventTheRideEndsIn) {
  const Signals sig = ride(12.0, {kMild(11.505)});
  ImpactDetector detector(figure414Model(), kRate);
  for (std::size_t k = 0; k < sig.t.size(); ++k) detector.step(sig.t[k], sig.omega[k], sig.s[k]);
  EXPECT_TRUE(detector.events().empty());
  detector.finish();
  ASSERT_EQ(detector.events().size(), 1u);
  EXPECT_NEAR(detector.events().front().t_s, 11.505, 1e-9);
  detector.finish();  // nothing open any more
  EXPECT_EQ(detector.events().size(), 1u);
  detector.reset();
  EXPECT_TRUE(detector.events().empty());
}

// An impact in two parts around a one-sample dropout: the windows holding the NaN are
// skipped, and the special windows before and after it lie 0.1 s apart.
TEST(ImpactDetector, ADropoutInsideAnImpactDoesNotSplitIt) {
  Signals sig = ride(12.0, {kMild(4.905), {5.205, 0.05, -0.03}});
  sig.s[505] = std::numeric_limits<double>::quiet_NaN();
  const ImpactDetection merged = detectImpacts(figure414Model(), sig.view());
  ASSERT_EQ(merged.events.size(), 1u);
  EXPECT_EQ(merged.events.front().windows, 3u);  // [4.0, 5.0]; then [5.1, 6.1], [5.2, 6.2]
  EXPECT_EQ(merged.events.front().label, ImpactClass::Mild);
  // Without the merge gap the two parts would count twice.
  EXPECT_EQ(detectImpacts(figure414Model(0.0), sig.view()).events.size(), 2u);
}

TEST(ImpactDetector, RefusesAModelWithoutClassifier) {
  ImpactModel m;
  EXPECT_THROW(ImpactDetector(m, kRate), std::invalid_argument);
}

// The whole path the labelling tool and `train` take: marked times → training windows →
// a tree → the detector finds the marked impacts again on a ride it did not see.
TEST(ImpactDetector, ATreeTrainedOnMarkedWindowsFindsTheImpacts) {
  std::vector<Step> steps;
  std::vector<LabelledTime> marks;
  for (int i = 0; i < 12; ++i) {
    const double t = 6.005 + 6.0 * i;
    const bool severe = i % 3 == 0;
    const double scale = 1.0 + 0.05 * (i % 4);
    steps.push_back(severe ? Step{t, 0.12 * scale, 0.05 * scale} : Step{t, 0.05 * scale, 0.03 * scale});
    marks.push_back({t + 0.2, severe ? ImpactClass::Severe : ImpactClass::Mild});
  }
  Signals train = ride(80.0, steps);
  for (std::size_t k = 0; k < train.t.size(); ++k) {  // a little road in between
    train.s[k] += 0.002 * std::sin(9.0 * train.t[k]) + 0.001 * std::sin(23.0 * train.t[k]);
    train.omega[k] += 0.02 * std::sin(4.0 * train.t[k]);
  }
  const auto windows = trainingWindows(train.view(), marks);
  const ImpactModel model = trainModel(windows);
  ASSERT_TRUE(model.classifier);

  const Signals other = ride(40.0, {kSevere(10.005), kMild(25.005)});
  const ImpactDetection d = detectImpacts(model, other.view());
  ASSERT_EQ(d.events.size(), 2u);
  EXPECT_EQ(d.events[0].label, ImpactClass::Severe);
  EXPECT_NEAR(d.events[0].t_s, 10.005, 1e-9);
  EXPECT_EQ(d.events[1].label, ImpactClass::Mild);
  EXPECT_NEAR(d.events[1].t_s, 25.005, 1e-9);
}
