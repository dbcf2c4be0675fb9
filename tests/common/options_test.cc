#include "common/options.h"

#include <gtest/gtest.h>

namespace coopnav {
namespace {

enum class Mode { kFast, kSlow };

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionsReader, ReadsTypedValuesInRange) {
  auto r = OptionsReader::FromString(
      "rate_hz: 10\nname: pr2\nenabled: true\nmode: slow\nlimits: {max_speed_mps: 0.7}\n"
      "radii: [0.3, 0.35]\n");
  EXPECT_EQ(r.GetInt("rate_hz", 1, 50), 10);
  EXPECT_EQ(r.GetString("name"), "pr2");
  EXPECT_TRUE(r.GetBool("enabled"));
  EXPECT_EQ(r.GetEnum<Mode>("mode", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}}), Mode::kSlow);
  auto limits = r.Child("limits");
  EXPECT_DOUBLE_EQ(limits.GetDouble("max_speed_mps", 0.0, 5.0), 0.7);
  EXPECT_EQ(r.GetDoubleList("radii", 0.0, 1.0, 1, 4), (std::vector<double>{0.3, 0.35}));
  EXPECT_NO_THROW(r.Finish());
}

TEST(OptionsReader, OutOfRangeNamesTheFullKeyAndRange) {
  auto r = OptionsReader::FromString("planner: {weights: {safety: 2000}}\n");
  auto w = r.Child("planner").Child("weights");
  w.GetDouble("safety", 0.0, 1000.0);
  const std::string err = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(err.find("planner.weights.safety: 2000 is outside [0, 1000]"), std::string::npos)
      << err;
}

TEST(OptionsReader, UnknownAndMissingKeysAreAllReported) {
  auto r = OptionsReader::FromString("loop: {rate_hz: 10, rate_hzz: 12}\n");
  auto loop = r.Child("loop");
  loop.GetInt("rate_hz", 1, 50);
  loop.GetDouble("budget_ms", 1.0, 100.0);
  const std::string err = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(err.find("loop.rate_hzz: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("loop.budget_ms: missing required key"), std::string::npos) << err;
  EXPECT_NE(err.find("2 configuration error(s)"), std::string::npos) << err;
}

// A list or a map as a key (YAML's "? " explicit key) is a ConfigError naming where, never a
// yaml-cpp exception (the config fuzzer's crash, fuzz/regressions/config/).
TEST(OptionsReader, NonScalarKeyIsAConfigError) {
  auto r = OptionsReader::FromString("loop:\n  rate_hz: 10\n  ? {horizon_s: 5.0}\n  : 1\n? [a, b]\n: 2\n");
  r.SkipAllExcept("loop");
  auto loop = r.Child("loop");
  loop.GetInt("rate_hz", 1, 50);
  const std::string err = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(err.find("loop: a key that is not a name"), std::string::npos) << err;
  EXPECT_NE(err.find("(top level): a key that is not a name"), std::string::npos) << err;
  EXPECT_NE(err.find("2 configuration error(s)"), std::string::npos) << err;
}

TEST(OptionsReader, WrongTypesAndBadEnumsAreErrors) {
  auto r = OptionsReader::FromString("a: fast\nb: maybe\nc: medium\nd: .nan\n");
  r.GetDouble("a", 0, 1);
  r.GetBool("b");
  r.GetEnum<Mode>("c", {{"fast", Mode::kFast}, {"slow", Mode::kSlow}});
  r.GetDouble("d", 0, 1);
  const std::string err = ErrorOf([&] { r.Finish(); });
  EXPECT_NE(err.find("a: expected a number"), std::string::npos) << err;
  EXPECT_NE(err.find("b: expected true or false"), std::string::npos) << err;
  EXPECT_NE(err.find("c: 'medium' is not one of {fast, slow}"), std::string::npos) << err;
  EXPECT_NE(err.find("d: nan is outside"), std::string::npos) << err;
}

TEST(OptionsReader, SyntaxErrorNamesTheSource) {
  const std::string err =
      ErrorOf([] { OptionsReader::FromString("a: [1, 2\n", "robot.yaml"); });
  EXPECT_NE(err.find("robot.yaml"), std::string::npos) << err;
}

TEST(OptionsReader, MissingFileIsAClearError) {
  const std::string err = ErrorOf([] { OptionsReader::FromFile("/nonexistent/coopnavd.yaml"); });
  EXPECT_NE(err.find("/nonexistent/coopnavd.yaml: cannot open file"), std::string::npos) << err;
}

}  // namespace
}  // namespace coopnav
