// The labelling tool's candidates (label_candidates.h) on a ride of closed-form signals
// (tests/support/bumpy_ride.h): a smooth ride with three sharp bumps at known times gives
// exactly three candidates, each at its bump; a model's flags make candidates on their own; a ride without s_ft is named.

#include "ridescope/engine/impact/label_candidates.h"

#include "../../support/bumpy_ride.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace ridescope::impact {
namespace {

using test::bumpyRide;
using test::kBumpRise_s;
using test::kBumps_s;
constexpr double kRate_hz = test::kBumpyRate_hz;
constexpr double kRise_s = kBumpRise_s;

// Flags a window as mild when its x2 exceeds 1 (a stand-in model with a known rule).
class X2Rule : public Classifier {
 public:
  ClassifierKind kind() const override { return ClassifierKind::DecisionTree; }
  void fit(const TrainingSet&) override {}
  Prediction predict(const Features& x) const override {
    Prediction p;
    p.label = x[1] > 1.0 ? ImpactClass::Mild : ImpactClass::Service;
    p.score[static_cast<std::size_t>(p.label)] = 0.8;
    p.score[static_cast<std::size_t>(p.label == ImpactClass::Mild ? ImpactClass::Service : ImpactClass::Mild)] = 0.2;
    return p;
  }
  ClassifierParameters parameters() const override { return {}; }
};

TEST(LabelCandidates, EachBumpIsOneCandidateAtItsRisingFlank) {
  const SampledSignals signals = sampleImpactSignals(bumpyRide(), kRate_hz);
  ASSERT_EQ(signals.t_s.size(), 6001u);
  const CandidateSearch found = findLabelCandidates(signals.view(), nullptr);
  EXPECT_TRUE(found.problem.empty()) << found.problem;
  EXPECT_FALSE(found.model_standardisation);
  // A window every hop (0.1 s) once the first second is full.
  EXPECT_EQ(found.windows.size(), 591u);
  ASSERT_EQ(found.candidates.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const LabelCandidate& c = found.candidates[i];
    // ṡ is largest on the rise, the 30 ms before the bump's top.
    EXPECT_GE(c.t_s, kBumps_s[i] - kRise_s - 1e-9) << i;
    EXPECT_LE(c.t_s, kBumps_s[i] + 1e-9) << i;
    EXPECT_LE(c.t_start_s, c.t_s);
    EXPECT_GE(c.t_end_s, c.t_s);
    EXPECT_NEAR(c.t_end_s - c.t_start_s, 1.0, 1e-9);
    EXPECT_TRUE(c.above_threshold);
    EXPECT_FALSE(c.flagged);
    EXPECT_GT(c.windows, 5u);
    EXPECT_FALSE(found.windows[c.window].prediction.has_value());
    // The strongest window of the ride's own standardisation stands far above the rest.
    EXPECT_GT(std::max(found.windows[c.window].x[0], found.windows[c.window].x[1]), 2.0);
  }
  EXPECT_EQ(found.nearestPeak(found.candidates[1].t_s, 0.05), &found.windows[found.candidates[1].window]);
  EXPECT_EQ(findLabelCandidates(signals.view(), nullptr, {1e6}).candidates.size(), 0u);
}

TEST(LabelCandidates, AModelsFlagsAreCandidatesWhateverTheThreshold) {
  const SampledSignals signals = sampleImpactSignals(bumpyRide(), kRate_hz);
  ImpactModel model;
  model.standardisation = findLabelCandidates(signals.view(), nullptr).standardisation;
  model.classifier = std::make_shared<X2Rule>();
  const CandidateSearch found = findLabelCandidates(signals.view(), &model, {1e6});
  EXPECT_TRUE(found.model_standardisation);
  ASSERT_EQ(found.candidates.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const LabelCandidate& c = found.candidates[i];
    EXPECT_TRUE(c.flagged);
    EXPECT_FALSE(c.above_threshold);
    EXPECT_NEAR(c.t_s, kBumps_s[i] - kRise_s / 2, kRise_s / 2 + 1e-9) << i;
    ASSERT_TRUE(found.windows[c.window].prediction.has_value());
    EXPECT_EQ(found.windows[c.window].prediction->label, ImpactClass::Mild);
    EXPECT_NEAR(found.windows[c.window].prediction->confidence(), 0.6, 1e-12);
  }
}

TEST(LabelCandidates, ARideWithoutSuspensionTravelIsNamed) {
  Ride ride;
  auto t = std::make_shared<SampleVector>(SampleVector{0.0, 0.01, 0.02});
  ride.addChannel(Channel("omega_ft", "rad/s", t, SampleVector{1.0, 1.0, 1.0}, ChannelGroup::Onboard,
                          Interpolation::Linear));
  try {
    sampleImpactSignals(ride);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "impact detection needs the channel s_ft");
  }
}

}  // namespace
}  // namespace ridescope::impact
