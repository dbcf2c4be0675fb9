// The byte layout of a tiny file, built by hand from the MCAP specification (mcap.dev/spec)
// field by field, against what the writer produces; and the record order of a chunked file.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "recording/crc32.h"
#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"

namespace coopnav::recording {
namespace {

std::vector<uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_golden_" + name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

// Little-endian appenders written independently of recording/mcap_format.
struct Bytes {
  std::vector<uint8_t> b;
  Bytes& u8(uint64_t v) { return le(v, 1); }
  Bytes& u16(uint64_t v) { return le(v, 2); }
  Bytes& u32(uint64_t v) { return le(v, 4); }
  Bytes& u64(uint64_t v) { return le(v, 8); }
  Bytes& str(const std::string& s) {
    u32(s.size());
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
  Bytes& raw(std::initializer_list<uint8_t> v) {
    b.insert(b.end(), v.begin(), v.end());
    return *this;
  }
  Bytes& le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
    return *this;
  }
  Bytes& record(uint8_t op, const Bytes& content) {
    u8(op).u64(content.b.size());
    b.insert(b.end(), content.b.begin(), content.b.end());
    return *this;
  }
};

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value (zlib's crc32 of "123456789").
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(Crc32("", 0), 0u);
  // Incremental use equals one pass.
  EXPECT_EQ(Crc32("6789", 4, Crc32("12345", 5)), 0xCBF43926u);
  // The 8-bytes-at-a-time path agrees with the bytewise definition at every length and split.
  std::vector<uint8_t> data(1000);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 131 + 7);
  auto bitwise = [](const uint8_t* p, size_t n) {
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i) {
      c ^= p[i];
      for (int b = 0; b < 8; ++b) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
  };
  for (size_t n : {0, 1, 7, 8, 9, 15, 16, 17, 63, 64, 999, 1000}) {
    EXPECT_EQ(Crc32(data.data(), n), bitwise(data.data(), n)) << n;
    EXPECT_EQ(Crc32(data.data() + n / 3, n - n / 3, Crc32(data.data(), n / 3)),
              bitwise(data.data(), n))
        << n;
  }
}

TEST(McapGolden, UnchunkedFileIsByteForByteTheSpecLayout) {
  const std::string path = TempPath("tiny");
  {
    McapWriter w;
    McapWriterOptions o;
    o.chunked = false;
    o.library = "t";
    ASSERT_TRUE(w.Open(path, o));
    ASSERT_EQ(w.AddSchema("a/msg/B", "ros2msg", "int8 x\n"), 1);
    ASSERT_EQ(w.AddChannel(1, "rt/x", "cdr"), 1);
    const uint8_t payload[] = {0xAA, 0xBB};
    ASSERT_TRUE(w.WriteMessage(1, 7, 100, 90, payload, 2));
    ASSERT_TRUE(w.Close()) << w.error();
  }
  const std::vector<uint8_t> got = ReadAll(path);

  Bytes e;
  e.raw({0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'});
  e.record(0x01, Bytes().str("ros2").str("t"));  // Header
  const Bytes schema = Bytes().u16(1).str("a/msg/B").str("ros2msg").str("int8 x\n");
  const Bytes channel = Bytes().u16(1).u16(1).str("rt/x").str("cdr").u32(0);  // empty map
  e.record(0x03, schema);
  e.record(0x04, channel);
  e.record(0x05, Bytes().u16(1).u32(7).u64(100).u64(90).raw({0xAA, 0xBB}));  // Message
  const uint32_t data_crc = Crc32(e.b.data(), e.b.size());
  e.record(0x0F, Bytes().u32(data_crc));  // DataEnd
  const uint64_t summary_start = e.b.size();
  const uint64_t schema_group = e.b.size();
  e.record(0x03, schema);
  const uint64_t channel_group = e.b.size();
  e.record(0x04, channel);
  const uint64_t stats_group = e.b.size();
  // Statistics: 1 message, 1 schema, 1 channel, 0 attachments, 0 metadata, 0 chunks, 100..100,
  // channel_message_counts {1: 1} (10 bytes).
  e.record(
      0x0B,
      Bytes().u64(1).u16(1).u32(1).u32(0).u32(0).u32(0).u64(100).u64(100).u32(10).u16(1).u64(1));
  const uint64_t summary_offset_start = e.b.size();
  e.record(0x0E, Bytes().u8(0x03).u64(schema_group).u64(channel_group - schema_group));
  e.record(0x0E, Bytes().u8(0x04).u64(channel_group).u64(stats_group - channel_group));
  e.record(0x0E, Bytes().u8(0x0B).u64(stats_group).u64(summary_offset_start - stats_group));
  e.u8(0x02).u64(20).u64(summary_start).u64(summary_offset_start);  // Footer
  e.u32(Crc32(e.b.data() + summary_start, e.b.size() - summary_start));
  e.raw({0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'});

  ASSERT_EQ(got.size(), e.b.size());
  for (size_t i = 0; i < got.size(); ++i)
    ASSERT_EQ(got[i], e.b[i]) << "first difference at byte " << i;

  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  EXPECT_TRUE(r.Verify()) << r.error();
  std::filesystem::remove(path);
}

TEST(McapGolden, ChunkedFileHasTheSpecRecordOrder) {
  const std::string path = TempPath("chunked");
  {
    McapWriter w;
    McapWriterOptions o;
    o.compression = Compression::kZstd;
    ASSERT_TRUE(w.Open(path, o));
    const uint16_t s = w.AddSchema("a/msg/B", "ros2msg", "int8 x\n");
    const uint16_t c1 = w.AddChannel(s, "rt/x", "cdr");
    const uint16_t c2 = w.AddChannel(s, "rt/y", "cdr");
    const uint8_t p[] = {1, 2, 3};
    ASSERT_TRUE(w.WriteMessage(c1, 0, 10, 10, p, 3));
    ASSERT_TRUE(w.WriteMessage(c2, 0, 20, 20, p, 3));
    ASSERT_TRUE(w.WriteMessage(c1, 1, 30, 30, p, 3));
    ASSERT_TRUE(w.Close()) << w.error();
  }
  const std::vector<uint8_t> f = ReadAll(path);
  ASSERT_GT(f.size(), 16u);
  ASSERT_EQ(std::memcmp(f.data(), "\x89MCAP0\r\n", 8), 0);
  ASSERT_EQ(std::memcmp(f.data() + f.size() - 8, "\x89MCAP0\r\n", 8), 0);
  std::vector<int> ops;
  std::vector<size_t> starts;
  size_t pos = 8;
  while (pos + 9 <= f.size() - 8) {
    uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<uint64_t>(f[pos + 1 + i]) << (8 * i);
    ops.push_back(f[pos]);
    starts.push_back(pos);
    pos += 9 + len;
  }
  ASSERT_EQ(pos, f.size() - 8) << "records must tile the file exactly";
  // Header, Chunk, one Message Index per channel, DataEnd, summary grouped by opcode
  // (Schema, Channel, Statistics, Chunk Index), one Summary Offset per group, Footer.
  const std::vector<int> want = {0x01, 0x06, 0x07, 0x07, 0x0F, 0x03, 0x04, 0x04,
                                 0x0B, 0x08, 0x0E, 0x0E, 0x0E, 0x0E, 0x02};
  EXPECT_EQ(ops, want);
  // Chunk: start/end log time 10/30, compression "zstd".
  const size_t chunk = starts[1] + 9;
  uint64_t start_time = 0, end_time = 0;
  for (int i = 0; i < 8; ++i) start_time |= static_cast<uint64_t>(f[chunk + i]) << (8 * i);
  for (int i = 0; i < 8; ++i) end_time |= static_cast<uint64_t>(f[chunk + 8 + i]) << (8 * i);
  EXPECT_EQ(start_time, 10u);
  EXPECT_EQ(end_time, 30u);
  // then uncompressed_size (8), uncompressed_crc (4), compression as a uint32-prefixed string.
  EXPECT_EQ(f[chunk + 28], 4);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&f[chunk + 32]), 4), "zstd");
  // Message Index for channel 1: two (log_time, offset) tuples = 32 bytes.
  const size_t mi = starts[2] + 9;
  EXPECT_EQ(f[mi] | f[mi + 1] << 8, 1);
  EXPECT_EQ(f[mi + 2], 32);
  // Footer's summary_start points at the first Schema record of the summary.
  uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i)
    summary_start |= static_cast<uint64_t>(f[starts.back() + 9 + i]) << (8 * i);
  EXPECT_EQ(summary_start, starts[5]);

  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  EXPECT_TRUE(r.Verify()) << r.error();
  std::vector<uint64_t> times;
  ASSERT_TRUE(r.ReadMessages([&](const McapMessageView& m) {
    times.push_back(m.log_time);
    return true;
  }));
  EXPECT_EQ(times, (std::vector<uint64_t>{10, 20, 30}));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace coopnav::recording
