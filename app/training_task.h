#pragma once
// Training an impact classifier from a label set in a worker thread (section 4.6.2): the
// training set of the labelled rides (label_training.h), the stratified k-fold
// cross-validation of the chosen classifier (its confusion matrix, Table 4.5), the model
// trained on the whole set, and the decision surfaces of every classifier of Table 4.4 over
// the set's part of the x1–x2 plane (Figure 4.13).

#include "app/task.h"
#include "importers/label_training.h"
#include "importers/labels_file.h"
#include "ridescope/engine/impact/classifier.h"
#include "widgets/decision_surface_view.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace ridescope {

struct TrainingRequest {
  LabelSet labels;
  LabelTrainingOptions set_options;
  impact::ClassifierKind kind = impact::ClassifierKind::DecisionTree;
  impact::ClassifierOptions options;
  int folds = 5;
  std::uint64_t seed = 1;
  bool all_surfaces = true;  // the decision surfaces of all nine classifiers, not only the chosen one's
  int grid_cells = 160;      // along each axis
};

struct TrainingOutcome {
  LabelTrainingSet windows;
  impact::StandardisedSet set;
  impact::CrossValidationResult cv;
  impact::ImpactModel model;  // the chosen classifier trained on the whole set
  FeatureRange range;
  struct Surface {
    impact::ClassifierKind kind = impact::ClassifierKind::DecisionTree;
    DecisionGrid grid;  // empty when `error` says why
    QString error;
  };
  std::vector<Surface> surfaces;  // the chosen classifier first
};

class TrainTask : public Task {
  Q_OBJECT
 public:
  explicit TrainTask(TrainingRequest request, QObject* parent = nullptr);
  // Valid after a successful finish.
  std::shared_ptr<const TrainingOutcome> outcome() const { return outcome_; }

 protected:
  bool run(QString& error) override;

 private:
  TrainingRequest request_;
  std::shared_ptr<const TrainingOutcome> outcome_;
};

}  // namespace ridescope
