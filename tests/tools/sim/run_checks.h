// Numbers the behaviour tests compute themselves from a run log (independent of tools/report):
// distances, speeds, times, backward motion, delays.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tools/report/run_log.h"
#include "tools/sim/lockstep.h"

namespace coopnav::sim::testing {

inline std::string ScenarioPath(const std::string& name) {
  return std::string(COOPNAV_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}
inline std::string ConfigPath() {
  return std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml";
}

inline RunResult Run(const std::string& scenario_name, PlannerKind planner, uint64_t seed,
                     double time_limit_s = 0.0) {
  Scenario s;
  std::string error;
  RunResult r;
  if (!LoadScenario(ScenarioPath(scenario_name), &s, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return r;
  }
  if (time_limit_s > 0.0) s.time_limit_s = time_limit_s;
  LockstepOptions o;
  o.config_path = ConfigPath();
  o.planner = planner;
  o.seed = seed;
  if (!RunLockstep(s, o, &r, &error)) std::fprintf(stderr, "%s\n", error.c_str());
  return r;
}

// Index of the first sample within goal tolerance, or samples.size().
inline size_t Arrival(const report::RunLog& log) {
  for (size_t i = 0; i < log.samples.size(); ++i) {
    const Pose2D& p = log.samples[i].robot.pose_in_map;
    if (std::hypot(p.x - log.robot_goal_in_map.x, p.y - log.robot_goal_in_map.y) <=
        log.goal_tolerance_m + 1e-9) {
      return i;
    }
  }
  return log.samples.size();
}

inline bool Success(const RunResult& r) {
  return !r.stats.collision && Arrival(r.log) < r.log.samples.size();
}

// Surface distance robot - human k at sample i (1e9 when inactive).
inline double Surface(const report::RunLog& log, size_t i, size_t k) {
  const auto& s = log.samples[i];
  if (!s.humans[k].active) return 1e9;
  const Vec2 d = s.humans[k].pose_in_map.Position() - s.robot.pose_in_map.Position();
  return d.Norm() - log.robot_radius_m - log.humans[k].radius_m;
}

inline double MinSurface(const report::RunLog& log) {
  double best = 1e9;
  for (size_t i = 0; i < log.samples.size(); ++i) {
    for (size_t k = 0; k < log.humans.size(); ++k) best = std::min(best, Surface(log, i, k));
  }
  return best;
}

inline double Speed(const report::AgentSample& a) { return a.velocity_in_map.Norm(); }

// Distance travelled with a negative forward speed, up to the arrival.
inline double Backward(const report::RunLog& log) {
  double d = 0.0;
  const size_t end = std::min(Arrival(log) + 1, log.samples.size());
  for (size_t i = 1; i < end; ++i) {
    if (log.samples[i].robot.forward_speed_mps < 0.0) {
      d += (log.samples[i].robot.pose_in_map.Position() -
            log.samples[i - 1].robot.pose_in_map.Position())
               .Norm();
    }
  }
  return d;
}

inline double PathRatio(const report::RunLog& log) {
  double len = 0.0;
  const size_t end = std::min(Arrival(log) + 1, log.samples.size());
  for (size_t i = 1; i < end; ++i) {
    len += (log.samples[i].robot.pose_in_map.Position() -
            log.samples[i - 1].robot.pose_in_map.Position())
               .Norm();
  }
  return len / (log.robot_goal_in_map.Position() - log.robot_start_in_map.Position()).Norm();
}

// Human k's delay against its run without the robot; a person who never arrives counts with
// the whole run time.
inline double HumanDelay(const report::RunLog& log, size_t k) {
  const report::HumanInfo& h = log.humans[k];
  const double took = h.reaches_goal ? h.goal_reached_time_s - h.start_time_s
                                     : log.samples.back().time_s - h.start_time_s;
  return took - h.nominal_time_s;
}

struct Stats {
  std::vector<double> v;
  void Add(double x) { v.push_back(x); }
  double Min() const { return v.empty() ? NAN : *std::min_element(v.begin(), v.end()); }
  double Max() const { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }
  double Mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / static_cast<double>(v.size());
  }
};

}  // namespace coopnav::sim::testing
