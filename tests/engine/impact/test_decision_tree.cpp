// The decision tree of Figure 4.14: CART on Gini impurity, grown best-first up to four
// leaves, thresholds midway between the neighbouring values they separate.

#include "ridescope/engine/impact/classifier.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using ridescope::impact::ClassifierKind;
using ridescope::impact::ClassifierOptions;
using ridescope::impact::Features;
using ridescope::impact::ImpactClass;
using ridescope::impact::makeClassifier;
using ridescope::impact::restoreClassifier;
using ridescope::impact::TrainingSet;

void add(TrainingSet& set, double x1, double x2, ImpactClass c) {
  set.x.push_back({x1, x2});
  set.y.push_back(c);
}

// Four regions laid out as Figure 4.14 cuts the plane: service loads below x2 = 2.21 and
// left of x1 = 3.11, mild events right of it, mild events above x2 = 2.21 left of
// x1 = 9.32 and severe ones right of it. The classes' outermost points sit on either side
// of each printed threshold (3.0 | 3.22, 2.0 | 2.42, 9.0 | 9.64), so that the midway
// thresholds are the figure's.
TrainingSet figure414Set() {
  TrainingSet set;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) add(set, 3.0 * i / 9.0, 2.0 * j / 9.0, ImpactClass::Service);
  }
  const double lower_right[5][2] = {{3.22, 0.5}, {4.0, 1.0}, {4.5, 1.5}, {5.0, 2.0}, {6.0, 0.0}};
  for (const auto& p : lower_right) add(set, p[0], p[1], ImpactClass::Mild);
  for (int k = 0; k < 18; ++k) add(set, 0.5 + (k % 6) * 0.5, 2.42 + (k / 6) * 1.0, ImpactClass::Mild);
  add(set, 9.0, 3.0, ImpactClass::Mild);
  add(set, 9.0, 5.0, ImpactClass::Mild);
  for (int k = 0; k < 10; ++k) add(set, 9.64 + k * 0.25, 2.42 + k * 0.4, ImpactClass::Severe);
  return set;
}

TEST(DecisionTree, FindsTheThresholdsOfFigure414MidwayBetweenTheClasses) {
  // Root candidates (Σ n_c²/n over both sides): x2 < 2.21 gives {100 S, 5 M} and
  // {20 M, 10 V}: 95.48 + 16.67 = 112.14; x1 < 3.11 gives {100 S, 18 M} and {7 M, 10 V}:
  // 87.49 + 8.76 = 96.25; x1 < 9.32 gives {100 S, 25 M} and {10 V}: 85 + 10 = 95.
  // Then the upper branch gains 30 − 16.67 = 13.33 by x1 < 9.32 and the lower one
  // 105 − 95.48 = 9.52 by x1 < 3.11.
  auto tree = makeClassifier(ClassifierKind::DecisionTree);
  tree->fit(figure414Set());
  const auto p = tree->parameters();
  const auto& feature = p.values.at("feature");
  const auto& threshold = p.values.at("threshold");
  ASSERT_EQ(feature.size(), 7u);  // four leaves, three splits
  EXPECT_EQ(feature[0], 1.0);
  EXPECT_DOUBLE_EQ(threshold[0], 2.21);
  EXPECT_EQ(feature[2], 0.0);  // the upper branch (x2 ≥ 2.21) split first
  EXPECT_DOUBLE_EQ(threshold[2], 9.32);
  EXPECT_EQ(feature[1], 0.0);
  EXPECT_DOUBLE_EQ(threshold[1], 3.11);

  const auto at = [&](double x1, double x2) { return tree->predict(Features{x1, x2}).label; };
  EXPECT_EQ(at(3.10, 2.20), ImpactClass::Service);
  EXPECT_EQ(at(3.12, 2.20), ImpactClass::Mild);
  EXPECT_EQ(at(3.10, 2.22), ImpactClass::Mild);
  EXPECT_EQ(at(9.31, 2.22), ImpactClass::Mild);
  EXPECT_EQ(at(9.33, 2.22), ImpactClass::Severe);
  // x < threshold goes left (Figure 4.14's "x2 < 2.21"): the threshold itself goes right.
  EXPECT_EQ(at(threshold[1], 0.0), ImpactClass::Mild);
  EXPECT_EQ(at(0.0, threshold[0]), ImpactClass::Mild);
  EXPECT_EQ(at(std::nextafter(threshold[1], 0.0), 0.0), ImpactClass::Service);
  // Every leaf is pure: the score of its class is 1.
  EXPECT_EQ(tree->predict(Features{0.0, 0.0}).score[0], 1.0);
  EXPECT_EQ(tree->predict(Features{20.0, 20.0}).score[2], 1.0);
  EXPECT_EQ(tree->predict(Features{20.0, 20.0}).confidence(), 1.0);
}

TEST(DecisionTree, MaxLeavesStopsTheGrowthBestFirst) {
  ClassifierOptions two;
  two.tree_max_leaves = 2;
  auto tree = makeClassifier(ClassifierKind::DecisionTree, two);
  tree->fit(figure414Set());
  const auto p = tree->parameters();
  ASSERT_EQ(p.values.at("feature").size(), 3u);
  EXPECT_DOUBLE_EQ(p.values.at("threshold")[0], 2.21);
  // The lower leaf holds 100 service loads and 5 mild events.
  const auto lower = tree->predict(Features{0.0, 0.0});
  EXPECT_EQ(lower.label, ImpactClass::Service);
  EXPECT_DOUBLE_EQ(lower.score[0], 100.0 / 105.0);
  EXPECT_DOUBLE_EQ(lower.score[1], 5.0 / 105.0);
  EXPECT_DOUBLE_EQ(lower.confidence(), 95.0 / 105.0);

  ClassifierOptions one;
  one.tree_max_leaves = 1;
  auto stump = makeClassifier(ClassifierKind::DecisionTree, one);
  stump->fit(figure414Set());
  const auto s = stump->predict(Features{20.0, 20.0});  // one leaf: the class shares of the set
  EXPECT_EQ(s.label, ImpactClass::Service);
  EXPECT_DOUBLE_EQ(s.score[0], 100.0 / 135.0);
  EXPECT_DOUBLE_EQ(s.score[1], 25.0 / 135.0);
  EXPECT_DOUBLE_EQ(s.score[2], 10.0 / 135.0);
}

TEST(DecisionTree, LeafScoresAreClassSharesOfAMixedLeaf) {
  // x1 = 0, 1, 2 service, 3 mild, 4 service. By hand, Σ n_c²/n of both sides for the
  // thresholds 0.5 … 3.5: 3.5, 3.67, 4.0, 3.5; so the split is x1 < 2.5 and the right leaf
  // holds one service load and one mild event (equal scores: the first class wins).
  TrainingSet set;
  for (int i = 0; i < 5; ++i) add(set, i, 0.0, i == 3 ? ImpactClass::Mild : ImpactClass::Service);
  ClassifierOptions two;
  two.tree_max_leaves = 2;
  auto tree = makeClassifier(ClassifierKind::DecisionTree, two);
  tree->fit(set);
  EXPECT_DOUBLE_EQ(tree->parameters().values.at("threshold")[0], 2.5);
  const auto right = tree->predict(Features{3.0, 0.0});
  EXPECT_EQ(right.score[0], 0.5);
  EXPECT_EQ(right.score[1], 0.5);
  EXPECT_EQ(right.label, ImpactClass::Service);
  EXPECT_EQ(right.confidence(), 0.0);
}

TEST(DecisionTree, MinLeafSizeIsRespected) {
  // A single mild event among service loads cannot be cut off into a leaf of its own when
  // a leaf needs two observations.
  TrainingSet set;
  for (int i = 0; i < 6; ++i) add(set, i, 0.0, i == 5 ? ImpactClass::Mild : ImpactClass::Service);
  ClassifierOptions options;
  options.tree_min_leaf_size = 2;
  auto tree = makeClassifier(ClassifierKind::DecisionTree, options);
  tree->fit(set);
  const auto p = tree->parameters();
  // Σ n_c²/n: x1 < 3.5 gives 4 + (1 + 1)/2 = 5, the best with two on each side.
  ASSERT_EQ(p.values.at("feature").size(), 3u);
  EXPECT_DOUBLE_EQ(p.values.at("threshold")[0], 3.5);
  EXPECT_EQ(tree->predict(Features{5.0, 0.0}).label, ImpactClass::Service);  // 1 : 1, first class
}

TEST(DecisionTree, PureSetIsOneLeafAndAnAbsentClassIsNeverPredicted) {
  TrainingSet set;
  for (int i = 0; i < 5; ++i) add(set, i, i, ImpactClass::Mild);
  auto tree = makeClassifier(ClassifierKind::DecisionTree);
  tree->fit(set);
  EXPECT_EQ(tree->parameters().values.at("feature").size(), 1u);
  EXPECT_EQ(tree->predict(Features{-100.0, 100.0}).label, ImpactClass::Mild);
}

TEST(DecisionTree, EmptySetIsRefused) {
  auto tree = makeClassifier(ClassifierKind::DecisionTree);
  EXPECT_THROW(tree->fit(TrainingSet{}), std::invalid_argument);
  ClassifierOptions bad;
  bad.tree_max_leaves = 0;
  EXPECT_THROW(makeClassifier(ClassifierKind::DecisionTree, bad), std::invalid_argument);
}

TEST(DecisionTree, RestoredFromItsParametersPredictsTheSame) {
  auto tree = makeClassifier(ClassifierKind::DecisionTree);
  tree->fit(figure414Set());
  const auto restored = restoreClassifier(tree->parameters());
  EXPECT_EQ(restored->kind(), ClassifierKind::DecisionTree);
  for (double x1 = -1.0; x1 < 13.0; x1 += 0.13) {
    for (double x2 = -1.0; x2 < 7.0; x2 += 0.11) {
      const auto a = tree->predict(Features{x1, x2});
      const auto b = restored->predict(Features{x1, x2});
      ASSERT_EQ(a.label, b.label);
      ASSERT_EQ(a.score, b.score);
    }
  }
}

TEST(DecisionTree, MalformedParametersNameTheKey) {
  auto tree = makeClassifier(ClassifierKind::DecisionTree);
  tree->fit(figure414Set());
  const auto expectMessage = [](ridescope::impact::ClassifierParameters p, const std::string& part) {
    try {
      restoreClassifier(p);
      ADD_FAILURE() << "accepted; expected " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  auto missing = tree->parameters();
  missing.values.erase("threshold");
  expectMessage(missing, "tree parameters: 'threshold' is missing");
  auto loop = tree->parameters();
  loop.values["left"][0] = 0.0;  // the root as its own child
  expectMessage(loop, "'left' must name a later node of node 0");
  auto size = tree->parameters();
  size.values["score"].pop_back();
  expectMessage(size, "'score' must hold 21 numbers");
}

}  // namespace
