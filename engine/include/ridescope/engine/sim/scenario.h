#pragma once
// A virtual test ride (scenario.md): the route as segments with curves, slopes and road
// surfaces, obstacles and stops on it, the load and how the rider rides. Lengths in metres,
// speeds here already in m/s, slopes as fractions (scenario files give km/h and percent;
// the file reader converts).

#include "ridescope/engine/road/road_class.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ridescope::sim {

struct GeoStart {
  double lat_deg = 48.18;
  double lon_deg = 11.56;
  double alt_m = 520.0;
  double heading_deg = 90.0;  // clockwise from north, as a compass
};

struct Load {
  double rider_kg = 85.0;
  double passenger_kg = 0.0;
  double luggage_kg = 0.0;
  double total_kg() const { return rider_kg + passenger_kg + luggage_kg; }
};

enum class Turn { Left, Right };

struct CurveSpec {
  double at_m = 0.0;         // start of the entry clothoid, from the segment's start
  double radius_m = 0.0;     // of the circular arc
  double angle_deg = 0.0;    // heading change of the whole curve, clothoids included
  Turn direction = Turn::Left;
  double clothoid_m = 0.0;   // length of the entry clothoid, and of the exit one
};

// A measured longitudinal road profile (x, z) to ride over instead of a class.
struct MeasuredProfile {
  std::string source;        // file it came from, for messages
  std::vector<double> x_m;
  std::vector<double> z_m;
};

struct SegmentSpec {
  double length_m = 0.0;
  road::RoadClass road_class = road::RoadClass::A;
  std::optional<MeasuredProfile> road_profile;  // replaces the class when present
  double speed_start_mps = 0.0;  // a constant speed has start == end;
  double speed_end_mps = 0.0;    // a pair is a constant acceleration over the segment
  double slope = 0.0;            // rise per run (0.08 for 8 %)
  std::vector<CurveSpec> curves;
};

enum class ObstacleType { Pothole, Kerb, SpeedTable, RailCrossing };

struct ObstacleSpec {
  double at_m = 0.0;  // from the route's start
  ObstacleType type = ObstacleType::Pothole;
  double height_m = 0.0;  // depth for a pothole (positive), height otherwise
  double length_m = 0.0;  // along the road
  std::optional<double> speed_mps;  // the speed to cross it at; the segment's otherwise
};

struct StopSpec {
  double at_m = 0.0;  // from the route's start
  double duration_s = 0.0;
  std::optional<Load> load_after;  // the load once the stop is over (a passenger got on)
};

struct RiderSpec {
  double accel_mps2 = 1.5;
  double brake_mps2 = 3.0;
  double max_roll_deg = 45.0;
};

struct Scenario {
  std::string name;
  std::string vehicle = "reference";  // preset name or a vehicle file's path
  std::uint64_t seed = 1;
  // Upper end of the spatial band of the generated class roads (eq. 3.13): ISO 8608's
  // 2.83 cycles/m, or up to road::kClassifiedBandsMax_cpm to carry the class line over
  // Table 3.3's top band too (JSON `road_max_cycles_per_m`).
  double road_max_cpm = road::kIsoBandMax_cpm;
  double sample_rate_hz = 100.0;
  double gps_rate_hz = 10.0;
  GeoStart start;
  Load load;
  std::vector<SegmentSpec> segments;
  std::vector<ObstacleSpec> obstacles;
  std::vector<StopSpec> stops;
  RiderSpec rider;

  double length_m() const;
};

// A scenario that cannot be ridden; `key` is the path of the value at fault as the file
// spells it ("segments[2].curves[0].radius_m").
struct ScenarioFault {
  std::string key;
  std::string problem;
};

}  // namespace ridescope::sim
