#include "ridescope/engine/channel_catalog.h"

#include <algorithm>
#include <array>

namespace ridescope {
namespace {

using enum ChannelGroup;
using enum Interpolation;

constexpr std::array kChannels{
    CanonicalChannel{"t", "s", Onboard, Linear, false, "logger clock"},
    CanonicalChannel{"v", "m/s", Onboard, Linear, false, "vehicle velocity (ABS)"},
    CanonicalChannel{"omega_ft", "rad/s", Onboard, Linear, false, "front wheel angular velocity"},
    CanonicalChannel{"omega_rr", "rad/s", Onboard, Linear, false, "rear wheel angular velocity"},
    CanonicalChannel{"ax", "m/s²", Onboard, Linear, false, "longitudinal acceleration (IMU, COG)"},
    CanonicalChannel{"ay", "m/s²", Onboard, Linear, false, "lateral acceleration (IMU, COG)"},
    CanonicalChannel{"az", "m/s²", Onboard, Linear, false, "vertical acceleration (IMU, COG)"},
    CanonicalChannel{"roll_rate", "rad/s", Onboard, Linear, false, "roll rate (IMU)"},
    CanonicalChannel{"pitch_rate", "rad/s", Onboard, Linear, false, "pitch rate (IMU)"},
    CanonicalChannel{"yaw_rate", "rad/s", Onboard, Linear, false, "yaw rate (IMU)"},
    CanonicalChannel{"roll", "rad", Onboard, Linear, false, "banking angle (engine ECU)"},
    CanonicalChannel{"s_ft", "m", Onboard, Linear, false, "front suspension travel, compression positive"},
    CanonicalChannel{"s_rr", "m", Onboard, Linear, false, "rear suspension travel, compression positive"},
    CanonicalChannel{"p_ft", "Pa", Onboard, Linear, false, "front brake pressure"},
    CanonicalChannel{"p_rr", "Pa", Onboard, Linear, false, "rear brake pressure"},
    CanonicalChannel{"Te", "N m", Onboard, Linear, false, "internal engine torque"},
    CanonicalChannel{"gear", "-", Onboard, Step, false, "gear position, 0 = neutral"},
    CanonicalChannel{"n_engine", "1/min", Onboard, Linear, false, "engine speed"},
    CanonicalChannel{"lat", "deg", Onboard, Linear, false, "GPS latitude (WGS84)"},
    CanonicalChannel{"lon", "deg", Onboard, Linear, false, "GPS longitude (WGS84)"},
    CanonicalChannel{"alt", "m", Onboard, Linear, false, "GPS altitude"},
    CanonicalChannel{"true_slope", "rad", Truth, Linear, false, "road slope under the vehicle"},
    CanonicalChannel{"true_mass", "kg", Truth, Step, false, "total vehicle mass"},
    CanonicalChannel{"true_road_class", "-", Truth, Step, true, "ISO 8608 class under the front wheel"},
    CanonicalChannel{"true_zr", "m", Truth, Linear, false, "road elevation under the front wheel"},
    CanonicalChannel{"true_curve_id", "-", Truth, Step, false, "curve number, 0 on straights"},
    CanonicalChannel{"true_event", "-", Truth, Step, true, "special event class"},
    CanonicalChannel{"true_Fx_ft", "N", Truth, Linear, false, "longitudinal force, front wheel"},
    CanonicalChannel{"true_Fx_rr", "N", Truth, Linear, false, "longitudinal force, rear wheel"},
    CanonicalChannel{"true_Fy_ft", "N", Truth, Linear, false, "lateral force, front wheel"},
    CanonicalChannel{"true_Fy_rr", "N", Truth, Linear, false, "lateral force, rear wheel"},
    CanonicalChannel{"true_Fz_ft", "N", Truth, Linear, false, "vertical force, front wheel"},
    CanonicalChannel{"true_Fz_rr", "N", Truth, Linear, false, "vertical force, rear wheel"},
};

struct UnitEntry {
  std::string_view unit;     // as written in a file
  std::string_view si_unit;  // canonical unit it converts to
  UnitConversion conversion;
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kStandardGravity = 9.80665;

constexpr std::array kUnits{
    UnitEntry{"s", "s", {1.0, 0.0}},
    UnitEntry{"ms", "s", {1e-3, 0.0}},
    UnitEntry{"m/s", "m/s", {1.0, 0.0}},
    UnitEntry{"km/h", "m/s", {1.0 / 3.6, 0.0}},
    UnitEntry{"kmh", "m/s", {1.0 / 3.6, 0.0}},
    UnitEntry{"m/s²", "m/s²", {1.0, 0.0}},
    UnitEntry{"m/s^2", "m/s²", {1.0, 0.0}},
    UnitEntry{"m/s2", "m/s²", {1.0, 0.0}},
    UnitEntry{"g", "m/s²", {kStandardGravity, 0.0}},
    UnitEntry{"rad/s", "rad/s", {1.0, 0.0}},
    UnitEntry{"deg/s", "rad/s", {kPi / 180.0, 0.0}},
    UnitEntry{"°/s", "rad/s", {kPi / 180.0, 0.0}},
    UnitEntry{"rad", "rad", {1.0, 0.0}},
    UnitEntry{"m", "m", {1.0, 0.0}},
    UnitEntry{"mm", "m", {1e-3, 0.0}},
    UnitEntry{"Pa", "Pa", {1.0, 0.0}},
    UnitEntry{"kPa", "Pa", {1e3, 0.0}},
    UnitEntry{"bar", "Pa", {1e5, 0.0}},
    UnitEntry{"N m", "N m", {1.0, 0.0}},
    UnitEntry{"Nm", "N m", {1.0, 0.0}},
    UnitEntry{"N·m", "N m", {1.0, 0.0}},
    UnitEntry{"1/min", "1/min", {1.0, 0.0}},
    UnitEntry{"rpm", "1/min", {1.0, 0.0}},
    UnitEntry{"N", "N", {1.0, 0.0}},
    UnitEntry{"kN", "N", {1e3, 0.0}},
    UnitEntry{"kg", "kg", {1.0, 0.0}},
    UnitEntry{"-", "-", {1.0, 0.0}},
};

}  // namespace

std::span<const CanonicalChannel> canonicalChannels() { return kChannels; }

const CanonicalChannel* findCanonicalChannel(std::string_view name) {
  const auto it = std::find_if(kChannels.begin(), kChannels.end(),
                               [name](const CanonicalChannel& c) { return c.name == name; });
  return it == kChannels.end() ? nullptr : &*it;
}

std::optional<UnitConversion> unitConversion(std::string_view from_unit, std::string_view si_unit) {
  if (from_unit.empty() || from_unit == si_unit) return UnitConversion{};
  // Angles: "deg" is radians' degree except where degrees are the canonical unit (lat, lon).
  if (from_unit == "deg" || from_unit == "°") {
    if (si_unit == "rad") return UnitConversion{kPi / 180.0, 0.0};
    return std::nullopt;
  }
  for (const UnitEntry& u : kUnits) {
    if (u.unit == from_unit && u.si_unit == si_unit) return u.conversion;
  }
  return std::nullopt;
}

}  // namespace ridescope
