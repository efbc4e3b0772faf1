#pragma once
// International Roughness Index (thesis eq. 3.11, ASTM E1926): the accumulated relative
// motion of the Golden Car quarter car at v = 80 km/h over the profile length,
//   IRI = 1000 / (v L) * integral_0^L |dy/dt| dx,  y = z_s - z_u,
// in m/km for a profile in m.
//
// Golden Car per unit sprung mass: k1 = 653 (tyre), k2 = 63.3 (suspension), c = 6,
// mu = 0.15 (unsprung / sprung mass), all in 1/s^2, 1/s or 1. State x = [z_s, z_s', z_u,
// z_u'] (time derivatives), x' = A x + b z_r with
//   A = [[0, 1, 0, 0], [-k2, -c, k2, c], [0, 0, 0, 1], [k2/mu, c/mu, -(k1+k2)/mu, -c/mu]],
//   b = [0, 0, 0, k1/mu].
//
// Method (Sayers' recursion as in ASTM E1926): the profile is smoothed by a 250 mm moving
// average (k = max(1, round(0.25 / dx)) samples), whose slope between neighbouring points
// is (z[i+k] - z[i]) / (k dx). The quarter car is driven by that slope, constant over each
// step dx (the profile is linear between samples), so the states are the x-derivatives of
// the time-domain states and the step is exact:
//   Z[i+1] = S Z[i] + p slope[i],  S = expm(A dt),  p = A^-1 (S - I) b,  dt = dx / v,
// with Z initialised to [s0, 0, s0, 0], s0 the profile's slope over its first 11 m.
// IRI = 1000 * mean_i |Z1[i] - Z3[i]| over the steps.

#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace ridescope::road {

struct GoldenCar {
  double k1 = 653.0;   // tyre stiffness / sprung mass, 1/s^2
  double k2 = 63.3;    // suspension stiffness / sprung mass, 1/s^2
  double c = 6.0;      // damping / sprung mass, 1/s
  double mu = 0.15;    // unsprung / sprung mass
  double speed_m_per_s = 80.0 / 3.6;
};

struct IriOptions {
  GoldenCar car;
  double moving_average_m = 0.25;  // tyre enveloping; 0 = no smoothing
  double init_length_m = 11.0;     // initial slope taken over this length
};

struct IriMatrices {
  Eigen::Matrix4d S;
  Eigen::Vector4d p;
};

Eigen::Matrix4d goldenCarA(const GoldenCar& car = {});
Eigen::Vector4d goldenCarB(const GoldenCar& car = {});

// S = expm(A dt) (Eigen's scaling-and-squaring Pade), p = A^-1 (S - I) b, dt = dx / v.
IriMatrices iriMatrices(double dx_m, const GoldenCar& car = {});

// Samples the moving average spans for a sample interval dx.
std::size_t movingAverageSamples(double dx_m, const IriOptions& options = {});

// IRI of a profile sampled every dx (m), in m/km; NaN for fewer than k + 1 samples.
double iri_m_per_km(std::span<const double> z_m, double dx_m, const IriOptions& options = {});

}  // namespace ridescope::road
