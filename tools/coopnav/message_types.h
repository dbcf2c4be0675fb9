// Our message types as the tools see them: by ROS 2 type name, with type-erased DDS taps
// (subscribe and hand over CDR bytes) and publishers (publish CDR bytes), and the default topic
// table of docs/topics.md. The only place in tools/coopnav that knows the typed transport API.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/time.h"
#include "transport/participant.h"
#include "transport/qos.h"

namespace coopnav::tools {

// One received sample, serialised exactly as on the wire (CDR with encapsulation header).
struct CdrSample {
  Time arrival;  // on the clock given to Subscribe (system clock for recordings)
  std::vector<uint8_t> cdr;
};

class TopicTap {
 public:
  virtual ~TopicTap() = default;
  virtual bool ok() const = 0;
  virtual const std::string& error() const = 0;
  // Appends every sample received since the last call.
  virtual void Drain(std::vector<CdrSample>* out) = 0;
  virtual uint64_t dropped() const = 0;  // lost to a full hand-over queue
  virtual int matched_writers() const = 0;
};

class TopicPublisher {
 public:
  virtual ~TopicPublisher() = default;
  virtual bool ok() const = 0;
  virtual const std::string& error() const = 0;
  // False if the bytes do not decode as this type or the write fails.
  virtual bool Publish(const uint8_t* cdr, size_t size) = 0;
  virtual bool WaitForReaders(int count, Duration timeout) const = 0;
  virtual bool WaitForAcknowledgments(Duration timeout) const = 0;
};

struct MessageType {
  std::string ros2_name;  // "sensor_msgs/msg/LaserScan"
  std::string dds_name;   // "sensor_msgs::msg::dds_::LaserScan_"
  std::unique_ptr<TopicTap> (*subscribe)(const transport::Participant&, const std::string& topic,
                                         transport::TopicKind kind, const Clock* clock);
  std::unique_ptr<TopicPublisher> (*advertise)(const transport::Participant&,
                                               const std::string& topic, transport::TopicKind kind);
};

// Every type coopnav can record and replay.
const std::vector<MessageType>& MessageTypes();
// By ROS 2 name ("nav_msgs/msg/Odometry") or DDS name; null if unknown.
const MessageType* FindMessageType(const std::string& name);

struct DefaultTopic {
  std::string topic;
  std::string ros2_type;
  transport::TopicKind kind;
};
// The topics of docs/topics.md with their types and QoS kinds.
const std::vector<DefaultTopic>& DefaultTopics();
const DefaultTopic* FindDefaultTopic(const std::string& topic);

std::optional<transport::TopicKind> ParseTopicKind(const std::string& name);

}  // namespace coopnav::tools
