#include "ridescope/engine/loads/damage.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ridescope::loads {

double pseudoDamage(std::span<const Cycle> cycles, double beta) {
  double d = 0.0;
  for (const Cycle& c : cycles) d += c.count * std::pow(c.amplitude(), beta);  // eq. 2.56
  return d;
}

double pseudoDamage(const FromToMatrix& matrix, double beta) {
  const std::size_t n = matrix.bins();
  // S^β of each range class once: the amplitude depends on |i − j| only.
  std::vector<double> by_range(n, 0.0);
  for (std::size_t r = 1; r < n; ++r) by_range[r] = std::pow(0.5 * static_cast<double>(r) * matrix.grid().width(), beta);
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double c = matrix(i, j);
      if (c != 0.0) d += c * by_range[i > j ? i - j : j - i];  // eq. 2.56
    }
  }
  return d;
}

double minerDamage(const FromToMatrix& matrix, const WoehlerCurve& curve) {
  if (!(curve.amplitude_ref > 0.0) || !(curve.cycles_ref > 0.0)) {
    throw std::invalid_argument("damage: the S-N curve needs S_ref > 0 and N_ref > 0");
  }
  // Σ h_i (S_i/S_ref)^k / N_ref
  const double k = curve.slope;
  const double scaled = pseudoDamage(matrix, k);
  return scaled / std::pow(curve.amplitude_ref, k) / curve.cycles_ref;
}

double damageRatio(double d_a, double d_b) {
  return d_b == 0.0 ? std::numeric_limits<double>::quiet_NaN() : d_a / d_b;
}

double damageRatio(const FromToMatrix& a, const FromToMatrix& b, double beta) {
  if (!(a.grid() == b.grid())) throw std::invalid_argument("damage: compare matrices of the same bins");
  return damageRatio(pseudoDamage(a, beta), pseudoDamage(b, beta));
}

}  // namespace ridescope::loads
