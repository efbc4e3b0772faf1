// impact_detector.h promises that after construction the feature extractor allocates nothing
// (an ECU could run it), and the detector nothing either while its events fit the room it
// keeps for them (allocation_counter.cpp counts every operator new).

#include "ridescope/engine/impact/impact_detector.h"

#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

using ridescope::test::g_allocations;

namespace {

using namespace ridescope::impact;

// A road with a step of s_ft and ω_ft every 4 s and a NaN now and then.
struct Sample {
  double t, omega, s;
};
Sample sampleAt(std::size_t k) {
  const double t = static_cast<double>(k) / 100.0;
  const double steps = std::floor(t / 4.0);
  Sample x{t, 30.0 + 0.05 * steps + 0.02 * std::sin(3.0 * t), 0.02 + 0.03 * steps + 0.001 * std::sin(11.0 * t)};
  if (k % 997 == 500) x.s = std::numeric_limits<double>::quiet_NaN();
  return x;
}

class Threshold : public Classifier {
 public:
  ClassifierKind kind() const override { return ClassifierKind::DecisionTree; }
  void fit(const TrainingSet&) override {}
  Prediction predict(const Features& x) const override {
    Prediction p;
    p.label = x[1] < 1.0 ? ImpactClass::Service : ImpactClass::Mild;
    p.score[static_cast<std::size_t>(p.label)] = 1.0;
    return p;
  }
  ClassifierParameters parameters() const override { return {}; }
};

TEST(ImpactFeaturesOnline, StepAllocatesNothing) {
  if (!RIDESCOPE_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  {
    const long before = g_allocations.load();
    auto probe = std::make_unique<int>(1);
    ASSERT_EQ(g_allocations.load() - before, 1) << "operator new is not counted";
  }
  ImpactFeatureExtractor x(100.0);
  const long before = g_allocations.load();
  std::size_t windows = 0;
  for (std::size_t k = 0; k < 20000; ++k) {
    const Sample s = sampleAt(k);
    windows += x.step(s.t, s.omega, s.s);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(windows, 1500u);
}

TEST(ImpactFeaturesOnline, DetectorStepAllocatesNothingWhileItsEventsFit) {
  if (!RIDESCOPE_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  ImpactModel model;
  model.classifier = std::make_shared<Threshold>();
  ImpactDetector d(model, 100.0);
  const long before = g_allocations.load();
  for (std::size_t k = 0; k < 20000; ++k) {  // 200 s: 50 steps, fewer events than the room kept
    const Sample s = sampleAt(k);
    d.step(s.t, s.omega, s.s);
  }
  d.finish();
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GE(d.events().size(), 45u);
  EXPECT_LE(d.events().size(), 50u);
}

}  // namespace
