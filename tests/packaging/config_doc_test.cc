// tools/config_doc: comments of the shipped YAML files by key path, and the rendered reference.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/options.h"
#include "tools/config_doc/parameter_reference.h"
#include "tools/config_doc/yaml_comments.h"

namespace coopnav::config_doc {
namespace {

TEST(YamlComments, LeadingEndOfLineAndContinuationCommentsByPath) {
  const std::string text =
      "# The file.\n"
      "# Second line.\n"
      "\n"
      "dds:\n"
      "  domain_id: 0       # 0..232\n"
      "  # Above the key,\n"
      "  # two lines.\n"
      "  profile: x         # and after it\n"
      "                     # continued here\n"
      "# ---------------------------\n"
      "loop:                # the loop\n"
      "  rate_hz: 10.0\n"
      "  name: \"a # b\"      # not a comment inside quotes\n"
      "  list: [1, 2]       # flow list\n";
  const auto c = ReadYamlComments(text);
  EXPECT_EQ(c.at(""), "The file. Second line.");
  EXPECT_EQ(c.at("dds"), "");
  EXPECT_EQ(c.at("dds.domain_id"), "0..232");
  EXPECT_EQ(c.at("dds.profile"), "Above the key, two lines. and after it continued here");
  EXPECT_EQ(c.at("loop"), "the loop");  // the separator line is dropped, not leading
  EXPECT_EQ(c.at("loop.rate_hz"), "");
  EXPECT_EQ(c.at("loop.name"), "not a comment inside quotes");
  EXPECT_EQ(c.at("loop.list"), "flow list");
}

TEST(YamlComments, DescriptionRightAboveTheFirstKeyBelongsToTheFile) {
  const auto c = ReadYamlComments("# A robot.\nname: r\nlimits:\n  max_mps: 1  # fast\n");
  EXPECT_EQ(c.at(""), "A robot.");
  EXPECT_EQ(c.at("name"), "");
  EXPECT_EQ(c.at("limits.max_mps"), "fast");
}

TEST(YamlComments, ShippedConfigHasACommentForDocumentedKeys) {
  std::ifstream in(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto c = ReadYamlComments(ss.str());
  EXPECT_EQ(c.at("dds.domain_id"), "0..232");
  EXPECT_EQ(c.at("loop.rate_hz"), "planning loop rate, 1..50 Hz");
  EXPECT_NE(c.at("perception.obstacle_map.shadow_size_m").find("4 bytes + 4 bytes per cell"),
            std::string::npos);
  EXPECT_NE(c.at("global_planner.costmap.inscribed_radius_m").find("INSCRIBED_INFLATED_OBSTACLE"),
            std::string::npos);
}

TEST(ParameterReference, OneTablePerMapWithEscapedCellsAndAProfileColumnEach) {
  const std::vector<OptionSchemaEntry> daemon = {{"dds.domain_id", "integer", "[0, 232]", "0"},
                                                 {"dds.profile", "enum", "a | b", "a"},
                                                 {"loop.rate_hz", "number", "[1, 50]", "10.0"}};
  const std::map<std::string, std::string> comments = {
      {"", "Whole file."}, {"dds", "DDS things"}, {"dds.profile", "a | b | c"}};
  RobotProfileSchema r1{"alpha",
                        "First robot.",
                        {{"limits.v_mps", "number", "[0, 5]", "0.5"}},
                        {{"limits.v_mps", "top speed"}}};
  RobotProfileSchema r2{"beta", "Second robot.", {{"limits.v_mps", "number", "[0, 5]", "0.7"}}, {}};
  const std::string md = RenderParameterReference(daemon, comments, {r1, r2});
  EXPECT_NE(md.find("Whole file."), std::string::npos);
  EXPECT_NE(
      md.find("### `dds`\n\nDDS things\n\n| key | type | allowed | shipped value | description |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| `domain_id` | integer | [0, 232] | `0` |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `profile` | enum | a \\| b | `a` | a \\| b \\| c |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("### `loop`"), std::string::npos);
  EXPECT_NE(md.find("| key | type | allowed | alpha | beta | description |"), std::string::npos);
  EXPECT_NE(md.find("| `limits.v_mps` | number | [0, 5] | `0.5` | `0.7` | top speed |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- `beta`: Second robot."), std::string::npos);
}

}  // namespace
}  // namespace coopnav::config_doc
