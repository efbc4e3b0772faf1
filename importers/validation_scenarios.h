#pragma once
// The shipped validation rides (resources/validation/*.json): scenario files (scenario.md)
// that also name, in the key `validation`, the check they are ridden for
// (validation/loads_validation.h): "slope_plateaus", "elevation", "mass", "pseudo_damage".
// `ridescope validate loads` and the validation tests both read them here.

#include "importers/import_error.h"
#include "ridescope/engine/validation/loads_validation.h"

#include <string>
#include <vector>

namespace ridescope {

// The folder of the shipped validation rides: resourceDirectory("validation").
std::string validationScenarioDirectory();

// One validation ride by its path; throws ImportError when its `validation` is not a loads check.
validation::LoadsScenario loadLoadsValidationScenario(const std::string& path);

// Every ride of `directory` (default: validationScenarioDirectory()) whose `validation` is
// one of the loads checks, in file name order. Throws ImportError for a file that cannot be
// read, a `validation` that is not a string, or none at all found.
std::vector<validation::LoadsScenario> loadLoadsValidationScenarios(const std::string& directory = {});

}  // namespace ridescope
