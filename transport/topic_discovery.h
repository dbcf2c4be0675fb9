// Which topics are being published, by name, type and offered QoS: a discovery-only DDS
// participant whose listener collects every remote writer (coopnav record --all, and bare
// topic names whose type is learnt from their publisher).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "transport/participant.h"
#include "transport/qos.h"

namespace coopnav::transport {

struct DiscoveredTopic {
  std::string topic;
  std::string dds_type;       // "sensor_msgs::msg::dds_::LaserScan_"
  TopicKind kind;  // the reader kind that matches the writer's offered QoS
};

class TopicDiscovery {
 public:
  // Null with *error on failure. Same domain and profile as the recording participant.
  static std::unique_ptr<TopicDiscovery> Create(const ParticipantOptions& options,
                                                std::string* error);
  ~TopicDiscovery();
  TopicDiscovery(const TopicDiscovery&) = delete;
  TopicDiscovery& operator=(const TopicDiscovery&) = delete;

  // Topics seen for the first time since the last call (one entry per topic name).
  std::vector<DiscoveredTopic> TakeNew();

 private:
  struct Impl;
  explicit TopicDiscovery(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace coopnav::transport
