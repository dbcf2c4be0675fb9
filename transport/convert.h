// The one place that converts between generated IDL types and our value types. Internal to
// transport/ (and its tests): nothing else includes generated headers.
#pragma once

#include "builtin_interfaces/msg/Duration.h"
#include "builtin_interfaces/msg/Time.h"
#include "common/messages.h"
#include "coopnav_msgs/msg/CooperativePlan.h"
#include "coopnav_msgs/msg/PlannerStatus.h"
#include "coopnav_msgs/msg/TrackedHumans.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace coopnav::transport {

// Time: nanoseconds <-> (sec, nanosec) with nanosec in [0, 1e9), also for negative times.
void ToIdl(Time t, builtin_interfaces::msg::Time* out);
Time FromIdl(const builtin_interfaces::msg::Time& in);
void ToIdl(Duration d, builtin_interfaces::msg::Duration* out);
Duration FromIdl(const builtin_interfaces::msg::Duration& in);

void ToIdl(const Header& in, std_msgs::msg::Header* out);
void FromIdl(const std_msgs::msg::Header& in, Header* out);

// Planar pose <-> 3-D pose (z = 0, orientation = yaw about +z; roll and pitch are dropped).
void ToIdl(const Pose2D& in, geometry_msgs::msg::Pose* out);
void FromIdl(const geometry_msgs::msg::Pose& in, Pose2D* out);
void ToIdl(const Twist2D& in, geometry_msgs::msg::Twist* out);
void FromIdl(const geometry_msgs::msg::Twist& in, Twist2D* out);

void ToIdl(const TrackedHumansMsg& in, coopnav_msgs::msg::TrackedHumans* out);
void FromIdl(const coopnav_msgs::msg::TrackedHumans& in, TrackedHumansMsg* out);
void ToIdl(const LaserScanMsg& in, sensor_msgs::msg::LaserScan* out);
void FromIdl(const sensor_msgs::msg::LaserScan& in, LaserScanMsg* out);
void ToIdl(const OdometryMsg& in, nav_msgs::msg::Odometry* out);
void FromIdl(const nav_msgs::msg::Odometry& in, OdometryMsg* out);
void ToIdl(const PoseStampedMsg& in, geometry_msgs::msg::PoseStamped* out);
void FromIdl(const geometry_msgs::msg::PoseStamped& in, PoseStampedMsg* out);
void ToIdl(const PathMsg& in, nav_msgs::msg::Path* out);
void FromIdl(const nav_msgs::msg::Path& in, PathMsg* out);
void ToIdl(const TwistMsg& in, geometry_msgs::msg::Twist* out);
void FromIdl(const geometry_msgs::msg::Twist& in, TwistMsg* out);
void ToIdl(const TwistStampedMsg& in, geometry_msgs::msg::TwistStamped* out);
void FromIdl(const geometry_msgs::msg::TwistStamped& in, TwistStampedMsg* out);
void ToIdl(const OccupancyGridMsg& in, nav_msgs::msg::OccupancyGrid* out);
void FromIdl(const nav_msgs::msg::OccupancyGrid& in, OccupancyGridMsg* out);
void ToIdl(const CooperativePlanMsg& in, coopnav_msgs::msg::CooperativePlan* out);
void FromIdl(const coopnav_msgs::msg::CooperativePlan& in, CooperativePlanMsg* out);
void ToIdl(const PlannerStatusMsg& in, coopnav_msgs::msg::PlannerStatus* out);
void FromIdl(const coopnav_msgs::msg::PlannerStatus& in, PlannerStatusMsg* out);

}  // namespace coopnav::transport
