#pragma once
// CSV ride logs as channels.md defines them: a header row of channel names with an optional
// unit in brackets (`v[km/h]`), `,` or `;` as separator, a decimal point or (with `;`) a
// decimal comma, detected per file; canonical channels converted to SI units, any other
// column kept as an extra channel.

#include "importers/import_error.h"
#include "ridescope/engine/ride.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

struct CsvParseConfig {
  std::string source_name;                    // the file name used in messages
  std::size_t max_line_length = 1u << 20;     // a longer line is refused, not read
};

struct CsvParseResult {
  Ride ride;
  std::vector<ImportWarning> warnings;
};

// Parses a whole CSV ride log held in memory. Throws ImportError ("FILE:LINE: what") for a
// bad file and ImportCanceled when `progress` returns false; never returns half a ride.
CsvParseResult parseCsvRide(std::string_view text, const CsvParseConfig& config,
                            const ImportProgress& progress = {});

}  // namespace ridescope
