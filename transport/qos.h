// Quality of service per kind of topic. This is the one table the docs (docs/topics.md) state;
// every reader and writer in coopnav picks one of these kinds, never raw QoS.
//
// | kind            | reliability | history     | durability      | used for                      |
// |-----------------|-------------|-------------|-----------------|-------------------------------|
// | kSensor         | best effort | keep last 5 | volatile        | scan, odom, tracks (ROS 2 sensor data) |
// | kReliableStream | reliable    | keep last 100 | volatile      | recording, loss-free tests    |
// | kCommand        | reliable    | keep last 1 | volatile        | cmd_vel                       |
// | kEvent          | reliable    | keep last 10| volatile        | goal_pose, cancel, local_plan, plan |
// | kLatched        | reliable    | keep last 1 | transient local | map, status                   |
//
// A best-effort reader matches both best-effort and reliable writers, so sensor readers accept
// any publisher. A transient-local reader only matches transient-local writers (ROS 2's
// map_server publishes the map that way).
#pragma once

#include <string_view>

namespace coopnav::transport {

enum class TopicKind { kSensor, kReliableStream, kCommand, kEvent, kLatched };

constexpr std::string_view ToString(TopicKind k) {
  switch (k) {
    case TopicKind::kSensor: return "sensor";
    case TopicKind::kReliableStream: return "reliable_stream";
    case TopicKind::kCommand: return "command";
    case TopicKind::kEvent: return "event";
    case TopicKind::kLatched: return "latched";
  }
  return "unknown";
}

}  // namespace coopnav::transport
