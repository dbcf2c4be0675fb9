// `coopnav sim --record FILE.mcap`: the simulation's messages (what the robot publishes and what
// the planner sends back) into an MCAP file with the ROS 2 profile, stamped with the messages'
// clock (simulated time from 1'700'000'000 s in lockstep, system time in real time).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "recording/mcap_writer.h"
#include "tools/coopnav/mcap_topics.h"
#include "tools/sim/message_sink.h"

namespace coopnav::tools {

class SimRecorder final : public sim::MessageSink {
 public:
  bool Open(const std::string& path, std::string* error);
  // False with `error` on the first failed write (later messages are dropped).
  bool Close(std::string* error);
  uint64_t messages() const { return messages_; }

  void Begin(const daemon::TopicNames& topics) override { topics_ = topics; }
  void Odometry(const OdometryMsg& msg) override;
  void Scan(const LaserScanMsg& msg) override;
  void Tracks(const TrackedHumansMsg& msg) override;
  void Map(const OccupancyGridMsg& msg, Time stamp) override;
  void Goal(const PoseStampedMsg& msg) override;
  void Command(const Twist2D& command, Time stamp) override;
  void LocalPlan(const CooperativePlanMsg& msg) override;

 private:
  template <typename Msg>
  void Write(const std::string& topic, const char* ros2_type, transport::TopicKind kind,
             const Msg& msg, Time stamp);

  recording::McapWriter writer_;
  std::unique_ptr<Ros2ChannelTable> channels_;
  daemon::TopicNames topics_;
  std::vector<uint8_t> cdr_;
  uint64_t messages_ = 0;
  std::string error_;
};

}  // namespace coopnav::tools
