#pragma once
// The impact classifiers of section 4.6.2 (Table 4.4): nine supervised methods that sort a
// window's standardised features x = (x1, x2) of eq. 4.8 into service loads, mild and
// severe special events, with stratified k-fold cross-validation and the confusion matrix
// of Table 4.5.
//
// Definitions (the usual ones; Table 4.5 prints its TPR on the rows of the *predicted*
// class, but its text defines them as here: "87 % of the actual mild special events have
// been predicted correctly"):
//   TPR(c) = correct c / actual c          (recall)
//   PPV(c) = correct c / predicted c       (precision)
//
// A classifier's trained state is a set of named arrays of numbers (ClassifierParameters),
// so that a model file can store it without the engine knowing any file format.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope::impact {

enum class ImpactClass : int { Service = 0, Mild = 1, Severe = 2 };
inline constexpr int kImpactClassCount = 3;
// The labels of profile.md, cli.md and the labels file, in ImpactClass order.
inline constexpr std::array<std::string_view, kImpactClassCount> kImpactClassLabels{"service", "mild",
                                                                                   "severe"};
std::string_view label(ImpactClass c);
std::optional<ImpactClass> parseImpactClass(std::string_view label);

// The standardised features of eq. 4.8: x1 from the angular wheel acceleration's
// peak-to-peak value, x2 from the suspension travel velocity's.
using Features = std::array<double, 2>;

// Observations and their labels, in the same order.
struct TrainingSet {
  std::vector<Features> x;
  std::vector<ImpactClass> y;
  std::size_t size() const { return x.size(); }
  std::array<std::size_t, kImpactClassCount> classCounts() const;
};

// Table 4.4, in its order. The names are the command line's (cli.md).
enum class ClassifierKind {
  LogisticRegression,     // logreg: multinomial (softmax), L2-regularised
  DecisionTree,           // tree: CART on Gini impurity, best-first up to max_leaves
  LinearDiscriminant,     // lda: Gaussian classes with a pooled covariance
  QuadraticDiscriminant,  // qda: Gaussian classes, one covariance each
  NaiveBayes,             // nb: Gaussian, independent features
  SvmLinear,              // svm-linear (libsvm, one-against-one)
  NearestNeighbour,       // knn: k nearest (k = 1, Table 4.4), Euclidean
  SvmQuadratic,           // svm-quadratic: polynomial kernel of degree 2
  SvmGaussian,            // svm-rbf
};
inline constexpr std::array<ClassifierKind, 9> kAllClassifierKinds{
    ClassifierKind::LogisticRegression, ClassifierKind::DecisionTree,
    ClassifierKind::LinearDiscriminant, ClassifierKind::QuadraticDiscriminant,
    ClassifierKind::NaiveBayes,         ClassifierKind::SvmLinear,
    ClassifierKind::NearestNeighbour,   ClassifierKind::SvmQuadratic,
    ClassifierKind::SvmGaussian};
std::string_view name(ClassifierKind kind);                   // "tree", "logreg", …
std::string_view displayName(ClassifierKind kind);            // "Decision tree", …
std::optional<ClassifierKind> parseClassifierKind(std::string_view name);

// The largest k of the nearest-neighbour classifier.
inline constexpr int kMaxNearestNeighbours = 100;

struct ClassifierOptions {
  int tree_max_leaves = 4;        // Figure 4.14: "a maximum number of four leafs"
  int tree_min_leaf_size = 1;
  int knn_k = 1;                  // Table 4.4: k = 1 (1 … kMaxNearestNeighbours)
  double logreg_l2 = 1e-4;        // ridge λ on the weights (not the intercepts), added as
                                  // λ/2 ‖w‖² to the summed log-loss (scikit-learn's C = 1/λ)
  double svm_c = 1.0;             // libsvm's C
  double svm_gamma = 0.5;         // RBF and polynomial γ, on standardised features
  double svm_coef0 = 1.0;         // polynomial kernel (γ xᵀy + coef0)²
};

struct Prediction {
  ImpactClass label = ImpactClass::Service;
  // A score per class where the method has one (posterior probabilities for logreg, lda,
  // qda, nb; leaf class shares for the tree; neighbour votes for knn; libsvm's pairwise
  // votes normalised for the SVMs), summing to 1.
  std::array<double, kImpactClassCount> score{};
  // How sure the classifier is: the score of the label minus the next-best score (0 … 1).
  // The review queue offers the smallest first.
  double confidence() const;
};

// A trained classifier's state: named arrays of numbers (e.g. the tree's "feature",
// "threshold", "left", "right", "score"; each method's source file lists its keys). What a
// model file stores.
struct ClassifierParameters {
  ClassifierKind kind = ClassifierKind::DecisionTree;
  std::map<std::string, std::vector<double>> values;
};

class Classifier {
 public:
  virtual ~Classifier() = default;
  virtual ClassifierKind kind() const = 0;
  // Trains on the set; throws std::invalid_argument for an empty set. A class absent from
  // the set is never predicted.
  virtual void fit(const TrainingSet& set) = 0;
  // Only after fit() or restore; no allocation (an ECU could run it).
  virtual Prediction predict(const Features& x) const = 0;
  virtual ClassifierParameters parameters() const = 0;
};

std::unique_ptr<Classifier> makeClassifier(ClassifierKind kind, const ClassifierOptions& options = {});
// A trained classifier from stored parameters; throws std::invalid_argument naming the
// missing or malformed key.
std::unique_ptr<Classifier> restoreClassifier(const ClassifierParameters& parameters);

// Rows: actual class; columns: predicted class.
struct ConfusionMatrix {
  std::array<std::array<std::size_t, kImpactClassCount>, kImpactClassCount> counts{};
  void add(ImpactClass actual, ImpactClass predicted);
  std::size_t total() const;
  double accuracy() const;
  double tpr(ImpactClass c) const;  // NaN when the class has no actual observation
  double ppv(ImpactClass c) const;  // NaN when it was never predicted
};

struct CrossValidationResult {
  ClassifierKind kind = ClassifierKind::DecisionTree;
  int folds = 5;
  ConfusionMatrix confusion;              // over all folds' held-out observations
  std::vector<ImpactClass> predicted;     // out-of-fold prediction of every observation
  double predict_ns_per_observation = 0;  // mean wall time of predict() (Table 4.4's column)
};

// Stratified k-fold cross-validation (section 4.6.2): each class is shuffled with the seed
// and dealt round-robin into k folds; a model is trained on k − 1 folds and tested on the
// held-out one. Same seed, same folds. progress(fraction) returning false cancels and
// throws CrossValidationCanceled.
class CrossValidationCanceled : public std::runtime_error {
 public:
  CrossValidationCanceled() : std::runtime_error("cross-validation canceled") {}
};
// The fold (0 … folds − 1) of every observation, as crossValidate deals them. Throws
// std::invalid_argument for fewer than 2 folds or fewer observations than folds.
std::vector<int> stratifiedFolds(const TrainingSet& set, int folds, std::uint64_t seed = 1);
CrossValidationResult crossValidate(ClassifierKind kind, const ClassifierOptions& options,
                                    const TrainingSet& set, int folds = 5, std::uint64_t seed = 1,
                                    const std::function<bool(double)>& progress = {});

}  // namespace ridescope::impact
