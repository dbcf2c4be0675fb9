// record -> replay -> record over real DDS, through the `coopnav` binary: the first recording
// holds exactly what was published (CDR payloads byte for byte, arrival times matching the send
// times), the replay of it recorded again holds the same payloads with the same timing, and
// both recorders were stopped with SIGINT and still left finalised, valid files.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"
#include "recording/ros2_schemas.h"
#include "testing/sample_messages.h"
#include "transport/participant.h"
#include "transport/typed.h"

extern char** environ;

namespace coopnav {
namespace {

const std::string kCoopnav = std::string(COOPNAV_BIN_DIR) + "/coopnav";

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 78;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_rr_" + name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

// Waits up to `timeout` for the child; -1 if it did not exit (then it is killed).
int WaitExit(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

std::vector<std::string> RecordCommand(const std::string& out) {
  return {kCoopnav,        "record",
          "--topics",      "rt/humans/tracks,rt/scan",
          "--qos",         "reliable_stream",
          "--out",         out,
          "--domain",      std::to_string(TestDomain()),
          "--compression", "lz4"};
}

// "" when equal, else where they first differ (a readable failure instead of two byte dumps).
std::string Difference(const std::vector<uint8_t>& got, const std::vector<uint8_t>& want) {
  if (got == want) return "";
  size_t i = 0;
  while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
  return "sizes " + std::to_string(got.size()) + "/" + std::to_string(want.size()) +
         ", first difference at byte " + std::to_string(i);
}

// The recorder stores what coopnav's typed reader received, serialised again (transport/typed.h
// SerializeCdr): the yaw <-> quaternion conversion of transport/convert.cc is not bit-exact, so a
// heading can move by an ulp per trip through DDS. Scans have no angle and must be identical byte
// for byte; tracks must decode to the same message with headings equal to 1e-12 rad.
std::string PayloadDifference(const std::string& topic, const std::vector<uint8_t>& got,
                              const std::vector<uint8_t>& want) {
  if (topic != "rt/humans/tracks") return Difference(got, want);
  TrackedHumansMsg g, w;
  if (!transport::DeserializeCdr(got.data(), got.size(), &g)) return "recorded bytes do not decode";
  if (!transport::DeserializeCdr(want.data(), want.size(), &w))
    return "expected bytes do not decode";
  if (g.humans.size() != w.humans.size()) return "different number of humans";
  for (size_t i = 0; i < g.humans.size(); ++i) {
    if (std::abs(g.humans[i].pose.theta - w.humans[i].pose.theta) > 1e-12) return "heading differs";
    g.humans[i].pose.theta = w.humans[i].pose.theta;
  }
  return g == w ? "" : "decoded tracks differ";
}

// Log times against reference times, both relative to their first message. Local DDS delivers
// in well under 25 ms, but this 2-core machine is shared with other builds and a process can be
// descheduled for ~100 ms: so most messages must be within 25 ms and every one within 250 ms.
struct TimingErrors {
  std::vector<double> errors_s;
  void Add(double got_s, double want_s) { errors_s.push_back(std::abs(got_s - want_s)); }
  void Check(const char* what) {
    ASSERT_FALSE(errors_s.empty());
    std::sort(errors_s.begin(), errors_s.end());
    EXPECT_LT(errors_s[errors_s.size() * 9 / 10], 0.025)
        << what << ": 90th percentile timing error";
    EXPECT_LT(errors_s.back(), 0.25) << what << ": worst timing error";
  }
};

struct Recorded {
  uint64_t log_time;
  std::vector<uint8_t> cdr;
};

// topic -> messages in log-time order, from a strictly opened (finalised) file.
std::map<std::string, std::vector<Recorded>> Load(const std::string& path) {
  std::map<std::string, std::vector<Recorded>> out;
  recording::McapReader r;
  EXPECT_TRUE(r.Open(path)) << r.error();
  EXPECT_TRUE(r.Verify()) << r.error();
  EXPECT_TRUE(r.ReadMessages([&](const recording::McapMessageView& m) {
    out[m.channel->topic].push_back({m.log_time, {m.data.begin(), m.data.end()}});
    return true;
  })) << r.error();
  return out;
}

TEST(RecordReplay, PayloadsAndTimingSurviveRecordReplayRecord) {
  const std::string first = TempPath("first");
  const std::string second = TempPath("second");
  constexpr int kTicks = 30;
  constexpr auto kPeriod = std::chrono::milliseconds(50);

  // 1. Record what this test publishes: tracks every tick (20 Hz), a scan every other tick.
  std::map<std::string, std::vector<std::vector<uint8_t>>> sent;
  std::map<std::string, std::vector<double>> sent_at_s;  // relative to the first send
  {
    const pid_t recorder = Spawn(RecordCommand(first));
    ASSERT_GT(recorder, 0);
    transport::ParticipantOptions po;
    po.domain_id = TestDomain();
    std::string error;
    auto participant = transport::Participant::Create(po, &error);
    ASSERT_NE(participant, nullptr) << error;
    transport::Writer<TrackedHumansMsg> tracks(*participant, "rt/humans/tracks",
                                               transport::TopicKind::kReliableStream);
    transport::Writer<LaserScanMsg> scans(*participant, "rt/scan",
                                          transport::TopicKind::kReliableStream);
    ASSERT_TRUE(tracks.ok() && scans.ok());
    ASSERT_TRUE(tracks.WaitForReaders(1, Duration::FromSeconds(20))) << "recorder never subscribed";
    ASSERT_TRUE(scans.WaitForReaders(1, Duration::FromSeconds(20)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // reader side of the match

    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < kTicks; ++k) {
      std::this_thread::sleep_until(start + k * kPeriod);
      const double at =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto t = testing::AfterWire(testing::MakeTrackedHumans(5 + k % 7, k));
      std::vector<uint8_t> cdr;
      ASSERT_TRUE(transport::SerializeCdr(t, &cdr));
      sent["rt/humans/tracks"].push_back(cdr);
      sent_at_s["rt/humans/tracks"].push_back(at);
      ASSERT_TRUE(tracks.Write(t));
      if (k % 2 == 0) {
        const auto s = testing::AfterWire(testing::MakeScan(360, k));
        ASSERT_TRUE(transport::SerializeCdr(s, &cdr));
        sent["rt/scan"].push_back(cdr);
        sent_at_s["rt/scan"].push_back(at);
        ASSERT_TRUE(scans.Write(s));
      }
    }
    ASSERT_TRUE(tracks.WaitForAcknowledgments(Duration::FromSeconds(5)));
    ASSERT_TRUE(scans.WaitForAcknowledgments(Duration::FromSeconds(5)));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // recorder drains every 5 ms
    ASSERT_EQ(kill(recorder, SIGINT), 0);
    ASSERT_EQ(WaitExit(recorder, std::chrono::seconds(15)), 0);
  }
  const auto a = Load(first);
  TimingErrors timing;
  ASSERT_EQ(a.size(), 2u);
  const uint64_t a0 =
      std::min(a.at("rt/humans/tracks").front().log_time, a.at("rt/scan").front().log_time);
  for (const auto& [topic, messages] : a) {
    ASSERT_EQ(messages.size(), sent[topic].size()) << topic;
    for (size_t i = 0; i < messages.size(); ++i) {
      EXPECT_EQ(PayloadDifference(topic, messages[i].cdr, sent[topic][i]), "")
          << topic << " #" << i;
      timing.Add(static_cast<double>(messages[i].log_time - a0) * 1e-9, sent_at_s[topic][i]);
    }
  }
  timing.Check("record");

  // 2. Replay the first recording while recording again.
  {
    const pid_t recorder = Spawn(RecordCommand(second));
    ASSERT_GT(recorder, 0);
    const pid_t replay = Spawn({kCoopnav, "replay", first, "--wait-subscribers", "20", "--domain",
                                std::to_string(TestDomain())});
    ASSERT_GT(replay, 0);
    ASSERT_EQ(WaitExit(replay, std::chrono::seconds(40)), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(kill(recorder, SIGINT), 0);
    ASSERT_EQ(WaitExit(recorder, std::chrono::seconds(15)), 0);
  }
  const auto b = Load(second);
  TimingErrors replay_timing;
  ASSERT_EQ(b.size(), 2u);
  const uint64_t b0 =
      std::min(b.at("rt/humans/tracks").front().log_time, b.at("rt/scan").front().log_time);
  for (const auto& [topic, messages] : b) {
    const auto& original = a.at(topic);
    ASSERT_EQ(messages.size(), original.size()) << topic;
    for (size_t i = 0; i < messages.size(); ++i) {
      EXPECT_EQ(PayloadDifference(topic, messages[i].cdr, original[i].cdr), "")
          << topic << " #" << i;
      replay_timing.Add(static_cast<double>(messages[i].log_time - b0) * 1e-9,
                        static_cast<double>(original[i].log_time - a0) * 1e-9);
    }
  }
  replay_timing.Check("replay");
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

// A source file written directly (no DDS): 2 s of scans and tracks at 10 Hz. Replayed at twice
// the speed from 0.5 s in, scans only: 15 scans arrive, 50 ms apart, byte for byte.
TEST(RecordReplay, ReplayHonoursRateStartAndTopics) {
  const std::string source = TempPath("source");
  const std::string out = TempPath("ratestart");
  std::vector<std::vector<uint8_t>> scans;
  {
    recording::McapWriter w;
    ASSERT_TRUE(w.Open(source, {}));
    std::string def, error;
    ASSERT_TRUE(recording::Ros2MsgDefinition("sensor_msgs/msg/LaserScan", &def, &error)) << error;
    const uint16_t scan_schema = w.AddSchema("sensor_msgs/msg/LaserScan", "ros2msg", def);
    ASSERT_TRUE(recording::Ros2MsgDefinition("coopnav_msgs/msg/TrackedHumans", &def, &error))
        << error;
    const uint16_t tracks_schema = w.AddSchema("coopnav_msgs/msg/TrackedHumans", "ros2msg", def);
    const uint16_t scan_channel =
        w.AddChannel(scan_schema, "rt/scan", "cdr", {{"coopnav_qos_kind", "reliable_stream"}});
    const uint16_t tracks_channel = w.AddChannel(tracks_schema, "rt/humans/tracks", "cdr",
                                                 {{"coopnav_qos_kind", "reliable_stream"}});
    const uint64_t t0 = 1'700'000'000'000'000'000ull;
    for (int k = 0; k < 20; ++k) {
      const uint64_t t = t0 + static_cast<uint64_t>(k) * 100'000'000ull;
      std::vector<uint8_t> cdr;
      ASSERT_TRUE(transport::SerializeCdr(testing::MakeScan(90, k), &cdr));
      scans.push_back(cdr);
      ASSERT_TRUE(w.WriteMessage(scan_channel, k, t, t, cdr.data(), cdr.size()));
      ASSERT_TRUE(transport::SerializeCdr(testing::MakeTrackedHumans(2, k), &cdr));
      ASSERT_TRUE(w.WriteMessage(tracks_channel, k, t, t, cdr.data(), cdr.size()));
    }
    ASSERT_TRUE(w.Close()) << w.error();
  }
  const pid_t recorder = Spawn(RecordCommand(out));
  ASSERT_GT(recorder, 0);
  const pid_t replay =
      Spawn({kCoopnav, "replay", source, "--rate", "2", "--start", "0.5", "--topics", "rt/scan",
             "--wait-subscribers", "20", "--domain", std::to_string(TestDomain())});
  ASSERT_GT(replay, 0);
  ASSERT_EQ(WaitExit(replay, std::chrono::seconds(40)), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(recorder, SIGINT), 0);
  ASSERT_EQ(WaitExit(recorder, std::chrono::seconds(15)), 0);

  const auto got = Load(out);
  EXPECT_FALSE(got.contains("rt/humans/tracks")) << "--topics rt/scan replays scans only";
  ASSERT_TRUE(got.contains("rt/scan"));
  const auto& recorded = got.at("rt/scan");
  ASSERT_EQ(recorded.size(), 15u);  // scans 5..19: from 0.5 s on
  TimingErrors timing;
  for (size_t i = 0; i < recorded.size(); ++i) {
    EXPECT_EQ(Difference(recorded[i].cdr, scans[i + 5]), "") << "scan #" << i + 5;
    timing.Add(static_cast<double>(recorded[i].log_time - recorded[0].log_time) * 1e-9,
               0.05 * static_cast<double>(i));
  }
  timing.Check("--rate 2");
  std::filesystem::remove(source);
  std::filesystem::remove(out);
}

TEST(RecordReplay, RecordRejectsTypesItDoesNotKnow) {
  const pid_t p = Spawn({kCoopnav, "record", "--topics", "rt/x=foo_msgs/msg/Bar", "--out",
                         TempPath("bad"), "--domain", std::to_string(TestDomain())});
  ASSERT_GT(p, 0);
  EXPECT_EQ(WaitExit(p, std::chrono::seconds(10)), 2);
}

// --all finds topics by discovery, whatever their names, and records those of coopnav types.
TEST(RecordReplay, RecordAllDiscoversTopicsAndTheirTypes) {
  const std::string out = TempPath("all");
  const pid_t recorder =
      Spawn({kCoopnav, "record", "--all", "--out", out, "--domain", std::to_string(TestDomain())});
  ASSERT_GT(recorder, 0);
  transport::ParticipantOptions po;
  po.domain_id = TestDomain();
  std::string error;
  auto participant = transport::Participant::Create(po, &error);
  ASSERT_NE(participant, nullptr) << error;
  transport::Writer<OdometryMsg> odom(*participant, "rt/odom", transport::TopicKind::kSensor);
  transport::Writer<TrackedHumansMsg> custom(*participant, "rt/elsewhere/people",
                                             transport::TopicKind::kReliableStream);
  ASSERT_TRUE(odom.WaitForReaders(1, Duration::FromSeconds(20))) << "rt/odom never discovered";
  ASSERT_TRUE(custom.WaitForReaders(1, Duration::FromSeconds(20)))
      << "custom topic never discovered";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(odom.Write(testing::MakeOdometry(k)));
    ASSERT_TRUE(custom.Write(testing::MakeTrackedHumans(3, k)));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(custom.WaitForAcknowledgments(Duration::FromSeconds(5)));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(kill(recorder, SIGINT), 0);
  ASSERT_EQ(WaitExit(recorder, std::chrono::seconds(15)), 0);

  recording::McapReader r;
  ASSERT_TRUE(r.Open(out)) << r.error();
  std::map<std::string, std::string> types;
  for (const auto& [id, c] : r.channels()) types[c.topic] = r.SchemaOf(c)->name;
  EXPECT_EQ(types["rt/odom"], "nav_msgs/msg/Odometry");
  EXPECT_EQ(types["rt/elsewhere/people"], "coopnav_msgs/msg/TrackedHumans");
  std::map<std::string, int> counts;
  for (const auto& [id, n] : r.statistics().channel_message_counts)
    counts[r.channels().at(id).topic] = static_cast<int>(n);
  EXPECT_EQ(counts["rt/elsewhere/people"], 20);  // reliable publisher: recorded reliably
  EXPECT_GE(counts["rt/odom"], 15);              // best effort: local loss is rare, not impossible
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace coopnav
