#include "tools/coopnav/sim_output.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tools/report/render.h"

namespace coopnav::tools {

bool WriteRunOutputs(const report::RunLog& log, const std::string& dir, bool pictures,
                     report::Metrics* metrics, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  *metrics = report::ComputeMetrics(log);
  const std::string json = dir + "/metrics.json";
  std::ofstream out(json);
  out << report::MetricsToJson(*metrics) << "\n";
  if (!out) {
    *error = "cannot write " + json;
    return false;
  }
  if (pictures) return report::RenderRun(log, dir + "/run.svg", dir + "/run.png", error);
  return true;
}

std::string FormatRunTable(const report::Metrics& m, const sim::RunResult& result) {
  std::string s;
  char line[160];
  auto row = [&](const char* name, const char* fmt, double v) {
    char value[64];
    std::snprintf(value, sizeof value, fmt, v);
    std::snprintf(line, sizeof line, "  %-22s %s\n", name, value);
    s += line;
  };
  std::snprintf(line, sizeof line, "%s / %s / seed %llu: %s (%.1f s wall clock)\n",
                m.scenario.c_str(), m.planner.c_str(), static_cast<unsigned long long>(m.seed),
                result.stats.end_reason.c_str(), result.wall_time_s);
  s += line;
  row("success", "%.0f", m.success ? 1.0 : 0.0);
  row("collision", "%.0f", m.collision ? 1.0 : 0.0);
  row("timeout", "%.0f", m.timeout ? 1.0 : 0.0);
  row("time_to_goal_s", "%.2f", m.time_to_goal_s);
  row("path_length_m", "%.2f", m.path_length_m);
  row("path_length_ratio", "%.3f", m.path_length_ratio);
  row("min_distance_m", "%.3f", m.min_distance_m);
  row("intimate_pct", "%.1f", m.intimate_pct);
  row("personal_pct", "%.1f", m.personal_pct);
  row("social_pct", "%.1f", m.social_pct);
  row("min_ttc_s", "%.2f", m.min_ttc_s);
  row("backward_distance_m", "%.3f", m.backward_distance_m);
  row("stalled_s", "%.2f", m.stalled_s);
  row("max_speed_mps", "%.2f", m.max_speed_mps);
  row("mean_speed_mps", "%.2f", m.mean_speed_mps);
  row("jerk_mean", "%.3f", m.jerk_mean);
  row("heading_change_rad", "%.2f", m.heading_change_rad);
  row("human_detour_m", "%.3f", m.human_detour_m);
  row("human_delay_s", "%.2f", m.human_delay_s);
  row("plan_ms_p50", "%.2f", m.plan_ms_p50);
  row("plan_ms_p99", "%.2f", m.plan_ms_p99);
  row("plan_ms_max", "%.2f", m.plan_ms_max);
  row("cycles", "%.0f", static_cast<double>(m.cycles));
  row("overruns", "%.0f", static_cast<double>(m.overruns));
  if (result.stats.wall_contacts > 0)
    row("wall_contacts (steps)", "%.0f", result.stats.wall_contacts);
  // Which model each person drew for this seed (a cooperative person may refuse, per seed):
  // what the numbers above are to be read against.
  // Per person up to kListed people, else the count of each model (a replayed crowd).
  constexpr size_t kListed = 6;
  if (!result.log.humans.empty()) {
    std::string people;
    if (result.log.humans.size() <= kListed) {
      for (const report::HumanInfo& h : result.log.humans) {
        if (!people.empty()) people += ", ";
        people += std::to_string(h.track_id) + " " + h.model;
      }
    } else {
      std::map<std::string, int> count;
      for (const report::HumanInfo& h : result.log.humans) ++count[h.model];
      for (const auto& [model, n] : count) {
        if (!people.empty()) people += ", ";
        people += std::to_string(n) + " " + model;
      }
    }
    std::snprintf(line, sizeof line, "  %-22s ", "people");
    s += line;
    s += people + "\n";
  }
  return s;
}

}  // namespace coopnav::tools
