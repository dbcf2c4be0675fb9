// Fully populated messages of every type, with distinct values in every field, so a round
// trip that drops, swaps or truncates a field fails the comparison.
#pragma once

#include <cmath>

#include "common/messages.h"

namespace coopnav::testing {

inline Header MakeHeader(int seed) {
  return Header{Time{1'700'000'000'123'456'789LL + seed}, "map"};
}

inline TrackedHumansMsg MakeTrackedHumans(int n_humans, int seed = 0) {
  TrackedHumansMsg m;
  m.header = MakeHeader(seed);
  for (int i = 0; i < n_humans; ++i) {
    HumanTrack h;
    h.id = 1000 + static_cast<uint64_t>(i);
    h.pose = {1.0 + i, -2.0 - 0.5 * i, NormalizeAngle(0.1 * i + 0.3)};
    h.velocity = {0.8 - 0.01 * i, 0.1 * std::sin(i), 0.05 * i};
    h.radius_m = 0.3;
    h.confidence = 0.9;
    for (int k = 0; k < 9; ++k) h.covariance[k] = 0.001 * (k + 1) + i;
    m.humans.push_back(h);
  }
  return m;
}

inline LaserScanMsg MakeScan(int n_beams, int seed = 0) {
  LaserScanMsg s;
  s.header = MakeHeader(seed);
  s.header.frame_id = "base_laser";
  s.angle_min_rad = -static_cast<float>(M_PI);
  s.angle_increment_rad = static_cast<float>(2.0 * M_PI / n_beams);
  s.angle_max_rad = s.angle_min_rad + s.angle_increment_rad * static_cast<float>(n_beams - 1);
  s.time_increment_s = 1.0f / (40.0f * static_cast<float>(n_beams));
  s.scan_time_s = 0.025f;
  s.range_min_m = 0.05f;
  s.range_max_m = 10.0f;
  for (int i = 0; i < n_beams; ++i) {
    s.ranges_m.push_back(1.0f + 0.01f * static_cast<float>((i + seed) % 500));
    s.intensities.push_back(static_cast<float>(i % 7));
  }
  return s;
}

inline OdometryMsg MakeOdometry(int seed = 0) {
  OdometryMsg o;
  o.header = MakeHeader(seed);
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose = {3.0, 4.0, 0.7};
  o.twist = {0.5, 0.01, -0.2};
  for (int k = 0; k < 36; ++k) {
    o.pose_covariance[k] = 0.01 * k;
    o.twist_covariance[k] = 0.02 * k;
  }
  return o;
}

inline PoseStampedMsg MakePoseStamped(int seed = 0) {
  return PoseStampedMsg{MakeHeader(seed), {8.0, -1.5, -2.0}};
}

inline PathMsg MakePath(int n, int seed = 0) {
  PathMsg p;
  p.header = MakeHeader(seed);
  for (int i = 0; i < n; ++i) p.poses.push_back({MakeHeader(seed + i), {0.1 * i, 0.2 * i, 0.01 * i}});
  return p;
}

inline OccupancyGridMsg MakeGrid(uint32_t w, uint32_t h, int seed = 0) {
  OccupancyGridMsg g;
  g.header = MakeHeader(seed);
  g.map_load_time = Time{1'600'000'000'000'000'001LL};
  g.resolution_m = 0.05f;
  g.width = w;
  g.height = h;
  g.origin = {-5.0, -2.5, 0.0};
  for (uint32_t i = 0; i < w * h; ++i) g.data.push_back(static_cast<int8_t>(i % 3 == 0 ? 100 : (i % 3 == 1 ? 0 : -1)));
  return g;
}

inline CooperativePlanMsg MakePlan(int n_poses, int n_humans, int seed = 0) {
  CooperativePlanMsg p;
  p.header = MakeHeader(seed);
  for (int i = 0; i < n_poses; ++i) {
    p.robot.push_back({{0.3 * i, 0.01 * i, 0.02 * i}, {0.7, 0.0, 0.1}, Duration::FromSeconds(0.3 * i)});
  }
  for (int k = 0; k < n_humans; ++k) {
    HumanTrajectoryMsg h;
    h.human_id = 7 + static_cast<uint64_t>(k);
    for (int i = 0; i < n_poses; ++i) {
      h.points.push_back({{5.0 - 0.3 * i, 1.0 * k, 3.1}, {-1.0, 0.0, 0.0}, Duration::FromSeconds(0.3 * i)});
    }
    p.humans.push_back(h);
  }
  p.costs = {{"human_robot_safety", 1.25}, {"velocity", 0.5}};
  return p;
}

inline PlannerStatusMsg MakeStatus(int seed = 0) {
  PlannerStatusMsg s;
  s.header = MakeHeader(seed);
  s.state = NavState::kNavigating;
  s.reason = "goal received";
  s.cycle_status = 1;
  s.cycle_time_ms = 4.5;
  s.iterations = 20;
  s.overrun_count = 3;
  s.cycle_count = 12345;
  return s;
}

}  // namespace coopnav::testing

namespace coopnav::testing {

// What a receiver decodes: headings travel as quaternions, so theta comes back as
// yaw(quaternion(theta)), which can differ from theta in the last bit. Both ends compute it
// the same way, so applying it here makes round-trip comparisons exact.
inline double WireYaw(double theta) {
  const Quaternion q = QuaternionFromYaw(theta);
  return YawFromQuaternion(q.x, q.y, q.z, q.w);
}
inline TrackedHumansMsg AfterWire(TrackedHumansMsg m) {
  for (auto& h : m.humans) h.pose.theta = WireYaw(h.pose.theta);
  return m;
}
inline OdometryMsg AfterWire(OdometryMsg m) {
  m.pose.theta = WireYaw(m.pose.theta);
  return m;
}
inline PoseStampedMsg AfterWire(PoseStampedMsg m) {
  m.pose.theta = WireYaw(m.pose.theta);
  return m;
}
inline PathMsg AfterWire(PathMsg m) {
  for (auto& p : m.poses) p.pose.theta = WireYaw(p.pose.theta);
  return m;
}
inline OccupancyGridMsg AfterWire(OccupancyGridMsg m) {
  m.origin.theta = WireYaw(m.origin.theta);
  return m;
}
template <typename Msg>
Msg AfterWire(Msg m) {
  return m;
}

}  // namespace coopnav::testing
