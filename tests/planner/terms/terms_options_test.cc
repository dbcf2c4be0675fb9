#include "planner/terms/terms_options.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace coopnav::planner {
namespace {

const std::string kShippedConfig = std::string(COOPNAV_SOURCE_DIR) + "/config/planner_terms.yaml";

std::string FinishError(OptionsReader& r) {
  try {
    r.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TermsOptions, ShippedConfigEqualsTheStructDefaults) {
  OptionsReader r = OptionsReader::FromFile(kShippedConfig);
  const TermsOptions o = ReadTermsOptions(r);
  EXPECT_EQ(FinishError(r), "");
  EXPECT_TRUE(o == TermsOptions{});
  // A few spot checks against planner-formulas.md, so a default changed in both places shows.
  EXPECT_DOUBLE_EQ(o.human_robot_safety.min_distance_m, 0.6);
  EXPECT_DOUBLE_EQ(o.time_to_collision.threshold_s, 5.0);
  EXPECT_DOUBLE_EQ(o.kinematics.weight, 1000.0);
  EXPECT_DOUBLE_EQ(o.robot_footprint.radius_m, 0.34);
  EXPECT_FALSE(o.relative_velocity.enabled);
}

// The shipped file's text with one replacement.
std::string ShippedWith(const std::string& from, const std::string& to) {
  std::ifstream in(kShippedConfig);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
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

TEST(TermsOptions, UnknownKeyAndBadEnumAreReported) {
  OptionsReader r = OptionsReader::FromString(
      ShippedWith("robot_model: differential_drive", "robot_model: tank\nrobot_modle: x"));
  ReadTermsOptions(r);
  const std::string err = FinishError(r);
  EXPECT_NE(err.find("robot_model: 'tank' is not one of"), std::string::npos) << err;
  EXPECT_NE(err.find("robot_modle: unknown key"), std::string::npos) << err;
}

TEST(TermsOptions, PolygonFootprintNeedsThreeVertices) {
  OptionsReader r = OptionsReader::FromString(ShippedWith("type: circle", "type: polygon"));
  ReadTermsOptions(r);
  EXPECT_NE(FinishError(r).find("robot_footprint.polygon_m"), std::string::npos);

  const std::string polygon = ShippedWith("polygon_m: []",
                                          "polygon_m: [{x: 0.4, y: 0.3}, "
                                          "{x: -0.2, y: 0.3}, {x: -0.2, y: -0.3}]");
  const size_t at = polygon.find("type: circle");
  ASSERT_NE(at, std::string::npos);
  std::string text = polygon;
  text.replace(at, 12, "type: polygon");
  OptionsReader ok = OptionsReader::FromString(text);
  const TermsOptions o = ReadTermsOptions(ok);
  EXPECT_EQ(FinishError(ok), "");
  ASSERT_EQ(o.robot_footprint.type, FootprintType::kPolygon);
  ASSERT_EQ(o.robot_footprint.polygon_m.size(), 3u);
  EXPECT_EQ(o.robot_footprint.polygon_m[1], (Vec2{-0.2, 0.3}));
  EXPECT_DOUBLE_EQ(MakeRobotFootprint(o.robot_footprint).circumscribed_radius_m(), 0.5);
}

TEST(TermsOptions, NominalSpeedAboveTheLimitIsRejected) {
  OptionsReader r =
      OptionsReader::FromString(ShippedWith("nominal_speed_mps: 1.1", "nominal_speed_mps: 1.5"));
  ReadTermsOptions(r);
  EXPECT_NE(FinishError(r).find("human_nominal_speed.nominal_speed_mps"), std::string::npos);
}

}  // namespace
}  // namespace coopnav::planner
