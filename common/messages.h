// Our own value types for what travels on the DDS topics. The transport layer converts between
// these and the generated IDL types in exactly one place (transport/convert.*); nothing else in
// coopnav sees a generated type. Stamps are UNIX-epoch time (ROS 2's convention).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/time.h"

namespace coopnav {

struct Header {
  Time stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};

// One tracked person. Velocity is in the header's frame (map), not the person's body frame.
struct HumanTrack {
  uint64_t id = 0;
  Pose2D pose;
  Twist2D velocity;
  double radius_m = 0.3;
  double confidence = 1.0;
  std::array<double, 9> covariance{};  // row-major (x, y, yaw); zeros when unknown
  friend bool operator==(const HumanTrack&, const HumanTrack&) = default;
};

struct TrackedHumansMsg {
  Header header;
  std::vector<HumanTrack> humans;
  friend bool operator==(const TrackedHumansMsg&, const TrackedHumansMsg&) = default;
};

struct LaserScanMsg {
  Header header;
  float angle_min_rad = 0.0f;
  float angle_max_rad = 0.0f;
  float angle_increment_rad = 0.0f;
  float time_increment_s = 0.0f;
  float scan_time_s = 0.0f;
  float range_min_m = 0.0f;
  float range_max_m = 0.0f;
  std::vector<float> ranges_m;
  std::vector<float> intensities;
  friend bool operator==(const LaserScanMsg&, const LaserScanMsg&) = default;
};

struct OdometryMsg {
  Header header;                 // frame of the pose (odom or map)
  std::string child_frame_id;    // frame of the twist (the robot's base)
  Pose2D pose;
  Twist2D twist;                 // in child_frame_id (the robot's base frame)
  std::array<double, 36> pose_covariance{};
  std::array<double, 36> twist_covariance{};
  friend bool operator==(const OdometryMsg&, const OdometryMsg&) = default;
};

struct PoseStampedMsg {
  Header header;
  Pose2D pose;
  friend bool operator==(const PoseStampedMsg&, const PoseStampedMsg&) = default;
};

struct PathMsg {
  Header header;
  std::vector<PoseStampedMsg> poses;
  friend bool operator==(const PathMsg&, const PathMsg&) = default;
};

// Velocity command in the robot's base frame.
struct TwistMsg {
  Twist2D twist;
  friend bool operator==(const TwistMsg&, const TwistMsg&) = default;
};

struct TwistStampedMsg {
  Header header;
  Twist2D twist;
  friend bool operator==(const TwistStampedMsg&, const TwistStampedMsg&) = default;
};

// ROS map convention: row-major from the origin cell, -1 unknown, 0 free .. 100 occupied.
struct OccupancyGridMsg {
  Header header;
  Time map_load_time;
  float resolution_m = 0.05f;
  uint32_t width = 0;
  uint32_t height = 0;
  Pose2D origin;  // pose of cell (0, 0)'s corner in the map frame
  std::vector<int8_t> data;
  friend bool operator==(const OccupancyGridMsg&, const OccupancyGridMsg&) = default;
};

struct TrajectoryPointMsg {
  Pose2D pose;
  Twist2D velocity;
  Duration time_from_start;
  friend bool operator==(const TrajectoryPointMsg&, const TrajectoryPointMsg&) = default;
};

struct HumanTrajectoryMsg {
  uint64_t human_id = 0;
  std::vector<TrajectoryPointMsg> points;
  friend bool operator==(const HumanTrajectoryMsg&, const HumanTrajectoryMsg&) = default;
};

struct TermCostMsg {
  std::string name;
  double cost = 0.0;
  friend bool operator==(const TermCostMsg&, const TermCostMsg&) = default;
};

struct CooperativePlanMsg {
  Header header;
  std::vector<TrajectoryPointMsg> robot;
  std::vector<HumanTrajectoryMsg> humans;
  std::vector<TermCostMsg> costs;
  friend bool operator==(const CooperativePlanMsg&, const CooperativePlanMsg&) = default;
};

enum class NavState : uint8_t {
  kIdle = 0,
  kNavigating = 1,
  kGoalReached = 2,
  kBlocked = 3,
  kFailed = 4,
};

struct PlannerStatusMsg {
  Header header;
  NavState state = NavState::kIdle;
  std::string reason;
  uint8_t cycle_status = 0;  // CycleStatus
  double cycle_time_ms = 0.0;
  uint32_t iterations = 0;
  uint64_t overrun_count = 0;
  uint64_t cycle_count = 0;
  friend bool operator==(const PlannerStatusMsg&, const PlannerStatusMsg&) = default;
};

}  // namespace coopnav
