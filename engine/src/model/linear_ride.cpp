#include "ridescope/engine/model/linear_ride.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridescope::model {
namespace {

// The profile, linear between samples, held at its ends.
struct Profile {
  std::span<const double> z;
  double dx;
  // z_R(x) and its slope dz/dx.
  std::pair<double, double> at(double x) const {
    if (x <= 0.0) return {z.front(), 0.0};
    const double u = x / dx;
    const auto i = static_cast<std::size_t>(u);
    if (i + 1 >= z.size()) return {z.back(), 0.0};
    const double slope = (z[i + 1] - z[i]) / dx;
    return {z[i] + slope * (x - static_cast<double>(i) * dx), slope};
  }
};

}  // namespace

LinearRide rideLinearModel(const LinearInPlaneModel& model, std::span<const double> v_mps,
                           std::span<const double> z_m, double dx_m, const LinearRideOptions& options) {
  if (z_m.size() < 2 || !(dx_m > 0.0)) throw std::invalid_argument("rideLinearModel: the profile needs two samples");
  if (!(options.sample_rate_hz > 0.0) || options.substeps < 1) throw std::invalid_argument("rideLinearModel: bad options");
  const double dt = 1.0 / options.sample_rate_hz;
  const double h = dt / options.substeps;
  const LinearInPlaneModel::Mat8 A = model.A();
  const LinearInPlaneModel::Mat8 Phi = (A * h).exp();
  const LinearInPlaneModel::Mat84 Gamma =
      A.partialPivLu().solve((Phi - LinearInPlaneModel::Mat8::Identity()) * model.B());
  const InPlaneParameters& par = model.parameters();
  const double a = par.p - par.b;  // COG to front axle
  const Profile road{z_m, dx_m};

  LinearRide ride;
  const std::size_t n = v_mps.size();
  ride.t_s.reserve(n);
  ride.v_mps.reserve(n);
  ride.x_m.reserve(n);
  ride.s_ft_m.reserve(n);
  ride.s_rr_m.reserve(n);
  Eigen::Matrix<double, 8, 1> xi = Eigen::Matrix<double, 8, 1>::Zero();
  double x = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = v_mps[k];
    for (int j = 0; j < options.substeps; ++j) {
      const double xm = x + 0.5 * v * h;
      const auto [zf, df] = road.at(xm);
      const auto [zr, dr] = road.at(xm - par.p);
      const Eigen::Vector4d u(zf, zr, v * df, v * dr);
      xi = Phi * xi + Gamma * u;
      x += v * h;
    }
    // eq. 3.27–3.28: s = z_s + (p − b) Θ − z_ft (extension positive); sensors read β (−s).
    const double s_ft = xi(Dof::ZS) + a * xi(Dof::THETA) - xi(Dof::ZFT);
    const double s_rr = xi(Dof::ZS) - par.b * xi(Dof::THETA) - xi(Dof::ZRR);
    ride.t_s.push_back(static_cast<double>(k + 1) * dt);
    ride.v_mps.push_back(v);
    ride.x_m.push_back(x);
    ride.s_ft_m.push_back(-par.beta_ft * s_ft);
    ride.s_rr_m.push_back(-par.beta_rr * s_rr);
  }
  return ride;
}

}  // namespace ridescope::model
