#pragma once
// Writing scenario files (scenario.md), the counterpart of scenario_file.h: what
// scenarioToJson writes, parseScenarioJson reads back to the same sim::Scenario.
//
// The file gives km/h, percent and degrees; the sim::Scenario holds m/s and fractions. Each
// number is written with the fewest digits that read back to the value held (10 m/s is
// "36", not "36.00000000000001"). A segment's speed is a number when start and end agree and
// a pair [start, end] otherwise. A measured road is written as `road_profile` by its source
// name, next to the road_class it replaces. A stop's `load_change` holds the keys of its
// load_after that differ from the load before the stop (the stops taken in order of at_m,
// as the reader applies them); an empty object when the load is given but unchanged, no
// load_change when there is none. Keys are written in scenario.md's order.

#include "ridescope/engine/sim/scenario.h"

#include <QByteArray>
#include <QString>

namespace ridescope {

// The scenario as a scenario file (UTF-8 JSON). A value that is not finite is written as
// null, so that reading the text back refuses it naming its key.
QByteArray scenarioToJson(const sim::Scenario& scenario);

// Writes scenarioToJson to `path` atomically (writeFileAtomically; throws WriteError). A
// road profile's source or a vehicle file's path that names an existing file (absolute, or
// relative to the working folder as loadScenario leaves them) is written relative to the
// folder of `path`, so that loadScenario finds it from there; other names are written as
// held.
void saveScenario(const QString& path, const sim::Scenario& scenario);

}  // namespace ridescope
