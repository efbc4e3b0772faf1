#pragma once
// The validations of the road classification (thesis section 3.6) on simulated rides:
// the ISO 8608 classes of the A–H test track of Figure 3.13 ridden by the linear model of
// eq. 3.15 (Table 3.5), the fourteen curves of Table 3.4 ridden by the virtual test rider,
// and the hilliness h_p, h_n (eq. 3.8–3.10) of the mountain ride. `ridescope validate road`
// and the validation tests run the same functions.
//
// The acceptance of each table (issue: road classification):
//   * Table 3.5: at least kClassShare of the windows classified as their class, none more
//     than one class off (the thesis: 99.5 %, its four errors each one class off);
//   * Table 3.4: every curve found once and nothing else; r̄_c and γ̄ within
//     kCurveTolerance of the curve's mean radius (CurveRow::radius_mean_m) and angle;
//   * hilliness: h_p and h_n from the estimated slope within kHillinessTolerance of the
//     same sums over the true slope.

#include "ridescope/engine/loads/loads_chain.h"
#include "ridescope/engine/ride.h"
#include "ridescope/engine/road/curve_estimator.h"
#include "ridescope/engine/road/profile_generator.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/scenario.h"
#include "ridescope/engine/vehicle.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ridescope::validation {

inline constexpr double kClassShare = 0.99;
inline constexpr double kCurveTolerance = 0.25;
inline constexpr double kHillinessTolerance = 0.05;

// ---- Table 3.5 ----

// Figure 3.13: every class ridden for kTrackSecondsPerClass, accelerating from
// kTrackStartSpeed_mps to its v_max of Table 3.1, on the profiles of eq. 3.13 (seed
// 100 + class index, dx 0.02 m) linked together; the linear in-plane model of eq. 3.15 with
// the vehicle's sprung mass rides it at 100 Hz and the roughness estimator classifies its
// strut travels in 1 s windows. `actual` is the class under the window's first sample.
// The profiles carry eq. 3.12's line up to the top edge of Table 3.3's highest band
// (road::classifiedBandsOptions): the classifier reads that band, and at the track's
// 3–5 m/s it is one of the four it has.
inline constexpr double kTrackSecondsPerClass = 100.0;
inline constexpr double kTrackStartSpeed_mps = 3.0;

struct RoadTrackRun {
  std::vector<std::optional<road::RoadClass>> predicted;  // per window; empty: unknown
  std::vector<road::RoadClass> actual;
};
// `seed` replaces the 100 of the profiles' seeds (100 + class index): the same track with
// another road of the same classes.
RoadTrackRun rideLinearRoadTrack(const VehicleParameters& vehicle, std::uint64_t seed = 100);

// Actual class (rows A–H) against the predicted one (columns A–H, then unknown).
struct ClassConfusion {
  std::array<std::array<int, road::kRoadClassCount + 1>, road::kRoadClassCount> counts{};
  int windows = 0;
  int correct = 0;
  int far_off = 0;  // more than one class off, or unknown
  double share() const { return windows > 0 ? static_cast<double>(correct) / windows : 0.0; }
  bool passed() const { return share() >= kClassShare && far_off == 0; }
};
ClassConfusion confusionOf(const RoadTrackRun& run);

// ---- Table 3.4 ----

// A curvy road ridden by the simulator; the estimator sees only the onboard v and roll.
struct CurveRun {
  sim::Route route;
  road::CurveAnalysis estimated;
  std::vector<double> true_curve_id;  // per sample of the ride
};
CurveRun rideCurves(const sim::Scenario& scenario, const VehicleParameters& vehicle);

// The true curve an estimated one lies in: the id most of its samples carry (0: none).
int trueCurveOf(const road::CurveEvent& event, const std::vector<double>& true_curve_id);

struct CurveRow {
  int id = 0;                     // 1-based, in route order
  int found = 0;                  // estimated curves lying in it
  double radius_m = 0.0;          // the arc's radius (the scenario's radius_m)
  // The truth of the mean radius: the radius of the circle with the curve's mean curvature,
  // whole length (clothoids included) / angle. r̄_c (eq. 3.3) is made of running means over
  // the whole curve, so it estimates this, not the arc's radius (Figure 3.10).
  double radius_mean_m = 0.0;
  double radius_estimated_m = 0.0;
  double angle_deg = 0.0;         // the curve's angle (heading change)
  double angle_estimated_deg = 0.0;
  double curviness_estimated_rad = 0.0;
  double radius_error_pct = 0.0;  // against radius_mean_m
  double angle_error_pct = 0.0;
  bool pass = false;
};

struct CurveValidation {
  std::string ride;
  std::vector<CurveRow> rows;  // one per true curve; the estimate is the first found in it
  int spurious = 0;            // estimated curves on a straight
  bool passed() const;
};
CurveValidation validateCurves(const std::string& name, const CurveRun& run);

// ---- hilliness ----

struct HillinessRow {
  std::string ride;
  double distance_km = 0.0;
  double hp_true_m = 0.0, hp_estimated_m = 0.0, hp_error_pct = 0.0;
  double hn_true_m = 0.0, hn_estimated_m = 0.0, hn_error_pct = 0.0;
  bool pass = false;
};

// Analyses `ride` (with its truth channel true_slope) as `ridescope analyze` does and sets
// the analysis' own h_p, h_n against eq. 3.9 summed over true_slope on the analysis'
// distance.
HillinessRow validateHilliness(const std::string& name, const Ride& ride, const VehicleParameters& vehicle,
                               const loads::LoadsConfig& tuning);

}  // namespace ridescope::validation
