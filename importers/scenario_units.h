#pragma once
// The units of a scenario file (scenario.md): speeds in km/h and slopes in percent, where
// the scenario model (engine/sim/scenario.h) holds m/s and fractions. The reader, the
// writer and the editor convert with these, so a value survives a round trip.

namespace ridescope::scenario_units {

inline constexpr double kMpsPerKmh = 1.0 / 3.6;
inline constexpr double kKmhPerMps = 3.6;
inline constexpr double kFractionPerPercent = 0.01;
inline constexpr double kPercentPerFraction = 100.0;

}  // namespace ridescope::scenario_units
