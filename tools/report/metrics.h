// Social-navigation metrics of one run, as defined in ../shared/reference/evaluation.md (the
// definitions the public benchmarks use, with their known bugs fixed; see metrics.cc).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "tools/report/run_log.h"

namespace coopnav::report {

struct Metrics {
  std::string scenario;
  std::string planner;
  uint64_t seed = 0;

  bool success = false;         // within goal tolerance before the time limit, no collision
  bool collision = false;       // surface distance < 0, checked continuously between samples
  bool timeout = false;         // goal not reached within the time limit, no collision
  double time_to_goal_s = 0.0;  // first sample to goal (successful runs; else the run time)
  double path_length_m = 0.0;
  double path_length_ratio = 0.0;    // path length / straight start-goal distance
  double min_distance_m = 0.0;       // surface to surface, min over samples and humans
  double intimate_pct = 0.0;         // % of samples with closest person < 0.45 m
  double personal_pct = 0.0;         // 0.45-1.2 m
  double social_pct = 0.0;           // 1.2-3.6 m
  double min_ttc_s = 0.0;            // closed-form disc time to collision, min over the run
  double backward_distance_m = 0.0;  // distance travelled against the robot's heading
  double stalled_s = 0.0;            // time with v < 0.01 m/s and |omega| < 0.02 rad/s
  double max_speed_mps = 0.0;
  double mean_speed_mps = 0.0;
  double jerk_mean = 0.0;           // mean |d a / dt| of the robot's speed, m/s^3
  double heading_change_rad = 0.0;  // sum |normalize(theta_{i+1} - theta_i)|
  double human_detour_m = 0.0;      // mean over humans with a nominal run
  double human_delay_s = 0.0;       // mean over humans with a nominal run
  double plan_ms_p50 = 0.0;
  double plan_ms_p99 = 0.0;
  double plan_ms_max = 0.0;
  uint64_t cycles = 0;
  uint64_t overruns = 0;
  double sample_dt_s = 0.0;  // the simulation step the numbers were sampled at
};

// Undefined values are NaN (e.g. path_length_ratio when start = goal, min_distance_m with no
// human in the run) and min_ttc_s is +inf when no human is ever on a collision course; JSON
// writes both as null, the summary leaves them out of its statistics.

// Robot metrics use the samples up to the robot's arrival (or all of them on failure).
// Aborts with a message on a malformed log (see CheckRunLog).
Metrics ComputeMetrics(const RunLog& log);

// A programmer error in whatever filled the log aborts with a message: a sample whose humans
// do not match RunLog::humans, or samples out of time order.
void CheckRunLog(const RunLog& log);

// One JSON object with the keys (metrics.json).
std::string MetricsToJson(const Metrics& metrics);

// A compact two-column table of one run's metrics for a terminal (`make demo` prints it).
std::string FormatMetricsTable(const Metrics& metrics);

// The robot's surface distance to the closest active human at `sample` (centre distance minus
// both radii, clamped at 0); NaN when no human is active.
double ClosestSurfaceDistance(const RunLog& log, const Sample& sample);

// Closed-form time to collision of two discs with radius sum `radius_sum_m`
// (planner-formulas.md): C = p_human - p_robot, V = v_robot - v_human; 0 when they overlap,
// +inf when no collision lies ahead on the current velocities.
double DiscTimeToCollision(Vec2 p_robot, Vec2 v_robot, Vec2 p_human, Vec2 v_human,
                           double radius_sum_m);

// Smallest distance between two points moving linearly from a0 to a1 and from b0 to b1 over the
// same interval (minimum of |(b - a)(s)| for s in [0, 1]).
double MinDistanceAlongLinearMotion(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

// Percentile `p` in [0, 100] of the finite entries of `values`, linearly interpolated between
// order statistics (numpy's default); NaN if there is no finite entry.
double Percentile(std::span<const double> values, double p);

// Index of the first sample within goal tolerance no later than the time limit, or
// samples.size() if the robot never arrives.
size_t ArrivalIndex(const RunLog& log);

}  // namespace coopnav::report
