#include "common/robot_profile.h"

#include <gtest/gtest.h>

#include <string>

namespace coopnav {
namespace {

std::string RobotFile(const std::string& name) {
  return std::string(COOPNAV_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

TEST(RobotProfile, ShippedProfilesLoadCleanly) {
  for (const char* name : {"diff_drive", "pr2", "pepper"}) {
    SCOPED_TRACE(name);
    auto r = OptionsReader::FromFile(RobotFile(name));
    const RobotProfile p = ReadRobotProfile(r);
    EXPECT_NO_THROW(r.Finish());
    EXPECT_EQ(p.name, name);
  }
}

TEST(RobotProfile, Pr2IsOmnidirectionalWithSquareFootprint) {
  auto r = OptionsReader::FromFile(RobotFile("pr2"));
  const RobotProfile p = ReadRobotProfile(r);
  r.Finish();
  EXPECT_EQ(p.drive, DriveType::kOmnidirectional);
  EXPECT_DOUBLE_EQ(p.footprint.radius_m, 0.34);
  ASSERT_EQ(p.footprint.polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(p.limits.max_forward_mps, 0.7);
}

TEST(RobotProfile, DifferentialWithLateralSpeedIsRejected) {
  auto r = OptionsReader::FromString(R"(
name: bad
drive: differential
footprint: {radius_m: 0.3, polygon_xy_m: [1, 2, 3]}
limits: {max_forward_mps: 0.5, max_backward_mps: 0.1, max_lateral_mps: 0.2,
         max_angular_radps: 1.0, max_forward_accel_mps2: 0.5, max_lateral_accel_mps2: 0.0,
         max_angular_accel_radps2: 1.0}
)");
  ReadRobotProfile(r);
  try {
    r.Finish();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("limits.max_lateral_mps: must be 0 for a differential-drive robot"),
              std::string::npos) << what;
    EXPECT_NE(what.find("footprint.polygon_xy_m"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace coopnav
