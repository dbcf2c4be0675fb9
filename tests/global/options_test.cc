#include "global/global_planner_options.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace coopnav::global {
namespace {

const std::string kConfig = std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml";

TEST(GlobalPlannerOptionsTest, ShippedConfigEqualsStructDefaults) {
  OptionsReader root = OptionsReader::FromFile(kConfig);
  root.SkipAllExcept("global_planner");
  OptionsReader reader = root.Child("global_planner");
  const GlobalPlannerOptions o = ReadGlobalPlannerOptions(reader);
  ASSERT_NO_THROW(root.Finish());
  const GlobalPlannerOptions d;
  EXPECT_DOUBLE_EQ(o.costmap.inscribed_radius_m, d.costmap.inscribed_radius_m);
  EXPECT_DOUBLE_EQ(o.costmap.inflation_radius_m, d.costmap.inflation_radius_m);
  EXPECT_DOUBLE_EQ(o.costmap.cost_scaling_factor, d.costmap.cost_scaling_factor);
  EXPECT_EQ(o.costmap.lethal_threshold, d.costmap.lethal_threshold);
  EXPECT_EQ(o.costmap.unknown_is_lethal, d.costmap.unknown_is_lethal);
  EXPECT_EQ(o.humans.enabled, d.humans.enabled);
  EXPECT_DOUBLE_EQ(o.humans.safety_weight, d.humans.safety_weight);
  EXPECT_DOUBLE_EQ(o.humans.safety_sigma_m, d.humans.safety_sigma_m);
  EXPECT_DOUBLE_EQ(o.humans.safety_radius_m, d.humans.safety_radius_m);
  EXPECT_DOUBLE_EQ(o.humans.visibility_weight, d.humans.visibility_weight);
  EXPECT_DOUBLE_EQ(o.humans.visibility_sigma_m, d.humans.visibility_sigma_m);
  EXPECT_DOUBLE_EQ(o.humans.visibility_radius_m, d.humans.visibility_radius_m);
  EXPECT_NEAR(o.humans.field_of_view_rad, d.humans.field_of_view_rad, 1e-12);
  EXPECT_EQ(o.planner.planner, d.planner.planner);
  EXPECT_DOUBLE_EQ(o.planner.time_budget_s, d.planner.time_budget_s);
  EXPECT_EQ(o.planner.max_evaluations, d.planner.max_evaluations);
  EXPECT_EQ(o.planner.stop_at_first_solution, d.planner.stop_at_first_solution);
  EXPECT_EQ(o.planner.reuse_roadmap, d.planner.reuse_roadmap);
  EXPECT_EQ(o.planner.roadmap_max_vertices, d.planner.roadmap_max_vertices);
  EXPECT_DOUBLE_EQ(o.planner.roadmap_vertices_per_m2, d.planner.roadmap_vertices_per_m2);
  EXPECT_DOUBLE_EQ(o.planner.warmup_time_s, d.planner.warmup_time_s);
  EXPECT_DOUBLE_EQ(o.planner.range_m, d.planner.range_m);
  EXPECT_DOUBLE_EQ(o.planner.cost_weight, d.planner.cost_weight);
  EXPECT_EQ(o.planner.simplify, d.planner.simplify);
  EXPECT_DOUBLE_EQ(o.planner.simplify_time_s, d.planner.simplify_time_s);
  EXPECT_EQ(o.planner.smooth, d.planner.smooth);
  EXPECT_DOUBLE_EQ(o.planner.via_point_spacing_m, d.planner.via_point_spacing_m);
  EXPECT_EQ(o.planner.random_seed, d.planner.random_seed);
  EXPECT_DOUBLE_EQ(o.replan.periodic_replan_period_s, d.replan.periodic_replan_period_s);
  EXPECT_EQ(o.replan.replan_when_blocked, d.replan.replan_when_blocked);
  EXPECT_DOUBLE_EQ(o.replan.stray_distance_m, d.replan.stray_distance_m);
  EXPECT_DOUBLE_EQ(o.replan.min_replan_interval_s, d.replan.min_replan_interval_s);
  EXPECT_DOUBLE_EQ(o.replan.failure_retry_period_s, d.replan.failure_retry_period_s);
}

std::string ConfigWith(const std::string& from, const std::string& to) {
  std::ifstream in(kConfig);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

std::string ErrorsOf(const std::string& text) {
  OptionsReader root = OptionsReader::FromString(text);
  root.SkipAllExcept("global_planner");
  OptionsReader reader = root.Child("global_planner");
  ReadGlobalPlannerOptions(reader);
  try {
    root.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GlobalPlannerOptionsTest, ErrorsNameTheKey) {
  EXPECT_NE(ErrorsOf(ConfigWith("type: prm_star", "type: kpiece")).find(
                "global_planner.planner.type"),
            std::string::npos);
  EXPECT_NE(ErrorsOf(ConfigWith("unknown_cells: lethal", "unknown_cells: maybe")).find(
                "global_planner.costmap.unknown_cells"),
            std::string::npos);
  EXPECT_NE(ErrorsOf(ConfigWith("time_budget_s: 0.06", "time_budget_s: -1")).find(
                "global_planner.planner.time_budget_s"),
            std::string::npos);
  EXPECT_NE(ErrorsOf(ConfigWith("inflation_radius_m: 1.0", "inflation_radius_m: 0.1")).find(
                "global_planner.costmap.inflation_radius_m"),
            std::string::npos);
  EXPECT_NE(ErrorsOf(ConfigWith("smooth: true", "smooth: true\n    smoothness: 3")).find(
                "smoothness"),
            std::string::npos);
  EXPECT_EQ(ErrorsOf(ConfigWith("smooth: true", "smooth: false")), "");
}

}  // namespace
}  // namespace coopnav::global
