#pragma once
// ISO 8608 road roughness classes A-H (thesis section 3.5.1, Table 3.1).
//
// The displacement PSD of a road class is the straight line of eq. 3.12,
//   G_d(n) = G_d(n0) (n / n0)^-w,  n0 = 0.1 cycles/m, w = 2,
// with G_d(n0) the class's geometric mean. Neighbouring classes are a factor 4 apart and a
// class spans its mean /2 .. x2. Class E is 4096e-6 m^3 (Table 3.1 misprints 4094).

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace ridescope::road {

enum class RoadClass { A, B, C, D, E, F, G, H };

inline constexpr std::size_t kRoadClassCount = 8;
inline constexpr std::array<RoadClass, kRoadClassCount> kAllRoadClasses = {
    RoadClass::A, RoadClass::B, RoadClass::C, RoadClass::D,
    RoadClass::E, RoadClass::F, RoadClass::G, RoadClass::H};

// Reference spatial frequency and waviness of eq. 3.12.
inline constexpr double kN0_cpm = 0.1;
inline constexpr double kWaviness = 2.0;

// ISO 8608 evaluation range of eq. 3.12: 0.011 < n < 2.83 cycles/m.
inline constexpr double kIsoBandMin_cpm = 0.011;
inline constexpr double kIsoBandMax_cpm = 2.83;

constexpr std::size_t index(RoadClass c) { return static_cast<std::size_t>(c); }
char letter(RoadClass c);
std::optional<RoadClass> parseRoadClass(std::string_view text);  // "C" or "c"

// Geometric mean G_d(n0) of the class in m^3 (Table 3.1): 16e-6 * 4^index.
double gdN0Mean_m3(RoadClass c);
// Class limits of G_d(n0) in m^3: mean / 2 and mean * 2. Class A has no lower and class H
// no upper limit in classify(); these are the nominal bounds.
double gdN0Lower_m3(RoadClass c);
double gdN0Upper_m3(RoadClass c);

// The class of a roughness coefficient G_d(n0) by the class limits; values below A's
// upper limit are A, above G's upper limit H (non-positive or NaN input: A).
RoadClass classify(double gd_n0_m3);

// eq. 3.12 with w = 2: G_d(n) = G_d(n0) (n / n0)^-w, in m^3, n in cycles/m.
double isoPsd_m3(double gd_n0_m3, double n_cpm);
// The ideal class PSD of eq. 3.12 at spatial frequency n (cycles/m), in m^3.
double classPsd_m3(RoadClass c, double n_cpm);

// Properties printed in Table 3.1 of the thesis (after Sayers and Karamihas).
struct RoadClassInfo {
  RoadClass road_class;
  double gd_n0_m3;  // geometric mean of G_d(n0)
  // IRI of Table 3.1. The thesis generated its tracks with A_i = sqrt(G_d dn) (eq. 3.14
  // without the factor 2), i.e. at half the class PSD: these values belong to the lower
  // class boundary. IRI scales with sqrt(G_d), so at the class mean it is sqrt(2) larger,
  // see iriAtClassMean_m_per_km().
  double iri_lower_bound_m_per_km;
  double v_max_m_per_s;  // maximum possible velocity, Table 3.1
  std::string_view description;
};
const RoadClassInfo& info(RoadClass c);
double iriAtClassMean_m_per_km(RoadClass c);

}  // namespace ridescope::road
