#pragma once
// Scenario files of `ridescope simulate` (scenario.md): a JSON object describing a route
// of segments with curves, slopes and road surfaces, obstacles and stops on it, the load
// and the rider. The file gives km/h and percent; the sim::Scenario read from it holds
// m/s and fractions (36 km/h → 10 m/s, 8 % → 0.08).
//
// Keys and their defaults (scenario.md's example):
//   name (the file's base name), vehicle ("reference"), seed (1), sample_rate_hz (100,
//   10 … 10000), gps_rate_hz (10, > 0 and ≤ sample_rate_hz), start {lat 48.18, lon 11.56,
//   alt_m 520, heading_deg 90}, load {rider_kg 85, passenger_kg 0, luggage_kg 0}, rider
//   {accel_mps2 1.5, brake_mps2 3.0, max_roll_deg 45}, obstacles [], stops [].
//   segments (required, not empty), each with length_m (> 0), speed_kmh (a number or a
//   pair [from, to], each > 0 and ≤ 250), road_class (ISO 8608 letter A–H) or road_profile
//   (a CSV file of x,z in metres; both may be given, the profile then replaces the class),
//   slope_pct (0, |…| ≤ 100) and curves [{at_m, radius_m, angle_deg, direction
//   left|right, clothoid_m (0)}].
//   obstacles [{at_m, type pothole|kerb|speed_table|rail_crossing, height_m (≤ 0.5),
//   length_m, speed_kmh (optional)}], stops [{at_m, duration_s, load_change {…}}]: the keys
//   of a load_change replace those of the load from that stop on.
// Unknown keys are ignored.
//
// What the reader checks needs the scenario alone: positive lengths, radii and durations;
// a curve's angle in (0°, 360°]; a curve inside its segment, not overlapping another; an
// obstacle or a stop on the route. A curve is an entry clothoid of length L, a circular
// arc of radius R and an exit clothoid of length L; each clothoid turns by L/(2R) rad, so
// the arc turns θ − L/R and the whole curve is L + R·θ long. Whether the route can be
// ridden with the vehicle (a radius too tight for max_roll_deg, a slope beyond traction)
// is for the simulator to tell.
//
// Every refusal names the key as the file spells it:
//   "ride.json: key 'segments[2].curves[0].radius_m': must be positive".
//
// The result's curves of a segment and its stops are sorted by at_m (stable); a stop's
// load_after is the whole load in effect after it, once the load_change of every stop up
// to it is applied.

#include "importers/import_error.h"
#include "ridescope/engine/sim/scenario.h"

#include <string>
#include <string_view>

namespace ridescope {

// Reads a scenario held in memory. A road_profile is not read here: its MeasuredProfile
// holds the file name as the scenario spells it in `source` and no points (loadScenario
// reads it). Throws ImportError ("FILE:LINE: not JSON: …" or "FILE: key 'K': …").
sim::Scenario parseScenarioJson(std::string_view json_text, const std::string& source_name);

// Reads a scenario file and the road_profile files it names, relative to the scenario's
// folder; a vehicle given as a relative file path (isVehicleFilePath) is made relative to
// that folder too. Throws ImportError.
sim::Scenario loadScenario(const std::string& path);

// A measured road profile held in memory: CSV with a header naming columns `x` and `z`
// (metres; a unit "[m]" is allowed, other columns are ignored), `,` as separator, at least
// two rows, x strictly increasing. Throws ImportError("FILE:LINE: …").
sim::MeasuredProfile parseRoadProfileCsv(std::string_view csv_text, const std::string& source_name);

// The same, read from a file.
sim::MeasuredProfile readRoadProfileCsv(const std::string& path);

}  // namespace ridescope
