// Hand-built RunLogs for the report tests: a robot driven by a speed / yaw-rate profile
// (integrated exactly as written, Euler steps), humans as functions of time.
#pragma once

#include <cmath>
#include <functional>
#include <utility>

#include "tools/report/run_log.h"

namespace coopnav::report::testing {

struct RobotCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

// Samples at t = i * dt, i = 0..n-1. The robot starts at `start` and moves with profile(t) over
// [t, t + dt); its sample carries that speed (forward) and yaw rate. The goal is placed by the
// caller.
inline RunLog RobotRun(int n, double dt, Pose2D start,
                       const std::function<RobotCommand(double)>& profile) {
  RunLog log;
  log.scenario = "synthetic";
  log.planner = "cooperative";
  log.seed = 7;
  log.sample_dt_s = dt;
  log.robot_start_in_map = start;
  Pose2D pose = start;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const RobotCommand c = profile(t);
    Sample s;
    s.time_s = t;
    s.robot.pose_in_map = pose;
    s.robot.forward_speed_mps = c.v_mps;
    s.robot.angular_speed_radps = c.omega_radps;
    s.robot.velocity_in_map = {c.v_mps * std::cos(pose.theta), c.v_mps * std::sin(pose.theta)};
    log.samples.push_back(s);
    pose.x += c.v_mps * dt * std::cos(pose.theta);
    pose.y += c.v_mps * dt * std::sin(pose.theta);
    pose.theta = NormalizeAngle(pose.theta + c.omega_radps * dt);
  }
  log.robot_goal_in_map = log.samples.back().robot.pose_in_map;
  log.goal_tolerance_m = 1e-6;
  return log;
}

// Adds a human whose position at time t is position(t) (velocity by central difference).
inline void AddHuman(
    RunLog* log, const HumanInfo& info, const std::function<Vec2(double)>& position,
    const std::function<bool(double)>& active = [](double) { return true; }) {
  log->humans.push_back(info);
  for (Sample& s : log->samples) {
    AgentSample h;
    h.active = active(s.time_s);
    const Vec2 p = position(s.time_s);
    constexpr double kH = 1e-6;
    const Vec2 v = (1.0 / (2.0 * kH)) * (position(s.time_s + kH) - position(s.time_s - kH));
    h.pose_in_map = {p.x, p.y, std::atan2(v.y, v.x)};
    h.velocity_in_map = v;
    h.forward_speed_mps = v.Norm();
    s.humans.push_back(h);
  }
}

}  // namespace coopnav::report::testing
