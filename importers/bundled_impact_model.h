#pragma once
// The bundled impact model (resources/models/impact_default.json): the decision tree
// (default options, Figure 4.14's four leaves) trained on the simulated obstacle set of
// `ridescope validate impacts` (engine validation/impact_validation.h). `ridescope analyze`
// without --model and the GUI's analysis use it. docs/impacts.md says how it is made and
// how to make it again; a validation test retrains it and compares.

#include "importers/impact_model_file.h"
#include "ridescope/engine/impact/impact_detector.h"
#include "ridescope/engine/validation/impact_validation.h"

#include <memory>
#include <string>

namespace ridescope {

// resourceDirectory("models") + "/impact_default.json".
std::string bundledImpactModelPath();

// Read once and kept (thread-safe); throws ImportError when the file is missing or bad.
std::shared_ptr<const impact::ImpactModel> bundledImpactModel();

// The training summary the bundled file carries: the set's class counts and the tree's
// cross-validated accuracy (no time stamp, so that the same set gives the same bytes).
ImpactTrainingSummary validationTrainingSummary(const validation::ImpactValidation& v);

}  // namespace ridescope
