// The evaluation summary: groups in first-seen order, the counts, and means/percentiles computed
// by hand for two groups.
#include "tools/report/summary.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace coopnav::report {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_summary_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (const char c : s) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back().push_back(c);
    }
  }
  return out;
}

Metrics Run(const std::string& planner, bool success, bool collision, double time_s,
            double min_distance_m, double delay_s) {
  Metrics m;
  m.scenario = "corridor";
  m.planner = planner;
  m.success = success;
  m.collision = collision;
  m.timeout = !success && !collision;
  m.time_to_goal_s = time_s;
  m.path_length_ratio = 1.1;
  m.min_distance_m = min_distance_m;
  m.personal_pct = 10.0;
  m.min_ttc_s = std::numeric_limits<double>::infinity();
  m.human_delay_s = delay_s;
  m.plan_ms_p50 = success ? 2.0 : 4.0;
  m.plan_ms_p99 = success ? 5.0 : 9.0;
  m.sample_dt_s = 0.05;
  return m;
}

std::vector<Metrics> Runs() {
  // Interleaved: cooperative (3 runs: 2 successes, 1 collision) first seen, then reactive (1
  // timeout).
  return {Run("cooperative", true, false, 10.0, 0.5, 1.0),
          Run("reactive", false, false, 60.0, 0.2, std::nan("")),
          Run("cooperative", true, false, 12.0, 0.7, 2.0),
          Run("cooperative", false, true, 30.0, 0.0, 3.0)};
}

TEST(SummaryTest, CsvHasOneRowPerGroupWithCountsMeansAndPercentiles) {
  const std::string csv = TempPath("s.csv");
  const std::string md = TempPath("s.md");
  const std::vector<Metrics> runs = Runs();
  std::string error;
  ASSERT_TRUE(WriteSummary(runs, csv, md, &error)) << error;
  const std::vector<std::string> lines = Split(ReadFile(csv), '\n');
  ASSERT_EQ(lines.size(), 4u);  // header, two groups, trailing newline
  EXPECT_EQ(lines[3], "");
  const std::vector<std::string> header = Split(lines[0], ',');
  ASSERT_EQ(header.size(), 6u + 21u * 3u);
  std::map<std::string, std::string> cooperative;
  std::map<std::string, std::string> reactive;
  const std::vector<std::string> row1 = Split(lines[1], ',');
  const std::vector<std::string> row2 = Split(lines[2], ',');
  ASSERT_EQ(row1.size(), header.size());
  ASSERT_EQ(row2.size(), header.size());
  for (size_t i = 0; i < header.size(); ++i) {
    cooperative[header[i]] = row1[i];
    reactive[header[i]] = row2[i];
  }
  EXPECT_EQ(cooperative["scenario"], "corridor");
  EXPECT_EQ(cooperative["planner"], "cooperative");  // first seen first
  EXPECT_EQ(cooperative["n"], "3");
  EXPECT_NEAR(std::stod(cooperative["success_pct"]), 200.0 / 3.0, 1e-4);
  EXPECT_EQ(cooperative["collisions"], "1");
  EXPECT_EQ(cooperative["timeouts"], "0");
  // Time to goal over the successful runs only: 10 and 12.
  EXPECT_DOUBLE_EQ(std::stod(cooperative["time_to_goal_s_mean"]), 11.0);
  EXPECT_DOUBLE_EQ(std::stod(cooperative["time_to_goal_s_p50"]), 11.0);
  EXPECT_DOUBLE_EQ(std::stod(cooperative["time_to_goal_s_p90"]), 11.8);
  // Min distance over all runs: 0, 0.5, 0.7 -> mean 0.4, p50 0.5, p90 0.5 + 0.8 * 0.2.
  EXPECT_DOUBLE_EQ(std::stod(cooperative["min_distance_m_mean"]), 0.4);
  EXPECT_DOUBLE_EQ(std::stod(cooperative["min_distance_m_p50"]), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(cooperative["min_distance_m_p90"]), 0.66);
  EXPECT_DOUBLE_EQ(std::stod(cooperative["human_delay_s_mean"]), 2.0);
  // Undefined everywhere (+inf ttc): empty cells, not "inf".
  EXPECT_EQ(cooperative["min_ttc_s_mean"], "");
  EXPECT_EQ(reactive["planner"], "reactive");
  EXPECT_EQ(reactive["n"], "1");
  EXPECT_EQ(reactive["success_pct"], "0");
  EXPECT_EQ(reactive["timeouts"], "1");
  EXPECT_EQ(reactive["time_to_goal_s_mean"], "");  // no successful run
  EXPECT_EQ(reactive["human_delay_s_mean"], "");   // NaN left out
  EXPECT_DOUBLE_EQ(std::stod(reactive["min_distance_m_mean"]), 0.2);
  std::filesystem::remove(csv);
  std::filesystem::remove(md);
}

TEST(SummaryTest, MarkdownTableHasTheReadableSubset) {
  const std::string csv = TempPath("t.csv");
  const std::string md = TempPath("t.md");
  const std::vector<Metrics> runs = Runs();
  std::string error;
  ASSERT_TRUE(WriteSummary(runs, csv, md, &error)) << error;
  const std::vector<std::string> lines = Split(ReadFile(md), '\n');
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("| scenario | planner | runs | success % | collisions |", 0), 0u)
      << lines[0];
  EXPECT_EQ(lines[1].rfind("| --- | --- |", 0), 0u);
  // min dist p10 over 0, 0.5, 0.7 = 0.1; plan p50 = median of the runs' p50s (2, 2, 4);
  // plan p99 = the worst run's p99 (9).
  EXPECT_EQ(lines[2],
            "| corridor | cooperative | 3 | 67 | 1 | 11.0 | 1.10 | 0.10 | 0.40 | 10.0 | 0.00 | "
            "2.00 | 2.00 | 9.00 |");
  EXPECT_EQ(lines[3],
            "| corridor | reactive | 1 | 0 | 0 | - | - | 0.20 | 0.20 | 10.0 | 0.00 | - | 4.00 | "
            "9.00 |");
  EXPECT_NE(ReadFile(md).find("Sampled every 0.05 s."), std::string::npos);
  std::filesystem::remove(csv);
  std::filesystem::remove(md);
}

TEST(SummaryTest, UnwritablePathIsAnError) {
  const std::vector<Metrics> runs = Runs();
  std::string error;
  EXPECT_FALSE(WriteSummary(runs, "/nonexistent-dir/s.csv", TempPath("u.md"), &error));
  EXPECT_NE(error.find("/nonexistent-dir/s.csv"), std::string::npos);
}

}  // namespace
}  // namespace coopnav::report
