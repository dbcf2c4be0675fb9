// The ETH/UCY importer: exact on synthetic walkers, and on a real file (students003) the
// recording the `coopnav import-crowd` command writes has the file's people, duration and the
// walking speeds the data set is known for; `coopnav info` reports it.
#include "tools/coopnav/crowd_import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "recording/mcap_reader.h"
#include "transport/typed.h"

namespace coopnav::tools {
namespace {

const std::string kCoopnav = std::string(COOPNAV_BIN_DIR) + "/coopnav";

std::string TempPath(const std::string& name, const std::string& ext) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_crowd_" + name + "_" + std::to_string(::getpid()) + ext))
      .string();
}

// Runs a command; returns its exit status and stdout.
int RunCommand(const std::string& command, std::string* out = nullptr) {
  FILE* p = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) {
    if (out != nullptr) out->append(buf, n);
  }
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(InterpolateCrowd, StraightWalkerIsExactAtAnyRate) {
  // 1.2 m/s along +x, then the same walker rotated by 90 degrees and offset.
  CrowdTracks tracks;
  for (int k = 0; k <= 10; ++k) tracks[7].push_back({0.4 * k, 1.0 + 0.48 * k, 2.0});
  CrowdImportOptions o;
  o.rate_hz = 25.0;
  o.start_time_ns = 5'000'000'000;
  const auto msgs = InterpolateCrowd(tracks, o);
  ASSERT_EQ(msgs.size(), 101u);  // 4 s at 25 Hz, both ends included
  EXPECT_EQ(msgs.front().header.stamp.ns, 5'000'000'000);
  EXPECT_EQ(msgs.back().header.stamp.ns, 9'000'000'000);
  for (size_t n = 0; n < msgs.size(); ++n) {
    ASSERT_EQ(msgs[n].humans.size(), 1u);
    const auto& h = msgs[n].humans[0];
    EXPECT_EQ(h.id, 7u);
    EXPECT_NEAR(h.pose.x, 1.0 + 1.2 * 0.04 * static_cast<double>(n), 1e-9);
    EXPECT_NEAR(h.pose.y, 2.0, 1e-12);
    EXPECT_NEAR(h.velocity.vx, 1.2, 1e-9);
    EXPECT_NEAR(h.velocity.vy, 0.0, 1e-12);
    EXPECT_NEAR(h.pose.theta, 0.0, 1e-12);
    EXPECT_NEAR(h.velocity.omega, 0.0, 1e-9);
  }
  o.rotate_rad = M_PI / 2;
  o.offset_x_m = 10.0;
  o.offset_y_m = -1.0;
  const auto rotated = InterpolateCrowd(tracks, o);
  const auto& h = rotated[50].humans[0];  // t = 2 s: x = 3.4, y = 2 before the transform
  EXPECT_NEAR(h.pose.x, 10.0 - 2.0, 1e-9);
  EXPECT_NEAR(h.pose.y, -1.0 + 3.4, 1e-9);
  EXPECT_NEAR(h.velocity.vx, 0.0, 1e-9);
  EXPECT_NEAR(h.velocity.vy, 1.2, 1e-9);
  EXPECT_NEAR(h.pose.theta, M_PI / 2, 1e-9);
}

TEST(InterpolateCrowd, CircleWalkerHasSmoothSpeedAndYawRate) {
  // A person on a 3 m circle at 1 rad/3 s: speed 1 m/s, yaw rate 1/3 rad/s.
  CrowdTracks tracks;
  const double w = 1.0 / 3.0;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.4 * k;
    tracks[1].push_back({t, 3.0 * std::cos(w * t), 3.0 * std::sin(w * t)});
  }
  const auto msgs = InterpolateCrowd(tracks, {});
  // Away from the one-sided ends, within a few per cent of the true values.
  for (size_t n = 10; n + 10 < msgs.size(); ++n) {
    const auto& h = msgs[n].humans.at(0);
    EXPECT_NEAR(std::hypot(h.velocity.vx, h.velocity.vy), 1.0, 0.02) << n;
    EXPECT_NEAR(h.velocity.omega, w, 0.02) << n;
    EXPECT_NEAR(std::hypot(h.pose.x, h.pose.y), 3.0, 0.005) << n;
  }
}

TEST(InterpolateCrowd, GapsSplitTracksInsteadOfInventingMotion) {
  CrowdTracks tracks;
  for (int k = 0; k < 5; ++k) tracks[3].push_back({0.4 * k, 0.5 * k, 0.0});
  for (int k = 20; k < 25; ++k) tracks[3].push_back({0.4 * k, 0.5 * k, 0.0});
  const auto msgs = InterpolateCrowd(tracks, {});
  size_t present = 0;
  for (const auto& m : msgs) present += m.humans.size();
  // Two 1.6 s pieces at 10 Hz (17 samples each); nothing during the 6.4 s gap.
  EXPECT_EQ(present, 34u);
}

TEST(ParseCrowdFile, RejectsMalformedLines) {
  const std::string path = TempPath("bad", ".txt");
  std::ofstream(path) << "0\t1\t2.0\t3.0\n10\t1\tnot_a_number\t3.0\n";
  CrowdTracks tracks;
  std::string error;
  EXPECT_FALSE(ParseCrowdFile(path, 0.4, &tracks, &error));
  EXPECT_NE(error.find(":2:"), std::string::npos) << error;
  std::filesystem::remove(path);
}

TEST(ImportCrowdCommand, Students003HasItsPeopleDurationAndWalkingSpeeds) {
  const std::string input = std::string(COOPNAV_SHARED_DIR) + "/data/pedestrians/students003.txt";
  ASSERT_TRUE(std::filesystem::exists(input)) << input;
  const std::string out = TempPath("students003", ".mcap");
  ASSERT_EQ(RunCommand(kCoopnav + " import-crowd " + input + " --out " + out), 0);

  recording::McapReader reader;
  ASSERT_TRUE(reader.Open(out)) << reader.error();
  ASSERT_TRUE(reader.Verify()) << reader.error();
  ASSERT_EQ(reader.channels().size(), 1u);
  const auto& channel = reader.channels().begin()->second;
  EXPECT_EQ(channel.topic, "rt/humans/tracks");
  EXPECT_EQ(channel.message_encoding, "cdr");
  EXPECT_EQ(reader.SchemaOf(channel)->name, "coopnav_msgs/msg/TrackedHumans");
  EXPECT_EQ(reader.SchemaOf(channel)->encoding, "ros2msg");

  // students003: frames 0..5400 every 10 frames (0.4 s) -> 216 s; at 10 Hz 2161 messages.
  EXPECT_EQ(reader.statistics().message_count, 2161u);
  EXPECT_NEAR(static_cast<double>(reader.statistics().message_end_time -
                                  reader.statistics().message_start_time) *
                  1e-9,
              216.0, 1e-6);
  std::set<uint64_t> people;
  std::vector<double> speeds;
  size_t max_in_scene = 0;
  uint64_t previous_stamp = 0;
  ASSERT_TRUE(reader.ReadMessages([&](const recording::McapMessageView& m) {
    TrackedHumansMsg msg;
    EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &msg));
    EXPECT_EQ(static_cast<uint64_t>(msg.header.stamp.ns), m.log_time);
    EXPECT_EQ(msg.header.frame_id, "map");
    if (previous_stamp != 0) {
      EXPECT_EQ(m.log_time - previous_stamp, 100'000'000u);
    }
    previous_stamp = m.log_time;
    max_in_scene = std::max(max_in_scene, msg.humans.size());
    for (const auto& h : msg.humans) {
      people.insert(h.id);
      speeds.push_back(std::hypot(h.velocity.vx, h.velocity.vy));
    }
    return true;
  }));
  // 434 distinct pedestrian ids in the file (counted with awk over column 2).
  EXPECT_EQ(people.size(), 434u);
  EXPECT_GT(max_in_scene, 30u);  // a dense scene: students crossing a square
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(speeds.size() / 2),
                   speeds.end());
  const double median = speeds[speeds.size() / 2];
  EXPECT_GT(median, 0.5);
  EXPECT_LT(median, 1.3);

  // info reports the same.
  std::string info;
  ASSERT_EQ(RunCommand(kCoopnav + " info " + out, &info), 0);
  EXPECT_NE(info.find("Topic: rt/humans/tracks | Type: coopnav_msgs/msg/TrackedHumans | Count: "
                      "2161 | Rate: 10.00 Hz"),
            std::string::npos)
      << info;
  EXPECT_NE(info.find("Duration:          216.000 s"), std::string::npos) << info;
  std::filesystem::remove(out);
}

TEST(CoopnavCommand, EverySubcommandHasHelp) {
  std::string top;
  ASSERT_EQ(RunCommand(kCoopnav + " --help", &top), 0);
  for (const char* sub : {"info", "import-crowd", "record", "replay"}) {
    EXPECT_NE(top.find(sub), std::string::npos) << sub;
    std::string help;
    EXPECT_EQ(RunCommand(kCoopnav + " " + sub + " --help", &help), 0) << sub;
    EXPECT_NE(help.find("--help"), std::string::npos) << sub;
  }
  EXPECT_NE(RunCommand(kCoopnav + " info /nonexistent.mcap"), 0);
  EXPECT_NE(RunCommand(kCoopnav + " no-such-command"), 0);
}

}  // namespace
}  // namespace coopnav::tools
