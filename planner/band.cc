#include "planner/band.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::planner {

BandSet::BandSet(int max_agents, int max_poses)
    : max_agents_(max_agents),
      max_poses_(max_poses),
      poses_(static_cast<size_t>(max_agents) * max_poses * 3, 0.0),
      dts_(static_cast<size_t>(std::max(max_poses - 1, 1)), 0.0) {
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
}

void BandSet::SetNumHumans(int humans) {
  assert(humans >= 0 && humans + 1 <= max_agents_);
  num_agents_ = humans + 1;
}

void BandSet::InitializeHuman(int agent, const Pose2D& measured,
                              std::span<const PredictedSample> path) {
  assert(agent >= 1 && agent < num_agents_);
  double t = 0.0;
  for (int i = 0; i < num_poses_; ++i) {
    Vec2 p = measured.Position();
    if (i > 0 && !path.empty()) {
      if (t <= path.front().t_s) {
        const double f = path.front().t_s > 0.0 ? t / path.front().t_s : 1.0;
        p = measured.Position() + f * (path.front().position - measured.Position());
      } else if (t >= path.back().t_s) {
        p = path.back().position;
      } else {
        size_t k = 1;
        while (k < path.size() && path[k].t_s < t) ++k;
        const PredictedSample& a = path[k - 1];
        const PredictedSample& b = path[k];
        const double f = (t - a.t_s) / std::max(b.t_s - a.t_s, 1e-9);
        p = a.position + f * (b.position - a.position);
      }
    }
    SetPose(agent, i, {p.x, p.y, measured.theta});
    if (i + 1 < num_poses_) t += dts_[i];
  }
  // Headings along the motion; a standing human keeps the measured heading.
  for (int i = 1; i < num_poses_; ++i) {
    const double* prev = pose(agent, i - 1);
    double* cur = pose(agent, i);
    const double dx = cur[0] - prev[0];
    const double dy = cur[1] - prev[1];
    cur[2] = (dx * dx + dy * dy > 1e-8) ? std::atan2(dy, dx) : prev[2];
  }
}

void BandSet::InsertPose(int after) {
  assert(num_poses_ < max_poses_ && after + 1 < num_poses_);
  for (int a = 0; a < num_agents_; ++a) {
    for (int i = num_poses_; i > after + 1; --i) {
      std::copy(pose(a, i - 1), pose(a, i - 1) + 3, pose(a, i));
    }
    const double* p0 = pose(a, after);
    const double* p2 = pose(a, after + 2);
    double* p1 = pose(a, after + 1);
    p1[0] = 0.5 * (p0[0] + p2[0]);
    p1[1] = 0.5 * (p0[1] + p2[1]);
    p1[2] = NormalizeAngle(p0[2] + 0.5 * NormalizeAngle(p2[2] - p0[2]));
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
    for (int k = i; k + 1 < num_poses_; ++k) std::copy(pose(a, k + 1), pose(a, k + 1) + 3, pose(a, k));
  }
  // The interval before pose i absorbs the one after it.
  dts_[i - 1] += dts_[i];
  for (int k = i; k + 2 < num_poses_; ++k) dts_[k] = dts_[k + 1];
  --num_poses_;
}

bool BandSet::Resize(double dt_ref_s, double hysteresis_s, int min_poses) {
  const int before = num_poses_;
  // One pass like the references' autoResize, but every band together.
  for (int i = 0; i + 1 < num_poses_; ++i) {
    if (dts_[i] > dt_ref_s + hysteresis_s && num_poses_ < max_poses_) {
      InsertPose(i);
      ++i;  // skip the new half interval
    } else if (dts_[i] < dt_ref_s - hysteresis_s && num_poses_ > std::max(min_poses, 2) &&
               i + 2 < num_poses_) {
      RemovePose(i + 1);
    }
  }
  return num_poses_ != before;
}

bool BandSet::PrunePassed(double elapsed_s, int min_poses) {
  int k = 0;
  double t = 0.0;
  while (k + 1 < num_poses_ && num_poses_ - (k + 1) >= std::max(min_poses, 2) &&
         t + dts_[k] <= elapsed_s) {
    t += dts_[k];
    ++k;
  }
  if (k == 0) return false;
  for (int a = 0; a < num_agents_; ++a) {
    for (int i = 0; i + k < num_poses_; ++i) std::copy(pose(a, i + k), pose(a, i + k) + 3, pose(a, i));
  }
  for (int i = 0; i + k + 1 < num_poses_; ++i) dts_[i] = dts_[i + k];
  num_poses_ -= k;
  return true;
}

void BandSet::CopyAgent(int from, int to) {
  if (from == to) return;
  std::copy(pose(from, 0), pose(from, 0) + 3 * static_cast<size_t>(max_poses_), pose(to, 0));
}

}  // namespace coopnav::planner

namespace coopnav::planner {

void BandSet::CopyAgentFrom(const BandSet& other, int from, int to) {
  assert(other.max_poses_ == max_poses_);
  std::copy(other.pose(from, 0), other.pose(from, 0) + 3 * static_cast<size_t>(max_poses_),
            pose(to, 0));
}

}  // namespace coopnav::planner
