#pragma once
// The virtual test ride: a scenario ridden by the rider model on the non-linear motorcycle,
// measured by the sensors at the bus rate, with the ground truth beside it. Deterministic:
// the same scenario (and seed) gives the same ride bit for bit.

#include "ridescope/engine/ride.h"
#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/scenario.h"
#include "ridescope/engine/vehicle.h"

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope::sim {

class SimulationCanceled : public std::runtime_error {
 public:
  SimulationCanceled() : std::runtime_error("simulation canceled") {}
};

// A special event of the truth: an obstacle crossed, labelled by the rule of
// simulation.cpp on the simulated peak loads.
struct TruthEvent {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double t_peak_s = 0.0;
  ObstacleType obstacle = ObstacleType::Pothole;
  std::size_t obstacle_index = 0;
  double peak_force_ratio = 0.0;  // peak F_z,ft over the static front load
  bool bottomed_out = false;      // a bump stop was hit
  bool lifted_off = false;        // a tyre left the road
  double travel_ft_max_m = 0.0;   // the front suspension's largest travel at the wheel
  std::string label;              // "none", "mild" or "severe"
};

struct SimulationResult {
  // Onboard channels (ChannelGroup::Onboard) and ground truth (ChannelGroup::Truth) on the
  // bus time base, canonical names and SI units (channels.md). No GPS channels: see below.
  Ride ride;
  // GPS fixes in the local east-north-up frame of the scenario's start, at gps_rate_hz;
  // gps_sample[i] is the bus sample the fix was taken at.
  std::vector<std::size_t> gps_sample;
  std::vector<double> gps_east_m;
  std::vector<double> gps_north_m;
  std::vector<double> gps_up_m;
  std::vector<TruthEvent> events;
};

// Fraction done (0…1); returning false cancels (SimulationCanceled).
using SimulationProgress = std::function<bool(double fraction)>;

// Throws ScenarioError (route.h) for a scenario that cannot be ridden with this vehicle.
SimulationResult simulate(const Scenario& scenario, const VehicleParameters& vehicle,
                          const SimulationProgress& progress = {});

}  // namespace ridescope::sim
