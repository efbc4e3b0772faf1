// Placeholder factories for the methods not yet built.
#include "classifier_support.h"

namespace ridescope::impact::detail {
namespace {
[[noreturn]] void pending(ClassifierKind kind) {
  throw std::invalid_argument(std::string(name(kind)) + ": not available in this version");
}
}  // namespace
std::unique_ptr<Classifier> makeDiscriminant(ClassifierKind kind) { pending(kind); }
std::unique_ptr<Classifier> restoreDiscriminant(const ClassifierParameters& p) { pending(p.kind); }
std::unique_ptr<Classifier> makeNaiveBayes() { pending(ClassifierKind::NaiveBayes); }
std::unique_ptr<Classifier> restoreNaiveBayes(const ClassifierParameters& p) { pending(p.kind); }
std::unique_ptr<Classifier> makeLogisticRegression(const ClassifierOptions&) { pending(ClassifierKind::LogisticRegression); }
std::unique_ptr<Classifier> restoreLogisticRegression(const ClassifierParameters& p) { pending(p.kind); }
std::unique_ptr<Classifier> makeNearestNeighbour(const ClassifierOptions&) { pending(ClassifierKind::NearestNeighbour); }
std::unique_ptr<Classifier> restoreNearestNeighbour(const ClassifierParameters& p) { pending(p.kind); }
std::unique_ptr<Classifier> makeSvm(ClassifierKind kind, const ClassifierOptions&) { pending(kind); }
std::unique_ptr<Classifier> restoreSvm(const ClassifierParameters& p) { pending(p.kind); }
}  // namespace ridescope::impact::detail
