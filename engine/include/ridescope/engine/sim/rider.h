#pragma once
// The virtual rider: a speed plan over the route and an online rider that tracks it and
// leans into the curves.
//
// Speed plan (SpeedPlan::build), on a grid of 0.5 m with v^2 linear between nodes (a
// constant acceleration inside each cell):
//  1. the segments' target speeds (a pair: constant acceleration, v^2 linear in s);
//  2. obstacles with a speed_mps are crossed at that speed from obstacle_lead_m before
//     their start to obstacle_trail_m after their end (so the rear wheel crosses too);
//  3. in curves the speed is lowered to the steady-cornering limit of eq. 3.3 with the
//     roll angle phi_lim = max_roll_deg - roll_margin_deg:
//       v_lim(s) = sqrt(g tan(phi_lim) / |kappa|),
//     with |kappa| the largest curvature of the node's two adjacent cells, so v^2 kappa
//     stays below g tan(phi_lim) everywhere between the nodes as well;
//  4. stops: v = 0 at both nodes around each stop's s, and at the route's start and end;
//  5. a forward pass v_k^2 <= v_{k-1}^2 + 2 accel ds and a backward pass
//     v_k^2 <= v_{k+1}^2 + 2 brake ds, so the rider brakes before curves and stops.
// Validation (ScenarioError with the key at fault):
//  - rider.accel_mps2, rider.brake_mps2 > 0; rider.max_roll_deg in (margin + 1, 80) deg;
//  - segments[i].speed_kmh > 0; a pair must not demand more than accel_mps2 (speeding
//    up) or brake_mps2 (slowing down): |v1^2 - v0^2| / (2 L) <= limit;
//  - segments[i].slope_pct: |grade| <= 40 % (a rider's limit; the thesis' proving ground
//    of Figure 2.9 has 32 %; traction is checked by the simulator on top);
//  - segments[i].curves[j].radius_m: the arc's limit sqrt(g R tan(phi_lim)) >= 10 km/h;
//  - stops[k].at_m on the route, stops[k].duration_s >= 0;
//    obstacles[k].speed_kmh > 0 where given.
//
// Rider (one step() per simulation step):
//  - longitudinal: a_dem = a_plan(s_p) + (v_plan(s_p) - v) / tau, bounded by
//    [-brake_mps2, accel_mps2], with the preview point s_p = s + v t_preview + d_min and
//    a_plan = d(v_plan^2 / 2) / ds the plan's own acceleration. Once s_p enters the plan's
//    braking ramp to the next stop (or to the route's end) at distance d,
//    a_dem = -v^2 / (2 d): the constant deceleration that ends there, not before it. Within stop_capture_m of the stop and below
//    stop_capture_speed_mps the rider brakes to standstill and holds for the stop's
//    duration_s, then rides on; at the route's end it stops and holds for good.
//  - roll: phi follows phi_target = atan(v^2 kappa(s + 2 T v) / g) (eq. 3.3; the
//    curvature previewed by the lag's delay 2 T, as a rider leans in before the curve)
//    plus the rider-induced motion, through the critically damped lag
//      phi'' = (phi_target - phi) / T^2 - 2 phi' / T,  T = lean_time_constant_s = 0.3 s,
//    integrated semi-implicitly in sub-steps of at most 1 ms. The rider-induced motion is
//    an Ornstein-Uhlenbeck process (std roll_noise_deg, correlation time roll_noise_tau_s)
//    from a std::mt19937_64 seeded with splitmix64(seed ^ 0x52494445), Box-Muller on the
//    top 53 bits of each draw, scaled by min(1, v / 5 m/s) so it fades at standstill.
//    Sign: roll_rad has the sign of the curvature, positive leaning into a left curve.

#include "ridescope/engine/sim/route.h"
#include "ridescope/engine/sim/scenario.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <vector>

namespace ridescope::sim {

inline constexpr double kGravity_mps2 = 9.81;

struct SpeedPlanOptions {
  double grid_m = 0.5;
  double roll_margin_deg = 5.0;
  double min_curve_speed_mps = 10.0 / 3.6;
  double max_grade = 0.40;
  double obstacle_lead_m = 2.0;
  double obstacle_trail_m = 3.0;
};

class SpeedPlan {
 public:
  static SpeedPlan build(const Scenario& scenario, const Route& route,
                         const SpeedPlanOptions& options = {});

  double speed_mps(double s_m) const;
  // d(v^2 / 2) / ds of the plan at s: the acceleration the plan asks for, m/s^2.
  double accel_mps2(double s_m) const;
  // The steady-cornering limit of eq. 3.3 at the curvature under s (infinite on straights).
  double curveLimit_mps(double s_m) const;
  double rollLimit_rad() const { return roll_limit_rad_; }

  double length_m() const { return length_m_; }
  double grid_m() const { return grid_m_; }
  // The plan at its nodes s_k = min(k grid_m, length).
  std::span<const double> speeds_mps() const { return v_; }
  double nodeS_m(std::size_t k) const;
  // Stops in route order: (s, duration).
  struct Stop {
    std::size_t index;  // into Scenario::stops
    double s_m;
    double duration_s;
    double brake_from_s_m;  // where the plan's braking ramp to this stop begins
  };
  const std::vector<Stop>& stops() const { return stops_; }
  double endBrakeFrom_m() const { return end_brake_from_m_; }

 private:
  std::size_t cell(double s_m) const;
  double length_m_ = 0.0;
  double grid_m_ = 0.5;
  double roll_limit_rad_ = 0.0;
  double end_brake_from_m_ = 0.0;
  const Route* route_ = nullptr;
  std::vector<double> v_;
  std::vector<Stop> stops_;
};

struct RiderOptions {
  double preview_s = 0.5;         // t_preview of the speed tracking
  double preview_min_m = 1.0;     // d_min, also lets the rider start from standstill
  double tracking_tau_s = 1.0;    // tau of the speed tracking
  double lean_time_constant_s = 0.3;
  double roll_noise_deg = 0.3;    // std of the rider-induced roll motion
  double roll_noise_tau_s = 0.5;
  double stop_capture_m = 2.0;
  double stop_capture_speed_mps = 0.3;
};

struct RiderCommand {
  double accel_mps2 = 0.0;       // demanded longitudinal acceleration
  double roll_rad = 0.0;         // phi, sign of the curvature
  double roll_rate_radps = 0.0;  // dphi/dt
  bool holding = false;          // standing at a stop (or at the end)
  std::optional<std::size_t> stop;  // index into Scenario::stops while holding there
  bool finished = false;         // stopped at the route's end
};

class Rider {
 public:
  // Keeps references to the route and the plan: they must outlive the rider.
  Rider(const Scenario& scenario, const Route& route, const SpeedPlan& plan,
        const RiderOptions& options = {});

  RiderCommand step(double dt_s, double s_m, double v_mps);

  double roll_rad() const { return phi_; }
  double rollRate_radps() const { return phi_rate_; }

 private:
  double gaussian();
  double accelDemand(double s_m, double v_mps) const;

  const Route* route_;
  const SpeedPlan* plan_;
  RiderOptions opt_;
  double accel_max_, brake_max_;
  std::mt19937_64 rng_;
  double noise_rad_ = 0.0;
  double phi_ = 0.0, phi_rate_ = 0.0;
  std::size_t next_stop_ = 0;
  bool holding_ = false;
  bool finished_ = false;
  double hold_left_s_ = 0.0;
};

}  // namespace ridescope::sim
