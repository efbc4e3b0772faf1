#pragma once
// The road surface of a virtual test ride: the elevation z_R(s) relative to the slope line
// of the Route (true_zr), the ISO 8608 class under the wheel (true_road_class) and the
// obstacles of Table 4.2 of the thesis as road geometry.
//
// Profile. Each segment gets its own pseudo-random profile of its class (section 3.5.2,
// eq. 3.13 via road::ProfileGenerator), seeded with splitmix64(seed + (i + 1) * golden) for
// segment i, or its measured profile (SegmentSpec::road_profile): resampled linearly,
// repeated to the segment's length, with the straight line through its end points removed
// so the repetition joins without a step (a measured road's own slope belongs to the slope
// line, not to z_R). Profiles are precomputed on a grid of dx = 0.05 m (well below the
// shortest ISO wavelength of 1 / 2.83 cycles/m = 0.35 m) and interpolated linearly.
//
// Transitions. Section 3.5.2 links the classes "multiplied by a window function to ensure
// a smooth transition": at each segment boundary the two profiles are crossfaded over
// W = min(4 m, a quarter of the shorter segment), centred on the boundary, with the
// power-complementary window z = cos(pi u / 2) z_a + sin(pi u / 2) z_b, u in [0, 1],
// which keeps the variance of two independent profiles constant through the transition.
//
// Obstacles (Table 4.2, Figure 4.5) are evaluated exactly, not on the grid, so a 7 cm rail
// keeps its shape. ObstacleSpec::at_m is where the obstacle begins (the first point where
// it differs from the road). Shapes, piecewise linear in s:
//  - pothole: depth height_m over length_m (30 cm and 1 m, 5 cm deep in the thesis), edges
//    sloped over e = min(5 cm, length_m / 4) at both ends;
//  - kerb: a step up of height_m (14 cm in the thesis) over a 1.5 cm ramp; with length_m > 0
//    the road comes down again after length_m (a ramp of 1.5 cm), with length_m = 0 the
//    raised level persists to the end of the route;
//  - speed table: a ramp up to height_m (20 cm in the thesis) of 1:5 (5 height_m long), a
//    plateau of length_m, and the same ramp down;
//  - rail crossing: two rail heads 7 cm wide standing height_m above the road (may be 0),
//    1.435 m apart between their inner faces, each with a flangeway gap 6.5 cm wide and
//    4 cm deep on its inner side, 2 mm walls; 1.575 m long in all (length_m is not used).

#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/scenario.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace ridescope::sim {

struct RoadSurfaceOptions {
  double dx_m = 0.05;                // grid of the precomputed profile
  double crossfade_m = 4.0;          // maximum class transition length
  // N = 2000 sinusoids over the ISO band by default; a scenario's road_max_cpm moves the
  // band's upper end (road::optionsUpTo).
  road::GeneratorOptions generator;
};

// The classes mixed at s: z_R = cos(pi w / 2) z_from + sin(pi w / 2) z_to. Outside a
// transition from == to and weight_to == 0.
struct ClassBlend {
  road::RoadClass from = road::RoadClass::A;
  road::RoadClass to = road::RoadClass::A;
  double weight_to = 0.0;
};

struct ObstacleTruth {
  std::size_t index = 0;  // into Scenario::obstacles
  ObstacleType type = ObstacleType::Pothole;
  double start_s_m = 0.0;
  double end_s_m = 0.0;          // where its shape ends (a persistent kerb: the ramp's end)
  double height_m = 0.0;         // the extreme of its shape: depth as a negative number
  double offset_after_m = 0.0;   // level it leaves behind (a persistent kerb's height)
};

class RoadSurface {
 public:
  // Throws ScenarioError for an obstacle off the route, overlapping the previous one or
  // with a non-physical size, and for a measured profile that cannot be used.
  static RoadSurface build(const Scenario& scenario, const Route& route,
                           const RoadSurfaceOptions& options = {});

  // z_R(s): the profile plus the obstacles, m.
  double elevation_m(double s_m) const { return profile_m(s_m) + obstacle_m(s_m); }
  // The class or measured profile alone (linear on the grid).
  double profile_m(double s_m) const;
  // The obstacles alone.
  double obstacle_m(double s_m) const;

  // The class under s: the segment's class, during a transition the one with the larger
  // window weight. A measured segment reports its SegmentSpec::road_class.
  road::RoadClass roadClass(double s_m) const;
  ClassBlend classBlend(double s_m) const;

  // The obstacle whose shape contains s, if any (for labelling events).
  std::optional<ObstacleTruth> obstacleAt(double s_m) const;
  const std::vector<ObstacleTruth>& obstacles() const { return obstacles_; }

  double length_m() const { return length_m_; }
  double dx_m() const { return dx_m_; }
  // The precomputed profile at s = k dx.
  std::span<const double> grid() const { return z_; }

 private:
  struct Shape {
    std::vector<double> u_m, z_m;  // breakpoints from the obstacle's start
  };
  struct SegmentInfo {
    double start_m, end_m;
    double w_in_m, w_out_m;  // crossfade lengths at the start and at the end
    road::RoadClass road_class;
  };

  double length_m_ = 0.0;
  double dx_m_ = 0.05;
  std::vector<double> z_;
  std::vector<SegmentInfo> segments_;
  std::vector<double> segment_start_m_;
  std::vector<ObstacleTruth> obstacles_;  // sorted by start
  std::vector<Shape> shapes_;
  std::vector<double> offset_before_m_;   // sum of the persistent offsets before obstacle k
};

// splitmix64 (Steele, Lea, Flood 2014): the seed of segment i's profile and of the rider.
std::uint64_t splitmix64(std::uint64_t x);

}  // namespace ridescope::sim
