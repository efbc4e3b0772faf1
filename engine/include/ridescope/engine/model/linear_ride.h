#pragma once
// The linear full-vehicle model of eq. 3.15–3.20 ridden over a road profile in the time
// domain: the thesis' own protocol for validating the road profile estimator (section 3.6.3,
// Figure 3.13, Table 3.5), where the model the transfer functions come from is the truth.
//
// The state ξ = (x, ẋ) of LinearInPlaneModel advances with the exact zero-order-hold
// discretisation of ξ̇ = A ξ + B u over `substeps` steps h per output sample,
//   ξ ← Φ ξ + Γ u,   Φ = e^(A h),   Γ = A⁻¹ (Φ − I) B,
// u = (z_R(x), z_R(x − p), v z_R'(x), v z_R'(x − p)) taken at the middle of each step (the
// rear wheel meets the front wheel's road p later, eq. 3.20). The profile is linear between
// its samples; before x = 0 it is z_R(0). Positions are deviations from the static
// equilibrium, so gravity does not appear. Outputs are the strut sensors' travel β (−s) of
// eq. 3.27–3.28 and 4.2, compression positive, as the `s_ft`, `s_rr` channels.

#include "ridescope/engine/model/linear_inplane.h"

#include <span>
#include <vector>

namespace ridescope::model {

struct LinearRideOptions {
  double sample_rate_hz = 100.0;
  int substeps = 20;
};

struct LinearRide {
  std::vector<double> t_s, v_mps, x_m;
  std::vector<double> s_ft_m, s_rr_m;  // strut travel, compression positive
};

// v_mps: the speed at each output sample (constant over its interval); z_m: the road
// elevation at x = k dx_m.
LinearRide rideLinearModel(const LinearInPlaneModel& model, std::span<const double> v_mps,
                           std::span<const double> z_m, double dx_m, const LinearRideOptions& options = {});

}  // namespace ridescope::model
