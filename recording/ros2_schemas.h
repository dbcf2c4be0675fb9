// The ROS 2 profile of MCAP for our types: schema encoding "ros2msg" whose data is the complete
// message definition (the type's .msg text, then every type it depends on, each after a line of
// 80 '=' and a "MSG: pkg/Name" line), message encoding "cdr". rosbag2's encoding note shows
// "MSG: pkg/msg/Name", but Foxglove's parser matches the MSG name against the field type as
// spelled in the .msg text ("std_msgs/Header header"), so we write "pkg/Name"; the optional
// @mcap/core cross-check test decodes our messages with it.
//
// The .msg texts are embedded at build time from idl/coopnav_msgs/msg and the ROS 2 interface
// definitions in ${COOPNAV_SHARED_DIR}/ros2_interfaces.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace coopnav::recording {

inline constexpr const char* kRos2Profile = "ros2";
inline constexpr const char* kRos2MsgSchemaEncoding = "ros2msg";
inline constexpr const char* kCdrMessageEncoding = "cdr";

// "sensor_msgs::msg::dds_::LaserScan_" -> "sensor_msgs/msg/LaserScan"; empty if not that form.
std::string Ros2TypeFromDdsTypeName(std::string_view dds_type_name);
// "sensor_msgs/msg/LaserScan" -> "sensor_msgs::msg::dds_::LaserScan_"; empty if not that form.
std::string DdsTypeNameFromRos2Type(std::string_view ros2_type);

// The complete ros2msg definition of `ros2_type` ("pkg/msg/Name"). False, with *error naming
// the missing type, if it or a type it depends on is not embedded.
bool Ros2MsgDefinition(std::string_view ros2_type, std::string* text, std::string* error);

// Every embedded type, sorted ("builtin_interfaces/msg/Time", ...).
std::vector<std::string> EmbeddedRos2Types();

}  // namespace coopnav::recording
