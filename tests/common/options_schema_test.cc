// OptionsReader::RecordSchema: what the generated parameter reference (docs/parameters.md) is
// made of. Each typed read records its key path, type, allowed values and the file's value.
#include <gtest/gtest.h>

#include "common/options.h"

namespace coopnav {
namespace {

enum class Mode { kFast, kSlow };

const OptionSchemaEntry* Find(const OptionsReader& r, const std::string& path) {
  for (const auto& e : r.schema()) {
    if (e.path == path) return &e;
  }
  return nullptr;
}

TEST(OptionsSchema, RecordsPathTypeRangeAndValueOfEveryRead) {
  auto r = OptionsReader::FromString(
      "loop: {rate_hz: 10.5, priority: 3, enabled: true, mode: slow, name: pr2}\n"
      "footprint: {polygon_xy_m: [0.3, 0.3, -0.3, 0.3, 0.0, -0.3], frames: [map, odom]}\n");
  r.RecordSchema();
  auto loop = r.Child("loop");
  EXPECT_DOUBLE_EQ(loop.GetDouble("rate_hz", 1.0, 50.0), 10.5);
  EXPECT_EQ(loop.GetInt("priority", 0, 99), 3);
  EXPECT_TRUE(loop.GetBool("enabled"));
  EXPECT_EQ(loop.GetEnum<Mode>("mode", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}}),
            Mode::kSlow);
  EXPECT_EQ(loop.GetString("name"), "pr2");
  auto fp = r.Child("footprint");
  EXPECT_EQ(fp.GetDoubleList("polygon_xy_m", -3.0, 3.0, 0, 64).size(), 6u);
  EXPECT_EQ(fp.GetStringList("frames").size(), 2u);
  EXPECT_NO_THROW(r.Finish());

  ASSERT_EQ(r.schema().size(), 7u);
  const auto* rate = Find(r, "loop.rate_hz");
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(rate->type, "number");
  EXPECT_EQ(rate->allowed, "[1, 50]");
  EXPECT_EQ(rate->value, "10.5");
  const auto* prio = Find(r, "loop.priority");
  ASSERT_NE(prio, nullptr);
  EXPECT_EQ(prio->type, "integer");
  EXPECT_EQ(prio->allowed, "[0, 99]");
  EXPECT_EQ(prio->value, "3");
  EXPECT_EQ(Find(r, "loop.enabled")->type, "boolean");
  // An enum is one entry of type enum listing its names (not a second "string" entry).
  const auto* mode = Find(r, "loop.mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, "enum");
  EXPECT_EQ(mode->allowed, "fast | slow");
  EXPECT_EQ(mode->value, "slow");
  EXPECT_EQ(Find(r, "loop.name")->allowed, "any, not empty");
  const auto* poly = Find(r, "footprint.polygon_xy_m");
  ASSERT_NE(poly, nullptr);
  EXPECT_EQ(poly->type, "list of numbers");
  EXPECT_EQ(poly->allowed, "0 to 64 numbers in [-3, 3]");
  EXPECT_EQ(poly->value, "[0.3, 0.3, -0.3, 0.3, 0.0, -0.3]");
  EXPECT_EQ(Find(r, "footprint.frames")->value, "[map, odom]");
  // Reading order is kept: the reference lists keys the way the components read them.
  EXPECT_EQ(r.schema().front().path, "loop.rate_hz");
  EXPECT_EQ(r.schema().back().path, "footprint.frames");
}

TEST(OptionsSchema, ListItemsAreOneEntryPerKeyWhateverTheirCount) {
  auto r = OptionsReader::FromString("goals: [{x_m: 1, y_m: 2}, {x_m: 3, y_m: 4}]\n");
  r.RecordSchema();
  for (OptionsReader g : r.ChildList("goals")) {
    g.GetDouble("x_m", -10, 10);
    g.GetDouble("y_m", -10, 10);
  }
  r.Finish();
  ASSERT_EQ(r.schema().size(), 3u);
  EXPECT_EQ(r.schema()[0].path, "goals");
  EXPECT_EQ(r.schema()[0].type, "list of maps");
  EXPECT_EQ(r.schema()[1].path, "goals[].x_m");
  EXPECT_EQ(r.schema()[2].path, "goals[].y_m");
}

TEST(OptionsSchema, DescribeAllowedReplacesTheTextOfAKeyAlreadyRead) {
  auto r = OptionsReader::FromString("topics: {namespace: robot1, scan: rt/scan}\n");
  r.RecordSchema();
  auto t = r.Child("topics");
  t.GetString("namespace", true);
  t.GetString("scan");
  t.DescribeAllowed("namespace", "ROS 2 name tokens");
  r.Finish();
  EXPECT_EQ(Find(r, "topics.namespace")->allowed, "ROS 2 name tokens");
  EXPECT_EQ(Find(r, "topics.scan")->allowed, "any, not empty");

  auto plain = OptionsReader::FromString("a: x\n");
  plain.GetString("a");
  plain.DescribeAllowed("a", "anything");  // not recording: nothing to describe
  EXPECT_TRUE(plain.schema().empty());
}

TEST(OptionsSchema, NothingIsRecordedUnlessAskedAndErrorsAreUnchanged) {
  auto plain = OptionsReader::FromString("a: 2000\n");
  plain.GetDouble("a", 0.0, 1000.0);
  EXPECT_TRUE(plain.schema().empty());

  // Recording changes neither values nor the errors a user sees.
  auto recorded = OptionsReader::FromString("a: 2000\nmode: medium\n");
  recorded.RecordSchema();
  recorded.GetDouble("a", 0.0, 1000.0);
  recorded.GetEnum<Mode>("mode", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}});
  std::string err;
  try {
    recorded.Finish();
  } catch (const ConfigError& e) {
    err = e.what();
  }
  EXPECT_NE(err.find("a: 2000 is outside [0, 1000]"), std::string::npos) << err;
  EXPECT_NE(err.find("mode: 'medium' is not one of {fast, slow}"), std::string::npos) << err;
  EXPECT_NE(err.find("2 configuration error(s)"), std::string::npos) << err;
  EXPECT_EQ(recorded.schema().size(), 2u);
  EXPECT_EQ(recorded.schema()[0].value, "2000");
}

}  // namespace
}  // namespace coopnav
