// `coopnav sim --record FILE.mcap` (tools/coopnav/sim_recorder.cc), run as a user runs it: the
// file passes our reader's full verification, has one channel per recorded topic with the
// ROS 2 type and encodings, message counts that match the scenario's sensor rates times the
// simulated duration, log times on the simulated clock, and messages that decode.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "common/messages.h"
#include "recording/mcap_reader.h"
#include "transport/typed.h"

namespace coopnav {
namespace {

// tests/replay/data/sim_corridor.yaml: 14 s; odometry 20 Hz, laser 180 beams at
// 10 Hz, tracks 10 Hz; the planning loop of config/coopnavd.yaml at 10 Hz.
const std::string kScenario =
    std::string(COOPNAV_SOURCE_DIR) + "/tests/replay/data/sim_corridor.yaml";
constexpr double kOdomHz = 20.0, kScanHz = 10.0, kTracksHz = 10.0, kLoopHz = 10.0;
constexpr int kBeams = 180;

int RunSim(const std::string& record, const std::string& out_dir) {
  const std::string cmd = std::string("cd '") + COOPNAV_SOURCE_DIR + "' && '" + COOPNAV_BIN_DIR +
                          "/coopnav' sim --scenario '" + kScenario +
                          "' --seed 3 --quiet --record '" + record + "' --out '" + out_dir +
                          "' >/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class SimRecord : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(std::filesystem::temp_directory_path() /
                           ("coopnav_sim_record_" + std::to_string(getpid())));
    std::filesystem::create_directories(*dir_);
    rc_ = RunSim(*dir_ + "/run.mcap", *dir_ + "/out");
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string* dir_;
  static int rc_;
};
std::string* SimRecord::dir_ = nullptr;
int SimRecord::rc_ = -1;

struct Expected {
  const char* type;
  const char* qos_kind;
};

TEST_F(SimRecord, FileHasTheTopicsTypesAndRates) {
  ASSERT_EQ(rc_, 0) << "coopnav sim --record failed";
  recording::McapReader reader;
  ASSERT_TRUE(reader.Open(*dir_ + "/run.mcap")) << reader.error();
  EXPECT_TRUE(reader.Verify()) << reader.error();
  EXPECT_FALSE(reader.recovered());
  EXPECT_TRUE(reader.indexed());
  EXPECT_EQ(reader.header().profile, "ros2");

  const std::map<std::string, std::string> expected_types = {
      {"rt/odom", "nav_msgs/msg/Odometry"},
      {"rt/scan", "sensor_msgs/msg/LaserScan"},
      {"rt/humans/tracks", "coopnav_msgs/msg/TrackedHumans"},
      {"rt/map", "nav_msgs/msg/OccupancyGrid"},
      {"rt/goal_pose", "geometry_msgs/msg/PoseStamped"},
      {"rt/cmd_vel", "geometry_msgs/msg/Twist"},
      {"rt/coopnav/local_plan", "coopnav_msgs/msg/CooperativePlan"}};
  std::map<std::string, uint64_t> counts;
  for (const auto& [id, channel] : reader.channels()) {
    SCOPED_TRACE(channel.topic);
    ASSERT_TRUE(expected_types.contains(channel.topic)) << "unexpected channel";
    const recording::mcap::Schema* schema = reader.SchemaOf(channel);
    ASSERT_NE(schema, nullptr);
    EXPECT_EQ(schema->name, expected_types.at(channel.topic));
    EXPECT_EQ(schema->encoding, "ros2msg");
    EXPECT_FALSE(schema->data.empty());
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_TRUE(channel.metadata.contains("coopnav_qos_kind"));
    counts[channel.topic] = reader.statistics().channel_message_counts.at(id);
  }
  EXPECT_EQ(counts.size(), expected_types.size());

  // Simulated time from 1'700'000'000 s: the run's 14 s (it ends at the time limit unless the
  // robot arrives, which it cannot in 14 s on a 12 m corridor at <= 0.7 m/s).
  const auto& st = reader.statistics();
  const double start_s = static_cast<double>(st.message_start_time) * 1e-9;
  const double duration_s = static_cast<double>(st.message_end_time - st.message_start_time) * 1e-9;
  EXPECT_NEAR(start_s, 1.7e9, 1.0);
  EXPECT_NEAR(duration_s, 14.0, 0.2);
  auto near_rate = [&](const std::string& topic, double hz) {
    const double expected = hz * duration_s;
    EXPECT_NEAR(static_cast<double>(counts[topic]), expected, 0.03 * expected + 2.0) << topic;
  };
  near_rate("rt/odom", kOdomHz);
  near_rate("rt/scan", kScanHz);
  near_rate("rt/humans/tracks", kTracksHz);
  near_rate("rt/cmd_vel", kLoopHz);
  EXPECT_EQ(counts["rt/map"], 1u);
  EXPECT_EQ(counts["rt/goal_pose"], 1u);
  EXPECT_GE(counts["rt/coopnav/local_plan"], 1u);
  EXPECT_LE(counts["rt/coopnav/local_plan"], counts["rt/cmd_vel"]);
  uint64_t total = 0;
  for (const auto& [topic, n] : counts) total += n;
  EXPECT_EQ(st.message_count, total);
}

TEST_F(SimRecord, MessagesDecodeAndAreOnTheSimulatedClock) {
  ASSERT_EQ(rc_, 0) << "coopnav sim --record failed";
  recording::McapReader reader;
  ASSERT_TRUE(reader.Open(*dir_ + "/run.mcap")) << reader.error();
  int scans = 0, odoms = 0, tracks = 0;
  uint64_t last_odom = 0;
  double max_x = -1e9, min_x = 1e9;
  bool ok = reader.ReadMessages([&](const recording::McapMessageView& m) {
    const std::string& topic = m.channel->topic;
    if (topic == "rt/scan") {
      LaserScanMsg scan;
      EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &scan));
      EXPECT_EQ(scan.ranges_m.size(), static_cast<size_t>(kBeams));
      EXPECT_EQ(static_cast<uint64_t>(scan.header.stamp.ns), m.log_time);
      // In a 2.5 m corridor some beam always hits a wall within 1.3 m of the centre line.
      float nearest = 1e9f;
      for (float r : scan.ranges_m) nearest = std::min(nearest, r);
      EXPECT_LT(nearest, 1.5f);
      ++scans;
    } else if (topic == "rt/odom") {
      OdometryMsg odom;
      EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &odom));
      EXPECT_EQ(static_cast<uint64_t>(odom.header.stamp.ns), m.log_time);
      if (last_odom != 0) {
        EXPECT_NEAR(static_cast<double>(m.log_time - last_odom), 1e9 / kOdomHz, 1e6);
      }
      last_odom = m.log_time;
      max_x = std::max(max_x, odom.pose.x);
      min_x = std::min(min_x, odom.pose.x);
      ++odoms;
    } else if (topic == "rt/humans/tracks") {
      TrackedHumansMsg msg;
      EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &msg));
      EXPECT_EQ(msg.humans.size(), 1u);  // the corridor's one person
      ++tracks;
    }
    return true;
  });
  EXPECT_TRUE(ok) << reader.error();
  EXPECT_GT(scans, 100);
  EXPECT_GT(odoms, 200);
  EXPECT_GT(tracks, 100);
  // Odometry is the simulated robot's closed loop: it starts at x = 0 and drives towards the goal.
  EXPECT_NEAR(min_x, 0.0, 0.05);
  EXPECT_GT(max_x, 1.0);
}

}  // namespace
}  // namespace coopnav
