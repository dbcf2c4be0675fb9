// Writes the seed corpus of every harness (fuzz/corpus/<harness>/) from our own writers: CDR
// from transport::SerializeCdr, recordings from recording::McapWriter, the shipped coopnavd.yaml
// and robot profiles, and maps in each PGM flavour the loader accepts. Seeds are valid inputs,
// so the fuzzer starts from the deep paths instead of having to discover the formats.
//
//   fuzz_make_corpus OUT_DIR     (scripts/fuzz --seed runs it into fuzz/corpus)
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/messages.h"
#include "recording/mcap_writer.h"
#include "recording/ros2_schemas.h"
#include "tests/testing/sample_messages.h"
#include "transport/typed.h"

namespace coopnav::fuzz {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

void Write(const fs::path& path, const Bytes& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

Bytes FromString(const std::string& s) { return Bytes(s.begin(), s.end()); }

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// One record of the record format in fuzz/fuzz_input.h.
void AppendRecord(uint8_t tag, const Bytes& payload, Bytes* out) {
  if (payload.size() > 0xffff) {
    std::fprintf(stderr, "seed record of %zu bytes is too long\n", payload.size());
    std::exit(1);
  }
  out->push_back(tag);
  out->push_back(static_cast<uint8_t>(payload.size() & 0xff));
  out->push_back(static_cast<uint8_t>(payload.size() >> 8));
  out->insert(out->end(), payload.begin(), payload.end());
}

template <typename Msg>
Bytes Cdr(const Msg& msg) {
  Bytes b;
  if (!transport::SerializeCdr(msg, &b)) {
    std::fprintf(stderr, "SerializeCdr failed\n");
    std::exit(1);
  }
  return b;
}

// Tags as in fuzz/cdr_fuzzer.cc.
enum Tag : uint8_t { kOdometry, kScan, kTracks, kGoal, kCancel, kMap, kPath, kTwist, kTwistStamped, kPlan, kStatus };

void CdrCorpus(const fs::path& dir) {
  using namespace coopnav::testing;
  const auto one = [&](const char* name, uint8_t tag, const Bytes& payload) {
    Bytes b;
    AppendRecord(tag, payload, &b);
    Write(dir / name, b);
  };
  one("odometry", kOdometry, Cdr(MakeOdometry()));
  one("scan", kScan, Cdr(MakeScan(360)));
  one("tracks", kTracks, Cdr(MakeTrackedHumans(5)));
  one("goal", kGoal, Cdr(MakePoseStamped()));
  one("cancel", kCancel, Cdr(MakePoseStamped(3)));
  one("map", kMap, Cdr(MakeGrid(40, 30)));
  one("path", kPath, Cdr(MakePath(20)));
  one("twist", kTwist, Cdr(TwistMsg{{0.4, 0.0, 0.2}}));
  one("twist_stamped", kTwistStamped, Cdr(TwistStampedMsg{MakeHeader(1), {0.4, 0.1, -0.2}}));
  one("plan", kPlan, Cdr(MakePlan(10, 2)));
  one("status", kStatus, Cdr(MakeStatus()));

  // A session as the daemon sees it: map, odometry at the scan's stamps, people, a scan placed
  // with that odometry, a goal, a person's external path, more odometry, a cancel.
  Bytes session;
  OccupancyGridMsg map = MakeGrid(60, 60);
  map.origin = {0.0, 0.0, 0.0};
  AppendRecord(kMap, Cdr(map), &session);
  for (int i = 0; i < 4; ++i) {
    OdometryMsg o = MakeOdometry(i * 50'000'000);
    o.header.frame_id = "map";
    o.pose = {1.5 + 0.05 * i, 1.5, 0.1};
    AppendRecord(kOdometry, Cdr(o), &session);
  }
  TrackedHumansMsg people = MakeTrackedHumans(3, 60'000'000);
  AppendRecord(kTracks, Cdr(people), &session);
  LaserScanMsg scan = MakeScan(180, 100'000'000);
  scan.time_increment_s = 0.0f;
  AppendRecord(kScan, Cdr(scan), &session);
  PoseStampedMsg goal = MakePoseStamped(120'000'000);
  goal.pose = {2.5, 2.0, 0.0};
  AppendRecord(kGoal, Cdr(goal), &session);
  AppendRecord(kPath, Cdr(MakePath(10, 130'000'000)), &session);
  AppendRecord(kTracks, Cdr(MakeTrackedHumans(3, 150'000'000)), &session);
  AppendRecord(kCancel, Cdr(goal), &session);
  Write(dir / "session", session);
}

void ConfigCorpus(const fs::path& dir) {
  const fs::path config = fs::path(COOPNAV_SOURCE_DIR) / "config";
  const std::string shipped = ReadText(config / "coopnavd.yaml");
  Write(dir / "coopnavd.yaml", FromString(shipped));
  for (const char* robot : {"diff_drive", "pepper"}) {
    std::string text = shipped;
    const std::string from = "profile: pr2", to = std::string("profile: ") + robot;
    if (const size_t at = text.find(from); at != std::string::npos) text.replace(at, from.size(), to);
    Write(dir / (std::string("coopnavd_") + robot + ".yaml"), FromString(text));
  }
  // The robot profiles on their own (their reader runs from coopnavd.yaml too; as a root they
  // exercise the error paths of the daemon sections).
  for (const auto& entry : fs::directory_iterator(config / "robots")) {
    Write(dir / ("robot_" + entry.path().filename().string()), FromString(ReadText(entry.path())));
  }
}

Bytes Pgm(const std::string& magic, uint32_t w, uint32_t h, uint32_t maxval) {
  std::string header = magic + "\n# coopnav seed\n" + std::to_string(w) + " " + std::to_string(h) +
                       "\n" + std::to_string(maxval) + "\n";
  Bytes b = FromString(header);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const uint32_t v = (x == 0 || y == 0 || x + 1 == w || y + 1 == h) ? 0 : (x * 37 + y) % (maxval + 1);
      if (magic == "P2") {
        const std::string s = std::to_string(v) + ((x + 1 == w) ? "\n" : " ");
        b.insert(b.end(), s.begin(), s.end());
      } else if (maxval > 255) {
        b.push_back(static_cast<uint8_t>(v >> 8));
        b.push_back(static_cast<uint8_t>(v & 0xff));
      } else {
        b.push_back(static_cast<uint8_t>(v));
      }
    }
  }
  return b;
}

void MapCorpus(const fs::path& dir) {
  struct Seed {
    const char* name;
    const char* mode;  // "" = key absent (trinary)
    int negate;
    Bytes image;
  };
  const Seed seeds[] = {
      {"p5_trinary", "", 0, Pgm("P5", 12, 9, 255)},
      {"p5_scale_negate", "scale", 1, Pgm("P5", 7, 5, 255)},
      {"p5_16bit_raw", "raw", 0, Pgm("P5", 6, 4, 1000)},
      {"p2_trinary", "trinary", 0, Pgm("P2", 5, 3, 15)},
  };
  for (const Seed& s : seeds) {
    std::string yaml = "image: map.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: " +
                       std::to_string(s.negate) +
                       "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    if (*s.mode != '\0') yaml += std::string("mode: ") + s.mode + "\n";
    Bytes b;
    AppendRecord(0, FromString(yaml), &b);
    AppendRecord(1, s.image, &b);
    Write(dir / s.name, b);
  }
}

// A recording of odometry, commands and people. With `full_schemas` the channels carry the real
// ROS 2 message definitions (several kB each); otherwise one-line stand-ins, which keep the
// seed small (fast to mutate) while exercising the same record structure.
void McapSeed(const fs::path& path, const recording::McapWriterOptions& options, bool full_schemas,
              uint32_t messages) {
  using namespace coopnav::testing;
  recording::McapWriter writer;
  const fs::path tmp = path.string() + ".tmp";
  fs::create_directories(path.parent_path());
  if (!writer.Open(tmp.string(), options)) {
    std::fprintf(stderr, "%s\n", writer.error().c_str());
    std::exit(1);
  }
  std::string text, error;
  const auto add = [&](const char* ros2_type, const char* topic) {
    if (!full_schemas) {
      text = "float64 x";
    } else if (!recording::Ros2MsgDefinition(ros2_type, &text, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      std::exit(1);
    }
    const uint16_t schema = writer.AddSchema(ros2_type, "ros2msg", text);
    return writer.AddChannel(schema, topic, "cdr", {{"offered_qos_profiles", ""}});
  };
  const uint16_t odom = add("nav_msgs/msg/Odometry", "/odom");
  const uint16_t twist = add("geometry_msgs/msg/Twist", "/cmd_vel");
  const uint16_t tracks = add("coopnav_msgs/msg/TrackedHumans", "/humans/tracks");
  for (uint32_t i = 0; i < messages; ++i) {
    const uint64_t t = 1'700'000'000'000'000'000ull + i * 20'000'000ull;
    const Bytes o = Cdr(MakeOdometry(static_cast<int>(i)));
    writer.WriteMessage(odom, i, t, t, o.data(), o.size());
    const Bytes v = Cdr(TwistMsg{{0.1 * i, 0.0, 0.01}});
    writer.WriteMessage(twist, i, t + 5, t + 5, v.data(), v.size());
    // Out of log-time order on purpose: readers sort.
    const Bytes h = Cdr(MakeTrackedHumans(1, static_cast<int>(i)));
    writer.WriteMessage(tracks, i, t - 3, t - 3, h.data(), h.size());
  }
  if (!writer.Close()) {
    std::fprintf(stderr, "%s\n", writer.error().c_str());
    std::exit(1);
  }
  fs::rename(tmp, path);
}

void McapCorpus(const fs::path& dir) {
  recording::McapWriterOptions o;
  o.chunk_size_bytes = 600;  // several chunks, so the indexes matter
  o.compression = recording::Compression::kZstd;
  McapSeed(dir / "chunked_zstd", o, false, 3);
  McapSeed(dir / "ros2_schemas_zstd", o, true, 2);
  o.compression = recording::Compression::kLz4;
  McapSeed(dir / "chunked_lz4", o, false, 3);
  o.compression = recording::Compression::kNone;
  McapSeed(dir / "chunked_none", o, false, 3);
  o.chunked = false;
  McapSeed(dir / "unchunked", o, false, 2);
}

}  // namespace
}  // namespace coopnav::fuzz

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: %s OUT_DIR\nwrites OUT_DIR/{cdr,config,map,mcap}/ seed inputs\n",
                 argv[0]);
    return argc == 2 ? 0 : 2;
  }
  const std::filesystem::path out(argv[1]);
  coopnav::fuzz::CdrCorpus(out / "cdr");
  coopnav::fuzz::ConfigCorpus(out / "config");
  coopnav::fuzz::MapCorpus(out / "map");
  coopnav::fuzz::McapCorpus(out / "mcap");
  std::printf("seed corpus written to %s\n", argv[1]);
  return 0;
}
