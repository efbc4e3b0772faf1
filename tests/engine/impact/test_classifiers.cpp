// The classifiers of Table 4.4 against closed forms: the Gaussian posteriors of LDA, QDA and
// naive Bayes computed here from the densities by hand, the stationarity conditions of the
// logistic regression's optimum, nearest neighbours on their own training set, and the SVMs
// against libsvm's own svm_predict. Every method round-trips through its parameters.

#include "ridescope/engine/impact/classifier.h"

#include <libsvm/svm.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace ridescope::impact;

void add(TrainingSet& set, double x1, double x2, ImpactClass c) {
  set.x.push_back({x1, x2});
  set.y.push_back(c);
}

// Each class a few points placed symmetrically about its mean, so that means and scatter
// matrices are known by hand:
//   service: (0, 0) ± (1, 1) corners, twice      n 8, scatter diag(8, 8)
//   mild:    (4, 0) + (±2, ±1)                   n 4, scatter diag(16, 4)
//   severe:  (0, 5) + (1,1), (−1,−1), (1,0), (−1,0)  n 4, scatter [4 2; 2 2]
TrainingSet handSet() {
  TrainingSet set;
  for (int rep = 0; rep < 2; ++rep) {
    for (double u : {-1.0, 1.0}) {
      for (double v : {-1.0, 1.0}) add(set, u, v, ImpactClass::Service);
    }
  }
  for (double u : {-2.0, 2.0}) {
    for (double v : {-1.0, 1.0}) add(set, 4.0 + u, v, ImpactClass::Mild);
  }
  for (const auto& [u, v] : {std::pair{1.0, 1.0}, {-1.0, -1.0}, {1.0, 0.0}, {-1.0, 0.0}}) add(set, u, 5.0 + v, ImpactClass::Severe);
  return set;
}

// N(x; µ, Σ) for Σ = [a b; b d], written out.
double gauss(const Features& x, double m1, double m2, double a, double b, double d) {
  const double det = a * d - b * b;
  const double u = x[0] - m1, v = x[1] - m2;
  const double q = (d * u * u - 2.0 * b * u * v + a * v * v) / det;
  return std::exp(-0.5 * q) / (2.0 * std::numbers::pi * std::sqrt(det));
}

std::array<double, 3> normalised(std::array<double, 3> p) {
  const double s = p[0] + p[1] + p[2];
  for (double& v : p) v /= s;
  return p;
}

const std::array<Features, 5> kProbes{{{2.0, 1.0}, {0.5, 3.0}, {3.0, 3.0}, {-1.0, -2.0}, {2.2, 0.4}}};

TEST(Discriminant, LinearPosteriorIsBayesWithThePooledCovariance) {
  auto lda = makeClassifier(ClassifierKind::LinearDiscriminant);
  lda->fit(handSet());
  // Pooled scatter [28 2; 2 14] over n − K = 16 − 3 = 13; priors 8/16, 4/16, 4/16.
  const double a = 28.0 / 13.0, b = 2.0 / 13.0, d = 14.0 / 13.0;
  for (const Features& x : kProbes) {
    const auto expected = normalised({0.5 * gauss(x, 0, 0, a, b, d), 0.25 * gauss(x, 4, 0, a, b, d),
                                      0.25 * gauss(x, 0, 5, a, b, d)});
    const Prediction p = lda->predict(x);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(p.score[c], expected[c], 1e-12) << x[0] << "," << x[1];
  }
  const auto params = lda->parameters();
  EXPECT_NEAR(params.values.at("covariance")[0], a, 1e-14);
  EXPECT_NEAR(params.values.at("covariance")[1], b, 1e-14);
}

TEST(Discriminant, QuadraticPosteriorIsBayesWithOneCovarianceEach) {
  auto qda = makeClassifier(ClassifierKind::QuadraticDiscriminant);
  qda->fit(handSet());
  // Scatter over n_c − 1: diag(8, 8)/7, diag(16, 4)/3, [4 2; 2 2]/3.
  for (const Features& x : kProbes) {
    const auto expected = normalised({0.5 * gauss(x, 0, 0, 8.0 / 7, 0, 8.0 / 7), 0.25 * gauss(x, 4, 0, 16.0 / 3, 0, 4.0 / 3),
                                      0.25 * gauss(x, 0, 5, 4.0 / 3, 2.0 / 3, 2.0 / 3)});
    const Prediction p = qda->predict(x);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(p.score[c], expected[c], 1e-12) << x[0] << "," << x[1];
  }
  TrainingSet thin = handSet();
  thin.x.resize(14);  // two severe events left: no covariance
  thin.y.resize(14);
  EXPECT_THROW(qda->fit(thin), std::invalid_argument);
}

TEST(NaiveBayes, PosteriorIsBayesWithIndependentFeatures) {
  auto nb = makeClassifier(ClassifierKind::NaiveBayes);
  nb->fit(handSet());
  // Variances over n_c per feature: service (1, 1), mild (4, 1), severe (1, 0.5); the
  // smoothing adds 10⁻⁹ × the largest variance of the set (x2: 5.1 at most), which moves
  // the posteriors by far less than the tolerance.
  for (const Features& x : kProbes) {
    const auto expected = normalised({0.5 * gauss(x, 0, 0, 1, 0, 1), 0.25 * gauss(x, 4, 0, 4, 0, 1),
                                      0.25 * gauss(x, 0, 5, 1, 0, 0.5)});
    const Prediction p = nb->predict(x);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(p.score[c], expected[c], 1e-7) << x[0] << "," << x[1];
  }
}

TEST(LogisticRegression, OptimumMeetsItsStationarityConditions) {
  // At the minimum of J = −Σ log P(y_i | x_i) + λ/2 Σ ‖w_c‖², for every class c:
  //   Σ_i P(c | x_i) = n_c                 (the intercepts are free)
  //   Σ_i (P(c | x_i) − [y_i = c]) x_i = −λ w_c
  TrainingSet set = handSet();
  add(set, 3.0, 0.5, ImpactClass::Service);  // overlap, so that the optimum is finite
  add(set, 1.0, 3.5, ImpactClass::Mild);
  ClassifierOptions options;
  options.logreg_l2 = 0.01;
  auto lr = makeClassifier(ClassifierKind::LogisticRegression, options);
  lr->fit(set);
  const auto w = lr->parameters().values.at("weights");
  for (std::size_t c = 0; c < 3; ++c) {
    double mass = 0.0, g1 = 0.0, g2 = 0.0, n = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double r = lr->predict(set.x[i]).score[c] - (static_cast<std::size_t>(set.y[i]) == c ? 1.0 : 0.0);
      mass += r;
      g1 += r * set.x[i][0];
      g2 += r * set.x[i][1];
      n += 1.0;
    }
    EXPECT_NEAR(mass, 0.0, 1e-9) << c;
    EXPECT_NEAR(g1, -options.logreg_l2 * w[2 * c], 1e-9) << c;
    EXPECT_NEAR(g2, -options.logreg_l2 * w[2 * c + 1], 1e-9) << c;
  }
}

TEST(NearestNeighbour, OneNeighbourReproducesTheTrainingLabels) {
  TrainingSet set;
  for (int i = 0; i < 200; ++i) {
    // Classes interleaved on a spiral: every point's nearest neighbour is itself.
    const double t = 0.1 * i;
    add(set, t * std::cos(t), t * std::sin(t), static_cast<ImpactClass>(i % 3));
  }
  auto knn = makeClassifier(ClassifierKind::NearestNeighbour);
  knn->fit(set);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Prediction p = knn->predict(set.x[i]);
    ASSERT_EQ(p.label, set.y[i]) << i;
    EXPECT_EQ(p.score[static_cast<std::size_t>(set.y[i])], 1.0);
  }
}

TEST(NearestNeighbour, ThreeNeighboursVote) {
  TrainingSet set;
  add(set, 0.0, 0.0, ImpactClass::Service);
  add(set, 1.0, 0.0, ImpactClass::Mild);
  add(set, 0.0, 1.2, ImpactClass::Mild);
  add(set, 5.0, 5.0, ImpactClass::Severe);
  ClassifierOptions options;
  options.knn_k = 3;
  auto knn = makeClassifier(ClassifierKind::NearestNeighbour, options);
  knn->fit(set);
  const Prediction p = knn->predict(Features{0.1, 0.1});  // the three near the origin
  EXPECT_EQ(p.label, ImpactClass::Mild);
  EXPECT_NEAR(p.score[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(p.score[1], 2.0 / 3.0, 1e-15);
  EXPECT_EQ(p.score[2], 0.0);
  const Prediction far = knn->predict(Features{6.0, 6.0});  // severe, and the two nearest mild
  EXPECT_EQ(far.label, ImpactClass::Mild);
  EXPECT_NEAR(far.score[2], 1.0 / 3.0, 1e-15);
  options.knn_k = 0;
  EXPECT_THROW(makeClassifier(ClassifierKind::NearestNeighbour, options), std::invalid_argument);
}

// Three classes apart from each other: service near the origin, mild to the right, severe
// above, on a lattice.
TrainingSet separableSet() {
  TrainingSet set;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 6; ++j) {
      add(set, 0.2 * i, 0.2 * j, ImpactClass::Service);
      if ((i + j) % 2 == 0) add(set, 3.0 + 0.2 * i, 0.2 * j, ImpactClass::Mild);
      if ((i + j) % 3 == 0) add(set, 0.2 * i, 3.0 + 0.2 * j, ImpactClass::Severe);
    }
  }
  return set;
}

TEST(Svm, EachKernelSeparatesASeparableSet) {
  const TrainingSet set = separableSet();
  for (ClassifierKind kind : {ClassifierKind::SvmLinear, ClassifierKind::SvmQuadratic, ClassifierKind::SvmGaussian}) {
    auto svm = makeClassifier(kind);
    svm->fit(set);
    for (std::size_t i = 0; i < set.size(); ++i) ASSERT_EQ(svm->predict(set.x[i]).label, set.y[i]) << name(kind) << " " << i;
    const Prediction p = svm->predict(Features{0.5, 0.5});  // service wins both its pairs
    EXPECT_EQ(p.score[0], 2.0 / 3.0) << name(kind);
  }
}

TEST(Svm, DecisionsAreLibsvmsOwn) {
  // libsvm trained directly with the same settings; its svm_predict on a grid, also where
  // the classes meet.
  TrainingSet set = separableSet();
  add(set, 2.0, 2.0, ImpactClass::Service);
  add(set, 1.2, 1.9, ImpactClass::Severe);
  add(set, 2.8, 0.9, ImpactClass::Service);
  const ClassifierOptions o;
  for (ClassifierKind kind : {ClassifierKind::SvmLinear, ClassifierKind::SvmQuadratic, ClassifierKind::SvmGaussian}) {
    auto ours = makeClassifier(kind, o);
    ours->fit(set);
    std::vector<double> y;
    std::vector<svm_node> nodes;
    for (std::size_t i = 0; i < set.size(); ++i) {
      y.push_back(static_cast<double>(set.y[i]));
      nodes.insert(nodes.end(), {{1, set.x[i][0]}, {2, set.x[i][1]}, {-1, 0.0}});
    }
    std::vector<svm_node*> rows;
    for (std::size_t i = 0; i < set.size(); ++i) rows.push_back(&nodes[3 * i]);
    svm_problem problem{static_cast<int>(set.size()), y.data(), rows.data()};
    svm_parameter param{};
    param.svm_type = C_SVC;
    param.kernel_type = kind == ClassifierKind::SvmLinear ? LINEAR : kind == ClassifierKind::SvmQuadratic ? POLY : RBF;
    param.degree = 2;
    param.gamma = o.svm_gamma;
    param.coef0 = o.svm_coef0;
    param.cache_size = 64;
    param.eps = 1e-3;
    param.C = o.svm_c;
    param.shrinking = 1;
    svm_model* model = svm_train(&problem, &param);
    int disagree = 0, cells = 0;
    for (double x1 = -1.0; x1 <= 5.0; x1 += 0.05) {
      for (double x2 = -1.0; x2 <= 5.0; x2 += 0.05) {
        const svm_node node[3] = {{1, x1}, {2, x2}, {-1, 0.0}};
        const int theirs = static_cast<int>(svm_predict(model, node));
        disagree += static_cast<int>(ours->predict(Features{x1, x2}).label) != theirs;
        ++cells;
      }
    }
    svm_free_and_destroy_model(&model);
    EXPECT_EQ(disagree, 0) << name(kind) << " over " << cells << " points";
  }
}

// A grid over the plane and beyond the data.
std::vector<Features> grid() {
  std::vector<Features> g;
  for (double x1 = -3.0; x1 <= 8.0; x1 += 0.25) {
    for (double x2 = -3.0; x2 <= 8.0; x2 += 0.25) g.push_back({x1, x2});
  }
  return g;
}

TEST(Classifiers, EveryKindRoundTripsThroughItsParameters) {
  TrainingSet set = handSet();
  add(set, 3.0, 0.5, ImpactClass::Service);
  add(set, 1.0, 3.5, ImpactClass::Mild);
  for (ClassifierKind kind : kAllClassifierKinds) {
    auto trained = makeClassifier(kind);
    trained->fit(set);
    const ClassifierParameters p = trained->parameters();
    EXPECT_EQ(p.kind, kind);
    const auto restored = restoreClassifier(p);
    EXPECT_EQ(restored->kind(), kind);
    for (const Features& x : grid()) {
      const Prediction a = trained->predict(x), b = restored->predict(x);
      ASSERT_EQ(a.label, b.label) << name(kind) << " at " << x[0] << "," << x[1];
      ASSERT_EQ(a.score, b.score) << name(kind) << " at " << x[0] << "," << x[1];
    }
    // The restored one's parameters are the same numbers again.
    EXPECT_EQ(restored->parameters().values, p.values) << name(kind);
  }
}

TEST(Classifiers, AClassAbsentFromTheSetIsNeverPredicted) {
  TrainingSet set = handSet();
  set.x.resize(12);  // service and mild only
  set.y.resize(12);
  for (ClassifierKind kind : kAllClassifierKinds) {
    auto c = makeClassifier(kind);
    c->fit(set);
    for (const Features& x : grid()) {
      const Prediction p = c->predict(x);
      ASSERT_NE(p.label, ImpactClass::Severe) << name(kind);
      ASSERT_EQ(p.score[2], 0.0) << name(kind);
      ASSERT_NEAR(p.score[0] + p.score[1], 1.0, 1e-12) << name(kind);
    }
  }
}

TEST(Classifiers, OneClassOnlyIsPredictedEverywhere) {
  TrainingSet set;
  for (int i = 0; i < 6; ++i) add(set, i, (i * 7) % 5, ImpactClass::Mild);
  for (ClassifierKind kind : kAllClassifierKinds) {
    auto c = makeClassifier(kind);
    c->fit(set);
    EXPECT_EQ(c->predict(Features{-4.0, 9.0}).label, ImpactClass::Mild) << name(kind);
    EXPECT_EQ(c->predict(Features{-4.0, 9.0}).score[1], 1.0) << name(kind);
    EXPECT_EQ(restoreClassifier(c->parameters())->predict(Features{30.0, 1.0}).label, ImpactClass::Mild) << name(kind);
  }
}

TEST(Classifiers, EmptySetAndBadParametersAreRefusedNamingTheKey) {
  for (ClassifierKind kind : kAllClassifierKinds) {
    auto c = makeClassifier(kind);
    EXPECT_THROW(c->fit(TrainingSet{}), std::invalid_argument) << name(kind);
    c->fit(handSet());
    ClassifierParameters p = c->parameters();
    const std::string key = p.values.begin()->first;
    p.values.erase(p.values.begin());
    try {
      restoreClassifier(p);
      ADD_FAILURE() << name(kind) << " restored without '" << key << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
  TrainingSet nan = handSet();
  nan.x[3][1] = std::nan("");
  EXPECT_THROW(makeClassifier(ClassifierKind::LinearDiscriminant)->fit(nan), std::invalid_argument);
}

TEST(Classifiers, ConfidenceIsTheMarginOfTheLabelsScore) {
  Prediction p;
  p.label = ImpactClass::Mild;
  p.score = {0.25, 0.6, 0.15};
  EXPECT_DOUBLE_EQ(p.confidence(), 0.35);
}

}  // namespace
