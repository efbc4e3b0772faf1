// The confusion matrix of Table 4.5 and the stratified k-fold cross-validation of section
// 4.6.2: the same seed deals the same folds, each fold holds each class in proportion, and
// a cancel stops it.

#include "ridescope/engine/impact/classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

using namespace ridescope::impact;

// Table 4.5 prints the predicted class on its rows and the actual class on its columns
// (the column sums are the training set of section 4.5.3: 2459 service loads, 46 mild and 6
// severe events), and labels its last column TPR and its last row PPV; by its own text
// ("87 % of the actual mild special events have been predicted correctly") the last row
// holds the TPR and the last column the PPV. Here rows are actual, as in classifier.h.
ConfusionMatrix table45() {
  ConfusionMatrix m;
  m.counts = {{{2456, 3, 0}, {6, 40, 0}, {0, 0, 6}}};
  return m;
}

TEST(ConfusionMatrix, RatesOfTable45) {
  const ConfusionMatrix m = table45();
  EXPECT_EQ(m.total(), 2459u + 46u + 6u);
  EXPECT_NEAR(m.accuracy(), 0.996, 0.0005);  // "an accuracy of 99.6 %"
  EXPECT_NEAR(m.tpr(ImpactClass::Mild), 0.870, 0.0005);  // 40 / 46
  EXPECT_NEAR(m.ppv(ImpactClass::Mild), 0.930, 0.0005);  // 40 / 43
  EXPECT_NEAR(m.tpr(ImpactClass::Service), 0.999, 0.0005);  // 2456 / 2459
  EXPECT_NEAR(m.ppv(ImpactClass::Service), 0.998, 0.0005);  // 2456 / 2462 (the table's 99.8)
  EXPECT_EQ(m.tpr(ImpactClass::Severe), 1.0);
  EXPECT_EQ(m.ppv(ImpactClass::Severe), 1.0);
}

TEST(ConfusionMatrix, AddCountsActualOnRowsAndRatesOfAbsentClassesAreNaN) {
  ConfusionMatrix m;
  m.add(ImpactClass::Service, ImpactClass::Mild);
  m.add(ImpactClass::Mild, ImpactClass::Mild);
  EXPECT_EQ(m.counts[0][1], 1u);
  EXPECT_EQ(m.tpr(ImpactClass::Service), 0.0);
  EXPECT_EQ(m.ppv(ImpactClass::Mild), 0.5);
  EXPECT_TRUE(std::isnan(m.tpr(ImpactClass::Severe)));
  EXPECT_TRUE(std::isnan(m.ppv(ImpactClass::Severe)));
  EXPECT_TRUE(std::isnan(ConfusionMatrix{}.accuracy()));
}

// 103 service loads near the origin, 23 mild events and 7 severe ones further out, on a
// fixed lattice (no random numbers).
TrainingSet latticeSet() {
  TrainingSet set;
  for (int i = 0; i < 103; ++i) {
    set.x.push_back({std::fmod(i * 0.37, 2.0), std::fmod(i * 0.61, 1.5)});
    set.y.push_back(ImpactClass::Service);
  }
  for (int i = 0; i < 23; ++i) {
    set.x.push_back({3.0 + std::fmod(i * 0.53, 3.0), 2.5 + std::fmod(i * 0.29, 2.0)});
    set.y.push_back(ImpactClass::Mild);
  }
  for (int i = 0; i < 7; ++i) {
    set.x.push_back({10.0 + i * 0.3, 3.0 + i * 0.2});
    set.y.push_back(ImpactClass::Severe);
  }
  return set;
}

TEST(CrossValidation, SameSeedSameFoldsOtherSeedOtherFolds) {
  const TrainingSet set = latticeSet();
  const auto a = stratifiedFolds(set, 5, 42);
  EXPECT_EQ(a, stratifiedFolds(set, 5, 42));
  EXPECT_NE(a, stratifiedFolds(set, 5, 43));
  const auto r1 = crossValidate(ClassifierKind::DecisionTree, {}, set, 5, 42);
  const auto r2 = crossValidate(ClassifierKind::DecisionTree, {}, set, 5, 42);
  EXPECT_EQ(r1.predicted, r2.predicted);
  EXPECT_EQ(r1.confusion.counts, r2.confusion.counts);
}

TEST(CrossValidation, EachFoldHoldsEachClassInProportion) {
  const TrainingSet set = latticeSet();
  for (int k : {2, 3, 5, 10}) {
    const auto fold = stratifiedFolds(set, k, 7);
    ASSERT_EQ(fold.size(), set.size());
    std::map<int, std::array<int, 3>> per_fold;
    std::map<int, int> size;
    for (std::size_t i = 0; i < set.size(); ++i) {
      ASSERT_GE(fold[i], 0);
      ASSERT_LT(fold[i], k);
      ++per_fold[fold[i]][static_cast<std::size_t>(set.y[i])];
      ++size[fold[i]];
    }
    ASSERT_EQ(per_fold.size(), static_cast<std::size_t>(k));
    const auto counts = set.classCounts();
    for (const auto& [f, n] : per_fold) {
      for (std::size_t c = 0; c < 3; ++c) {
        const double share = static_cast<double>(counts[c]) / k;
        EXPECT_LE(std::abs(n[c] - share), 1.0) << "fold " << f << " class " << c << " of " << k;
      }
      EXPECT_LE(std::abs(size[f] - static_cast<double>(set.size()) / k), 1.0) << "fold " << f << " of " << k;
    }
  }
}

TEST(CrossValidation, EveryObservationIsPredictedOnceOutOfFold) {
  const TrainingSet set = latticeSet();
  const auto r = crossValidate(ClassifierKind::DecisionTree, {}, set, 5, 1);
  EXPECT_EQ(r.kind, ClassifierKind::DecisionTree);
  EXPECT_EQ(r.folds, 5);
  EXPECT_EQ(r.confusion.total(), set.size());
  ASSERT_EQ(r.predicted.size(), set.size());
  ConfusionMatrix again;
  for (std::size_t i = 0; i < set.size(); ++i) again.add(set.y[i], r.predicted[i]);
  EXPECT_EQ(again.counts, r.confusion.counts);
  // The classes lie apart: a four-leaf tree is right on every held-out observation.
  EXPECT_EQ(r.confusion.accuracy(), 1.0);
  EXPECT_GT(r.predict_ns_per_observation, 0.0);
}

TEST(CrossValidation, ProgressReturningFalseCancels) {
  const TrainingSet set = latticeSet();
  int calls = 0;
  EXPECT_THROW(crossValidate(ClassifierKind::DecisionTree, {}, set, 5, 1,
                             [&](double fraction) {
                               ++calls;
                               return fraction < 0.5;
                             }),
               CrossValidationCanceled);
  EXPECT_EQ(calls, 4);  // 0, 0.2, 0.4, then 0.6 cancels before the fourth fold
  std::vector<double> seen;
  crossValidate(ClassifierKind::DecisionTree, {}, set, 4, 1, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_EQ(seen, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
}

TEST(CrossValidation, TooFewFoldsOrObservationsAreRefused) {
  TrainingSet tiny;
  tiny.x = {{0, 0}, {1, 1}};
  tiny.y = {ImpactClass::Service, ImpactClass::Mild};
  EXPECT_THROW(crossValidate(ClassifierKind::DecisionTree, {}, tiny, 1), std::invalid_argument);
  EXPECT_THROW(crossValidate(ClassifierKind::DecisionTree, {}, tiny, 3), std::invalid_argument);
}

TEST(ClassifierNames, RoundTripAndLabels) {
  for (ClassifierKind k : kAllClassifierKinds) EXPECT_EQ(parseClassifierKind(name(k)), k);
  EXPECT_EQ(name(ClassifierKind::SvmGaussian), "svm-rbf");
  EXPECT_EQ(name(ClassifierKind::DecisionTree), "tree");
  EXPECT_FALSE(parseClassifierKind("forest"));
  EXPECT_EQ(parseImpactClass("severe"), ImpactClass::Severe);
  EXPECT_EQ(label(ImpactClass::Mild), "mild");
  EXPECT_FALSE(parseImpactClass("Mild"));
}

}  // namespace
