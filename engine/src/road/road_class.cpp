#include "ridescope/engine/road/road_class.h"

#include <cmath>

namespace ridescope::road {

namespace {

// Table 3.1 of the thesis (class E with 4096, see the header).
constexpr std::array<RoadClassInfo, kRoadClassCount> kTable31 = {{
    {RoadClass::A, 16e-6, 1.6, 60.0, "Airport runways and superhighways"},
    {RoadClass::B, 64e-6, 3.1, 50.0, "Normal pavements"},
    {RoadClass::C, 256e-6, 6.3, 30.0, "Unpaved roads and damaged pavements"},
    {RoadClass::D, 1024e-6, 12.5, 20.0, "Rough unpaved roads"},
    {RoadClass::E, 4096e-6, 25.1, 10.0, "Enduro tracks"},
    {RoadClass::F, 16384e-6, 49.7, 5.0, "Off-road tracks"},
    {RoadClass::G, 65536e-6, 99.1, 5.0, "Rough off-road tracks"},
    {RoadClass::H, 262144e-6, 198.5, 5.0, "Simulation purpose only"},
}};

}  // namespace

char letter(RoadClass c) { return static_cast<char>('A' + static_cast<int>(index(c))); }

std::optional<RoadClass> parseRoadClass(std::string_view text) {
  if (text.size() != 1) return std::nullopt;
  char ch = text.front();
  if (ch >= 'a' && ch <= 'h') ch = static_cast<char>(ch - 'a' + 'A');
  if (ch < 'A' || ch > 'H') return std::nullopt;
  return static_cast<RoadClass>(ch - 'A');
}

double gdN0Mean_m3(RoadClass c) { return kTable31[index(c)].gd_n0_m3; }
double gdN0Lower_m3(RoadClass c) { return gdN0Mean_m3(c) / 2.0; }
double gdN0Upper_m3(RoadClass c) { return gdN0Mean_m3(c) * 2.0; }

RoadClass classify(double gd_n0_m3) {
  if (!(gd_n0_m3 > 0.0)) return RoadClass::A;  // also NaN
  for (RoadClass c : kAllRoadClasses) {
    if (c == RoadClass::H || gd_n0_m3 < gdN0Upper_m3(c)) return c;
  }
  return RoadClass::H;
}

double isoPsd_m3(double gd_n0_m3, double n_cpm) {
  const double r = n_cpm / kN0_cpm;
  return gd_n0_m3 / (r * r);  // w = 2
}

double classPsd_m3(RoadClass c, double n_cpm) { return isoPsd_m3(gdN0Mean_m3(c), n_cpm); }

const RoadClassInfo& info(RoadClass c) { return kTable31[index(c)]; }

double iriAtClassMean_m_per_km(RoadClass c) {
  return info(c).iri_lower_bound_m_per_km * std::sqrt(2.0);
}

}  // namespace ridescope::road
