// Acceptance: the discriminant, Bayes, nearest-neighbour and logistic classifiers agree with
// an independent implementation, scikit-learn's (tests/data/impact/make_reference.py), on
// at least 98 % of the predictions of a fixed test set that crosses their decision
// boundaries. Where both compute closed-form posteriors (LDA, QDA, naive Bayes), these
// agree to 1e-9: a different estimate (a covariance over n instead of n − 1, other priors)
// would move them by far more near the boundaries.

#include "reference_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace ridescope::impact;
using ridescope::impact::test::referencePredictions;
using ridescope::impact::test::referenceSet;

struct Agreement {
  double share = 0.0;
  double max_posterior_difference = 0.0;
};

Agreement compare(ClassifierKind kind, const std::string& reference) {
  const TrainingSet train = referenceSet("train.csv");
  const TrainingSet test = referenceSet("test.csv");
  const auto theirs = referencePredictions(reference);
  EXPECT_EQ(theirs.size(), test.size());
  auto ours = makeClassifier(kind);
  ours->fit(train);
  Agreement a;
  std::size_t same = 0;
  for (std::size_t i = 0; i < test.size() && i < theirs.size(); ++i) {
    const Prediction p = ours->predict(test.x[i]);
    same += p.label == theirs[i].label;
    for (std::size_t c = 0; c < 3; ++c) {
      a.max_posterior_difference = std::max(a.max_posterior_difference, std::abs(p.score[c] - theirs[i].p[c]));
    }
  }
  a.share = static_cast<double>(same) / static_cast<double>(test.size());
  std::cout << name(kind) << ": " << same << " of " << test.size() << " predictions as scikit-learn's ("
            << 100.0 * a.share << " %), largest posterior difference " << a.max_posterior_difference << '\n';
  return a;
}

TEST(ImpactReference, SetsAreTheScriptsOwn) {
  const TrainingSet train = referenceSet("train.csv");
  EXPECT_EQ(train.classCounts(), (std::array<std::size_t, 3>{1200, 120, 25}));
  EXPECT_EQ(referenceSet("test.csv").size(), 600u + 60u + 12u + 400u + 300u);
}

TEST(ImpactReference, LinearDiscriminantAgreesWithScikitLearn) {
  const Agreement a = compare(ClassifierKind::LinearDiscriminant, "lda");
  EXPECT_GE(a.share, 0.98);
  EXPECT_LT(a.max_posterior_difference, 1e-9);
}

TEST(ImpactReference, QuadraticDiscriminantAgreesWithScikitLearn) {
  const Agreement a = compare(ClassifierKind::QuadraticDiscriminant, "qda");
  EXPECT_GE(a.share, 0.98);
  EXPECT_LT(a.max_posterior_difference, 1e-9);
}

TEST(ImpactReference, NaiveBayesAgreesWithScikitLearn) {
  const Agreement a = compare(ClassifierKind::NaiveBayes, "nb");
  EXPECT_GE(a.share, 0.98);
  EXPECT_LT(a.max_posterior_difference, 1e-9);
}

TEST(ImpactReference, NearestNeighbourAgreesWithScikitLearn) {
  EXPECT_GE(compare(ClassifierKind::NearestNeighbour, "knn").share, 0.98);
}

TEST(ImpactReference, LogisticRegressionAgreesWithScikitLearn) {
  EXPECT_GE(compare(ClassifierKind::LogisticRegression, "logreg").share, 0.98);
}

}  // namespace
