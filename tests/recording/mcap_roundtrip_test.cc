// Writer -> reader round trips over every compression, chunked and not; ranged reads through
// the indexes; corrupted and truncated files rejected with errors, and recovered when asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"

namespace coopnav::recording {
namespace {

struct Sent {
  std::string topic;
  uint32_t sequence;
  uint64_t log_time;
  uint64_t publish_time;
  std::vector<uint8_t> data;
};

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_" + name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

// Where message `m`'s payload sits in an uncompressed file (to corrupt payload bytes only).
size_t PayloadOffset(const std::vector<uint8_t>& file, const Sent& m) {
  auto it = std::search(file.begin(), file.end(), m.data.begin(), m.data.begin() + 32);
  EXPECT_NE(it, file.end());
  return static_cast<size_t>(it - file.begin()) + 10;
}

// The first message from index `from` on whose payload is long enough to find in the file.
const Sent& Big(const std::vector<Sent>& messages, size_t from) {
  while (messages[from].data.size() < 64) ++from;
  return messages[from];
}

std::vector<uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::vector<uint8_t>& bytes, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

// Three topics at different rates over 10 s, log times jittered so they arrive slightly out of
// order (as from several reader threads), payload sizes varying from 0 to a few kB.
std::vector<Sent> MakeMessages() {
  std::mt19937 rng(42);
  std::vector<Sent> out;
  const uint64_t t0 = 1'700'000'000'000'000'000ull;
  // 20 ms steps: odom every step (50 Hz), scan 4 steps in 5 (40 Hz), tracks 1 in 5 (10 Hz).
  for (int step = 0; step < 500; ++step) {
    for (const std::string topic : {"rt/scan", "rt/odom", "rt/humans/tracks"}) {
      if (topic == "rt/scan" && step % 5 == 4) continue;
      if (topic == "rt/humans/tracks" && step % 5 != 0) continue;
      Sent s;
      s.topic = topic;
      s.sequence = static_cast<uint32_t>(out.size());
      s.log_time = t0 + static_cast<uint64_t>(step) * 20'000'000ull + rng() % 3'000'000ull;
      s.publish_time = s.log_time - 1'000'000ull;
      s.data.resize(rng() % 3000);
      for (auto& b : s.data) b = static_cast<uint8_t>(rng());
      out.push_back(std::move(s));
    }
  }
  return out;
}

bool WriteFile(const std::string& path, const McapWriterOptions& options,
               const std::vector<Sent>& messages) {
  McapWriter w;
  if (!w.Open(path, options)) return false;
  std::map<std::string, uint16_t> channel;
  const uint16_t schema = w.AddSchema("test_msgs/msg/Blob", "ros2msg", "uint8[] data\n");
  for (const auto& m : messages) {
    if (!channel.contains(m.topic))
      channel[m.topic] = w.AddChannel(schema, m.topic, "cdr", {{"k", "v"}});
    if (!w.WriteMessage(channel[m.topic], m.sequence, m.log_time, m.publish_time, m.data.data(),
                        m.data.size())) {
      return false;
    }
  }
  return w.Close();
}

std::vector<Sent> ReadBack(McapReader* r, const McapReadRange& range = {}) {
  std::vector<Sent> got;
  EXPECT_TRUE(r->ReadMessages(range, [&](const McapMessageView& m) {
    got.push_back({m.channel->topic, m.sequence, m.log_time, m.publish_time,
                   std::vector<uint8_t>(m.data.begin(), m.data.end())});
    return true;
  })) << r->error();
  return got;
}

// What a correct reader returns: the matching messages, sorted by log time (stable).
std::vector<Sent> Expected(std::vector<Sent> all, const McapReadRange& range = {}) {
  std::vector<Sent> out;
  for (auto& m : all) {
    const bool topic_ok =
        range.topics.empty() ||
        std::find(range.topics.begin(), range.topics.end(), m.topic) != range.topics.end();
    if (topic_ok && m.log_time >= range.start_time && m.log_time < range.end_time) out.push_back(m);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Sent& a, const Sent& b) { return a.log_time < b.log_time; });
  return out;
}

void ExpectSame(const std::vector<Sent>& got, const std::vector<Sent>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].log_time, want[i].log_time) << i;
    ASSERT_EQ(got[i].sequence, want[i].sequence) << i;
    ASSERT_EQ(got[i].topic, want[i].topic) << i;
    ASSERT_EQ(got[i].publish_time, want[i].publish_time) << i;
    ASSERT_EQ(got[i].data, want[i].data) << i;
  }
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<Compression, bool>> {};

TEST_P(RoundTrip, EveryMessageBackInLogTimeOrderWithIndexesAndCrcs) {
  const auto [compression, chunked] = GetParam();
  const auto messages = MakeMessages();
  const std::string path = TempPath("roundtrip");
  McapWriterOptions o;
  o.compression = compression;
  o.chunked = chunked;
  o.chunk_size_bytes = 64 * 1024;  // many chunks
  ASSERT_TRUE(WriteFile(path, o, messages));

  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  EXPECT_EQ(r.header().profile, "ros2");
  EXPECT_EQ(r.indexed(), chunked);
  ASSERT_EQ(r.channels().size(), 3u);
  ASSERT_EQ(r.schemas().size(), 1u);
  EXPECT_EQ(r.channels().begin()->second.metadata.at("k"), "v");
  EXPECT_EQ(r.statistics().message_count, messages.size());
  EXPECT_EQ(r.statistics().channel_count, 3u);
  if (chunked) {
    EXPECT_GT(r.statistics().chunk_count, 10u);
    EXPECT_EQ(r.chunk_indexes().size(), r.statistics().chunk_count);
  }
  uint64_t first = UINT64_MAX, last = 0;
  for (const auto& m : messages)
    first = std::min(first, m.log_time), last = std::max(last, m.log_time);
  EXPECT_EQ(r.statistics().message_start_time, first);
  EXPECT_EQ(r.statistics().message_end_time, last);
  EXPECT_TRUE(r.Verify()) << r.error();

  ExpectSame(ReadBack(&r), Expected(messages));

  // By topic and time range: 2 s out of 10 s of the 10 Hz topic.
  McapReadRange range;
  range.topics = {"rt/humans/tracks"};
  range.start_time = first + 4'000'000'000ull;
  range.end_time = first + 6'000'000'000ull;
  const uint64_t before = r.chunks_decompressed();
  const auto ranged = ReadBack(&r, range);
  ExpectSame(ranged, Expected(messages, range));
  EXPECT_NEAR(static_cast<double>(ranged.size()), 20.0, 2.0);
  if (chunked) {
    // The indexes let the reader skip the other 80 % of the file.
    EXPECT_LT(r.chunks_decompressed() - before, r.chunk_indexes().size() / 3);
  }
  // Two topics, open-ended range.
  range.topics = {"rt/scan", "rt/odom"};
  range.end_time = UINT64_MAX;
  ExpectSame(ReadBack(&r, range), Expected(messages, range));
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    AllLayouts, RoundTrip,
    ::testing::Combine(::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4),
                       ::testing::Bool()));

TEST(McapReader, EmptyRecordingOpensWithNoMessages) {
  const std::string path = TempPath("empty");
  ASSERT_TRUE(WriteFile(path, {}, {}));
  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  EXPECT_EQ(r.statistics().message_count, 0u);
  EXPECT_TRUE(ReadBack(&r).empty());
  EXPECT_TRUE(r.Verify()) << r.error();
  std::remove(path.c_str());
}

TEST(McapReader, StopsEarlyWhenTheVisitorSaysSo) {
  const std::string path = TempPath("early");
  const auto messages = MakeMessages();
  ASSERT_TRUE(WriteFile(path, {}, messages));
  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  int n = 0;
  EXPECT_TRUE(r.ReadMessages([&](const McapMessageView&) { return ++n < 7; }));
  EXPECT_EQ(n, 7);
  std::remove(path.c_str());
}

TEST(McapReader, ChunkCrcMismatchIsDetected) {
  const std::string path = TempPath("chunkcrc");
  const auto messages = MakeMessages();
  McapWriterOptions o;
  o.compression = Compression::kNone;  // so a flipped byte reaches the CRC, not the decompressor
  ASSERT_TRUE(WriteFile(path, o, messages));
  auto bytes = ReadAll(path);
  bytes[PayloadOffset(bytes, Big(messages, 100))] ^= 0x5A;
  WriteAll(path, bytes, bytes.size());
  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();  // summary intact
  EXPECT_FALSE(r.ReadMessages([](const McapMessageView&) { return true; }));
  EXPECT_NE(r.error().find("chunk CRC mismatch"), std::string::npos) << r.error();
  EXPECT_FALSE(r.Verify());
  std::remove(path.c_str());
}

TEST(McapReader, DataSectionCrcMismatchIsDetectedByVerify) {
  const std::string path = TempPath("datacrc");
  McapWriterOptions o;
  o.chunked = false;
  const auto messages = MakeMessages();
  ASSERT_TRUE(WriteFile(path, o, messages));
  auto bytes = ReadAll(path);
  bytes[PayloadOffset(bytes, Big(messages, 300))] ^= 0x01;
  WriteAll(path, bytes, bytes.size());
  McapReader r;
  ASSERT_TRUE(r.Open(path)) << r.error();
  EXPECT_FALSE(r.Verify());
  EXPECT_NE(r.error().find("data section CRC mismatch"), std::string::npos) << r.error();
  std::remove(path.c_str());
}

TEST(McapReader, SummaryCrcMismatchRejectsTheFile) {
  const std::string path = TempPath("summarycrc");
  ASSERT_TRUE(WriteFile(path, {}, MakeMessages()));
  auto bytes = ReadAll(path);
  // Inside the summary: the last Chunk Index / Summary Offset records sit before the footer.
  bytes[bytes.size() - 8 - 29 - 30] ^= 0x10;
  WriteAll(path, bytes, bytes.size());
  McapReader r;
  EXPECT_FALSE(r.Open(path));
  EXPECT_NE(r.error().find("summary CRC mismatch"), std::string::npos) << r.error();
  std::remove(path.c_str());
}

TEST(McapReader, NotAnMcapFile) {
  const std::string path = TempPath("notmcap");
  std::vector<uint8_t> junk(100, 'x');
  WriteAll(path, junk, junk.size());
  McapReader r;
  EXPECT_FALSE(r.Open(path));
  EXPECT_NE(r.error().find("not an MCAP file"), std::string::npos) << r.error();
  McapReader missing;
  EXPECT_FALSE(missing.Open(path + ".does_not_exist"));
  EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
  std::remove(path.c_str());
}

TEST(McapReader, TruncatedFilesAreRejectedAndRecoverTheirReadablePrefix) {
  const std::string full = TempPath("full");
  const std::string cut = TempPath("cut");
  const auto messages = MakeMessages();
  McapWriterOptions o;
  o.compression = Compression::kLz4;
  o.chunk_size_bytes = 32 * 1024;
  ASSERT_TRUE(WriteFile(full, o, messages));
  const auto bytes = ReadAll(full);
  std::map<uint32_t, const Sent*> by_sequence;
  for (const auto& m : messages) by_sequence[m.sequence] = &m;

  size_t best_recovered = 0;
  for (size_t len :
       {size_t{0}, size_t{5}, size_t{8}, size_t{20}, bytes.size() / 10, bytes.size() / 2,
        bytes.size() * 9 / 10, bytes.size() - 40, bytes.size() - 1}) {
    WriteAll(cut, bytes, len);
    McapReader strict;
    EXPECT_FALSE(strict.Open(cut)) << "cut at " << len;
    EXPECT_FALSE(strict.error().empty());

    McapReader lenient;
    if (!lenient.Open(cut, {.recover = true}))
      continue;  // nothing readable: too short for a header
    EXPECT_TRUE(lenient.recovered());
    EXPECT_FALSE(lenient.recovery_note().empty());
    // Whatever comes back is real: each message equals the one written with its sequence.
    const auto got = ReadBack(&lenient);
    for (const auto& g : got) {
      ASSERT_TRUE(by_sequence.contains(g.sequence));
      EXPECT_EQ(g.data, by_sequence[g.sequence]->data);
      EXPECT_EQ(g.log_time, by_sequence[g.sequence]->log_time);
    }
    EXPECT_EQ(lenient.statistics().message_count, got.size());
    if (len == bytes.size() / 2) {
      EXPECT_GT(got.size(), messages.size() / 3) << "half the file should give back ~half";
    }
    best_recovered = std::max(best_recovered, got.size());
  }
  // Cutting only the footer loses no message.
  EXPECT_EQ(best_recovered, messages.size());
  std::remove(full.c_str());
  std::remove(cut.c_str());
}

// A small fuzz: random byte flips and cuts never crash the reader; whatever it accepts reads.
TEST(McapReader, RandomCorruptionNeverCrashes) {
  const std::string full = TempPath("fuzzsrc");
  const std::string bad = TempPath("fuzz");
  const auto all = MakeMessages();
  const std::vector<Sent> few(all.begin(), all.begin() + 60);
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    McapWriterOptions o;
    o.compression = c;
    o.chunk_size_bytes = 8 * 1024;
    ASSERT_TRUE(WriteFile(full, o, few));
    const auto bytes = ReadAll(full);
    std::mt19937 rng(7);
    for (int iter = 0; iter < 300; ++iter) {
      auto b = bytes;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<uint8_t>(rng());
      const size_t len = rng() % 4 == 0 ? rng() % b.size() : b.size();
      WriteAll(bad, b, len);
      for (bool recover : {false, true}) {
        McapReader r;
        if (!r.Open(bad, {.recover = recover})) {
          EXPECT_FALSE(r.error().empty());
          continue;
        }
        const bool ok = r.ReadMessages([&](const McapMessageView& m) {
          EXPECT_NE(m.channel, nullptr);
          return true;
        });
        if (!ok) {
          EXPECT_FALSE(r.error().empty());
        }
        if (!r.Verify()) {
          EXPECT_FALSE(r.error().empty());
        }
      }
    }
  }
  std::remove(full.c_str());
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace coopnav::recording
