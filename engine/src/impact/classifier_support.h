#pragma once
// What the classifiers of classifier.h share inside the engine: the factories of each
// method, the checks on stored parameters and the turn from per-class log scores to a
// Prediction.

#include "ridescope/engine/impact/classifier.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ridescope::impact::detail {

// Which classes the training set holds; a class it lacks is never predicted.
using ClassMask = std::array<bool, kImpactClassCount>;
ClassMask presentClasses(const TrainingSet& set);

// Throws std::invalid_argument naming the method when the set is empty or inconsistent.
void checkTrainingSet(const TrainingSet& set, ClassifierKind kind);

// The class with the largest score among `present` (the first of equal ones), and the
// scores as they are.
Prediction fromScores(const std::array<double, kImpactClassCount>& score);
// Scores from log scores (log posteriors up to a constant): a softmax over the present
// classes, 0 for the others.
Prediction fromLogScores(const std::array<double, kImpactClassCount>& log_score, const ClassMask& present);

// The stored array `key`, of `size` values (any size ≥ 1 when size is 0); throws
// std::invalid_argument("<kind> parameters: '<key>' …") when it is missing, of another
// size or not finite.
const std::vector<double>& parameterArray(const ClassifierParameters& p, const std::string& key, std::size_t size = 0);
double parameterScalar(const ClassifierParameters& p, const std::string& key);
// A whole number within [lo, hi].
int parameterInteger(const ClassifierParameters& p, const std::string& key, int lo, int hi);
ClassMask parameterMask(const ClassifierParameters& p, const std::string& key);
[[noreturn]] void badParameter(const ClassifierParameters& p, const std::string& key, const std::string& what);

std::unique_ptr<Classifier> makeDecisionTree(const ClassifierOptions& options);
std::unique_ptr<Classifier> restoreDecisionTree(const ClassifierParameters& p);
std::unique_ptr<Classifier> makeDiscriminant(ClassifierKind kind);  // lda, qda
std::unique_ptr<Classifier> restoreDiscriminant(const ClassifierParameters& p);
std::unique_ptr<Classifier> makeNaiveBayes();
std::unique_ptr<Classifier> restoreNaiveBayes(const ClassifierParameters& p);
std::unique_ptr<Classifier> makeLogisticRegression(const ClassifierOptions& options);
std::unique_ptr<Classifier> restoreLogisticRegression(const ClassifierParameters& p);
std::unique_ptr<Classifier> makeNearestNeighbour(const ClassifierOptions& options);
std::unique_ptr<Classifier> restoreNearestNeighbour(const ClassifierParameters& p);
std::unique_ptr<Classifier> makeSvm(ClassifierKind kind, const ClassifierOptions& options);
std::unique_ptr<Classifier> restoreSvm(const ClassifierParameters& p);

}  // namespace ridescope::impact::detail
