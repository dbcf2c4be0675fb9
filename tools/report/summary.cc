// The evaluation summary (see summary.h).
//
// Statistics per group use the finite values only (an undefined metric, NaN or +inf, is left
// out, e.g. min_ttc_s of a run where nobody was ever on a collision course). Time to goal, path
// length and path length ratio are taken over the group's successful runs only, as CrowdNav
// reports navigation time: a failed run's "time to goal" is its time limit, not a result.
#include "tools/report/summary.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <utility>
#include <vector>

namespace coopnav::report {
namespace {

struct NumericMetric {
  const char* key;
  bool successful_runs_only;
  std::function<double(const Metrics&)> get;
};

const std::vector<NumericMetric>& NumericMetrics() {
  static const std::vector<NumericMetric> metrics = {
      {"time_to_goal_s", true, [](const Metrics& m) { return m.time_to_goal_s; }},
      {"path_length_m", true, [](const Metrics& m) { return m.path_length_m; }},
      {"path_length_ratio", true, [](const Metrics& m) { return m.path_length_ratio; }},
      {"min_distance_m", false, [](const Metrics& m) { return m.min_distance_m; }},
      {"intimate_pct", false, [](const Metrics& m) { return m.intimate_pct; }},
      {"personal_pct", false, [](const Metrics& m) { return m.personal_pct; }},
      {"social_pct", false, [](const Metrics& m) { return m.social_pct; }},
      {"min_ttc_s", false, [](const Metrics& m) { return m.min_ttc_s; }},
      {"backward_distance_m", false, [](const Metrics& m) { return m.backward_distance_m; }},
      {"stalled_s", false, [](const Metrics& m) { return m.stalled_s; }},
      {"max_speed_mps", false, [](const Metrics& m) { return m.max_speed_mps; }},
      {"mean_speed_mps", false, [](const Metrics& m) { return m.mean_speed_mps; }},
      {"jerk_mean", false, [](const Metrics& m) { return m.jerk_mean; }},
      {"heading_change_rad", false, [](const Metrics& m) { return m.heading_change_rad; }},
      {"human_detour_m", false, [](const Metrics& m) { return m.human_detour_m; }},
      {"human_delay_s", false, [](const Metrics& m) { return m.human_delay_s; }},
      {"plan_ms_p50", false, [](const Metrics& m) { return m.plan_ms_p50; }},
      {"plan_ms_p99", false, [](const Metrics& m) { return m.plan_ms_p99; }},
      {"plan_ms_max", false, [](const Metrics& m) { return m.plan_ms_max; }},
      {"cycles", false, [](const Metrics& m) { return static_cast<double>(m.cycles); }},
      {"overruns", false, [](const Metrics& m) { return static_cast<double>(m.overruns); }},
  };
  return metrics;
}

struct Group {
  std::string scenario;
  std::string planner;
  std::vector<const Metrics*> runs;
  double sample_dt_s = 0.0;
};

std::vector<Group> GroupRuns(std::span<const Metrics> runs) {
  std::vector<Group> groups;
  for (const Metrics& run : runs) {
    Group* group = nullptr;
    for (Group& g : groups) {
      if (g.scenario == run.scenario && g.planner == run.planner) group = &g;
    }
    if (group == nullptr) {
      groups.push_back({run.scenario, run.planner, {}, run.sample_dt_s});
      group = &groups.back();
    }
    group->runs.push_back(&run);
  }
  return groups;
}

struct Stats {
  double mean = std::nan("");
  double p10 = std::nan("");
  double p50 = std::nan("");
  double p90 = std::nan("");
  double max = std::nan("");
};

Stats StatsOf(const Group& group, const NumericMetric& metric) {
  std::vector<double> values;
  for (const Metrics* run : group.runs) {
    if (metric.successful_runs_only && !run->success) continue;
    const double v = metric.get(*run);
    if (std::isfinite(v)) values.push_back(v);
  }
  Stats s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.p10 = Percentile(values, 10.0);
  s.p50 = Percentile(values, 50.0);
  s.p90 = Percentile(values, 90.0);
  s.max = Percentile(values, 100.0);
  return s;
}

const NumericMetric& Find(const char* key) {
  for (const NumericMetric& m : NumericMetrics()) {
    if (std::string(m.key) == key) return m;
  }
  std::abort();  // a key of this file's own tables
}

// A CSV field: quoted if it needs to be.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  return out + "\"";
}

std::string Number(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string MarkdownCell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

int Count(const Group& g, bool Metrics::*flag) {
  int n = 0;
  for (const Metrics* run : g.runs) n += (run->*flag) ? 1 : 0;
  return n;
}

double SuccessPct(const Group& g) {
  return 100.0 * Count(g, &Metrics::success) / static_cast<double>(g.runs.size());
}

std::string Csv(const std::vector<Group>& groups) {
  std::string out = "scenario,planner,n,success_pct,collisions,timeouts";
  for (const NumericMetric& m : NumericMetrics()) {
    for (const char* stat : {"mean", "p50", "p90"}) {
      out.append(",").append(m.key).append("_").append(stat);
    }
  }
  out.append("\n");
  for (const Group& g : groups) {
    out.append(CsvField(g.scenario)).append(",").append(CsvField(g.planner));
    out.append(",").append(std::to_string(g.runs.size()));
    out.append(",").append(Number(SuccessPct(g)));
    out.append(",").append(std::to_string(Count(g, &Metrics::collision)));
    out.append(",").append(std::to_string(Count(g, &Metrics::timeout)));
    for (const NumericMetric& m : NumericMetrics()) {
      const Stats s = StatsOf(g, m);
      out.append(",").append(Number(s.mean));
      out.append(",").append(Number(s.p50));
      out.append(",").append(Number(s.p90));
    }
    out.append("\n");
  }
  return out;
}

std::string Markdown(const std::vector<Group>& groups) {
  std::string out =
      "| scenario | planner | runs | success % | collisions | time to goal (s) | path ratio | "
      "min dist p10 (m) | min dist mean (m) | personal % | backward (m) | human delay (s) | "
      "plan p50 (ms) | plan p99 (ms) |\n"
      "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
      "| ---: |\n";
  auto cell = [](double v, const char* format) {
    const std::string s = Number(v, format);
    return s.empty() ? std::string("-") : s;
  };
  for (const Group& g : groups) {
    const Stats min_distance = StatsOf(g, Find("min_distance_m"));
    const Stats plan_p50 = StatsOf(g, Find("plan_ms_p50"));
    const Stats plan_p99 = StatsOf(g, Find("plan_ms_p99"));
    out.append("| ").append(MarkdownCell(g.scenario));
    out.append(" | ").append(MarkdownCell(g.planner));
    out.append(" | ").append(std::to_string(g.runs.size()));
    out.append(" | ").append(cell(SuccessPct(g), "%.0f"));
    out.append(" | ").append(std::to_string(Count(g, &Metrics::collision)));
    out.append(" | ").append(cell(StatsOf(g, Find("time_to_goal_s")).mean, "%.1f"));
    out.append(" | ").append(cell(StatsOf(g, Find("path_length_ratio")).mean, "%.2f"));
    out.append(" | ").append(cell(min_distance.p10, "%.2f"));
    out.append(" | ").append(cell(min_distance.mean, "%.2f"));
    out.append(" | ").append(cell(StatsOf(g, Find("personal_pct")).mean, "%.1f"));
    out.append(" | ").append(cell(StatsOf(g, Find("backward_distance_m")).mean, "%.2f"));
    out.append(" | ").append(cell(StatsOf(g, Find("human_delay_s")).mean, "%.2f"));
    out.append(" | ").append(cell(plan_p50.p50, "%.2f"));
    out.append(" | ").append(cell(plan_p99.max, "%.2f"));
    out.append(" |\n");
  }
  // State the sampling rate with the numbers (it changes several of them).
  std::vector<double> rates;
  for (const Group& g : groups) {
    bool seen = false;
    for (const double r : rates) seen = seen || r == g.sample_dt_s;
    if (!seen) rates.push_back(g.sample_dt_s);
  }
  out.append(
      "\nMeans over the runs of each group; time to goal and path ratio over its successful runs "
      "only; min dist is surface to surface (p10 over runs of each run's minimum); plan p50 is the "
      "median over runs of each run's median planning time, plan p99 the worst run's p99. "
      "Sampled every");
  for (size_t i = 0; i < rates.size(); ++i) {
    out.append(i == 0 ? " " : ", ").append(Number(rates[i], "%g")).append(" s");
  }
  out.append(".\n");
  return out;
}

bool WriteFile(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  file.close();
  if (!file) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace

bool WriteSummary(std::span<const Metrics> runs, const std::string& csv_path,
                  const std::string& md_path, std::string* error) {
  const std::vector<Group> groups = GroupRuns(runs);
  return WriteFile(csv_path, Csv(groups), error) && WriteFile(md_path, Markdown(groups), error);
}

}  // namespace coopnav::report
