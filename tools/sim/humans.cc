#include "tools/sim/humans.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "perception_bridge/grid_search.h"

namespace coopnav::sim {
namespace {

constexpr double kSfmGoalReachedM = 0.3;  // the social force model only gets close
constexpr double kSfmLookaheadM = 1.0;
constexpr double kProposalMaxStartGapM = 0.7;  // a proposal must start where the person is
constexpr double kProposalMaxDeviationM = 1.5;
constexpr double kProposalMaxRegressM = 0.3;
constexpr double kRefuseLateralSpeedMps = 0.6;
constexpr double kMinSpeedForHeadingMps = 0.05;
constexpr double kBodyClearanceM = 0.05;  // a person who sees the robot stops this far from it
// A person kept back by the robot this long walks around it (a person waits a moment for a
// robot in their way to move, then goes round), passing it at kDetourClearanceM.
constexpr double kDetourAfterS = 1.0;
constexpr double kDetourClearanceM = 0.08;

}  // namespace

SimHuman::SimHuman(const HumanSpec& spec, Polyline global_path)
    : spec_(spec), global_(std::move(global_path)) {
  position_ = global_.empty() ? spec.start_in_map : global_.At(0.0);
  const Vec2 t = global_.Tangent(0.0);
  heading_ = std::atan2(t.y, t.x);
}

void SimHuman::Step(double t, double dt, const World& world, std::span<const Neighbour> others,
                    const Neighbour& robot) {
  yaw_rate_ = 0.0;
  if (done_ || t + 1e-12 < spec_.start_delay_s) {
    velocity_ = {};
    return;
  }
  started_ = true;
  const Vec2 before = position_;
  if (spec_.model == HumanModel::kSocialForce) {
    SocialForceStep(dt, world, others, robot);
  } else {
    const double global_s = global_s_;
    const double adopted_s = adopted_s_;
    const bool on_adopted = on_adopted_;
    const double refuse_offset = refuse_offset_m_;
    FollowPath(t, dt, robot);
    // A cooperative or refusing person sees the robot and does not walk into it: a step that
    // would bring them within kBodyClearanceM of it, closer than they are, is not taken (they
    // wait). Path followers stay blind (the paper's teleport controller): avoiding them is the
    // robot's job alone.
    if (robot.present && spec_.model != HumanModel::kPathFollower) {
      const double reach = robot.radius_m + spec_.radius_m;
      const double now_d = (before - robot.position).Norm() - reach;
      const double next_d = (position_ - robot.position).Norm() - reach;
      if (next_d < kBodyClearanceM && next_d < now_d) {
        position_ = before;
        global_s_ = global_s;
        adopted_s_ = adopted_s;
        on_adopted_ = on_adopted;
        refuse_offset_m_ = refuse_offset;
        blocked_s_ += dt;
        if (blocked_s_ >= kDetourAfterS - 1e-9) DetourAround(robot, world);
      } else {
        blocked_s_ = 0.0;
      }
    }
  }
  const Vec2 moved = position_ - before;
  walked_m_ += moved.Norm();
  velocity_ = (1.0 / dt) * moved;
  if (velocity_.Norm() > kMinSpeedForHeadingMps) {
    const double h = std::atan2(velocity_.y, velocity_.x);
    yaw_rate_ = NormalizeAngle(h - heading_) / dt;
    heading_ = h;
  }
  const double to_goal = (position_ - spec_.goal_in_map).Norm();
  const bool at_end = spec_.model == HumanModel::kSocialForce
                          ? to_goal < kSfmGoalReachedM
                          : !on_adopted_ && global_s_ >= global_.length() - 1e-9 &&
                                std::abs(refuse_offset_m_) < 1e-3;
  if (at_end) {
    done_ = true;
    goal_time_s_ = t + dt;
  }
}

void SimHuman::DetourAround(const Neighbour& robot, const World& world) {
  blocked_s_ = 0.0;  // tried again after another kDetourAfterS when there is no way round
  perception::GridSearchOptions o;
  o.inflation_m = spec_.radius_m + 0.02;
  perception::GridSearch search(o);
  std::vector<Vec2> points;
  // The keep-out disc is the robot plus this person, so the route's centre line passes the
  // robot's surface at kDetourClearanceM. The person stands inside it (5 cm from the robot), and
  // a search from inside may cross it, i.e. through the robot: it starts from the disc's edge
  // straight away from the robot instead, the person's first step (which the robot allows).
  const double keep_out_m = robot.radius_m + spec_.radius_m + kDetourClearanceM;
  const Vec2 away = position_ - robot.position;
  const double distance_m = away.Norm();
  if (distance_m < 1e-6) return;
  const double edge_m = keep_out_m + world.grid().resolution_m;
  const Vec2 start =
      distance_m < edge_m ? robot.position + (edge_m / distance_m) * away : position_;
  if (search.SetMap(world.grid()) != CycleStatus::kOk || search.IsWall(start) ||
      !search.FindPath(start, spec_.goal_in_map, robot.position, keep_out_m, points) ||
      points.size() < 2) {
    return;
  }
  points.front() = start;
  points.back() = spec_.goal_in_map;
  if ((start - position_).SquaredNorm() > 1e-12) points.insert(points.begin(), position_);
  global_ = Polyline(std::move(points));
  global_s_ = 0.0;
  on_adopted_ = false;
  refuse_target_m_ = 0.0;  // the detour is its own side
  refuse_offset_m_ = 0.0;
  ++detours_;
}

void SimHuman::FollowPath(double t, double dt, const Neighbour& robot) {
  const double step = spec_.speed_mps * dt;
  if (on_adopted_) {
    // Where the proposal has the person at the end of this step; past its last time, no limit.
    double target = adopted_path_.length();
    const double t_end = t + dt;
    const auto& ts = adopted_timing_s_;
    if (!ts.empty() && t_end < ts.back()) {
      const size_t k = std::upper_bound(ts.begin(), ts.end(), t_end) - ts.begin();
      if (k == 0) {
        target = adopted_timing_arc_m_.front();
      } else {
        const double w = (t_end - ts[k - 1]) / std::max(ts[k] - ts[k - 1], 1e-9);
        target = adopted_timing_arc_m_[k - 1] +
                 w * (adopted_timing_arc_m_[k] - adopted_timing_arc_m_[k - 1]);
      }
    }
    adopted_s_ += std::clamp(target - adopted_s_, 0.0, step);
    position_ = adopted_path_.At(adopted_s_);
    // Progress along its own path never goes back (a reference for judging proposals).
    global_s_ = global_.Project(position_, global_s_, global_s_ + 3.0);
    if (adopted_s_ >= adopted_path_.length()) {
      on_adopted_ = false;
      global_s_ = (position_ - global_.At(global_.length())).Norm() < 1e-9
                      ? global_.length()
                      : global_.Project(position_, global_s_ - 0.5, global_s_ + 3.0);
    }
    return;
  }
  global_s_ = std::min(global_s_ + step, global_.length());
  const Vec2 base = global_.At(global_s_);
  if (spec_.model == HumanModel::kRefusing && refused_) {
    const Vec2 tangent = global_.Tangent(global_s_);
    // Back on the path once the robot is behind.
    if (robot.present && (robot.position - base).Dot(tangent) < -0.3) refuse_target_m_ = 0.0;
    if (global_.length() - global_s_ < 1.0) refuse_target_m_ = 0.0;
    const double max_change = kRefuseLateralSpeedMps * dt;
    refuse_offset_m_ += std::clamp(refuse_target_m_ - refuse_offset_m_, -max_change, max_change);
    const Vec2 left{-tangent.y, tangent.x};
    position_ = base + refuse_offset_m_ * left;
    return;
  }
  position_ = base;
}

void SimHuman::SocialForceStep(double dt, const World& world, std::span<const Neighbour> others,
                               const Neighbour& robot) {
  global_s_ = global_.Project(position_, global_s_ - 1.0, global_s_ + 3.0);
  Vec2 target = global_.At(global_s_ + kSfmLookaheadM);
  if ((spec_.goal_in_map - position_).Norm() < kSfmLookaheadM) target = spec_.goal_in_map;
  const Vec2 to_target = target - position_;
  const double len = to_target.Norm();
  const Vec2 dir = len > 1e-9 ? (1.0 / len) * to_target : Vec2{};
  SfmAgent self{position_, velocity_};
  Vec2 force = GoalForce(self, dir, spec_.speed_mps, sfm_);
  Vec2 closest;
  const double d = world.Distance(position_, 3.0, &closest);
  if (d < 3.0) {
    const Vec2 away = position_ - closest;
    const double n = away.Norm();
    if (n > 1e-9)
      force = force + ObstacleForce(d - spec_.radius_m, (d >= 0 ? 1.0 : -1.0) / n * away, sfm_);
  }
  // Everyone else is a social agent and, like any body a person sees, an obstacle (on the
  // surface distance): the social term alone, on centre distances, lets a walker run into a
  // standing robot head-on.
  auto push = [&](const Neighbour& o) {
    if (!o.present) return;
    force = force + SocialForce(self, {o.position, o.velocity}, sfm_);
    const Vec2 away = position_ - o.position;
    const double n = away.Norm();
    if (n > 1e-9)
      force = force + ObstacleForce(n - o.radius_m - spec_.radius_m, (1.0 / n) * away, sfm_);
  };
  for (const Neighbour& o : others) push(o);
  push(robot);
  IntegrateSfm(force, spec_.speed_mps, dt, &self);
  position_ = self.position;
}

size_t SimHuman::ProposalPartBeforeGoal(std::span<const Vec2> band) const {
  const double end_s = global_.length();
  const Vec2 goal = global_.At(end_s);
  const Vec2 tangent = global_.Tangent(end_s);
  for (size_t i = 0; i < band.size(); ++i) {
    const double s = global_.Project(band[i], global_s_ - 1.0, global_s_ + 10.0);
    if (s >= end_s - 1e-6 && (band[i] - goal).Dot(tangent) >= 0.0) return i;
  }
  return band.size();
}

void SimHuman::OnProposal(double now_s, std::span<const Vec2> band,
                          std::span<const double> band_times_s, const Neighbour& robot,
                          const World& world) {
  if (!started_ || done_ || band.size() < 2 || band_times_s.size() != band.size()) return;
  if (spec_.model != HumanModel::kCooperative && spec_.model != HumanModel::kRefusing) return;
  if (spec_.model == HumanModel::kRefusing) {
    if (refused_) return;  // committed to its own side
    // The side the proposal asks for: its largest lateral offset from the person's path, or
    // (a proposal straight along the path) away from the robot.
    double extreme = 0.0;
    for (const Vec2& p : band) {
      const double l = global_.Lateral(p, global_.Project(p, global_s_ - 0.5, global_s_ + 10.0));
      if (std::abs(l) > std::abs(extreme)) extreme = l;
    }
    double side = extreme > 0.0 ? 1.0 : -1.0;
    if (std::abs(extreme) < 0.05 && robot.present) {
      const double r = global_.Lateral(robot.position, global_.Project(robot.position));
      side = r < 0.0 ? 1.0 : -1.0;
    }
    // The opposite side, as far as the walls allow.
    double offset = -side * spec_.refuse_offset_m;
    const double s = global_.Project(position_, global_s_ - 0.5, global_s_ + 0.5);
    const Vec2 t = global_.Tangent(s);
    const Vec2 left{-t.y, t.x};
    while (std::abs(offset) > 0.05 &&
           world.Distance(global_.At(s + 2.0) + offset * left, spec_.radius_m + 0.1) <
               spec_.radius_m + 0.05) {
      offset -= (offset > 0 ? 0.05 : -0.05);
    }
    refuse_target_m_ = offset;
    refused_ = true;
    ++adopted_;
    return;
  }
  // cooperative: is the proposal reasonable?
  if ((band.front() - position_).Norm() > kProposalMaxStartGapM) return;
  // A person walks a proposal towards their goal, not past it: the planner predicts them at
  // constant velocity beyond a goal it does not know, and a person adopting that band walked
  // on to its end (through the map's bounds) and back (door seed 1: 7.5 m of the 7.5 m
  // "detour" counted against the robot). The band ends where it reaches the goal.
  band = band.first(ProposalPartBeforeGoal(band));
  band_times_s = band_times_s.first(band.size());
  if (band.size() < 2) return;
  double band_length = 0.0;
  for (size_t i = 0; i < band.size(); ++i) {
    if (world.Blocked(band[i])) return;  // inside a wall or outside the map
    if (world.Distance(band[i], spec_.radius_m) < 0.5 * spec_.radius_m) return;
    const double s = global_.Project(band[i], global_s_ - 1.0, global_s_ + 10.0);
    if (std::abs(global_.Lateral(band[i], s)) > kProposalMaxDeviationM) return;
    if (s < global_s_ - kProposalMaxRegressM) return;  // sends the person back
    if (i > 0) band_length += (band[i] - band[i - 1]).Norm();
  }
  const double s_end = global_.Project(band.back(), global_s_ - 0.5, global_s_ + band_length + 2.0);
  // Mostly forward along its own path, or the person keeps walking that path.
  if (s_end < global_s_ + std::max(0.1, 0.5 * band_length)) return;
  std::vector<Vec2> path;
  path.reserve(band.size() + global_.points().size() + 1);
  path.push_back(position_);
  adopted_timing_s_.assign(1, now_s);
  adopted_timing_arc_m_.assign(1, 0.0);
  // The band starts at the tracked position, which lags the person (the tracker's window):
  // walk on from the point of the band nearest to where the person really is, never back.
  const Polyline shape(std::vector<Vec2>(band.begin(), band.end()));
  const double s_here = shape.Project(position_);
  // The proposal's time at that point: the person is ahead of it by the lag, so its timing is
  // followed from where the person is (shifted earlier by the lag), not waited for.
  double lag_s = 0.0;
  {
    double s_acc = 0.0;
    for (size_t i = 1; i < band.size(); ++i) {
      const double len = (band[i] - band[i - 1]).Norm();
      // The earliest time the band is there (a band that waits at that point: its start).
      if (s_acc + len >= s_here - 1e-6) {
        const double w = len > 1e-9 ? std::clamp((s_here - s_acc) / len, 0.0, 1.0) : 0.0;
        const double t_here = band_times_s[i - 1] + w * (band_times_s[i] - band_times_s[i - 1]);
        lag_s = std::max(0.0, t_here - now_s);
        break;
      }
      s_acc += len;
    }
  }
  double s_acc_band = 0.0;
  double arc_m = 0.0;
  for (size_t i = 1; i < band.size(); ++i) {
    s_acc_band += (band[i] - band[i - 1]).Norm();
    if (s_acc_band > s_here + 0.05) {
      arc_m += (band[i] - path.back()).Norm();
      path.push_back(band[i]);
    }
    // A point the person has passed still times it: a proposal to wait there is followed.
    const double t_i = band_times_s[i] - lag_s;
    if (t_i > adopted_timing_s_.back()) {
      adopted_timing_s_.push_back(t_i);
      adopted_timing_arc_m_.push_back(arc_m);
    }
  }
  // Rejoin the global path a little ahead of the band's end (no step back).
  const double rejoin = std::min(s_end + 0.5, global_.length());
  path.push_back(global_.At(rejoin));
  const auto& gp = global_.points();
  double s_acc = 0.0;
  for (size_t i = 0; i < gp.size(); ++i) {
    if (i > 0) s_acc += (gp[i] - gp[i - 1]).Norm();
    if (s_acc > rejoin + 1e-9) path.push_back(gp[i]);
  }
  adopted_path_ = Polyline(std::move(path));
  adopted_s_ = 0.0;
  on_adopted_ = true;
  ++adopted_;
}

}  // namespace coopnav::sim
