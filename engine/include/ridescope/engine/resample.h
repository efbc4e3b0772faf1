#pragma once
// The common analysis time base: the thesis' 100 Hz CAN bus (section 2.2), onto which every
// channel of a ride is carried without inventing data. A channel is interpolated only
// between two neighbouring samples of its own that are both valid and no further apart
// than `max_gap_factor` times its typical sample interval; everywhere else the analysis
// sample is NaN, so a gap stays a gap.

#include "ridescope/engine/ride.h"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

struct ResampleOptions {
  double rate_hz = 100.0;
  // Two samples further apart than this many typical (median) intervals of their channel
  // are a gap. 1.5 lets a 100 Hz channel with jitter through and catches a lost frame.
  double max_gap_factor = 1.5;
};

// Sample times of the analysis base: t_k = t0 + k / rate over [t0, t_end].
std::vector<double> analysisTimes(double t0_s, double t_end_s, double rate_hz);

// The median interval between consecutive samples (0 for fewer than two).
double typicalInterval_s(std::span<const double> time_s);

// Values of one channel at the times `at_s` (increasing), by the rule above.
std::vector<double> resampleChannel(const Channel& channel, std::span<const double> at_s,
                                    double max_gap_factor = ResampleOptions{}.max_gap_factor);

// A ride on the analysis time base: one column a channel, every column as long as t_s.
struct SampledRide {
  double rate_hz = 100.0;
  std::vector<double> t_s;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;

  const std::vector<double>* column(std::string_view name) const;
  std::size_t size() const { return t_s.size(); }
};

// Every channel of `ride` on the analysis base spanning the ride from its `v` channel's first
// to its last sample (all channels when there is no `v`).
SampledRide resampleRide(const Ride& ride, const ResampleOptions& options = {});

// Distance travelled at each sample: the trapezoidal integral of `v_mps` over `t_s`; a NaN
// speed adds nothing (a gap is not driven through in the record).
std::vector<double> distanceTravelled_m(std::span<const double> t_s, std::span<const double> v_mps);

}  // namespace ridescope
