// Fuzz harness of the fleet's profile.json reader (fleet_profile.h): any bytes give the
// profile's mergeable aggregates, or an ImportError naming the file.

#include "importers/fleet_profile.h"
#include "importers/import_error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ridescope;
  try {
    (void)parseFleetProfile(fuzz::asText(data, size), fuzz::kSourceName);
  } catch (const ImportError& e) {
    fuzz::checkErrorNamesFile(e);
  }
  return 0;
}
