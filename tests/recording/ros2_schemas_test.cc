// The ros2msg schema texts: complete definitions in rosbag2's concatenation convention.
#include "recording/ros2_schemas.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace coopnav::recording {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Ros2Schemas, TrackedHumansCarriesEveryDependencyOnce) {
  std::string text, error;
  ASSERT_TRUE(Ros2MsgDefinition("coopnav_msgs/msg/TrackedHumans", &text, &error)) << error;
  const std::string top =
      Slurp(std::string(COOPNAV_SOURCE_DIR) + "/idl/coopnav_msgs/msg/TrackedHumans.msg");
  ASSERT_FALSE(top.empty());
  EXPECT_EQ(text.substr(0, top.size()), top) << "the top-level definition comes first, verbatim";
  for (const char* dep : {"coopnav_msgs/TrackedHuman", "std_msgs/Header", "builtin_interfaces/Time",
                          "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
                          "geometry_msgs/Twist", "geometry_msgs/Vector3"}) {
    EXPECT_EQ(Count(text, std::string("\nMSG: ") + dep + "\n"), 1u) << dep;
  }
  const std::string separator = "\n" + std::string(80, '=') + "\nMSG: ";
  EXPECT_EQ(Count(text, separator), 8u);
  EXPECT_EQ(Count(text, std::string(81, '=')), 0u) << "separator lines are exactly 80 '='";
}

TEST(Ros2Schemas, LaserScanFromTheRos2Definitions) {
  std::string text, error;
  ASSERT_TRUE(Ros2MsgDefinition("sensor_msgs/msg/LaserScan", &text, &error)) << error;
  EXPECT_NE(text.find("float32[] ranges"), std::string::npos);
  EXPECT_EQ(Count(text, "\nMSG: "), 2u);  // std_msgs/Header, builtin_interfaces/Time
  EXPECT_NE(text.find("\nMSG: std_msgs/Header\n"), std::string::npos);
}

TEST(Ros2Schemas, EveryEmbeddedTypeResolves) {
  const auto types = EmbeddedRos2Types();
  EXPECT_GE(types.size(), 25u);
  for (const auto& t : types) {
    std::string text, error;
    EXPECT_TRUE(Ros2MsgDefinition(t, &text, &error)) << t << ": " << error;
  }
}

TEST(Ros2Schemas, UnknownTypesAreErrors) {
  std::string text, error;
  EXPECT_FALSE(Ros2MsgDefinition("nope_msgs/msg/Nothing", &text, &error));
  EXPECT_NE(error.find("nope_msgs/msg/Nothing"), std::string::npos);
}

TEST(Ros2Schemas, DdsTypeNamesMapToRos2Names) {
  EXPECT_EQ(Ros2TypeFromDdsTypeName("sensor_msgs::msg::dds_::LaserScan_"),
            "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(DdsTypeNameFromRos2Type("coopnav_msgs/msg/TrackedHumans"),
            "coopnav_msgs::msg::dds_::TrackedHumans_");
  EXPECT_EQ(Ros2TypeFromDdsTypeName("LaserScan"), "");
  EXPECT_EQ(DdsTypeNameFromRos2Type("LaserScan"), "");
}

}  // namespace
}  // namespace coopnav::recording
