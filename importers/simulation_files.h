#pragma once
// The files of `ridescope simulate` (cli.md): ride.csv (the onboard channels as a logger
// would write them, GPS columns filled at the fixes), truth.csv (the true_* channels) and
// ride.gpx (the GPS track in WGS84). Each is written whole or not at all.

#include "ridescope/engine/sim/simulation.h"

#include <QString>

namespace ridescope {

struct SimulationFiles {
  QString ride_csv;
  QString truth_csv;
  QString ride_gpx;
};

// The GPS fixes of a simulation as lat/lon/alt channels on their own (GPS) time base.
void addGpsChannels(sim::SimulationResult& result, const sim::Scenario& scenario);

// Writes the three files into `dir` (created if needed); throws WriteError.
SimulationFiles writeSimulationFiles(const QString& dir, const sim::SimulationResult& result,
                                     const sim::Scenario& scenario);

}  // namespace ridescope
