// make_recordings: synthesises the input recordings of tests/replay/data/ (until the simulator
// can record its runs). Each is an MCAP file of what coopnavd subscribes to — rt/map,
// rt/goal_pose, rt/odom (50 Hz), rt/scan (20 Hz, 360 beams ray-cast against the map and the
// people), rt/humans/tracks (20 Hz) — for a scripted world. Odometry is scripted too: offline,
// nothing can integrate the commands the replay produces, so the robot's motion is part of the
// scenario and the tests judge the commands the daemon gives in that situation.
//
//   make_recordings OUT_DIR [--pedestrians DIR]
//
// Scenarios (all stamps from 1700000000 s, deterministic: the same bytes on every run):
//   corridor_crossing  3 m wide corridor, robot creeping forward, a person walking towards it
//   odom_dropout       open room, robot moving, odometry silent from 4.0 s to 5.5 s
//   human_blocking     1.6 m wide corridor, a person standing 1.2 m in front of a still robot
//   crowd_students003  5 s of the students003 crowd (ETH/UCY) around a slowly moving robot
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/messages.h"
#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"
#include "recording/ros2_schemas.h"
#include "tools/coopnav/crowd_import.h"
#include "transport/qos.h"
#include "transport/typed.h"

namespace coopnav::replay_data {
namespace {

constexpr int64_t kStartNs = 1'700'000'000'000'000'000;

struct Scenario {
  std::string name;
  double duration_s = 10.0;
  OccupancyGridMsg map;
  Pose2D goal;
  std::function<Pose2D(double)> robot;                    // scripted pose at t
  std::function<std::vector<HumanTrack>(double)> humans;  // people at t
  double odom_gap_from_s = -1.0, odom_gap_to_s = -1.0;    // no odometry in [from, to)
};

// A free rectangle [x0, x1] x [y0, y1] with walls on its border, 5 cm cells.
OccupancyGridMsg Box(double x0, double y0, double x1, double y1) {
  OccupancyGridMsg m;
  m.header.frame_id = "map";
  m.resolution_m = 0.05f;
  m.origin = {x0, y0, 0.0};
  m.width = static_cast<uint32_t>(std::lround((x1 - x0) / 0.05));
  m.height = static_cast<uint32_t>(std::lround((y1 - y0) / 0.05));
  m.data.assign(static_cast<size_t>(m.width) * m.height, 0);
  for (uint32_t x = 0; x < m.width; ++x) {
    m.data[x] = 100;
    m.data[(m.height - 1) * m.width + x] = 100;
  }
  for (uint32_t y = 0; y < m.height; ++y) {
    m.data[y * m.width] = 100;
    m.data[y * m.width + m.width - 1] = 100;
  }
  return m;
}

bool Occupied(const OccupancyGridMsg& m, double x, double y) {
  const double r = m.resolution_m;
  const auto cx = static_cast<int64_t>(std::floor((x - m.origin.x) / r));
  const auto cy = static_cast<int64_t>(std::floor((y - m.origin.y) / r));
  if (cx < 0 || cy < 0 || cx >= m.width || cy >= m.height) return true;
  return m.data[static_cast<size_t>(cy) * m.width + static_cast<size_t>(cx)] >= 65;
}

// A 360-beam scan from `robot`: marching in 2.5 cm steps to the first wall cell or person.
LaserScanMsg Scan(const Scenario& s, const Pose2D& robot, const std::vector<HumanTrack>& people,
                  Time stamp) {
  LaserScanMsg scan;
  scan.header = {stamp, "base_laser"};
  constexpr int kBeams = 360;
  scan.angle_min_rad = static_cast<float>(-M_PI);
  scan.angle_increment_rad = static_cast<float>(2.0 * M_PI / kBeams);
  scan.angle_max_rad = scan.angle_min_rad + (kBeams - 1) * scan.angle_increment_rad;
  scan.range_min_m = 0.05f;
  scan.range_max_m = 10.0f;
  scan.scan_time_s = 0.05f;
  scan.ranges_m.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double a = robot.theta + scan.angle_min_rad + i * scan.angle_increment_rad;
    const double c = std::cos(a), sn = std::sin(a);
    float range = INFINITY;
    for (double d = 0.1; d <= 10.0; d += 0.025) {
      const double x = robot.x + d * c, y = robot.y + d * sn;
      bool hit = Occupied(s.map, x, y);
      for (const auto& h : people) {
        hit = hit || std::hypot(x - h.pose.x, y - h.pose.y) < h.radius_m;
      }
      if (hit) {
        range = static_cast<float>(d);
        break;
      }
    }
    scan.ranges_m[static_cast<size_t>(i)] = range;
  }
  return scan;
}

class Recording {
 public:
  bool Open(const std::string& path) {
    recording::McapWriterOptions o;
    o.library = "tests/replay/make_recordings";
    if (!writer_.Open(path, o)) return Fail(writer_.error());
    return true;
  }
  template <typename Msg>
  uint16_t Channel(const std::string& topic, transport::TopicKind kind) {
    const std::string type =
        recording::Ros2TypeFromDdsTypeName(transport::RegisteredTypeName<Msg>());
    std::string text, error;
    if (!recording::Ros2MsgDefinition(type, &text, &error)) return Fail(error), 0;
    const uint16_t schema = writer_.AddSchema(type, recording::kRos2MsgSchemaEncoding, text);
    return writer_.AddChannel(schema, topic, recording::kCdrMessageEncoding,
                              {{"coopnav_qos_kind", std::string(transport::ToString(kind))}});
  }
  template <typename Msg>
  bool Write(uint16_t channel, const Msg& msg, Time log_time) {
    if (!transport::SerializeCdr(msg, &buffer_)) return Fail("serialisation failed");
    const auto t = static_cast<uint64_t>(log_time.ns);
    if (!writer_.WriteMessage(channel, sequence_++, t, t, buffer_.data(), buffer_.size())) {
      return Fail(writer_.error());
    }
    return true;
  }
  bool Close() { return writer_.Close() || Fail(writer_.error()); }

 private:
  bool Fail(const std::string& what) {
    std::fprintf(stderr, "make_recordings: %s\n", what.c_str());
    return false;
  }
  recording::McapWriter writer_;
  std::vector<uint8_t> buffer_;
  uint32_t sequence_ = 0;
};

bool WriteScenario(const Scenario& s, const std::string& dir) {
  const std::string path = dir + "/" + s.name + ".mcap";
  Recording rec;
  if (!rec.Open(path)) return false;
  const uint16_t ch_map = rec.Channel<OccupancyGridMsg>("rt/map", transport::TopicKind::kLatched);
  const uint16_t ch_goal =
      rec.Channel<PoseStampedMsg>("rt/goal_pose", transport::TopicKind::kEvent);
  const uint16_t ch_odom = rec.Channel<OdometryMsg>("rt/odom", transport::TopicKind::kSensor);
  const uint16_t ch_scan = rec.Channel<LaserScanMsg>("rt/scan", transport::TopicKind::kSensor);
  const uint16_t ch_tracks =
      rec.Channel<TrackedHumansMsg>("rt/humans/tracks", transport::TopicKind::kSensor);
  if (ch_map == 0 || ch_goal == 0 || ch_odom == 0 || ch_scan == 0 || ch_tracks == 0) return false;
  OccupancyGridMsg map = s.map;
  map.header.stamp = Time{kStartNs};
  bool ok = rec.Write(ch_map, map, Time{kStartNs});
  // 20 ms steps: odometry every step, scan and tracks every other step, the goal at 0.5 s.
  const int steps = static_cast<int>(std::lround(s.duration_s / 0.02));
  for (int k = 0; k <= steps && ok; ++k) {
    const double t = k * 0.02;
    const Time now{kStartNs + static_cast<int64_t>(k) * 20'000'000};
    const Pose2D pose = s.robot(t);
    if (!(t >= s.odom_gap_from_s && t < s.odom_gap_to_s)) {
      OdometryMsg o;
      o.header = {now, "map"};
      o.child_frame_id = "base_link";
      o.pose = pose;
      // The scripted velocity in the base frame, by finite difference.
      const Pose2D next = s.robot(t + 0.02);
      const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
      const double dx = (next.x - pose.x) / 0.02, dy = (next.y - pose.y) / 0.02;
      o.twist = {c * dx + sn * dy, -sn * dx + c * dy,
                 NormalizeAngle(next.theta - pose.theta) / 0.02};
      ok = ok && rec.Write(ch_odom, o, now);
    }
    if (k % 2 == 0) {
      const std::vector<HumanTrack> people = s.humans(t);
      ok = ok && rec.Write(ch_scan, Scan(s, pose, people, now), now);
      TrackedHumansMsg tracks;
      tracks.header = {now, "map"};
      tracks.humans = people;
      ok = ok && rec.Write(ch_tracks, tracks, now);
    }
    if (k == 25) ok = ok && rec.Write(ch_goal, PoseStampedMsg{{now, "map"}, s.goal}, now);
  }
  ok = ok && rec.Close();
  if (ok) std::printf("wrote %s\n", path.c_str());
  return ok;
}

HumanTrack Person(uint64_t id, double x, double y, double vx, double vy) {
  HumanTrack h;
  h.id = id;
  // A standing person faces -x (towards the robots of these scenarios).
  h.pose = {x, y, vx == 0.0 && vy == 0.0 ? M_PI : std::atan2(vy, vx)};
  h.velocity = {vx, vy, 0.0};
  h.radius_m = 0.3;
  return h;
}

std::vector<Scenario> Scenarios(const std::string& pedestrians_dir, bool* ok) {
  std::vector<Scenario> out;
  {
    Scenario s;
    s.name = "corridor_crossing";
    s.map = Box(-2.0, -1.5, 12.0, 1.5);
    s.goal = {10.0, 0.0, 0.0};
    s.robot = [](double t) {
      return Pose2D{std::min(0.3 * std::max(t - 1.0, 0.0), 2.5), 0.0, 0.0};
    };
    s.humans = [](double t) {
      return std::vector<HumanTrack>{Person(7, 9.0 - 0.9 * t, 0.2, -0.9, 0.0)};
    };
    out.push_back(s);
  }
  {
    Scenario s;
    s.name = "odom_dropout";
    s.map = Box(-2.0, -4.0, 10.0, 4.0);
    s.goal = {8.0, 0.0, 0.0};
    s.robot = [](double t) { return Pose2D{0.25 * std::max(t - 1.0, 0.0), 0.0, 0.0}; };
    s.humans = [](double) { return std::vector<HumanTrack>{}; };
    s.odom_gap_from_s = 4.0;
    s.odom_gap_to_s = 5.5;
    out.push_back(s);
  }
  {
    Scenario s;
    s.name = "human_blocking";
    s.map = Box(-2.0, -0.8, 10.0, 0.8);
    s.goal = {8.0, 0.0, 0.0};
    s.robot = [](double) { return Pose2D{0.0, 0.0, 0.0}; };
    s.humans = [](double) { return std::vector<HumanTrack>{Person(3, 1.2, 0.0, 0.0, 0.0)}; };
    out.push_back(s);
  }
  {
    // students003: 5 s from 60 s in, the scene moved so the robot's line y = 7 crosses it.
    tools::CrowdTracks tracks;
    std::string error;
    if (!tools::ParseCrowdFile(pedestrians_dir + "/students003.txt", 0.4, &tracks, &error)) {
      std::fprintf(stderr, "make_recordings: %s\n", error.c_str());
      *ok = false;
      return out;
    }
    tools::CrowdImportOptions o;
    o.rate_hz = 50.0;  // one message per 20 ms step; scenario time t picks one
    o.start_time_ns = 0;
    auto crowd =
        std::make_shared<std::vector<TrackedHumansMsg>>(tools::InterpolateCrowd(tracks, o));
    Scenario s;
    s.name = "crowd_students003";
    s.duration_s = 5.0;  // dozens of people: keeps the file small and the replay quick
    s.map = Box(-1.0, -1.0, 16.0, 15.0);
    s.goal = {14.0, 7.0, 0.0};
    s.robot = [](double t) { return Pose2D{1.0 + 0.2 * std::max(t - 1.0, 0.0), 7.0, 0.0}; };
    s.humans = [crowd](double t) {
      const auto k = static_cast<size_t>(std::lround((60.0 + t) * 50.0));
      std::vector<HumanTrack> people =
          k < crowd->size() ? (*crowd)[k].humans : std::vector<HumanTrack>{};
      return people;
    };
    out.push_back(s);
  }
  return out;
}

// make_recordings --strip IN OUT TOPIC...: copies a recording without the channels of the given
// topics (schemas, channels with their metadata, sequences and times kept). The simulator's
// recordings carry the planner's local plans, which the replay does not read and which make up
// most of a file's size (docs/replay.md).
bool Strip(const std::string& in, const std::string& out, const std::set<std::string>& drop) {
  recording::McapReader reader;
  if (!reader.Open(in)) {
    std::fprintf(stderr, "make_recordings: %s\n", reader.error().c_str());
    return false;
  }
  recording::McapWriter writer;
  if (!writer.Open(out, recording::McapWriterOptions{})) {
    std::fprintf(stderr, "make_recordings: %s\n", writer.error().c_str());
    return false;
  }
  std::map<uint16_t, uint16_t> schema_ids, channel_ids;  // input id -> output id
  for (const auto& [id, channel] : reader.channels()) {
    if (drop.contains(channel.topic)) continue;
    const recording::mcap::Schema* schema = reader.SchemaOf(channel);
    uint16_t schema_id = 0;
    if (schema != nullptr) {
      if (!schema_ids.contains(schema->id)) {
        schema_ids[schema->id] = writer.AddSchema(schema->name, schema->encoding, schema->data);
      }
      schema_id = schema_ids[schema->id];
    }
    channel_ids[id] =
        writer.AddChannel(schema_id, channel.topic, channel.message_encoding, channel.metadata);
  }
  bool ok = reader.ReadMessages([&](const recording::McapMessageView& m) {
    const auto it = channel_ids.find(m.channel->id);
    if (it == channel_ids.end()) return true;
    return writer.WriteMessage(it->second, m.sequence, m.log_time, m.publish_time, m.data.data(),
                               m.data.size());
  });
  if (!ok) {
    std::fprintf(stderr, "make_recordings: %s%s\n", reader.error().c_str(), writer.error().c_str());
  }
  if (!writer.Close()) {
    std::fprintf(stderr, "make_recordings: %s\n", writer.error().c_str());
    return false;
  }
  return ok;
}

}  // namespace
}  // namespace coopnav::replay_data

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::printf(
        "usage: make_recordings OUT_DIR [--pedestrians DIR]\n"
        "       make_recordings --strip IN.mcap OUT.mcap TOPIC...\n"
        "Writes the synthetic input recordings of tests/replay/data/ (see the source), or copies\n"
        "a recording without the given topics' channels.\n");
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--strip") {
    if (argc < 4) return 2;
    const std::set<std::string> drop(argv + 4, argv + argc);
    return coopnav::replay_data::Strip(argv[2], argv[3], drop) ? 0 : 1;
  }
  std::string pedestrians = COOPNAV_SHARED_DIR "/data/pedestrians";
  if (argc >= 4 && std::string(argv[2]) == "--pedestrians") pedestrians = argv[3];
  bool ok = true;
  for (const auto& s : coopnav::replay_data::Scenarios(pedestrians, &ok)) {
    ok = coopnav::replay_data::WriteScenario(s, argv[1]) && ok;
  }
  return ok ? 0 : 1;
}
