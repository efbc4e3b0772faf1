#pragma once
// The shipped validation rides (resources/validation/*.json): scenario files (scenario.md)
// that also name, in the key `validation`, the check they are ridden for
// (validation/loads_validation.h): "slope_plateaus", "elevation", "mass", "pseudo_damage";
// and "curves" (validation/road_validation.h).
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

// Every ride of `directory` (default: validationScenarioDirectory()) whose `validation` is
// `check`, in file name order: "curves" for the road validation's curvy road (Table 3.4);
// its hilliness is compared on the "elevation" rides. Throws ImportError as above.
std::vector<sim::Scenario> loadValidationScenarios(const std::string& check, const std::string& directory = {});

}  // namespace ridescope
