#include "planner/terms/terms_options.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

namespace coopnav::planner {
namespace {

const std::string kShippedConfig = std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml";

// The shipped `planner.terms` sub-map as YAML text (yaml-cpp keeps the scalars as written).
std::string ShippedTermsText() {
  const YAML::Node root = YAML::LoadFile(kShippedConfig);
  return YAML::Dump(root["planner"]["terms"]);
}

std::string FinishError(OptionsReader& r) {
  try {
    r.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TermsOptions, ShippedConfigEqualsTheStructDefaults) {
  OptionsReader r = OptionsReader::FromString(ShippedTermsText());
  const TermsOptions o = ReadTermsOptions(r);
  EXPECT_EQ(FinishError(r), "");
  EXPECT_TRUE(o == TermsOptions{});
  // A few spot checks against planner-formulas.md, so a default changed in both places shows.
  EXPECT_DOUBLE_EQ(o.human_robot_safety.min_distance_m, 0.6);
  EXPECT_DOUBLE_EQ(o.time_to_collision.threshold_s, 5.0);
  EXPECT_DOUBLE_EQ(o.kinematics.weight, 1000.0);
  EXPECT_DOUBLE_EQ(o.robot_footprint.radius_m, 0.34);
  EXPECT_FALSE(o.relative_velocity.enabled);
  EXPECT_TRUE(o.passing_speed.enabled);
}

// The shipped file's text with one replacement.
std::string ShippedWith(const std::string& from, const std::string& to) {
  std::string text = ShippedTermsText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(TermsOptions, OutOfRangeValueIsReportedWithItsKey) {
  OptionsReader r = OptionsReader::FromString(ShippedWith("threshold_s: 5.0", "threshold_s: -1.0"));
  ReadTermsOptions(r);
  const std::string err = FinishError(r);
  EXPECT_NE(err.find("time_to_collision.threshold_s"), std::string::npos) << err;
}

TEST(TermsOptions, PassingSpeedRampMustRiseWithDistance) {
  OptionsReader r =
      OptionsReader::FromString(ShippedWith("far_distance_m: 1.2", "far_distance_m: 0.45"));
  ReadTermsOptions(r);
  const std::string err = FinishError(r);
  EXPECT_NE(err.find("passing_speed.far_distance_m"), std::string::npos) << err;
  EXPECT_NE(err.find("greater than near_distance_m"), std::string::npos) << err;
}

TEST(TermsOptions, UnknownKeyIsReported) {
  OptionsReader r = OptionsReader::FromString(
      ShippedWith("penalty_epsilon: 0.05", "penalty_epsilon: 0.05\npenalty_epsilonn: 1"));
  ReadTermsOptions(r);
  const std::string err = FinishError(r);
  EXPECT_NE(err.find("penalty_epsilonn: unknown key"), std::string::npos) << err;
}

// The robot's limits belong to the robot profile: the terms section must not carry them.
TEST(TermsOptions, RobotLimitsAreNotPlannerConfiguration) {
  OptionsReader r = OptionsReader::FromString(
      ShippedWith("penalty_epsilon: 0.05", "penalty_epsilon: 0.05\nrobot_model: holonomic"));
  ReadTermsOptions(r);
  EXPECT_NE(FinishError(r).find("robot_model: unknown key"), std::string::npos);
}

TEST(TermsOptions, PolygonFootprintCircumscribedRadius) {
  RobotFootprintOptions o;
  o.type = FootprintType::kPolygon;
  o.polygon_m = {{0.4, 0.3}, {-0.2, 0.3}, {-0.2, -0.3}};
  EXPECT_DOUBLE_EQ(MakeRobotFootprint(o).circumscribed_radius_m(), 0.5);
}

TEST(TermsOptions, NominalSpeedAboveTheLimitIsRejected) {
  OptionsReader r =
      OptionsReader::FromString(ShippedWith("nominal_speed_mps: 1.1", "nominal_speed_mps: 1.5"));
  ReadTermsOptions(r);
  EXPECT_NE(FinishError(r).find("human_nominal_speed.nominal_speed_mps"), std::string::npos);
}

}  // namespace
}  // namespace coopnav::planner
