// MTS RPC III time histories: the reference files of tests/data/rpc (written by
// make_reference_rpc.py from the format description, not by this code) read back to the
// script's formulas; the writer's files read back within the SHORT_INTEGER quantisation;
// the same files read by an independent reader (tests/data/rpc/read_rpc.py) give every value
// within half a SHORT_INTEGER scale step, and the float32 exactly; the first point's UTC
// time comes back through RIDESCOPE_START_TIME; and the files the reader must refuse, with
// the keyword or byte offset named.

#include "importers/atomic_file.h"
#include "importers/ride_loader.h"
#include "importers/rpc3_file.h"

#include "../support/file_bytes.h"
#include "../support/independent_rpc_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace ridescope {
namespace {

using ::testing::HasSubstr;

QByteArray readData(const char* name) {
  QFile f(QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/rpc/") + QLatin1String(name));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
  return f.readAll();
}

Rpc3ParseResult parse(const QByteArray& bytes, const std::string& name = "test.rsp") {
  return parseRpc3(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), Rpc3ParseConfig{name});
}

std::string refusal(const QByteArray& bytes) {
  try {
    parse(bytes, "bad.rsp");
  } catch (const ImportError& e) {
    EXPECT_EQ(e.file(), "bad.rsp");
    return e.what();
  }
  ADD_FAILURE() << "the file was read";
  return {};
}

// The byte offset of the header record of `keyword`.
qsizetype recordOf(const QByteArray& bytes, const char* keyword) {
  for (qsizetype at = 0; at + 128 <= bytes.size(); at += 128) {
    if (std::strncmp(bytes.constData() + at, keyword, 32) == 0) return at;
  }
  ADD_FAILURE() << "no record " << keyword;
  return 0;
}

void setValue(QByteArray& bytes, const char* keyword, const char* value) {
  const qsizetype at = recordOf(bytes, keyword) + 32;
  std::memset(bytes.data() + at, 0, 96);
  std::memcpy(bytes.data() + at, value, std::strlen(value));
}

// make_reference_rpc.py: the integer of channel c (1-based) at point i.
int raw(int c, int i) { return (i * (c + 6) * 131) % 65501 - 32750; }

TEST(Rpc3Reference, ShortIntegerGroupsAreDemultiplexedAndScaled) {
  const Rpc3ParseResult r = parse(readData("short_integer.rsp"));
  const Ride& ride = r.ride;
  ASSERT_EQ(ride.channels().size(), 3u);
  EXPECT_EQ(*r.value("FORMAT"), "BINARY");
  EXPECT_EQ(*r.value("DATA_TYPE"), "SHORT_INTEGER");
  EXPECT_EQ(*r.value("INT_FULL_SCALE"), "32752");
  EXPECT_EQ(*r.value("PTS_PER_GROUP"), "1024");
  EXPECT_EQ(*r.value("SCALE.CHAN_3"), "5.000000E-01");
  EXPECT_EQ(ride.metadata.format, "rpc3");

  // FRAMES 5 of PTS_PER_FRAME 256: 1280 points, the last 80 of them the frame's padding.
  const Channel* v = ride.find("v");
  const Channel* ax = ride.find("ax");
  const Channel* fz = ride.find("Fz front");
  ASSERT_TRUE(v && ax && fz);
  ASSERT_EQ(v->size(), 1280u);
  EXPECT_EQ(v->timeBase(), fz->timeBase());  // one clock
  EXPECT_DOUBLE_EQ(v->time_s()[1279], 1279 * 0.005);
  EXPECT_EQ(v->unit(), "m/s");  // km/h, canonical: converted (channels.md)
  EXPECT_EQ(v->group(), ChannelGroup::Onboard);
  EXPECT_EQ(fz->unit(), "N");  // an extra channel keeps the file's unit
  EXPECT_EQ(fz->group(), ChannelGroup::Extra);
  for (int i : {0, 1, 255, 256, 1023, 1024, 1100, 1199, 1200, 1279}) {
    SCOPED_TRACE(i);
    const int p = std::min(i, 1199);  // the padding repeats the last point
    EXPECT_NEAR(v->values()[static_cast<std::size_t>(i)], raw(1, p) * 0.0125 / 3.6, 1e-12);
    EXPECT_NEAR(ax->values()[static_cast<std::size_t>(i)], raw(2, p) * 0.0005, 1e-12);
    EXPECT_NEAR(fz->values()[static_cast<std::size_t>(i)], raw(3, p) * 0.5, 1e-12);
  }
}

TEST(Rpc3Reference, BigEndianFloatsWithSamplesAndQuotedDescription) {
  const Rpc3ParseResult r = parse(readData("float_big_endian.tim"));
  ASSERT_EQ(r.ride.channels().size(), 2u);
  const Channel& left = r.ride.channels()[0];
  const Channel& s_ft = r.ride.channels()[1];
  EXPECT_EQ(left.name(), "Left longitudinal axis");
  EXPECT_EQ(left.unit(), "mm");
  EXPECT_EQ(s_ft.name(), "s_ft");
  EXPECT_EQ(s_ft.unit(), "m");
  // The script's RIDESCOPE_START_TIME, to the millisecond; its DATE is kept, not read.
  EXPECT_EQ(r.ride.metadata.start_time_utc, "2000-02-22T10:20:11.500Z");
  EXPECT_EQ(*r.value("DATE"), "22-Feb-2000  10:20:11");
  ASSERT_EQ(left.size(), 300u);  // SAMPLES, not FRAMES · PTS_PER_FRAME = 384
  EXPECT_DOUBLE_EQ(left.time_s()[299], 2.99);  // DELTA_T 1.0D-02
  for (std::size_t i : {0u, 127u, 128u, 255u, 256u, 299u}) {
    EXPECT_EQ(left.values()[i], (1000.0 + static_cast<double>(i)) / 8.0) << i;
    EXPECT_NEAR(s_ft.values()[i], (2000.0 + static_cast<double>(i)) / 8.0 * 1e-3, 1e-15) << i;
  }
}

TEST(Rpc3Reference, RideLoaderOpensTheRpcSuffixes) {
  const LoadedRide loaded = loadRideFile(RIDESCOPE_TEST_DATA_DIR "/rpc/short_integer.rsp");
  EXPECT_EQ(loaded.ride.metadata.format, "rpc3");
  EXPECT_FALSE(loaded.ride.metadata.start_time_utc.has_value());  // no RIDESCOPE_START_TIME
  EXPECT_EQ(loadRideFile(RIDESCOPE_TEST_DATA_DIR "/rpc/float_big_endian.tim").ride.metadata.start_time_utc,
            "2000-02-22T10:20:11.500Z");
  EXPECT_EQ(loaded.ride.metadata.source_sha256.size(), 64u);
  EXPECT_TRUE(loaded.ride.has("Fz front"));
  EXPECT_EQ(loadRideFile(RIDESCOPE_TEST_DATA_DIR "/rpc/float_big_endian.tim").ride.channels().size(), 2u);
}

ChannelTable testTable(std::size_t n) {
  ChannelTable table;
  for (std::size_t k = 0; k < n; ++k) table.t_s.push_back(static_cast<double>(k) * 0.01);
  TableColumn sine{"FZ_ft", "N", {}, {}}, ramp{"v", "m/s", {}, {}}, zero{"flat", "", {}, {}};
  for (std::size_t k = 0; k < n; ++k) {
    sine.values.push_back(1500.0 + 900.0 * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) / 173.0));
    ramp.values.push_back(-3.0 + 0.0041 * static_cast<double>(k));
    zero.values.push_back(0.0);
  }
  table.columns = {sine, ramp, zero};
  return table;
}

QByteArray written(const ChannelTable& table, const Rpc3WriteOptions& options) {
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  writeRpc3(buffer, table, options);
  return buffer.data();
}

TEST(Rpc3RoundTrip, ShortIntegerComesBackWithinHalfAScaleStep) {
  const ChannelTable table = testTable(5000);
  Rpc3WriteOptions options;
  options.pts_per_frame = 256;
  options.frames_per_group = 4;  // 20 frames, 5 groups
  const QByteArray bytes = written(table, options);
  const Rpc3ParseResult r = parse(bytes);
  const std::size_t blocks = std::stoul(*r.value("NUM_HEADER_BLOCKS"));
  EXPECT_EQ(std::stoul(*r.value("NUM_PARAMS")), r.header.size());
  EXPECT_EQ(*r.value("FRAMES"), "20");
  EXPECT_EQ(*r.value("DELTA_T"), "0.01");
  EXPECT_EQ(static_cast<std::size_t>(bytes.size()), blocks * 512 + 5 * 3 * 1024 * 2);
  ASSERT_EQ(r.ride.channels().size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    const TableColumn& in = table.columns[c];
    const Channel& out = r.ride.channels()[c];
    SCOPED_TRACE(in.name);
    EXPECT_EQ(out.name(), in.name);
    ASSERT_EQ(out.size(), 5000u);
    double peak = 0.0;
    for (double y : in.values) peak = std::max(peak, std::abs(y));
    const double scale = peak > 0.0 ? peak / 32752.0 : 1.0;  // SCALE = max|value| / INT_FULL_SCALE
    EXPECT_DOUBLE_EQ(std::stod(*r.value("SCALE.CHAN_" + std::to_string(c + 1))), scale);
    double worst = 0.0;
    for (std::size_t k = 0; k < 5000; ++k) worst = std::max(worst, std::abs(out.values()[k] - in.values[k]));
    EXPECT_LE(worst, scale / 2.0 * (1.0 + 1e-9));
  }
  // The padding of the last frame repeats the last integer, the sine's sample 4999.
  const std::size_t group4 = blocks * 512 + 4 * 3 * 1024 * 2;
  std::int16_t last = 0, pad = 0;
  std::memcpy(&last, bytes.constData() + group4 + (4999 - 4096) * 2, 2);
  std::memcpy(&pad, bytes.constData() + group4 + 1023 * 2, 2);
  EXPECT_EQ(pad, last);
  double peak = 0.0;
  for (double y : table.columns[0].values) peak = std::max(peak, std::abs(y));
  EXPECT_EQ(last, static_cast<std::int16_t>(std::lround(table.columns[0].values[4999] / (peak / 32752.0))));
}

TEST(Rpc3RoundTrip, FloatingPointComesBackAsFloat32) {
  const ChannelTable table = testTable(777);
  Rpc3WriteOptions options;
  options.data_type = Rpc3DataType::FloatingPoint;
  options.time_type = "DRIVE";
  const Rpc3ParseResult r = parse(written(table, options));
  EXPECT_EQ(*r.value("DATA_TYPE"), "FLOATING_POINT");
  EXPECT_EQ(*r.value("TIME_TYPE"), "DRIVE");
  EXPECT_EQ(*r.value("PTS_PER_FRAME"), "2048");
  EXPECT_EQ(*r.value("SAMPLES"), "777");
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < 777; ++k) {
      ASSERT_EQ(r.ride.channels()[c].values()[k], static_cast<double>(static_cast<float>(table.columns[c].values[k])));
    }
  }
}

TEST(Rpc3RoundTrip, AnIndependentReaderGetsEveryValueWithinTheInt16Scale) {
  if (const std::string why = test::independentRpcReaderMissing(); !why.empty()) GTEST_SKIP() << why;
  QTemporaryDir dir;
  struct Layout {
    std::size_t points;
    int pts_per_frame, frames_per_group;
    Rpc3DataType type;
  };
  for (const Layout& l : {Layout{5000, 256, 4, Rpc3DataType::ShortInteger}, Layout{777, 2048, 1, Rpc3DataType::ShortInteger},
                          Layout{4096, 512, 2, Rpc3DataType::ShortInteger}, Layout{3001, 1024, 2, Rpc3DataType::FloatingPoint}}) {
    const bool shorts = l.type == Rpc3DataType::ShortInteger;
    SCOPED_TRACE(std::to_string(l.points) + " points, " + std::to_string(l.pts_per_frame) + " a frame, " +
                 std::to_string(l.frames_per_group) + " frames a group, " + (shorts ? "short" : "float"));
    const ChannelTable table = testTable(l.points);
    Rpc3WriteOptions options;
    options.data_type = l.type;
    options.pts_per_frame = l.pts_per_frame;
    options.frames_per_group = l.frames_per_group;
    const QString path = dir.filePath(QStringLiteral("t.rsp"));
    writeRpc3File(path, table, options);
    const test::IndependentRpc r = test::readRpcIndependently(path);
    EXPECT_EQ(r.header.at("DELTA_T"), "0.01");
    ASSERT_EQ(r.channels.size(), table.columns.size());
    const std::string bytes = test::fileBytes(path.toStdString());
    const Rpc3ParseResult ours = parseRpc3(bytes, Rpc3ParseConfig{"t.rsp"});
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const TableColumn& in = table.columns[c];
      const test::IndependentRpcChannel& out = r.channels[c];
      SCOPED_TRACE(in.name);
      EXPECT_EQ(out.desc, in.name);
      EXPECT_EQ(out.units, in.unit);
      ASSERT_EQ(out.values.size(), l.points);
      double peak = 0.0;
      for (double y : in.values) peak = std::max(peak, std::abs(y));
      for (std::size_t k = 0; k < l.points; ++k) {
        if (shorts) {
          // value = integer · SCALE, the integer within the full scale, the value within half
          // a step of what was written.
          ASSERT_LE(std::abs(out.values[k] / out.scale), kRpc3IntFullScale + 1e-6) << k;
          ASSERT_LE(std::abs(out.values[k] - in.values[k]), out.scale / 2.0 * (1.0 + 1e-9)) << k;
        } else {
          ASSERT_EQ(out.values[k], static_cast<double>(static_cast<float>(in.values[k]))) << k;
        }
        // What ridescope's reader gives, bit for bit.
        ASSERT_EQ(ours.ride.channels()[c].values()[k], out.values[k]) << k;
      }
      // The step is no coarser than the full scale needs.
      if (shorts && peak > 0.0) EXPECT_LE(out.scale, peak / kRpc3IntFullScale * (1.0 + 1e-12));
    }
  }
}

std::vector<double> valuesOf(const Channel& c) { return {c.values().begin(), c.values().end()}; }

// The header as a reader that knows only the layout sees it: NUM_HEADER_BLOCKS and
// NUM_PARAMS from the bytes, every keyword of the NUM_PARAMS records, and whether the rest
// of the blocks is NUL.
struct RawHeader {
  std::size_t blocks = 0;
  std::size_t params = 0;
  std::vector<std::string> keywords;
  std::vector<std::string> values;
  bool nul_after_params = true;
};

RawHeader rawHeader(const QByteArray& bytes) {
  RawHeader h;
  const auto text = [&bytes](qsizetype at, std::size_t n) {
    const char* p = bytes.constData() + at;
    return std::string(p, strnlen(p, n));
  };
  h.blocks = std::stoul(text(128 + 32, 96));
  h.params = std::stoul(text(256 + 32, 96));
  for (std::size_t r = 0; r < h.params; ++r) {
    h.keywords.push_back(text(static_cast<qsizetype>(r * 128), 32));
    h.values.push_back(text(static_cast<qsizetype>(r * 128 + 32), 96));
  }
  for (std::size_t at = h.params * 128; at < h.blocks * 512; ++at) {
    if (bytes[static_cast<qsizetype>(at)] != '\0') h.nul_after_params = false;
  }
  return h;
}

TEST(Rpc3StartTime, RoundTripKeepsTheFirstPointsTimeToTheMillisecond) {
  ChannelTable table = testTable(600);
  Rpc3WriteOptions options;
  options.start_time_utc = "2024-05-17T08:30:15.25Z";
  Rpc3ParseResult r = parse(written(table, options));
  EXPECT_EQ(*r.value(kRpc3StartTimeKeyword), "2024-05-17T08:30:15.250Z");
  EXPECT_EQ(r.ride.metadata.start_time_utc, "2024-05-17T08:30:15.250Z");
  // A table from t = 12.345 s of the ride (a range): the file's t = 0 is 12.345 s later.
  for (double& t : table.t_s) t += 12.345;
  r = parse(written(table, options));
  EXPECT_EQ(r.ride.metadata.start_time_utc, "2024-05-17T08:30:27.595Z");
  // Across midnight and the year; a start without a zone is UTC.
  table = testTable(600);
  for (double& t : table.t_s) t += 0.2;
  options.start_time_utc = "2024-12-31T23:59:59.900";
  r = parse(written(table, options));
  EXPECT_EQ(r.ride.metadata.start_time_utc, "2025-01-01T00:00:00.100Z");
  // The values are those of a file without the keyword.
  options.start_time_utc.reset();
  const Rpc3ParseResult plain = parse(written(table, options));
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(valuesOf(r.ride.channels()[c]), valuesOf(plain.ride.channels()[c]));
}

TEST(Rpc3StartTime, WithoutAStartTimeThereIsNoKeyword) {
  const QByteArray bytes = written(testTable(300), {});
  const Rpc3ParseResult r = parse(bytes);
  EXPECT_EQ(r.value(kRpc3StartTimeKeyword), nullptr);
  EXPECT_FALSE(r.ride.metadata.start_time_utc.has_value());
  EXPECT_FALSE(bytes.contains(kRpc3StartTimeKeyword));
  // A start that is not ISO 8601 is not written (nothing to stand for).
  Rpc3WriteOptions options;
  options.start_time_utc = "yesterday";
  EXPECT_FALSE(parse(written(testTable(300), options)).ride.metadata.start_time_utc.has_value());
}

TEST(Rpc3StartTime, TheRecordThatOpensANinthHeaderBlockIsCountedAndRead) {
  // Two channels: 20 records and 6 a channel fill 8 blocks exactly; the start time is the
  // 33rd record, the first of a ninth block, and the data move 512 bytes on.
  ChannelTable table = testTable(1000);
  table.columns.resize(2);
  Rpc3WriteOptions options;
  const QByteArray without = written(table, options);
  options.start_time_utc = "2024-05-17T08:30:15.250Z";
  const QByteArray with = written(table, options);
  const RawHeader a = rawHeader(without), b = rawHeader(with);
  EXPECT_EQ(a.params, 32u);
  EXPECT_EQ(a.blocks, 8u);
  EXPECT_EQ(b.params, 33u);
  EXPECT_EQ(b.blocks, 9u);
  EXPECT_TRUE(a.nul_after_params);
  EXPECT_TRUE(b.nul_after_params);
  EXPECT_EQ(with.size(), without.size() + 512);
  EXPECT_EQ(with.mid(9 * 512), without.mid(8 * 512));  // the same data after the header
  // The raw records: the keyword after OPERATION, every other keyword as before.
  ASSERT_EQ(b.keywords.size(), 33u);
  EXPECT_EQ(b.keywords[5], "OPERATION");
  EXPECT_EQ(b.keywords[6], kRpc3StartTimeKeyword);
  EXPECT_EQ(b.values[6], "2024-05-17T08:30:15.250Z");
  std::vector<std::string> others = b.keywords;
  others.erase(others.begin() + 6);
  EXPECT_EQ(others, a.keywords);
  // The first point of FZ_ft at byte 9 · 512: round(value / SCALE), SCALE = peak / 32752.
  double peak = 0.0;
  for (double y : table.columns[0].values) peak = std::max(peak, std::abs(y));
  std::int16_t first = 0;
  std::memcpy(&first, with.constData() + 9 * 512, 2);
  EXPECT_EQ(first, static_cast<std::int16_t>(std::lround(table.columns[0].values[0] / (peak / 32752.0))));
  const Rpc3ParseResult r = parse(with);
  EXPECT_EQ(r.header.size(), 33u);
  EXPECT_EQ(r.ride.metadata.start_time_utc, "2024-05-17T08:30:15.250Z");
  ASSERT_EQ(r.ride.channels().size(), 2u);
  EXPECT_EQ(valuesOf(r.ride.channels()[1]), valuesOf(parse(without).ride.channels()[1]));
}

TEST(Rpc3StartTime, AMalformedStartTimeIsRefusedNamingTheKeyword) {
  Rpc3WriteOptions options;
  options.start_time_utc = "2024-05-17T08:30:15.250Z";
  const QByteArray good = written(testTable(300), options);
  for (const char* bad : {"17.05.2024 08:30:15", "2024-13-17T08:30:15Z", "2024-05-17T08:30:15.250Zoo", ""}) {
    SCOPED_TRACE(bad);
    QByteArray bytes = good;
    setValue(bytes, kRpc3StartTimeKeyword, bad);
    // Record 7: FORMAT, NUM_HEADER_BLOCKS, NUM_PARAMS, FILE_TYPE, TIME_TYPE, OPERATION.
    EXPECT_EQ(refusal(bytes), std::string("bad.rsp: RIDESCOPE_START_TIME (header record 7): '") + bad +
                                  "' is not an ISO 8601 UTC time (YYYY-MM-DDTHH:MM:SS.sssZ)");
  }
}

TEST(Rpc3Writer, RefusesWhatRpc3CannotHoldAndLeavesNoFile) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("out.rsp"));
  ChannelTable gap = testTable(100);
  gap.columns[1].values[42] = NAN;
  EXPECT_THROW(writeRpc3File(path, gap), Rpc3TableError);
  ChannelTable uneven = testTable(100);
  uneven.t_s[50] += 0.003;
  EXPECT_THROW(writeRpc3File(path, uneven), Rpc3TableError);
  ChannelTable wide = testTable(10);
  const TableColumn first = wide.columns[0];
  wide.columns.resize(129, first);
  EXPECT_THROW(writeRpc3File(path, wide), Rpc3TableError);
  EXPECT_FALSE(QFile::exists(path));
  EXPECT_TRUE(QDir(dir.path()).isEmpty());
  try {
    writeRpc3File(path, gap);
  } catch (const Rpc3TableError& e) {
    EXPECT_THAT(e.what(), HasSubstr("channel 'v' has no value at t = 0.42 s"));
  }
  writeRpc3File(path, testTable(10));
  EXPECT_TRUE(QFile::exists(path));
}

TEST(Rpc3Refusals, TruncatedDataNamesTheByteOffset) {
  QByteArray bytes = readData("short_integer.rsp");
  bytes.chop(100);
  EXPECT_THAT(refusal(bytes), HasSubstr("bad.rsp: data truncated at byte offset 16284"));
  EXPECT_THAT(refusal(bytes), HasSubstr("group 2 is incomplete"));
  EXPECT_THAT(refusal(readData("short_integer.rsp").left(3000)), HasSubstr("NUM_HEADER_BLOCKS (header record 2)"));
  EXPECT_THAT(refusal(QByteArray(200, '\0')), HasSubstr("too short for an RPC III file"));
}

TEST(Rpc3Refusals, MissingKeywordIsNamed) {
  QByteArray bytes = readData("short_integer.rsp");
  std::memset(bytes.data() + recordOf(bytes, "DELTA_T"), 0, 128);
  EXPECT_EQ(refusal(bytes), "bad.rsp: missing keyword DELTA_T");
  bytes = readData("short_integer.rsp");
  std::memset(bytes.data() + recordOf(bytes, "SCALE.CHAN_2"), 0, 128);
  EXPECT_EQ(refusal(bytes), "bad.rsp: missing keyword SCALE.CHAN_2");
  bytes = readData("short_integer.rsp");
  std::memcpy(bytes.data(), "FORMAX", 6);
  EXPECT_THAT(refusal(bytes), HasSubstr("FORMAT (header record 1): expected at byte 0, found 'FORMAX'"));
}

TEST(Rpc3Refusals, BadNumberNamesKeywordAndRecord) {
  QByteArray bytes = readData("short_integer.rsp");
  setValue(bytes, "CHANNELS", "3x");
  // CHANNELS is the 7th record: FORMAT, NUM_HEADER_BLOCKS, NUM_PARAMS, FILE_TYPE, TIME_TYPE, DELTA_T.
  EXPECT_EQ(refusal(bytes), "bad.rsp: CHANNELS (header record 7): '3x' is not a whole number");
  bytes = readData("short_integer.rsp");
  setValue(bytes, "SCALE.CHAN_1", "1.0E-0x");
  EXPECT_THAT(refusal(bytes), HasSubstr("SCALE.CHAN_1 (header record"));
  EXPECT_THAT(refusal(bytes), HasSubstr("'1.0E-0x' is not a number"));
  bytes = readData("short_integer.rsp");
  setValue(bytes, "PTS_PER_GROUP", "1000");
  EXPECT_THAT(refusal(bytes), HasSubstr("PTS_PER_GROUP (header record 11): 1000 is not a whole number of frames"));
  bytes = readData("short_integer.rsp");
  setValue(bytes, "UNITS.CHAN_1", "furlong/fortnight");
  EXPECT_THAT(refusal(bytes), HasSubstr("UNITS.CHAN_1 (header record"));
  EXPECT_THAT(refusal(bytes), HasSubstr("unit 'furlong/fortnight' cannot be converted to m/s"));
  bytes = readData("short_integer.rsp");
  setValue(bytes, "DATA_TYPE", "DOUBLE");
  EXPECT_THAT(refusal(bytes), HasSubstr("DATA_TYPE (header record"));
  bytes = readData("short_integer.rsp");
  setValue(bytes, "DESC.CHAN_3", "ax");
  EXPECT_THAT(refusal(bytes), HasSubstr("channel name 'ax' is that of channel 2 too"));
}

TEST(Rpc3Import, CancelFromProgress) {
  const QByteArray bytes = readData("short_integer.rsp");
  EXPECT_THROW(parseRpc3(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), {"x.rsp"},
                         [](std::size_t, std::size_t) { return false; }),
               ImportCanceled);
}

}  // namespace
}  // namespace ridescope
