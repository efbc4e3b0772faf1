#include "importers/rpc3_file.h"

#include "importers/atomic_file.h"
#include "ridescope/engine/channel_catalog.h"

#include <QDateTime>
#include <QTimeZone>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>

namespace ridescope {
namespace {

constexpr std::size_t kRecordBytes = 128;  // one keyword/value record
constexpr std::size_t kKeywordBytes = 32;
constexpr std::size_t kValueBytes = kRecordBytes - kKeywordBytes;
constexpr std::size_t kBlockBytes = 512;  // header blocks and data records
constexpr std::size_t kRecordsPerBlock = kBlockBytes / kRecordBytes;
constexpr int kMaxChannelsWritten = 128;  // CHANNELS: 1 to 128

std::string number(double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v);
  return std::string(text, r.ptr);
}

// 12 significant digits: an interval computed from time stamps as 0.010000000000000009
// is written as 0.01 (over a million samples that is a microsecond).
std::string shortNumber(double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 12);
  return std::string(text, r.ptr);
}

// An ISO 8601 time in milliseconds since 1970-01-01T00:00:00Z (one without a zone is
// UTC, as RideMetadata::start_time_utc says); nullopt for anything else.
std::optional<std::int64_t> utcMs(const std::string& iso) {
  QDateTime dt = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs);
  if (!dt.isValid()) return std::nullopt;
  if (dt.timeSpec() == Qt::LocalTime) dt.setTimeZone(QTimeZone::utc());
  return dt.toMSecsSinceEpoch();
}

// "2024-05-17T08:30:15.250Z"
std::string isoUtcMs(std::int64_t ms) {
  return QDateTime::fromMSecsSinceEpoch(ms, QTimeZone::utc())
      .toString(QStringLiteral("yyyy-MM-dd'T'HH:mm:ss.zzz'Z'"))
      .toStdString();
}

// A keyword or value as stored: up to the first NUL, without surrounding blanks, and a
// description in double quotes without them.
std::string field(std::string_view raw) {
  raw = raw.substr(0, std::min(raw.find('\0'), raw.size()));
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!raw.empty() && blank(raw.front())) raw.remove_prefix(1);
  while (!raw.empty() && blank(raw.back())) raw.remove_suffix(1);
  if (raw.size() >= 2 && raw.front() == '"' && raw.back() == '"') raw = raw.substr(1, raw.size() - 2);
  return std::string(raw);
}

// The header records with what the messages need to name them.
class Header {
 public:
  explicit Header(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& message) const { throw ImportError(source_, message); }
  [[noreturn]] void fail(std::size_t record, const std::string& keyword, const std::string& message) const {
    throw ImportError(source_, keyword + " (header record " + std::to_string(record) + "): " + message);
  }

  void add(std::string keyword, std::string value, std::size_t record) {
    if (const Entry* twice = entry(keyword)) {
      fail(record, keyword, "given twice (first in header record " + std::to_string(twice->record) + ")");
    }
    entries_.push_back({std::move(keyword), std::move(value), record});
  }

  const std::string* find(std::string_view keyword) const {
    const Entry* e = entry(keyword);
    return e ? &e->value : nullptr;
  }
  const std::string& required(const std::string& keyword) const {
    const Entry* e = entry(keyword);
    if (!e) fail("missing keyword " + keyword);
    return e->value;
  }
  long long integer(const std::string& keyword, long long min, long long max) const {
    const std::string& text = required(keyword);
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      failAt(keyword, "'" + text + "' is not a whole number");
    }
    if (v < min || v > max) {
      failAt(keyword, text + " is out of range (" + std::to_string(min) + " to " + std::to_string(max) + ")");
    }
    return v;
  }
  double real(const std::string& keyword) const {
    std::string text = required(keyword);
    std::replace(text.begin(), text.end(), 'D', 'E');  // a Fortran exponent, 1.0D-03
    std::replace(text.begin(), text.end(), 'd', 'e');
    const char* first = text.data();
    if (!text.empty() && *first == '+') ++first;
    double v = 0.0;
    const auto r = std::from_chars(first, text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
      failAt(keyword, "'" + required(keyword) + "' is not a number");
    }
    return v;
  }
  std::size_t record(std::string_view keyword) const { return entry(keyword)->record; }
  // Names the record of `keyword` when the header has one.
  [[noreturn]] void failAt(const std::string& keyword, const std::string& message) const {
    if (const Entry* e = entry(keyword)) fail(e->record, keyword, message);
    fail(keyword + ": " + message);
  }

  std::vector<std::pair<std::string, std::string>> pairs() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Entry& e : entries_) out.emplace_back(e.keyword, e.value);
    return out;
  }

 private:
  struct Entry {
    std::string keyword;
    std::string value;
    std::size_t record;  // 1-based
  };
  const Entry* entry(std::string_view keyword) const {
    for (const Entry& e : entries_) {
      if (e.keyword == keyword) return &e;
    }
    return nullptr;
  }
  std::string source_;
  std::vector<Entry> entries_;
};

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

Header readHeader(std::string_view bytes, const std::string& source, std::size_t& header_bytes) {
  Header header(source);
  if (bytes.size() < 3 * kRecordBytes) {
    header.fail("too short for an RPC III file (" + std::to_string(bytes.size()) +
                " bytes; the header's first three records need 384)");
  }
  const auto keywordAt = [&bytes](std::size_t r) { return upper(field(bytes.substr(r * kRecordBytes, kKeywordBytes))); };
  const auto valueAt = [&bytes](std::size_t r) {
    return field(bytes.substr(r * kRecordBytes + kKeywordBytes, kValueBytes));
  };
  static const char* const kFirst[] = {"FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"};
  for (std::size_t r = 0; r < 3; ++r) {
    const std::string keyword = keywordAt(r);
    if (keyword != kFirst[r]) {
      header.fail(r + 1, kFirst[r],
                  "expected at byte " + std::to_string(r * kRecordBytes) + ", found " +
                      (keyword.empty() ? std::string("no keyword") : "'" + keyword + "'") +
                      " (an RPC III header starts with FORMAT, NUM_HEADER_BLOCKS, NUM_PARAMS)");
    }
    header.add(keyword, valueAt(r), r + 1);
  }
  const auto blocks = static_cast<std::size_t>(header.integer("NUM_HEADER_BLOCKS", 1, 1 << 20));
  const auto params = static_cast<std::size_t>(
      header.integer("NUM_PARAMS", 3, static_cast<long long>(blocks * kRecordsPerBlock)));
  header_bytes = blocks * kBlockBytes;
  if (bytes.size() < header_bytes) {
    header.fail(2, "NUM_HEADER_BLOCKS",
                std::to_string(blocks) + " blocks of 512 bytes need " + std::to_string(header_bytes) +
                    " bytes, the file has " + std::to_string(bytes.size()) + " (truncated)");
  }
  for (std::size_t r = 3; r < params; ++r) {
    const std::string keyword = keywordAt(r);
    if (keyword.empty()) continue;  // an unused record
    header.add(keyword, valueAt(r), r + 1);
  }
  return header;
}

template <typename T>
T load(const char* p, bool big_endian) {
  using U = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::uint32_t>;
  U u = 0;
  std::memcpy(&u, p, sizeof u);
  if (big_endian != (std::endian::native == std::endian::big)) {
    if constexpr (sizeof(U) == 2) {
      u = static_cast<U>((u >> 8) | (u << 8));
    } else {
      u = ((u >> 24) & 0xFFu) | ((u >> 8) & 0xFF00u) | ((u << 8) & 0xFF0000u) | (u << 24);
    }
  }
  return std::bit_cast<T>(u);
}

}  // namespace

const std::string* Rpc3ParseResult::value(std::string_view keyword) const {
  for (const auto& [k, v] : header) {
    if (k == keyword) return &v;
  }
  return nullptr;
}

Rpc3ParseResult parseRpc3(std::string_view bytes, const Rpc3ParseConfig& config, const ImportProgress& progress) {
  const std::string& source = config.source_name;
  std::size_t header_bytes = 0;
  const Header header = readHeader(bytes, source, header_bytes);
  Rpc3ParseResult result;

  const std::string& format = header.required("FORMAT");
  bool big_endian = false;
  if (format == "BINARY_IEEE_BIG_END") {
    big_endian = true;
  } else if (format != "BINARY" && format != "BINARY_IEEE_LITTLE_END") {
    header.fail(1, "FORMAT",
                "'" + format + "' is not read (BINARY, BINARY_IEEE_LITTLE_END or BINARY_IEEE_BIG_END are)");
  }
  if (const std::string* type = header.find("FILE_TYPE"); type && *type != "TIME_HISTORY") {
    header.failAt("FILE_TYPE", "'" + *type + "' is not a time history (TIME_HISTORY)");
  }
  const std::string data_type = header.find("DATA_TYPE") ? *header.find("DATA_TYPE") : "SHORT_INTEGER";
  if (data_type != "SHORT_INTEGER" && data_type != "FLOATING_POINT") {
    header.failAt("DATA_TYPE",
                "'" + data_type + "' is not read (SHORT_INTEGER or FLOATING_POINT are)");
  }
  const bool integers = data_type == "SHORT_INTEGER";
  std::optional<std::int64_t> start_ms;
  if (const std::string* start = header.find(kRpc3StartTimeKeyword)) {
    start_ms = utcMs(*start);
    if (!start_ms) {
      header.failAt(kRpc3StartTimeKeyword,
                    "'" + *start + "' is not an ISO 8601 UTC time (YYYY-MM-DDTHH:MM:SS.sssZ)");
    }
  }
  const auto channels = static_cast<std::size_t>(header.integer("CHANNELS", 1, 4096));
  const double dt = header.real("DELTA_T");
  if (!(dt > 0.0)) header.failAt("DELTA_T", "the sample interval must be > 0");
  const auto ppf = static_cast<std::size_t>(header.integer("PTS_PER_FRAME", 1, 1 << 24));
  const auto ppg = static_cast<std::size_t>(header.integer("PTS_PER_GROUP", 1, 1 << 26));
  if (ppg % ppf != 0) {
    header.failAt("PTS_PER_GROUP",
                std::to_string(ppg) + " is not a whole number of frames of PTS_PER_FRAME " + std::to_string(ppf));
  }
  const auto frames = static_cast<std::size_t>(header.integer("FRAMES", 0, std::numeric_limits<int>::max()));
  std::size_t points = frames * ppf;
  if (header.find("SAMPLES")) {
    points = static_cast<std::size_t>(header.integer("SAMPLES", 0, static_cast<long long>(points)));
  }
  if (header.find("HALF_FRAMES") && header.integer("HALF_FRAMES", 0, 1) == 1) {
    result.warnings.push_back({0, "HALF_FRAMES 1: the half frames added at the start and the end are read as data"});
  }
  const std::size_t groups = (frames * ppf + ppg - 1) / ppg;
  const std::size_t point_bytes = integers ? 2 : 4;
  const std::size_t needed = groups * channels * ppg * point_bytes;
  const std::size_t present = bytes.size() - header_bytes;
  if (present < needed) {
    const std::size_t group_bytes = channels * ppg * point_bytes;
    throw ImportError(source, "data truncated at byte offset " + std::to_string(bytes.size()) + ": " +
                                  std::to_string(frames) + " frames of " + std::to_string(ppf) + " points in " +
                                  std::to_string(groups) + " groups of " + std::to_string(group_bytes) +
                                  " bytes need " + std::to_string(needed) + " bytes from byte offset " +
                                  std::to_string(header_bytes) + ", the file holds " + std::to_string(present) +
                                  " (group " + std::to_string(present / std::max<std::size_t>(group_bytes, 1) + 1) +
                                  " is incomplete)");
  }
  if (present > needed) {
    result.warnings.push_back({0, std::to_string(present - needed) + " bytes after the last group (from byte offset " +
                                      std::to_string(header_bytes + needed) + ") are ignored"});
  }

  // The channels' names, units and scales, and what they become in the ride.
  struct Target {
    std::string name;
    std::string unit;
    double scale = 1.0;  // SHORT_INTEGER
    UnitConversion to_si;
    const CanonicalChannel* canonical = nullptr;
  };
  std::vector<Target> targets(channels);
  for (std::size_t c = 0; c < channels; ++c) {
    const std::string n = std::to_string(c + 1);
    Target& t = targets[c];
    const std::string* desc = header.find("DESC.CHAN_" + n);
    t.name = desc && !desc->empty() ? *desc : "CHAN_" + n;
    const std::string* unit = header.find("UNITS.CHAN_" + n);
    t.unit = unit ? *unit : std::string();
    if (integers) t.scale = header.real("SCALE.CHAN_" + n);
    for (std::size_t other = 0; other < c; ++other) {
      if (targets[other].name == t.name) {
        header.failAt("DESC.CHAN_" + n,
                    "channel name '" + t.name + "' is that of channel " + std::to_string(other + 1) + " too");
      }
    }
    t.canonical = findCanonicalChannel(t.name);
    if (t.canonical) {
      const auto conversion = unitConversion(t.unit, t.canonical->unit);
      if (!conversion) {
        header.failAt("UNITS.CHAN_" + n,
                    "channel '" + t.name + "': unit '" + t.unit + "' cannot be converted to " +
                        std::string(t.canonical->unit));
      }
      t.to_si = *conversion;
      t.unit = std::string(t.canonical->unit);
    }
  }

  std::vector<SampleVector> values(channels, SampleVector(points));
  const char* const data = bytes.data() + header_bytes;
  for (std::size_t g = 0; g < groups; ++g) {
    for (std::size_t c = 0; c < channels; ++c) {
      const char* block = data + (g * channels + c) * ppg * point_bytes;
      const std::size_t first = g * ppg;
      const std::size_t count = first < points ? std::min(ppg, points - first) : 0;
      const Target& t = targets[c];
      for (std::size_t i = 0; i < count; ++i) {
        const double raw = integers ? static_cast<double>(load<std::int16_t>(block + 2 * i, big_endian)) * t.scale
                                    : static_cast<double>(load<float>(block + 4 * i, big_endian));
        values[c][first + i] = t.to_si.apply(raw);
      }
    }
    if (progress && !progress(header_bytes + (g + 1) * channels * ppg * point_bytes, bytes.size())) {
      throw ImportCanceled();
    }
  }

  auto time = std::make_shared<SampleVector>(points);
  for (std::size_t k = 0; k < points; ++k) (*time)[k] = static_cast<double>(k) * dt;
  const TimeBase shared = std::move(time);
  for (std::size_t c = 0; c < channels; ++c) {
    Target& t = targets[c];
    const ChannelGroup group = t.canonical ? t.canonical->group : ChannelGroup::Extra;
    const Interpolation interpolation = t.canonical ? t.canonical->interpolation : Interpolation::Linear;
    result.ride.addChannel(Channel(std::move(t.name), std::move(t.unit), shared, std::move(values[c]), group, interpolation));
  }
  result.ride.metadata.source_path = source;
  result.ride.metadata.format = "rpc3";
  if (start_ms) result.ride.metadata.start_time_utc = isoUtcMs(*start_ms);
  result.header = header.pairs();
  return result;
}

namespace {

// One 128-byte record; a keyword of more than 31 or a value of more than 95 bytes is cut
// there (both keep their NUL terminator).
void appendRecord(QByteArray& out, const std::string& keyword, const std::string& value) {
  QByteArray record(static_cast<qsizetype>(kRecordBytes), '\0');
  std::memcpy(record.data(), keyword.data(), std::min(keyword.size(), kKeywordBytes - 1));
  std::memcpy(record.data() + kKeywordBytes, value.data(), std::min(value.size(), kValueBytes - 1));
  out.append(record);
}

// RPC III headers are ASCII: the units' signs written the ASCII way (m/s² → m/s^2, ° →
// deg), any other byte beyond ASCII as '?'.
std::string ascii(const std::string& text) {
  static const std::pair<std::string_view, std::string_view> kSigns[] = {
      {"\xC2\xB2", "^2"}, {"\xC2\xB3", "^3"}, {"\xC2\xB0", "deg"}, {"\xC2\xB7", " "}, {"\xC2\xB5", "u"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [sign, plain] : kSigns) {
      if (text.compare(i, sign.size(), sign) == 0) {
        out += plain;
        i += sign.size();
        replaced = true;
        break;
      }
    }
    if (replaced) continue;
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      out += text[i++];
      continue;
    }
    out += '?';  // one '?' for the whole UTF-8 sequence
    ++i;
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
  }
  return out;
}

void store(char* p, std::int16_t v) { std::memcpy(p, &v, 2); }
void store(char* p, float v) { std::memcpy(p, &v, 4); }

bool powerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

}  // namespace

void checkRpc3Table(const ChannelTable& table, const Rpc3WriteOptions& options) {
  const std::size_t n = table.t_s.size();
  const std::size_t channels = table.columns.size();
  if (channels == 0) throw Rpc3TableError("RPC III: no channel to write");
  if (channels > static_cast<std::size_t>(kMaxChannelsWritten)) {
    throw Rpc3TableError("RPC III holds at most 128 channels, not " + std::to_string(channels));
  }
  if (n < 2) throw Rpc3TableError("RPC III needs at least two samples (one DELTA_T), not " + std::to_string(n));
  if (!uniformInterval_s(table.t_s)) throw Rpc3TableError("RPC III needs evenly spaced samples (one DELTA_T)");
  if (!powerOfTwo(options.pts_per_frame) || !powerOfTwo(options.frames_per_group)) {
    throw Rpc3TableError("RPC III: points per frame and frames per group must be powers of two");
  }
  for (const TableColumn& c : table.columns) {
    if (c.values.size() != n) throw Rpc3TableError("RPC III: channel '" + c.name + "' is not as long as the time base");
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(c.values[k])) {
        throw Rpc3TableError("RPC III has no gaps: channel '" + c.name + "' has no value at t = " +
                             number(table.t_s[k]) + " s (choose a range or other channels)");
      }
    }
  }
}

void writeRpc3(QIODevice& out, const ChannelTable& table, const Rpc3WriteOptions& options) {
  static_assert(std::endian::native == std::endian::little, "the writer stores little-endian numbers as they are");
  checkRpc3Table(table, options);
  const std::size_t n = table.t_s.size();
  const std::size_t channels = table.columns.size();
  const double dt = *uniformInterval_s(table.t_s);
  const bool integers = options.data_type == Rpc3DataType::ShortInteger;
  const auto ppf = static_cast<std::size_t>(options.pts_per_frame);
  const std::size_t ppg = ppf * static_cast<std::size_t>(options.frames_per_group);
  const std::size_t frames = (n + ppf - 1) / ppf;
  const std::size_t groups = (frames * ppf + ppg - 1) / ppg;

  std::vector<double> scales(channels, 1.0);
  std::vector<std::pair<std::string, std::string>> records = {
      {"FORMAT", "BINARY_IEEE_LITTLE_END"},
      {"NUM_HEADER_BLOCKS", ""},
      {"NUM_PARAMS", ""},
      {"FILE_TYPE", "TIME_HISTORY"},
      {"TIME_TYPE", options.time_type},
      {"OPERATION", options.operation},
      {"DELTA_T", shortNumber(dt)},
      {"CHANNELS", std::to_string(channels)},
      {"DATA_TYPE", integers ? "SHORT_INTEGER" : "FLOATING_POINT"},
      {"INT_FULL_SCALE", std::to_string(kRpc3IntFullScale)},
      {"PTS_PER_FRAME", std::to_string(ppf)},
      {"PTS_PER_GROUP", std::to_string(ppg)},
      {"FRAMES", std::to_string(frames)},
      {"SAMPLES", std::to_string(n)},
      {"HALF_FRAMES", "0"},
      {"REPEATS", "1"},
      {"BYPASS_FILTER", "0"},
      {"PARTITIONS", "1"},
      {"PART.CHAN_1", "1"},
      {"PART.NCHAN_1", std::to_string(channels)},
  };
  // The first point's instant, after OPERATION (the table's t = 0 is the start's).
  if (options.start_time_utc) {
    if (const std::optional<std::int64_t> start = utcMs(*options.start_time_utc)) {
      const std::int64_t first = *start + std::llround(table.t_s.front() * 1000.0);
      records.insert(records.begin() + 6, {kRpc3StartTimeKeyword, isoUtcMs(first)});
    }
  }
  for (std::size_t c = 0; c < channels; ++c) {
    const TableColumn& column = table.columns[c];
    const auto [lo, hi] = std::minmax_element(column.values.begin(), column.values.end());
    const double peak = std::max(std::abs(*lo), std::abs(*hi));
    if (integers && peak > 0.0) scales[c] = peak / kRpc3IntFullScale;
    const std::string k = std::to_string(c + 1);
    records.push_back({"DESC.CHAN_" + k, ascii(column.name)});
    records.push_back({"UNITS.CHAN_" + k, ascii(column.unit)});
    records.push_back({"SCALE.CHAN_" + k, number(scales[c])});
    records.push_back({"LOWER_LIMIT.CHAN_" + k, number(*lo)});
    records.push_back({"UPPER_LIMIT.CHAN_" + k, number(*hi)});
    records.push_back({"MAP.CHAN_" + k, k});
  }
  const std::size_t blocks = (records.size() + kRecordsPerBlock - 1) / kRecordsPerBlock;
  records[1].second = std::to_string(blocks);
  records[2].second = std::to_string(records.size());

  QByteArray header;
  for (const auto& [keyword, value] : records) appendRecord(header, keyword, value);
  header.append(QByteArray(static_cast<qsizetype>(blocks * kBlockBytes) - header.size(), '\0'));
  if (out.write(header) != header.size()) throw WriteError(out.errorString().toStdString());

  // One group at a time: every channel's PTS_PER_GROUP points, the last real value repeated
  // into the padding so that a rig playing the file out holds still.
  const std::size_t point_bytes = integers ? 2 : 4;
  QByteArray group(static_cast<qsizetype>(channels * ppg * point_bytes), '\0');
  for (std::size_t g = 0; g < groups; ++g) {
    for (std::size_t c = 0; c < channels; ++c) {
      char* block = group.data() + c * ppg * point_bytes;
      const std::vector<double>& v = table.columns[c].values;
      for (std::size_t i = 0; i < ppg; ++i) {
        const double y = v[std::min(g * ppg + i, n - 1)];
        if (integers) {
          const double q = std::clamp(std::round(y / scales[c]), -32768.0, 32767.0);
          store(block + 2 * i, static_cast<std::int16_t>(q));
        } else {
          store(block + 4 * i, static_cast<float>(y));
        }
      }
    }
    if (out.write(group) != group.size()) throw WriteError(out.errorString().toStdString());
  }
}

void writeRpc3File(const QString& path, const ChannelTable& table, const Rpc3WriteOptions& options) {
  checkRpc3Table(table, options);
  writeFileAtomically(path, [&](QIODevice& out) {
    try {
      writeRpc3(out, table, options);
    } catch (const WriteError& e) {
      throw WriteError(path.toStdString() + ": " + e.what());
    }
  });
}

}  // namespace ridescope
