#include "app/training_task.h"

#include "widgets/labelling_palette.h"

#include <stdexcept>

namespace ridescope {

TrainTask::TrainTask(TrainingRequest request, QObject* parent)
    : Task(tr("Training %1").arg(ImpactClassNames::classifier(request.kind)), parent),
      request_(std::move(request)) {}

bool TrainTask::run(QString& error) {
  auto out = std::make_shared<TrainingOutcome>();
  try {
    // 0 … 30 %: the training set from the labelled rides' files.
    out->windows = trainingSetFromLabels(request_.labels, request_.set_options, {},
                                         [this](double f) { return setProgress(0.3 * f); });
    if (out->windows.windows.empty()) {
      error = out->windows.notes.empty()
                  ? tr("no labelled window: label some candidates first")
                  : tr("no labelled window: %1").arg(QString::fromStdString(out->windows.notes.front()));
      return false;
    }
    out->set = impact::standardise(out->windows.windows);
    // 30 … 80 %: the cross-validation of the chosen classifier.
    out->cv = impact::crossValidate(request_.kind, request_.options, out->set.set, request_.folds, request_.seed,
                                    [this](double f) { return setProgress(0.3 + 0.5 * f); });
    out->model = impact::trainModel(out->windows.windows, request_.kind, request_.options, request_.set_options.tuning);
    // 80 … 100 %: decision surfaces, the chosen classifier's from its final model.
    out->range = featureRange(out->set.set);
    std::vector<impact::ClassifierKind> kinds{request_.kind};
    if (request_.all_surfaces) {
      for (impact::ClassifierKind k : impact::kAllClassifierKinds)
        if (k != request_.kind) kinds.push_back(k);
    }
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (!setProgress(0.8 + 0.2 * static_cast<double>(i) / static_cast<double>(kinds.size()))) return false;
      TrainingOutcome::Surface s;
      s.kind = kinds[i];
      try {
        if (i == 0) {
          s.grid = decisionGrid(*out->model.classifier, out->range, request_.grid_cells, request_.grid_cells);
        } else {
          std::unique_ptr<impact::Classifier> c = impact::makeClassifier(kinds[i], request_.options);
          c->fit(out->set.set);
          s.grid = decisionGrid(*c, out->range, request_.grid_cells, request_.grid_cells);
        }
      } catch (const std::exception& e) {
        s.error = QString::fromStdString(e.what());
      }
      out->surfaces.push_back(std::move(s));
    }
    setProgress(1.0);
  } catch (const ImportCanceled&) {
    return false;
  } catch (const impact::CrossValidationCanceled&) {
    return false;
  } catch (const std::invalid_argument& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
  outcome_ = std::move(out);
  return true;
}

}  // namespace ridescope
