// Static scenes for the cooperative planner's behaviour tests and benchmarks: corridors, a
// door, humans with constant-velocity predictions, and what to measure on the planned bands.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/geometry.h"
#include "common/robot_profile.h"
#include "planner/cooperative_planner.h"

namespace coopnav::planner::scenarios {

// A differential-drive base of radius 0.25 m with the cruise speed 0.7 m/s.
inline RobotProfile DiffDriveRobot() {
  RobotProfile r;
  r.name = "test_diff_drive";
  r.drive = DriveType::kDifferential;
  r.footprint.radius_m = 0.25;
  r.limits.max_forward_mps = 0.7;
  r.limits.max_backward_mps = 0.2;
  r.limits.max_lateral_mps = 0.0;
  r.limits.max_angular_radps = 1.2;
  r.limits.max_forward_accel_mps2 = 0.5;
  r.limits.max_angular_accel_radps2 = 1.0;
  return r;
}

inline RobotProfile OmniRobot() {
  RobotProfile r = DiffDriveRobot();
  r.name = "test_omni";
  r.drive = DriveType::kOmnidirectional;
  r.limits.max_lateral_mps = 0.4;
  r.limits.max_lateral_accel_mps2 = 0.5;
  return r;
}

// Points every `spacing_m` along y = y_m for x in [x0, x1].
inline void AddWall(std::vector<Vec2>* points, double x0, double x1, double y_m, double spacing_m) {
  for (double x = x0; x <= x1 + 1e-9; x += spacing_m) points->push_back({x, y_m});
}
// Points along x = x_m for y in [y0, y1].
inline void AddCrossWall(std::vector<Vec2>* points, double y0, double y1, double x_m,
                         double spacing_m) {
  for (double y = y0; y <= y1 + 1e-9; y += spacing_m) points->push_back({x_m, y});
}

struct Walker {
  uint64_t id = 1;
  Vec2 position;
  Vec2 velocity;
  double radius_m = 0.3;
};

// A scene: the robot at the origin heading +x, a straight global path to goal_x, humans with
// constant-velocity predictions (10 samples over 5 s), obstacle points.
struct Scene {
  Pose2D robot{0.0, 0.0, 0.0};
  Twist2D robot_velocity{0.0, 0.0, 0.0};
  Pose2D goal{10.0, 0.0, 0.0};
  std::vector<Pose2D> path;
  std::vector<Vec2> obstacles;
  std::vector<Walker> walkers;
  std::vector<std::vector<PredictedSample>> predictions;
  std::vector<PlannerHuman> humans;

  PlannerInput Input(Time stamp = Time::FromSeconds(100.0)) {
    path.clear();
    const Vec2 d = goal.Position() - robot.Position();
    const int steps = std::max(1, static_cast<int>(std::ceil(d.Norm() / 0.1)));
    for (int k = 0; k <= steps; ++k) {
      const Vec2 p = robot.Position() + (static_cast<double>(k) / steps) * d;
      path.push_back({p.x, p.y, std::atan2(d.y, d.x)});
    }
    predictions.assign(walkers.size(), {});
    humans.clear();
    for (size_t k = 0; k < walkers.size(); ++k) {
      const Walker& w = walkers[k];
      for (int s = 1; s <= 10; ++s) {
        const double t = 0.5 * s;
        predictions[k].push_back({t, w.position + t * w.velocity});
      }
      PlannerHuman h;
      h.id = w.id;
      h.pose_in_map = {w.position.x, w.position.y, std::atan2(w.velocity.y, w.velocity.x)};
      h.velocity_in_map = {w.velocity.x, w.velocity.y, 0.0};
      h.radius_m = w.radius_m;
      h.pace_mps = w.velocity.Norm();  // walking at their pace since before the snapshot
      h.predicted_path = predictions[k];
      humans.push_back(h);
    }
    PlannerInput in;
    in.stamp = stamp;
    in.robot_pose_in_map = robot;
    in.robot_velocity_in_base = robot_velocity;
    in.goal_in_map = goal;
    in.global_path_in_map = path;
    in.humans = humans;
    in.obstacles_in_map = obstacles;
    return in;
  }
};

// The standard problem P(h): a 2.2 m wide, 12 m long corridor (walls as points, about
// 60 of them inside the local window), the robot at its start heading for a goal 10 m ahead at
// cruise 0.7 m/s, h humans walking towards it (1.0-1.3 m/s) from 4-9 m, spread across it.
inline Scene StandardProblem(int h) {
  Scene s;
  s.robot = {0.0, 0.0, 0.0};
  s.robot_velocity = {0.5, 0.0, 0.0};
  s.goal = {10.0, 0.0, 0.0};
  AddWall(&s.obstacles, -1.0, 11.0, 1.1, 0.2);
  AddWall(&s.obstacles, -1.0, 11.0, -1.1, 0.2);
  for (int k = 0; k < h; ++k) {
    Walker w;
    w.id = 100 + k;
    const double f = h > 1 ? static_cast<double>(k) / (h - 1) : 0.5;
    w.position = {4.0 + 5.0 * f, -0.6 + 1.2 * std::fmod(0.618 * k + 0.3, 1.0)};
    w.velocity = {-(1.0 + 0.3 * std::fmod(0.37 * k, 1.0)), 0.0};
    s.walkers.push_back(w);
  }
  return s;
}

// ---- measurements on a plan ----

inline double Speed(const BandSet& b, int agent, int i) {
  const double* p = b.pose(agent, i);
  const double* q = b.pose(agent, i + 1);
  return std::hypot(q[0] - p[0], q[1] - p[1]) / b.dt_value(i);
}

// Signed forward speed of the robot band between poses i and i+1 (along pose i's heading).
inline double ForwardSpeed(const BandSet& b, int i) {
  const double* p = b.pose(0, i);
  const double* q = b.pose(0, i + 1);
  return ((q[0] - p[0]) * std::cos(p[2]) + (q[1] - p[1]) * std::sin(p[2])) / b.dt_value(i);
}

inline double MinY(const BandSet& b, int agent) {
  double y = b.pose(agent, 0)[1];
  for (int i = 0; i < b.num_poses(agent); ++i) y = std::min(y, b.pose(agent, i)[1]);
  return y;
}
inline double MaxY(const BandSet& b, int agent) {
  double y = b.pose(agent, 0)[1];
  for (int i = 0; i < b.num_poses(agent); ++i) y = std::max(y, b.pose(agent, i)[1]);
  return y;
}
// Largest |y - y0| of a band (lateral deviation from a straight path along y = y0).
inline double MaxDeviation(const BandSet& b, int agent, double y0) {
  double d = 0.0;
  for (int i = 0; i < b.num_poses(agent); ++i) d = std::max(d, std::abs(b.pose(agent, i)[1] - y0));
  return d;
}

// Surface distance between the robot disc and human disc a at grid index i (same time).
inline double SurfaceDistance(const BandSet& b, int agent, int i, double robot_radius,
                              double human_radius) {
  const double* r = b.pose(0, i);
  const double* h = b.pose(agent, i);
  return std::hypot(h[0] - r[0], h[1] - r[1]) - robot_radius - human_radius;
}

// Index of the pose where robot and human a are closest (within the human band's horizon:
// a human band covers only the grid poses of its prediction, band.h).
inline int PassingIndex(const BandSet& b, int agent) {
  int best = 0;
  double best_d = 1e9;
  for (int i = 0; i < b.num_poses(agent); ++i) {
    const double d = SurfaceDistance(b, agent, i, 0.0, 0.0);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

inline double TimeAt(const BandSet& b, int i) {
  double t = 0.0;
  for (int k = 0; k < i; ++k) t += b.dt_value(k);
  return t;
}

}  // namespace coopnav::planner::scenarios
