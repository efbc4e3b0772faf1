#pragma once
// MTS RPC III time-history files (.rsp, .drv, .tim, .rpc): read into a ride, written from a
// table of channels. docs/formats.md, "RPC III", says what is read and written.
//
// The layout: a header of NUM_HEADER_BLOCKS 512-byte blocks, each holding four 128-byte
// records of a keyword (32 bytes) and a value (96 bytes), both ASCII and NUL-padded, the
// first three FORMAT, NUM_HEADER_BLOCKS and NUM_PARAMS in that order; then the data, in
// groups: a group holds PTS_PER_GROUP points (PTS_PER_GROUP / PTS_PER_FRAME frames) of
// channel 1, then as many of channel 2, and so on ("demultiplexed"). FRAMES frames of
// PTS_PER_FRAME points are in the file; the last group is padded to its full size. The
// points are 16-bit integers (DATA_TYPE SHORT_INTEGER; value = integer · SCALE.CHAN_n) or
// 32-bit IEEE floats (FLOATING_POINT), little-endian (FORMAT BINARY or
// BINARY_IEEE_LITTLE_END) or big-endian (BINARY_IEEE_BIG_END).
//
// The format keeps only DELTA_T, not when the first point was measured; ridescope keeps
// that in a keyword of its own, RIDESCOPE_START_TIME, an ISO 8601 UTC time to the
// millisecond ("2024-05-17T08:30:15.250Z"). Other readers skip a keyword they do not know.
// (DATE is left alone: writers give it in forms of their own, "22-Feb-2000 10:20:11" or
// "10:20:11 22-2-2000", as the file's date, and to the second.)

#include "importers/channel_table.h"
#include "importers/import_error.h"
#include "ridescope/engine/ride.h"

#include <QIODevice>
#include <QString>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ridescope {

struct Rpc3ParseConfig {
  std::string source_name;  // the file name used in messages
};

struct Rpc3ParseResult {
  Ride ride;  // one time base t = k · DELTA_T from 0; start_time_utc from RIDESCOPE_START_TIME
  std::vector<ImportWarning> warnings;
  // Every header record in file order (keyword, value), for callers that need more.
  std::vector<std::pair<std::string, std::string>> header;
  const std::string* value(std::string_view keyword) const;
};

// Reads a whole RPC III time history held in memory. Channel DESC.CHAN_n names a canonical
// channel (channels.md) → that channel, its UNITS.CHAN_n converted to SI by the unit table;
// any other name → an extra channel in the unit the file gives. Throws ImportError naming
// the file and the keyword and header record ("FILE: DELTA_T (header record 6): …") or the
// byte offset of the data at fault; ImportCanceled when `progress` returns false. A
// RIDESCOPE_START_TIME that is not an ISO 8601 time is refused like a bad number; the
// ride's start_time_utc is then the instant of t = 0, written as the writer writes it.
Rpc3ParseResult parseRpc3(std::string_view bytes, const Rpc3ParseConfig& config,
                          const ImportProgress& progress = {});

enum class Rpc3DataType { ShortInteger, FloatingPoint };

struct Rpc3WriteOptions {
  Rpc3DataType data_type = Rpc3DataType::ShortInteger;  // MTS's default, read by every RPC III program
  int pts_per_frame = 2048;                              // a power of two, 256 … 8192
  int frames_per_group = 1;                              // a power of two
  std::string time_type = "RESPONSE";                    // TIME_TYPE: RESPONSE, DRIVE, …
  std::string operation = "ridescope";                   // OPERATION: what made the file
  // The UTC instant (ISO 8601) of t = 0 of the table's times, the ride's
  // RideMetadata::start_time_utc: the first point's instant, start + t_s[0], is written as
  // RIDESCOPE_START_TIME, to the millisecond. None, or one that is not ISO 8601: no keyword.
  std::optional<std::string> start_time_utc;
};

// The keyword of the first point's UTC time (see the top of this file).
inline constexpr const char* kRpc3StartTimeKeyword = "RIDESCOPE_START_TIME";

// The 16-bit full scale this writer uses (INT_FULL_SCALE, MTS's default 2^15 − 16).
inline constexpr int kRpc3IntFullScale = 32752;

// A table RPC III cannot hold: uneven samples, a gap (NaN), no or more than 128 channels.
class Rpc3TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Rpc3TableError when `table` cannot be written with `options`.
void checkRpc3Table(const ChannelTable& table, const Rpc3WriteOptions& options = {});

// Writes `table` (evenly spaced: one DELTA_T) as an RPC III time history. SHORT_INTEGER:
// SCALE.CHAN_n = max|value| / 32752 (1 for a channel of zeros), integer = round(value /
// SCALE), so a value comes back within SCALE / 2. The last frame (and the rest of the last
// group) is padded with each channel's last value; SAMPLES gives the number of real
// points. Throws Rpc3TableError (checkRpc3Table) before writing anything, WriteError for a
// failed write.
void writeRpc3(QIODevice& out, const ChannelTable& table, const Rpc3WriteOptions& options = {});
// The same into `path`, atomically (atomic_file.h): nothing is left there on an error.
void writeRpc3File(const QString& path, const ChannelTable& table, const Rpc3WriteOptions& options = {});

}  // namespace ridescope
