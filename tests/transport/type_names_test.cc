// The registered type names must be ROS 2's ("pkg::msg::dds_::Name_"), or ROS 2 nodes will not
// match our topics.
#include <gtest/gtest.h>

#include "common/messages.h"
#include "transport/typed.h"

namespace coopnav::transport {
namespace {

TEST(TypeNames, AreRos2Names) {
  EXPECT_EQ(RegisteredTypeName<LaserScanMsg>(), "sensor_msgs::msg::dds_::LaserScan_");
  EXPECT_EQ(RegisteredTypeName<OdometryMsg>(), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(RegisteredTypeName<PathMsg>(), "nav_msgs::msg::dds_::Path_");
  EXPECT_EQ(RegisteredTypeName<OccupancyGridMsg>(), "nav_msgs::msg::dds_::OccupancyGrid_");
  EXPECT_EQ(RegisteredTypeName<PoseStampedMsg>(), "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_EQ(RegisteredTypeName<TwistMsg>(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(RegisteredTypeName<TwistStampedMsg>(), "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_EQ(RegisteredTypeName<TrackedHumansMsg>(), "coopnav_msgs::msg::dds_::TrackedHumans_");
  EXPECT_EQ(RegisteredTypeName<CooperativePlanMsg>(), "coopnav_msgs::msg::dds_::CooperativePlan_");
  EXPECT_EQ(RegisteredTypeName<PlannerStatusMsg>(), "coopnav_msgs::msg::dds_::PlannerStatus_");
}

}  // namespace
}  // namespace coopnav::transport
