// Default topic names. ROS 2 maps a ROS topic "/scan" to the DDS topic "rt/scan"; using the
// same names lets any ROS 2 node talk to coopnav with no bridge. All are overridable in config.
#pragma once

namespace coopnav::transport::topics {

inline constexpr const char* kScan = "rt/scan";
inline constexpr const char* kOdom = "rt/odom";
inline constexpr const char* kHumanTracks = "rt/humans/tracks";
inline constexpr const char* kGoalPose = "rt/goal_pose";
inline constexpr const char* kMap = "rt/map";
inline constexpr const char* kCmdVel = "rt/cmd_vel";
inline constexpr const char* kGlobalPlan = "rt/plan";
inline constexpr const char* kLocalPlan = "rt/coopnav/local_plan";
inline constexpr const char* kStatus = "rt/coopnav/status";

}  // namespace coopnav::transport::topics
