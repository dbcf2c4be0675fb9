// Writing our typed messages into an MCAP file with the ROS 2 profile: one ros2msg schema per
// type, one cdr channel per topic, created on first use.
#pragma once

#include <map>
#include <string>

#include "recording/mcap_writer.h"
#include "transport/qos.h"

namespace coopnav::tools {

class Ros2ChannelTable {
 public:
  explicit Ros2ChannelTable(recording::McapWriter* writer) : writer_(writer) {}
  // The channel for `topic` of ROS 2 type `ros2_type`; 0 with *error if the type has no
  // embedded definition or the writer failed.
  uint16_t Channel(const std::string& topic, const std::string& ros2_type,
                   transport::TopicKind kind, std::string* error);

 private:
  recording::McapWriter* writer_;
  std::map<std::string, uint16_t> schemas_;   // by type
  std::map<std::string, uint16_t> channels_;  // by topic
};

}  // namespace coopnav::tools
