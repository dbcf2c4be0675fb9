#include "planner/band.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::planner {

BandSet::BandSet(int max_agents, int max_poses)
    : max_agents_(max_agents),
      max_poses_(max_poses),
      poses_(static_cast<size_t>(max_agents) * max_poses * 3, 0.0),
      dts_(static_cast<size_t>(std::max(max_poses - 1, 1)), 0.0),
      agent_poses_(static_cast<size_t>(max_agents), 0) {
  assert(max_agents >= 1 && max_poses >= 2);
}

void BandSet::SetPose(int agent, int i, const Pose2D& p) {
  double* v = pose(agent, i);
  v[0] = p.x;
  v[1] = p.y;
  v[2] = p.theta;
}

double BandSet::duration_s() const {
  double sum = 0.0;
  for (int i = 0; i + 1 < num_poses_; ++i) sum += dts_[i];
  return sum;
}

void BandSet::InitializeRobot(const Pose2D& start, const Pose2D& goal, double cruise_speed_mps,
                              double dt_ref_s, int min_poses) {
  const Vec2 delta = goal.Position() - start.Position();
  const double distance = delta.Norm();
  const double step = std::max(cruise_speed_mps * dt_ref_s, 1e-3);
  int n = static_cast<int>(std::ceil(distance / step)) + 1;
  n = std::clamp(n, std::max(min_poses, 2), max_poses_);
  num_poses_ = n;
  const double heading = distance > 1e-6 ? std::atan2(delta.y, delta.x) : start.theta;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    double theta = heading;
    if (i == 0) theta = start.theta;
    if (i == n - 1) theta = goal.theta;
    SetPose(0, i, {start.x + f * delta.x, start.y + f * delta.y, theta});
  }
  // Interval so that the straight line is driven at cruise speed (at least a small positive
  // time when start and goal coincide).
  const double dt = std::max(distance / (n - 1) / std::max(cruise_speed_mps, 1e-3), 1e-2);
  for (int i = 0; i + 1 < n; ++i) dts_[i] = dt;
  for (int a = 1; a < max_agents_; ++a) agent_poses_[a] = std::min(agent_poses_[a], n);
}

void BandSet::SetNumHumans(int humans) {
  assert(humans >= 0 && humans + 1 <= max_agents_);
  // New slots span the whole grid until they are initialised.
  for (int a = num_agents_; a < humans + 1; ++a) agent_poses_[a] = num_poses_;
  num_agents_ = humans + 1;
}

namespace {

// The predicted position at time t (relative to now): linear interpolation between samples,
// from the measured position before the first, held at the last.
Vec2 PredictedAt(const Vec2& measured, std::span<const PredictedSample> path, double t) {
  if (path.empty() || t <= 0.0) return measured;
  if (t <= path.front().t_s) {
    const double f = path.front().t_s > 0.0 ? t / path.front().t_s : 1.0;
    return measured + f * (path.front().position - measured);
  }
  if (t >= path.back().t_s) return path.back().position;
  size_t k = 1;
  while (k < path.size() && path[k].t_s < t) ++k;
  const PredictedSample& a = path[k - 1];
  const PredictedSample& b = path[k];
  const double f = (t - a.t_s) / std::max(b.t_s - a.t_s, 1e-9);
  return a.position + f * (b.position - a.position);
}

}  // namespace

int BandSet::PosesWithin(double horizon_s) const {
  int m = 1;
  double t = 0.0;
  while (m < num_poses_ && t + dts_[m - 1] <= horizon_s + 1e-9) {
    t += dts_[m - 1];
    ++m;
  }
  return std::clamp(m, std::min(2, num_poses_), num_poses_);
}

void BandSet::AlignHumanHeadings(int agent, int from, bool walking_steps) {
  for (int i = std::max(from, 1); i < agent_poses_[agent]; ++i) {
    const double* prev = pose(agent, i - 1);
    double* cur = pose(agent, i);
    const double dx = cur[0] - prev[0];
    const double dy = cur[1] - prev[1];
    const double step_m = kHumanStandingSpeedMps * std::max(dts_[i - 1], 0.0);
    if (dx * dx + dy * dy <= std::max(step_m * step_m, 1e-8)) {
      cur[2] = prev[2];
    } else if (walking_steps) {
      cur[2] = std::atan2(dy, dx);
    }
  }
}

void BandSet::HoldStandingHumanHeadings(int agent) {
  assert(agent >= 1 && agent < num_agents_);
  AlignHumanHeadings(agent, 1, false);
}

void BandSet::InitializeHuman(int agent, const Pose2D& measured,
                              std::span<const PredictedSample> path, double horizon_s) {
  assert(agent >= 1 && agent < num_agents_);
  agent_poses_[agent] = PosesWithin(horizon_s);
  double t = 0.0;
  for (int i = 0; i < agent_poses_[agent]; ++i) {
    const Vec2 p = PredictedAt(measured.Position(), path, t);
    SetPose(agent, i, {p.x, p.y, measured.theta});
    t += dts_[i];
  }
  AlignHumanHeadings(agent, 1, true);
}

bool BandSet::ExtendHuman(int agent, std::span<const PredictedSample> path, double horizon_s) {
  assert(agent >= 1 && agent < num_agents_);
  const int target = PosesWithin(horizon_s);
  const int have = agent_poses_[agent];
  if (target <= have) return false;
  double t = 0.0;
  for (int i = 0; i < have; ++i) t += dts_[i];
  const Pose2D first = pose2d(agent, 0);
  for (int i = have; i < target; ++i) {
    const Vec2 p = PredictedAt(first.Position(), path, t);
    SetPose(agent, i, {p.x, p.y, pose(agent, i - 1)[2]});
    t += dts_[i];
  }
  agent_poses_[agent] = target;
  AlignHumanHeadings(agent, have, true);
  return true;
}

void BandSet::BulgeRight(int agent, double offset_m) {
  const int m = num_poses(agent);
  if (m < 3 || offset_m == 0.0) return;
  const double* a = pose(agent, 0);
  const double* b = pose(agent, m - 1);
  const double dx = b[0] - a[0];
  const double dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  if (len < 1e-6) return;
  const double rx = dy / len;  // right of the chord
  const double ry = -dx / len;
  for (int i = 1; i + 1 < m; ++i) {
    const double f = std::sin(M_PI * static_cast<double>(i) / (m - 1));
    double* p = pose(agent, i);
    p[0] += offset_m * f * rx;
    p[1] += offset_m * f * ry;
  }
}

void BandSet::InsertPose(int after) {
  assert(num_poses_ < max_poses_ && after + 1 < num_poses_);
  for (int a = 0; a < num_agents_; ++a) {
    const int m = num_poses(a);
    if (m <= after + 1) continue;  // a human band that ends at or before pose `after`
    for (int i = m; i > after + 1; --i) {
      std::copy(pose(a, i - 1), pose(a, i - 1) + 3, pose(a, i));
    }
    const double* p0 = pose(a, after);
    const double* p2 = pose(a, after + 2);
    double* p1 = pose(a, after + 1);
    p1[0] = 0.5 * (p0[0] + p2[0]);
    p1[1] = 0.5 * (p0[1] + p2[1]);
    p1[2] = NormalizeAngle(p0[2] + 0.5 * NormalizeAngle(p2[2] - p0[2]));
    if (a > 0) ++agent_poses_[a];
  }
  for (int i = num_poses_ - 1; i > after + 1; --i) dts_[i] = dts_[i - 1];
  const double half = 0.5 * dts_[after];
  dts_[after] = half;
  dts_[after + 1] = half;
  ++num_poses_;
}

void BandSet::RemovePose(int i) {
  assert(i > 0 && i < num_poses_ - 1);
  for (int a = 0; a < num_agents_; ++a) {
    const int m = num_poses(a);
    if (m <= i) continue;           // the band ends before pose i
    if (a > 0 && m == 2) continue;  // keep two poses: the last one just moves to the later time
    for (int k = i; k + 1 < m; ++k) std::copy(pose(a, k + 1), pose(a, k + 1) + 3, pose(a, k));
    if (a > 0) --agent_poses_[a];
  }
  // The interval before pose i absorbs the one after it.
  dts_[i - 1] += dts_[i];
  for (int k = i; k + 2 < num_poses_; ++k) dts_[k] = dts_[k + 1];
  --num_poses_;
}

bool BandSet::Resize(double dt_ref_s, double hysteresis_s, int min_poses, int max_poses) {
  const int cap = max_poses < 0 ? max_poses_ : std::min(max_poses, max_poses_);
  bool changed = false;
  // One pass like the references' autoResize, but every band together.
  for (int i = 0; i + 1 < num_poses_; ++i) {
    if (dts_[i] > dt_ref_s + hysteresis_s && num_poses_ < cap) {
      InsertPose(i);
      changed = true;
      ++i;  // skip the new half interval
    } else if (dts_[i] < dt_ref_s - hysteresis_s && num_poses_ > std::max(min_poses, 2) &&
               i + 2 < num_poses_) {
      RemovePose(i + 1);
      changed = true;
    }
  }
  return changed;
}

bool BandSet::PrunePassed(double elapsed_s, int min_poses, Vec2 robot_position_in_map) {
  int k = 0;
  double t = 0.0;
  while (k + 1 < num_poses_ && num_poses_ - (k + 1) >= std::max(min_poses, 2) &&
         t + dts_[k] <= elapsed_s) {
    t += dts_[k];
    ++k;
  }
  // The robot is now part-way into interval k, and pose 0 is about to become its measured
  // pose: that interval keeps its planned speed over the distance left from there. Keeping its
  // whole duration for a shorter distance made the commanded velocity (taken from it) fall by
  // the consumed fraction every cycle: the robot crawled below its plan and, with no solver
  // iterations left to repair it (a loaded machine), decayed to a stall. Trimming by the time
  // alone instead asked a robot that had not moved (waiting at a door) to catch up: 0.125 m/s
  // towards an occupied door. A rotation in place, or a robot past the interval's end, falls
  // back to the time left.
  const double into = elapsed_s - t;
  if (into > 0.0 && k + 1 < num_poses_) {
    const Vec2 from = pose2d(0, k).Position();
    const Vec2 to = pose2d(0, k + 1).Position();
    const double planned_m = (to - from).Norm();
    const double left_m = (to - robot_position_in_map).Norm();
    double left_s = dts_[k] - into;
    if (planned_m > 1e-6 && left_m <= planned_m) left_s = dts_[k] * left_m / planned_m;
    dts_[k] = std::clamp(left_s, 0.1 * dts_[k], dts_[k]);
  }
  if (k == 0) return false;
  for (int a = 0; a < num_agents_; ++a) {
    const int m = num_poses(a);
    // A human band keeps at least two poses (its remaining end stands still).
    const int remaining = std::max(m - k, 2);
    for (int i = 0; i < remaining; ++i) {
      const int from = std::min(i + k, m - 1);
      std::copy(pose(a, from), pose(a, from) + 3, pose(a, i));
    }
    if (a > 0) agent_poses_[a] = std::min(remaining, num_poses_ - k);
  }
  for (int i = 0; i + k + 1 < num_poses_; ++i) dts_[i] = dts_[i + k];
  num_poses_ -= k;
  return true;
}

void BandSet::CopyAgent(int from, int to) {
  if (from == to) return;
  agent_poses_[to] = num_poses(from);
  std::copy(pose(from, 0), pose(from, 0) + 3 * static_cast<size_t>(max_poses_), pose(to, 0));
}

}  // namespace coopnav::planner

namespace coopnav::planner {

void BandSet::CopyAgentFrom(const BandSet& other, int from, int to) {
  assert(other.max_poses_ == max_poses_);
  agent_poses_[to] = other.num_poses(from);
  std::copy(other.pose(from, 0), other.pose(from, 0) + 3 * static_cast<size_t>(max_poses_),
            pose(to, 0));
}

}  // namespace coopnav::planner
