#pragma once
// Pseudo-damage (thesis section 2.4.3, eq. 2.56): d = Σ_i S_i^β, the Palmgren–Miner sum with
// the S-N curve reduced to its slope. "The counted amplitudes S are exponentiated by β,
// which is the damage exponent": S is the amplitude, half the range of a loop, and a cycle
// counted as a half adds half its S^β. Only ratios of such numbers mean something (Table
// 2.2: d_mes/d_sim per wheel-force component), and they need the same β and the same bins.
//
// The thesis gives no value for β. The default, 5, is the slope of the S-N curve of
// unwelded (notched) steel components used in vehicle durability, and the default of the
// reference counter a-ma72/rainflow; welded joints are usually assessed with 3 (IIW,
// Eurocode 3). Say which β a number was made with (profile.md: loads.damage_exponent).

#include "ridescope/engine/loads/rainflow.h"

#include <span>

namespace ridescope::loads {

inline constexpr double kDefaultDamageExponent = 5.0;

// From the counted loops themselves: S = |to − from| / 2 of the raw turning points.
double pseudoDamage(std::span<const Cycle> cycles, double beta = kDefaultDamageExponent);

// From a from-to matrix: S of cell (i, j) = |i − j|·w/2, the amplitude between the bins'
// midpoints (what a matrix keeps; the diagonal adds nothing).
double pseudoDamage(const FromToMatrix& matrix, double beta = kDefaultDamageExponent);

// An S-N (Wöhler) curve of one slope without endurance limit ("elementary Miner"): a cycle of
// amplitude S_a lasts N = N_ref·(S_a/S_ref)^−k cycles.
struct WoehlerCurve {
  double amplitude_ref = 1000.0;  // S_ref
  double cycles_ref = 1e7;        // N_ref at S_ref
  double slope = 5.0;             // k
};

// Miner's sum D = Σ h_i / N_i = pseudoDamage(matrix, k) / (N_ref·S_ref^k).
double minerDamage(const FromToMatrix& matrix, const WoehlerCurve& curve);

// d_a / d_b, the entries of Table 2.2 (d_mes/d_sim); NaN when d_b is zero.
double damageRatio(double d_a, double d_b);
double damageRatio(const FromToMatrix& a, const FromToMatrix& b, double beta = kDefaultDamageExponent);

}  // namespace ridescope::loads
