#pragma once
// Small scenarios for the simulator's tests, written out as the user would write them.

#include "importers/scenario_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"

#include <string>

namespace ridescope::test {

inline sim::Scenario scenarioFrom(const std::string& json) { return parseScenarioJson(json, "test.json"); }

inline const VehicleParameters& referenceVehicle() {
  static const VehicleParameters v = loadVehicle("reference");
  return v;
}

}  // namespace ridescope::test
