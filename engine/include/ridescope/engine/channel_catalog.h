#pragma once
// The canonical channel vocabulary of the ride model (channels.md; Table A.1 and Table 2.1
// of the thesis) and the unit table every importer converts through.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ridescope {

enum class ChannelGroup { Onboard, Truth, Extra, Derived };

// How a channel is carried onto another time base: linearly between neighbouring samples,
// or held (discrete signals such as the gear or a road class).
enum class Interpolation { Linear, Step };

struct CanonicalChannel {
  std::string_view name;
  std::string_view unit;  // SI unit the engine works in
  ChannelGroup group;
  Interpolation interpolation;
  bool categorical;          // values are labels (road class letters, event classes)
  std::string_view meaning;  // one line for tooltips and the help text
};

// Every canonical channel, onboard signals first, then the ground truth.
std::span<const CanonicalChannel> canonicalChannels();

// The canonical channel of that exact name, or nullptr.
const CanonicalChannel* findCanonicalChannel(std::string_view name);

// value_in_si = value * scale + offset
struct UnitConversion {
  double scale = 1.0;
  double offset = 0.0;
  double apply(double value) const { return value * scale + offset; }
};

// The conversion from `from_unit` (as written in a file header, e.g. "km/h", "deg", "bar")
// to `si_unit` (a canonical unit of the catalogue). An empty `from_unit` means the
// canonical unit itself. nullopt when the unit is unknown or of another quantity.
std::optional<UnitConversion> unitConversion(std::string_view from_unit, std::string_view si_unit);

}  // namespace ridescope
