// The social-navigation metrics of ../shared/reference/evaluation.md, computed from a RunLog.
//
// Where we deliberately differ from a public benchmark (docs/evaluation.md has the reasons):
// - collision is surface distance < 0 (HuNavSim uses < 0.02 m), and it is checked continuously
//   along each step's linear relative motion, as CrowdNav does, so a pass *between* two samples
//   still counts; min_distance_m is that same continuous minimum (CrowdNav's dmin), so a
//   collision always shows as a minimum distance of 0.
// - stalled time tests v < 0.01 m/s AND |omega| < 0.02 rad/s on the absolute values (HuNavSim's
//   test is mis-bracketed).
// - jerk is the finite difference of the acceleration divided by dt, with the acceleration itself
//   the finite difference of the speed divided by dt (HuNavSim divides only once; Arena-Rosnav
//   never divides by dt).
// - the outcomes are exclusive, as in CrowdNav (success, collision, timeout add up to the runs),
//   but a collision is a collision even if the robot still reached its goal afterwards (our
//   simulator ends a run at the first collision; a log that goes on is judged the same way).
#include "tools/report/metrics.h"

#include <algorithm>
#include <cassert>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace coopnav::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Proxemic band limits (Hall), surface distance to the closest person.
constexpr double kIntimateLimitM = 0.45;
constexpr double kPersonalLimitM = 1.2;
constexpr double kSocialLimitM = 3.6;

// Stalled: both below these (HuNavSim's thresholds).
constexpr double kStalledSpeedMps = 0.01;
constexpr double kStalledYawRateRadps = 0.02;

// The robot's speed at a sample: |forward speed|, or the norm of its map velocity if that is
// larger (an omnidirectional robot moving sideways has forward speed 0 but is not stalled).
double RobotSpeed(const AgentSample& robot) {
  return std::max(std::abs(robot.forward_speed_mps), robot.velocity_in_map.Norm());
}

// An agent's map-frame velocity: the logged one, or, if that was left zero while the agent has a
// speed, its speed along its heading (a log that only filled the scalar speeds).
Vec2 VelocityInMap(const AgentSample& a) {
  if (a.velocity_in_map.SquaredNorm() > 0.0 || a.forward_speed_mps == 0.0) {
    return a.velocity_in_map;
  }
  return a.forward_speed_mps * Vec2{std::cos(a.pose_in_map.theta), std::sin(a.pose_in_map.theta)};
}

double PathLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).Norm();
  return length;
}

// Detour and delay of human `k` against its run without the robot. False if it has no nominal
// run (replayed pedestrians) or never moved in this run.
bool HumanDetourAndDelay(const RunLog& log, size_t k, double* detour_m, double* delay_s) {
  const HumanInfo& info = log.humans[k];
  if (info.nominal_path_length_m <= 0.0 || info.nominal_time_s <= 0.0) return false;
  // The human's path in this run ends when it reaches its goal; if it never does, its whole
  // logged path and time are used, which bounds its detour and delay from below.
  const double end_time_s = info.reaches_goal ? info.goal_reached_time_s : kInf;
  std::vector<Vec2> points;
  double last_time_s = info.start_time_s;
  for (const Sample& sample : log.samples) {
    if (sample.time_s > end_time_s + 1e-9) break;
    const AgentSample& human = sample.humans[k];
    if (!human.active) continue;
    points.push_back(human.pose_in_map.Position());
    last_time_s = sample.time_s;
  }
  if (points.empty()) return false;
  const double time_s =
      (info.reaches_goal ? info.goal_reached_time_s : last_time_s) - info.start_time_s;
  *detour_m = PathLength(points) - info.nominal_path_length_m;
  *delay_s = time_s - info.nominal_time_s;
  return true;
}

void AppendJsonNumber(std::string* out, const char* key, double value) {
  char buf[64];
  if (std::isfinite(value)) {
    std::snprintf(buf, sizeof(buf), "\"%s\": %.10g", key, value);
  } else {
    std::snprintf(buf, sizeof(buf), "\"%s\": null", key);
  }
  out->append(buf);
}

void AppendJsonString(std::string* out, const char* key, const std::string& value) {
  out->append("\"").append(key).append("\": \"");
  for (const char c : value) {
    switch (c) {
      case '"':
        out->append("\\\"");
        break;
      case '\\':
        out->append("\\\\");
        break;
      case '\n':
        out->append("\\n");
        break;
      case '\t':
        out->append("\\t");
        break;
      case '\r':
        out->append("\\r");
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
          out->append(buf);
        } else {
          out->push_back(c);
        }
    }
  }
  out->append("\"");
}

}  // namespace

void CheckRunLog(const RunLog& log) {
  for (size_t i = 0; i < log.samples.size(); ++i) {
    if (log.samples[i].humans.size() != log.humans.size()) {
      std::fprintf(stderr, "coopnav report: sample %zu has %zu humans, the run log lists %zu\n", i,
                   log.samples[i].humans.size(), log.humans.size());
      std::abort();
    }
    if (i > 0 && !(log.samples[i].time_s >= log.samples[i - 1].time_s)) {
      std::fprintf(stderr, "coopnav report: sample %zu goes back in time (%g s after %g s)\n", i,
                   log.samples[i].time_s, log.samples[i - 1].time_s);
      std::abort();
    }
  }
}

double DiscTimeToCollision(Vec2 p_robot, Vec2 v_robot, Vec2 p_human, Vec2 v_human,
                           double radius_sum_m) {
  const Vec2 c = p_human - p_robot;
  const Vec2 v = v_robot - v_human;
  const double c2 = c.SquaredNorm();
  const double r2 = radius_sum_m * radius_sum_m;
  if (c2 <= r2) return 0.0;
  const double cv = c.Dot(v);
  const double v2 = v.SquaredNorm();
  if (cv <= 0.0 || v2 <= 0.0) return kInf;
  const double f = cv * cv - v2 * (c2 - r2);
  if (f <= 0.0) return kInf;
  return (cv - std::sqrt(f)) / v2;
}

double MinDistanceAlongLinearMotion(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // Relative position r(s) = r0 + s * dr; its norm is smallest at the clamped projection.
  const Vec2 r0 = b0 - a0;
  const Vec2 dr = (b1 - a1) - r0;
  const double dr2 = dr.SquaredNorm();
  double s = 0.0;
  if (dr2 > 0.0) s = std::clamp(-r0.Dot(dr) / dr2, 0.0, 1.0);
  return (r0 + s * dr).Norm();
}

double Percentile(std::span<const double> values, double p) {
  assert(p >= 0.0 && p <= 100.0);
  std::vector<double> sorted;
  sorted.reserve(values.size());
  for (const double v : values) {
    if (std::isfinite(v)) sorted.push_back(v);
  }
  if (sorted.empty()) return kNaN;
  std::sort(sorted.begin(), sorted.end());
  const double rank = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

size_t ArrivalIndex(const RunLog& log) {
  if (log.samples.empty()) return 0;
  const Vec2 goal = log.robot_goal_in_map.Position();
  const double t0 = log.samples.front().time_s;
  for (size_t i = 0; i < log.samples.size(); ++i) {
    const Sample& sample = log.samples[i];
    if (sample.time_s - t0 > log.time_limit_s + 1e-9) break;
    if ((sample.robot.pose_in_map.Position() - goal).Norm() <= log.goal_tolerance_m) return i;
  }
  return log.samples.size();
}

double ClosestSurfaceDistance(const RunLog& log, const Sample& sample) {
  double closest = kInf;
  const Vec2 robot = sample.robot.pose_in_map.Position();
  for (size_t k = 0; k < std::min(sample.humans.size(), log.humans.size()); ++k) {
    const AgentSample& human = sample.humans[k];
    if (!human.active) continue;
    const double surface =
        (human.pose_in_map.Position() - robot).Norm() - log.robot_radius_m - log.humans[k].radius_m;
    closest = std::min(closest, std::max(surface, 0.0));
  }
  return std::isfinite(closest) ? closest : kNaN;
}

Metrics ComputeMetrics(const RunLog& log) {
  CheckRunLog(log);
  Metrics m;
  m.scenario = log.scenario;
  m.planner = log.planner;
  m.seed = log.seed;
  m.sample_dt_s = log.sample_dt_s;
  m.cycles = log.timing.cycles;
  m.overruns = log.timing.overruns;
  m.plan_ms_p50 = Percentile(log.timing.plan_ms, 50.0);
  m.plan_ms_p99 = Percentile(log.timing.plan_ms, 99.0);
  m.plan_ms_max = Percentile(log.timing.plan_ms, 100.0);

  const std::vector<Sample>& samples = log.samples;
  const size_t arrival = ArrivalIndex(log);
  const bool arrived = arrival < samples.size();
  // Robot metrics end at the arrival sample: the robot stays logged at its goal afterwards, and
  // counting that standing time (or people walking past the parked robot) would blur them.
  const size_t used = arrived ? arrival + 1 : samples.size();

  // Human metrics first: they use the whole log (people go on after the robot arrives).
  double detour_sum = 0.0;
  double delay_sum = 0.0;
  int with_nominal = 0;
  for (size_t k = 0; k < log.humans.size(); ++k) {
    double detour = 0.0;
    double delay = 0.0;
    if (HumanDetourAndDelay(log, k, &detour, &delay)) {
      detour_sum += detour;
      delay_sum += delay;
      ++with_nominal;
    }
  }
  m.human_detour_m = with_nominal > 0 ? detour_sum / with_nominal : kNaN;
  m.human_delay_s = with_nominal > 0 ? delay_sum / with_nominal : kNaN;

  if (used == 0) {
    m.timeout = true;
    m.time_to_goal_s = kNaN;
    m.path_length_ratio = kNaN;
    m.min_distance_m = kNaN;
    m.min_ttc_s = kInf;
    return m;
  }

  const double straight_m =
      (log.robot_goal_in_map.Position() - log.robot_start_in_map.Position()).Norm();
  double min_center_gap = kInf;  // continuous minimum of centre distance - radii
  double min_ttc = kInf;
  int intimate = 0;
  int personal = 0;
  int social = 0;
  double speed_sum = 0.0;
  double jerk_sum = 0.0;
  int jerk_count = 0;

  for (size_t i = 0; i < used; ++i) {
    const Sample& s = samples[i];
    const Vec2 p_robot = s.robot.pose_in_map.Position();
    const double speed = RobotSpeed(s.robot);
    const Vec2 robot_velocity = VelocityInMap(s.robot);
    m.max_speed_mps = std::max(m.max_speed_mps, speed);
    speed_sum += speed;

    // Per sample: proxemic band of the closest person, time to collision.
    const double closest = ClosestSurfaceDistance(log, s);
    if (closest < kIntimateLimitM) {
      ++intimate;
    } else if (closest < kPersonalLimitM) {
      ++personal;
    } else if (closest < kSocialLimitM) {
      ++social;
    }
    for (size_t k = 0; k < s.humans.size(); ++k) {
      const AgentSample& h = s.humans[k];
      if (!h.active) continue;
      const double radius_sum = log.robot_radius_m + log.humans[k].radius_m;
      min_ttc =
          std::min(min_ttc, DiscTimeToCollision(p_robot, robot_velocity, h.pose_in_map.Position(),
                                                VelocityInMap(h), radius_sum));
      min_center_gap =
          std::min(min_center_gap, (h.pose_in_map.Position() - p_robot).Norm() - radius_sum);
    }

    if (i + 1 >= used) continue;
    // Per step i -> i+1.
    const Sample& n = samples[i + 1];
    const double dt = n.time_s - s.time_s;
    const Vec2 p_next = n.robot.pose_in_map.Position();
    const double step_m = (p_next - p_robot).Norm();
    m.path_length_m += step_m;
    // The step is backward when its displacement points against the robot's mean heading over
    // the step. Geometric rather than from the sampled speeds, so a step is never misfiled
    // because the speed sample at one of its ends already belongs to the next phase of motion.
    const double mean_heading =
        s.robot.pose_in_map.theta +
        0.5 * NormalizeAngle(n.robot.pose_in_map.theta - s.robot.pose_in_map.theta);
    if ((p_next - p_robot).Dot({std::cos(mean_heading), std::sin(mean_heading)}) < 0.0) {
      m.backward_distance_m += step_m;
    }
    if (speed < kStalledSpeedMps && std::abs(s.robot.angular_speed_radps) < kStalledYawRateRadps) {
      m.stalled_s += dt;
    }
    m.heading_change_rad +=
        std::abs(NormalizeAngle(n.robot.pose_in_map.theta - s.robot.pose_in_map.theta));
    // Continuous collision check along the step's linear relative motion (CrowdNav).
    for (size_t k = 0; k < s.humans.size(); ++k) {
      if (!s.humans[k].active || !n.humans[k].active) continue;
      const double radius_sum = log.robot_radius_m + log.humans[k].radius_m;
      const double gap =
          MinDistanceAlongLinearMotion(p_robot, p_next, s.humans[k].pose_in_map.Position(),
                                       n.humans[k].pose_in_map.Position()) -
          radius_sum;
      min_center_gap = std::min(min_center_gap, gap);
    }
    // Jerk over samples i, i+1, i+2: two accelerations (speed differences / their dt), their
    // difference over the time between the two accelerations' midpoints.
    if (i + 2 < used) {
      const Sample& nn = samples[i + 2];
      const double dt2 = nn.time_s - n.time_s;
      if (dt > 0.0 && dt2 > 0.0) {
        const double a1 = (n.robot.forward_speed_mps - s.robot.forward_speed_mps) / dt;
        const double a2 = (nn.robot.forward_speed_mps - n.robot.forward_speed_mps) / dt2;
        jerk_sum += std::abs(a2 - a1) / (0.5 * (dt + dt2));
        ++jerk_count;
      }
    }
  }

  m.collision = min_center_gap < 0.0;
  m.success = arrived && !m.collision;
  m.timeout = !arrived && !m.collision;
  m.time_to_goal_s = samples[used - 1].time_s - samples.front().time_s;
  m.path_length_ratio = straight_m > 1e-9 ? m.path_length_m / straight_m : kNaN;
  m.min_distance_m = std::isfinite(min_center_gap) ? std::max(min_center_gap, 0.0) : kNaN;
  m.min_ttc_s = min_ttc;
  const double n_used = static_cast<double>(used);
  m.intimate_pct = 100.0 * intimate / n_used;
  m.personal_pct = 100.0 * personal / n_used;
  m.social_pct = 100.0 * social / n_used;
  m.mean_speed_mps = speed_sum / n_used;
  m.jerk_mean = jerk_count > 0 ? jerk_sum / jerk_count : 0.0;
  return m;
}

std::string MetricsToJson(const Metrics& m) {
  std::string out = "{\n  ";
  AppendJsonString(&out, "scenario", m.scenario);
  out.append(",\n  ");
  AppendJsonString(&out, "planner", m.planner);
  char buf[96];
  std::snprintf(buf, sizeof(buf), ",\n  \"seed\": %" PRIu64, m.seed);
  out.append(buf);
  auto boolean = [&](const char* key, bool value) {
    out.append(",\n  \"").append(key).append("\": ").append(value ? "true" : "false");
  };
  auto number = [&](const char* key, double value) {
    out.append(",\n  ");
    AppendJsonNumber(&out, key, value);
  };
  auto integer = [&](const char* key, uint64_t value) {
    std::snprintf(buf, sizeof(buf), ",\n  \"%s\": %" PRIu64, key, value);
    out.append(buf);
  };
  boolean("success", m.success);
  boolean("collision", m.collision);
  boolean("timeout", m.timeout);
  number("time_to_goal_s", m.time_to_goal_s);
  number("path_length_m", m.path_length_m);
  number("path_length_ratio", m.path_length_ratio);
  number("min_distance_m", m.min_distance_m);
  number("intimate_pct", m.intimate_pct);
  number("personal_pct", m.personal_pct);
  number("social_pct", m.social_pct);
  number("min_ttc_s", m.min_ttc_s);
  number("backward_distance_m", m.backward_distance_m);
  number("stalled_s", m.stalled_s);
  number("max_speed_mps", m.max_speed_mps);
  number("mean_speed_mps", m.mean_speed_mps);
  number("jerk_mean", m.jerk_mean);
  number("heading_change_rad", m.heading_change_rad);
  number("human_detour_m", m.human_detour_m);
  number("human_delay_s", m.human_delay_s);
  number("plan_ms_p50", m.plan_ms_p50);
  number("plan_ms_p99", m.plan_ms_p99);
  number("plan_ms_max", m.plan_ms_max);
  integer("cycles", m.cycles);
  integer("overruns", m.overruns);
  number("sample_dt_s", m.sample_dt_s);
  out.append("\n}\n");
  return out;
}

std::string FormatMetricsTable(const Metrics& m) {
  std::string out;
  char buf[160];
  auto row = [&](const char* name, const char* unit, double value) {
    if (std::isfinite(value)) {
      std::snprintf(buf, sizeof(buf), "  %-22s %12.3f %s\n", name, value, unit);
    } else {
      std::snprintf(buf, sizeof(buf), "  %-22s %12s %s\n", name, "-", unit);
    }
    out.append(buf);
  };
  std::snprintf(buf, sizeof(buf), "%s / %s / seed %" PRIu64 " (sampled every %.3f s)\n",
                m.scenario.c_str(), m.planner.c_str(), m.seed, m.sample_dt_s);
  out.append(buf);
  const char* outcome = m.success ? "success" : (m.collision ? "COLLISION" : "TIMEOUT");
  std::snprintf(buf, sizeof(buf), "  %-22s %12s\n", "outcome", outcome);
  out.append(buf);
  row("time to goal", "s", m.time_to_goal_s);
  row("path length", "m", m.path_length_m);
  row("path length ratio", "", m.path_length_ratio);
  row("min distance (surface)", "m", m.min_distance_m);
  row("intimate (< 0.45 m)", "%", m.intimate_pct);
  row("personal (0.45-1.2 m)", "%", m.personal_pct);
  row("social (1.2-3.6 m)", "%", m.social_pct);
  row("min time to collision", "s", m.min_ttc_s);
  row("backward distance", "m", m.backward_distance_m);
  row("stalled", "s", m.stalled_s);
  row("max speed", "m/s", m.max_speed_mps);
  row("mean speed", "m/s", m.mean_speed_mps);
  row("mean |jerk|", "m/s^3", m.jerk_mean);
  row("heading change", "rad", m.heading_change_rad);
  row("human detour", "m", m.human_detour_m);
  row("human delay", "s", m.human_delay_s);
  row("plan p50", "ms", m.plan_ms_p50);
  row("plan p99", "ms", m.plan_ms_p99);
  row("plan max", "ms", m.plan_ms_max);
  std::snprintf(buf, sizeof(buf), "  %-22s %12" PRIu64 "\n  %-22s %12" PRIu64 "\n", "cycles",
                m.cycles, "overruns", m.overruns);
  out.append(buf);
  return out;
}

}  // namespace coopnav::report
