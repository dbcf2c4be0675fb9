#include "tools/coopnav/mcap_topics.h"

#include "recording/ros2_schemas.h"

namespace coopnav::tools {

uint16_t Ros2ChannelTable::Channel(const std::string& topic, const std::string& ros2_type,
                                   transport::TopicKind kind, std::string* error) {
  if (auto it = channels_.find(topic); it != channels_.end()) return it->second;
  uint16_t schema = 0;
  if (auto it = schemas_.find(ros2_type); it != schemas_.end()) {
    schema = it->second;
  } else {
    std::string text;
    if (!recording::Ros2MsgDefinition(ros2_type, &text, error)) return 0;
    schema = writer_->AddSchema(ros2_type, recording::kRos2MsgSchemaEncoding, text);
    if (schema == 0) {
      *error = writer_->error();
      return 0;
    }
    schemas_[ros2_type] = schema;
  }
  // The QoS kind lets `coopnav replay` publish the way the original publisher did.
  const uint16_t channel =
      writer_->AddChannel(schema, topic, recording::kCdrMessageEncoding,
                          {{"coopnav_qos_kind", std::string(transport::ToString(kind))}});
  if (channel == 0) {
    *error = writer_->error();
    return 0;
  }
  channels_[topic] = channel;
  return channel;
}

}  // namespace coopnav::tools
