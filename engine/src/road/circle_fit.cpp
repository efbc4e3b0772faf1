#include "ridescope/engine/road/circle_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace ridescope::road {
namespace {

double rmsOf(std::span<const double> x, std::span<const double> y, const Circle& c) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = std::hypot(x[i] - c.east_m, y[i] - c.north_m) - c.radius_m;
    sum += d * d;
  }
  return x.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(x.size()));
}

// The Gauss–Newton step of the normal equations jtj s = jtr; nullopt when singular.
template <int N>
std::optional<Eigen::Matrix<double, N, 1>> step(const Eigen::Matrix<double, N, N>& jtj,
                                                const Eigen::Matrix<double, N, 1>& jtr) {
  const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(jtj);
  if (!lu.isInvertible()) return std::nullopt;
  return lu.solve(jtr);
}

}  // namespace

std::optional<Circle> fitCircle(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return std::nullopt;
  // Centred coordinates keep the normal equations well conditioned far from the origin.
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  // Kåsa: x² + y² + D x + E y + F = 0 in the least-squares sense (linear in D, E, F).
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double u = x[i] - mx, v = y[i] - my;
    const Eigen::Vector3d row(u, v, 1.0);
    a += row * row.transpose();
    b -= row * (u * u + v * v);
  }
  const auto def = step<3>(a, b);
  if (!def) return std::nullopt;
  double ca = -(*def)(0) / 2.0, cb = -(*def)(1) / 2.0;
  const double r2 = ca * ca + cb * cb - (*def)(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return std::nullopt;
  double r = std::sqrt(r2);
  // Gauss–Newton on the geometric distances ρ_i − r.
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = x[i] - mx - ca, v = y[i] - my - cb, rho = std::hypot(u, v);
      if (!(rho > 0.0)) continue;
      const Eigen::Vector3d j(-u / rho, -v / rho, -1.0);
      jtj += j * j.transpose();
      jtr -= j * (rho - r);
    }
    const auto s = step<3>(jtj, jtr);
    if (!s) break;
    ca += (*s)(0);
    cb += (*s)(1);
    r += (*s)(2);
    if (s->cwiseAbs().sum() < 1e-9 * (1.0 + r)) break;
  }
  if (!(r > 0.0) || !std::isfinite(r)) return std::nullopt;
  Circle c{ca + mx, cb + my, r, 0.0};
  c.rms_m = rmsOf(x.first(n), y.first(n), c);
  return c;
}

std::optional<Circle> fitCircleOfRadius(std::span<const double> x, std::span<const double> y, double radius_m,
                                        const Circle& start) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2 || !(radius_m > 0.0)) return std::nullopt;
  double ca = start.east_m, cb = start.north_m;
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = x[i] - ca, v = y[i] - cb, rho = std::hypot(u, v);
      if (!(rho > 0.0)) continue;
      const Eigen::Vector2d j(-u / rho, -v / rho);
      jtj += j * j.transpose();
      jtr -= j * (rho - radius_m);
    }
    const auto s = step<2>(jtj, jtr);
    if (!s) return std::nullopt;
    ca += (*s)(0);
    cb += (*s)(1);
    if (s->cwiseAbs().sum() < 1e-9 * (1.0 + radius_m)) break;
  }
  if (!std::isfinite(ca) || !std::isfinite(cb)) return std::nullopt;
  Circle c{ca, cb, radius_m, 0.0};
  c.rms_m = rmsOf(x.first(n), y.first(n), c);
  return c;
}

}  // namespace ridescope::road
