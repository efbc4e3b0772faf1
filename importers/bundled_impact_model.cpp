#include "importers/bundled_impact_model.h"

#include "importers/resources.h"

#include <mutex>

namespace ridescope {

std::string bundledImpactModelPath() { return resourceDirectory("models") + "/impact_default.json"; }

std::shared_ptr<const impact::ImpactModel> bundledImpactModel() {
  static std::mutex mutex;
  static std::shared_ptr<const impact::ImpactModel> model;
  std::lock_guard lock(mutex);
  if (!model) model = std::make_shared<const impact::ImpactModel>(loadImpactModel(bundledImpactModelPath()));
  return model;
}

ImpactTrainingSummary validationTrainingSummary(const validation::ImpactValidation& v) {
  ImpactTrainingSummary s;
  s.class_counts = v.counts;
  s.cv_folds = validation::kImpactFolds;
  s.cv_accuracy = v.tree.confusion.accuracy();
  s.source = "ridescope validate impacts: the simulated obstacles of Table 4.2, service rides and manoeuvres";
  return s;
}

}  // namespace ridescope
