#pragma once
// Where the application's bundled files are: vehicle presets, scenarios. Installed, they are
// in <prefix>/share/ridescope beside <prefix>/bin; run from the build tree, in the source
// tree's resources/. RIDESCOPE_RESOURCES overrides both.

#include <string>
#include <string_view>

namespace ridescope {

// The folder of one kind of resource ("vehicles", "scenarios").
std::string resourceDirectory(std::string_view kind);

// The bundled sample ride's scenario (resources/scenarios/sample_ride.json).
std::string sampleScenarioPath();

}  // namespace ridescope
