#include "ridescope/engine/road/iri.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace ridescope::road {

Eigen::Matrix4d goldenCarA(const GoldenCar& car) {
  Eigen::Matrix4d a;
  a << 0.0, 1.0, 0.0, 0.0,                                                     //
      -car.k2, -car.c, car.k2, car.c,                                          //
      0.0, 0.0, 0.0, 1.0,                                                      //
      car.k2 / car.mu, car.c / car.mu, -(car.k1 + car.k2) / car.mu, -car.c / car.mu;
  return a;
}

Eigen::Vector4d goldenCarB(const GoldenCar& car) {
  return Eigen::Vector4d(0.0, 0.0, 0.0, car.k1 / car.mu);
}

IriMatrices iriMatrices(double dx_m, const GoldenCar& car) {
  if (!(dx_m > 0.0)) throw std::invalid_argument("iriMatrices: dx must be > 0");
  const double dt = dx_m / car.speed_m_per_s;
  const Eigen::Matrix4d a = goldenCarA(car);
  IriMatrices m;
  m.S = (a * dt).exp();
  m.p = a.partialPivLu().solve((m.S - Eigen::Matrix4d::Identity()) * goldenCarB(car));
  return m;
}

std::size_t movingAverageSamples(double dx_m, const IriOptions& options) {
  if (!(options.moving_average_m > 0.0)) return 1;
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(options.moving_average_m / dx_m)));
}

double iri_m_per_km(std::span<const double> z_m, double dx_m, const IriOptions& options) {
  if (!(dx_m > 0.0)) throw std::invalid_argument("iri: dx must be > 0");
  const std::size_t k = movingAverageSamples(dx_m, options);
  if (z_m.size() < k + 1) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t steps = z_m.size() - k;
  const double base = static_cast<double>(k) * dx_m;
  const IriMatrices m = iriMatrices(dx_m, options.car);

  // Initial state: the car at rest relative to a ramp of the first 11 m's slope.
  const std::size_t i11 = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(options.init_length_m / dx_m)), 1, z_m.size() - 1);
  const double s0 =
      (z_m[i11] - z_m[0]) / (static_cast<double>(i11) * dx_m);
  Eigen::Vector4d state(s0, 0.0, s0, 0.0);

  double sum = 0.0;
  for (std::size_t i = 0; i < steps; ++i) {
    const double slope = (z_m[i + k] - z_m[i]) / base;  // slope of the moving average
    state = m.S * state + m.p * slope;
    sum += std::abs(state[0] - state[2]);
  }
  return 1000.0 * sum / static_cast<double>(steps);  // eq. 3.11, m/km
}

}  // namespace ridescope::road
