#include "tools/coopnav/sim_recorder.h"

#include "transport/typed.h"

namespace coopnav::tools {

bool SimRecorder::Open(const std::string& path, std::string* error) {
  recording::McapWriterOptions o;
  if (!writer_.Open(path, o)) {
    *error = writer_.error();
    return false;
  }
  channels_ = std::make_unique<Ros2ChannelTable>(&writer_);
  return true;
}

bool SimRecorder::Close(std::string* error) {
  const bool closed = writer_.Close();
  if (!error_.empty()) {
    *error = error_;
    return false;
  }
  if (!closed) {
    *error = writer_.error();
    return false;
  }
  return true;
}

template <typename Msg>
void SimRecorder::Write(const std::string& topic, const char* ros2_type, transport::TopicKind kind,
                        const Msg& msg, Time stamp) {
  if (!error_.empty() || !channels_) return;
  const uint16_t channel = channels_->Channel(topic, ros2_type, kind, &error_);
  if (channel == 0) return;
  if (!transport::SerializeCdr(msg, &cdr_)) {
    error_ = "cannot serialise a " + std::string(ros2_type);
    return;
  }
  const auto t = static_cast<uint64_t>(stamp.ns);
  if (!writer_.WriteMessage(channel, static_cast<uint32_t>(messages_), t, t, cdr_.data(),
                            cdr_.size())) {
    error_ = writer_.error();
    return;
  }
  ++messages_;
}

using transport::TopicKind;

void SimRecorder::Odometry(const OdometryMsg& m) {
  Write(topics_.odom, "nav_msgs/msg/Odometry", TopicKind::kSensor, m, m.header.stamp);
}
void SimRecorder::Scan(const LaserScanMsg& m) {
  Write(topics_.scan, "sensor_msgs/msg/LaserScan", TopicKind::kSensor, m, m.header.stamp);
}
void SimRecorder::Tracks(const TrackedHumansMsg& m) {
  Write(topics_.human_tracks, "coopnav_msgs/msg/TrackedHumans", TopicKind::kSensor, m,
        m.header.stamp);
}
void SimRecorder::Map(const OccupancyGridMsg& m, Time stamp) {
  OccupancyGridMsg stamped = m;
  stamped.header.stamp = stamp;
  stamped.map_load_time = stamp;
  Write(topics_.map, "nav_msgs/msg/OccupancyGrid", TopicKind::kLatched, stamped, stamp);
}
void SimRecorder::Goal(const PoseStampedMsg& m) {
  Write(topics_.goal_pose, "geometry_msgs/msg/PoseStamped", TopicKind::kEvent, m, m.header.stamp);
}
void SimRecorder::Command(const Twist2D& c, Time stamp) {
  Write(topics_.cmd_vel, "geometry_msgs/msg/Twist", TopicKind::kCommand, TwistMsg{c}, stamp);
}
void SimRecorder::LocalPlan(const CooperativePlanMsg& m) {
  Write(topics_.local_plan, "coopnav_msgs/msg/CooperativePlan", TopicKind::kEvent, m,
        m.header.stamp);
}

}  // namespace coopnav::tools
