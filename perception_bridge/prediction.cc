#include "perception_bridge/prediction.h"

#include <algorithm>
#include <cmath>

namespace coopnav::perception {
namespace {

size_t PointCount(double horizon_s, double dt_s) {
  return static_cast<size_t>(std::floor(horizon_s / dt_s + 1e-9)) + 1;
}

Duration Step(size_t k, double dt_s) {
  return Duration{static_cast<int64_t>(k) * Duration::FromSeconds(dt_s).ns};
}

Vec2 Unit(Vec2 v) {
  const double n = v.Norm();
  return n > 1e-12 ? (1.0 / n) * v : Vec2{0.0, 0.0};
}

// Walking speed for strategies that move a person along a route.
double RouteSpeed(const FilteredTrack& h, const PredictionOptions& o) {
  return (h.is_static || h.speed_mps < o.static_speed_mps) ? o.nominal_speed_mps : h.speed_mps;
}

template <typename V>
void Forget(V& v, uint64_t uid) {
  std::erase_if(v, [uid](const auto& e) { return e.first == uid; });
}

}  // namespace

std::string_view ToString(PredictionMode m) {
  switch (m) {
    case PredictionMode::kAuto:
      return "auto";
    case PredictionMode::kConstantVelocity:
      return "constant_velocity";
    case PredictionMode::kBehindRobot:
      return "behind_robot";
    case PredictionMode::kKnownGoals:
      return "known_goals";
    case PredictionMode::kExternal:
      return "external";
  }
  return "unknown";
}

void SamplePolyline(std::span<const Vec2> polyline, double speed_mps, double dt_s, double horizon_s,
                    double start_heading, HumanTrajectoryMsg& out) {
  const size_t n = PointCount(horizon_s, dt_s);
  out.points.resize(n);
  size_t seg = 0;        // current segment [seg, seg + 1]
  double seg_start = 0;  // arc length at polyline[seg]
  double heading = start_heading;
  for (size_t k = 0; k < n; ++k) {
    const double s = speed_mps * static_cast<double>(k) * dt_s;
    while (seg + 1 < polyline.size() &&
           seg_start + (polyline[seg + 1] - polyline[seg]).Norm() < s) {
      seg_start += (polyline[seg + 1] - polyline[seg]).Norm();
      ++seg;
    }
    TrajectoryPointMsg& p = out.points[k];
    p.time_from_start = Step(k, dt_s);
    if (seg + 1 >= polyline.size()) {  // at the end: standing there
      const Vec2 end = polyline.empty() ? Vec2{} : polyline.back();
      p.pose = {end.x, end.y, heading};
      p.velocity = {};
      continue;
    }
    const Vec2 a = polyline[seg], b = polyline[seg + 1];
    const double len = (b - a).Norm();
    const Vec2 u = Unit(b - a);
    if (len > 1e-9) heading = std::atan2(u.y, u.x);
    const Vec2 q = a + std::min(s - seg_start, len) * u;
    p.pose = {q.x, q.y, heading};
    p.velocity = {speed_mps * u.x, speed_mps * u.y, 0.0};
  }
}

bool ConstantVelocityStrategy::Predict(const PredictionContext& /*ctx*/, const FilteredTrack& h,
                                       HumanTrajectoryMsg& out) {
  const size_t n = PointCount(o_.horizon_s, o_.dt_s);
  out.points.resize(n);
  const bool standing = h.is_static || h.speed_mps < o_.static_speed_mps;
  const double v = h.speed_mps;
  const double th0 = standing ? h.pose.theta : std::atan2(h.velocity_mps.y, h.velocity_mps.x);
  const double w = h.turn_rate_radps;
  const bool arc = !standing && std::abs(w) >= o_.min_turn_rate_radps;
  const double tau = o_.turn_time_constant_s;
  Vec2 at = h.pose.Position();  // the decaying turn's integrated position
  for (size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * o_.dt_s;
    TrajectoryPointMsg& p = out.points[k];
    p.time_from_start = Step(k, o_.dt_s);
    if (standing) {
      p.pose = h.pose;
      p.velocity = {};
    } else if (arc && tau > 0.0) {
      // Heading th0 + w tau (1 - exp(-t / tau)); the position integrated by the midpoint rule
      // from the previous point (kSubsteps per interval: < 1 mm off over 5 s at 1 rad/s).
      constexpr int kSubsteps = 8;
      auto heading = [&](double u) { return th0 + w * tau * (1.0 - std::exp(-u / tau)); };
      if (k == 0) {
        at = h.pose.Position();
      } else {
        const double h_s = o_.dt_s / kSubsteps;
        for (int j = 0; j < kSubsteps; ++j) {
          const double th_mid = heading(t - o_.dt_s + (j + 0.5) * h_s);
          at = at + (v * h_s) * Vec2{std::cos(th_mid), std::sin(th_mid)};
        }
      }
      const double th = heading(t);
      const double w_t = w * std::exp(-t / tau);
      p.pose = {at.x, at.y, NormalizeAngle(th)};
      p.velocity = {v * std::cos(th), v * std::sin(th), w_t};
    } else if (arc) {
      const double th = th0 + w * t;
      p.pose = {h.pose.x + v / w * (std::sin(th) - std::sin(th0)),
                h.pose.y - v / w * (std::cos(th) - std::cos(th0)), NormalizeAngle(th)};
      p.velocity = {v * std::cos(th), v * std::sin(th), w};
    } else {
      p.pose = {h.pose.x + h.velocity_mps.x * t, h.pose.y + h.velocity_mps.y * t, th0};
      p.velocity = {h.velocity_mps.x, h.velocity_mps.y, 0.0};
    }
  }
  return true;
}

std::optional<Vec2> BehindRobotStrategy::GoalOf(uint64_t uid) const {
  for (const auto& [id, g] : goals_) {
    if (id == uid) return g;
  }
  return std::nullopt;
}

void BehindRobotStrategy::Forget(uint64_t uid) { perception::Forget(goals_, uid); }

bool BehindRobotStrategy::Predict(const PredictionContext& ctx, const FilteredTrack& h,
                                  HumanTrajectoryMsg& out) {
  std::optional<Vec2> goal = GoalOf(h.uid);
  if (!goal) {
    // Behind the robot as seen from the person, fixed from the first prediction on (the
    // corridor's far end does not move when the robot does).
    Vec2 away = Unit(ctx.robot_pose.Position() - h.pose.Position());
    if (away.SquaredNorm() == 0.0) {
      away = {-std::cos(ctx.robot_pose.theta), -std::sin(ctx.robot_pose.theta)};
    }
    goal = ctx.robot_pose.Position() + o_.behind_distance_m * away;
    goals_.emplace_back(h.uid, *goal);
  }
  if (ctx.grid != nullptr && ctx.grid->has_map()) {
    if (!ctx.grid->FindPath(h.pose.Position(), *goal, path_)) return false;
    // Close to the robot the person's route passes beside it, not through it: a route through
    // a robot that has moved aside pulled the band proposed to them into it, where the safety
    // term held it, and the two stood off (confined corridor, seeds 1-40: the person's delay
    // 11.6 -> 10.4 s, backward motion max 0.78 -> 0.60 m). No room beside it: they wait for
    // it, on the route through it. The second search only where the first route goes through
    // the robot (a failing one explores everything reachable, up to max_expansions).
    const Vec2 robot = ctx.robot_pose.Position();
    const double keep_out_m = o_.robot_radius_m + h.radius_m;
    if (o_.robot_radius_m > 0.0 &&
        (robot - h.pose.Position()).Norm() < o_.route_around_robot_within_m &&
        (NearestPointOnPolyline(path_, robot) - robot).Norm() < keep_out_m &&
        ctx.grid->FindPath(h.pose.Position(), *goal, robot, keep_out_m, around_)) {
      path_.swap(around_);
    }
  } else {
    path_.assign({h.pose.Position(), *goal});
  }
  SamplePolyline(path_, RouteSpeed(h, o_), o_.dt_s, o_.horizon_s, h.pose.theta, out);
  return true;
}

void KnownGoalsStrategy::Forget(uint64_t uid) { perception::Forget(first_seen_, uid); }

int KnownGoalsStrategy::MostLikelyGoal(const FilteredTrack& h) {
  if (o_.known_goals.empty()) return -1;
  Vec2 first = h.pose.Position();
  bool known = false;
  for (const auto& [id, p] : first_seen_) {
    if (id == h.uid) {
      first = p;
      known = true;
    }
  }
  if (!known) first_seen_.emplace_back(h.uid, first);
  if (h.is_static || h.speed_mps < o_.static_speed_mps) return -1;
  const Vec2 heading = Unit(h.velocity_mps);
  const double min_cos = std::cos(o_.goal_cone_rad);
  int best = -1;
  double best_score = 0.0;
  for (size_t i = 0; i < o_.known_goals.size(); ++i) {
    const Vec2 g = o_.known_goals[i];
    const Vec2 to = g - h.pose.Position();
    const double d = to.Norm();
    if (d < o_.goal_reached_m) continue;
    const double c = heading.Dot((1.0 / d) * to);
    if (c < min_cos) continue;
    const double d0 = (g - first).Norm();
    const double progress = d0 > 1e-3 ? (d0 - d) / d0 : 0.0;
    const double score = c + o_.progress_weight * progress;
    if (best < 0 || score > best_score) {
      best = static_cast<int>(i);
      best_score = score;
    }
  }
  return best;
}

bool KnownGoalsStrategy::Predict(const PredictionContext& ctx, const FilteredTrack& h,
                                 HumanTrajectoryMsg& out) {
  const int i = MostLikelyGoal(h);
  if (i < 0) return false;
  const Vec2 goal = o_.known_goals[static_cast<size_t>(i)];
  if (ctx.grid != nullptr && ctx.grid->has_map()) {
    if (!ctx.grid->FindPath(h.pose.Position(), goal, path_)) return false;
  } else {
    path_.assign({h.pose.Position(), goal});
  }
  SamplePolyline(path_, RouteSpeed(h, o_), o_.dt_s, o_.horizon_s, h.pose.theta, out);
  return true;
}

CycleStatus ExternalPathStrategy::SetPath(uint64_t human_id, const PathMsg& path, Time received) {
  if (path.poses.empty()) return CycleStatus::kInvalidInput;
  for (const auto& p : path.poses) {
    if (!IsFinite(p.pose)) return CycleStatus::kInvalidInput;
  }
  Entry* e = nullptr;
  for (Entry& x : paths_) {
    if (x.id == human_id) e = &x;
  }
  if (e == nullptr) e = &paths_.emplace_back(Entry{human_id, received, {}});
  e->received = received;
  e->points.clear();
  for (const auto& p : path.poses) e->points.push_back(p.pose.Position());
  return CycleStatus::kOk;
}

const ExternalPathStrategy::Entry* ExternalPathStrategy::Find(uint64_t id) const {
  for (const Entry& e : paths_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

bool ExternalPathStrategy::HasFreshPath(uint64_t human_id, Time now) const {
  const Entry* e = Find(human_id);
  return e != nullptr && (now - e->received).Seconds() <= o_.external_timeout_s &&
         e->received <= now;
}

bool ExternalPathStrategy::Predict(const PredictionContext& ctx, const FilteredTrack& h,
                                   HumanTrajectoryMsg& out) {
  if (!HasFreshPath(h.id, ctx.now)) return false;
  const Entry& e = *Find(h.id);
  // Join the path at the point closest to the person, then follow the rest of it.
  const Vec2 p = h.pose.Position();
  size_t best_seg = 0;
  Vec2 best_q = e.points[0];
  double best_d2 = (p - best_q).SquaredNorm();
  for (size_t i = 0; i + 1 < e.points.size(); ++i) {
    const Vec2 a = e.points[i], b = e.points[i + 1];
    const Vec2 ab = b - a;
    const double l2 = ab.SquaredNorm();
    const double s = l2 > 1e-12 ? std::clamp((p - a).Dot(ab) / l2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + s * ab;
    const double d2 = (p - q).SquaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_seg = i;
      best_q = q;
    }
  }
  scratch_.clear();
  scratch_.push_back(p);
  if (best_d2 > 1e-12) scratch_.push_back(best_q);
  for (size_t i = best_seg + 1; i < e.points.size(); ++i) scratch_.push_back(e.points[i]);
  SamplePolyline(scratch_, RouteSpeed(h, o_), o_.dt_s, o_.horizon_s, h.pose.theta, out);
  return true;
}

HumanPredictor::HumanPredictor(const PredictionOptions& options)
    : options_(options),
      grid_(options.grid),
      constant_(options),
      behind_(options),
      goals_(options),
      external_(options) {}

CycleStatus HumanPredictor::SetStaticMap(const OccupancyGridMsg& grid) {
  return grid_.SetMap(grid);
}

bool HumanPredictor::IsConfined(Vec2 human, Vec2 robot) const {
  if (!grid_.has_map()) return false;
  const Vec2 u = Unit(robot - human);
  const Vec2 n{-u.y, u.x};
  const double cap = options_.confined_width_m;
  for (const Vec2 p : {human, 0.5 * (human + robot)}) {
    const double width = grid_.FreeDistance(p, n, cap) + grid_.FreeDistance(p, -1.0 * n, cap);
    if (width < cap) return true;
  }
  return false;
}

PredictionMode HumanPredictor::Select(const PredictionContext& ctx, const FilteredTrack& h) {
  if (external_.HasFreshPath(h.id, ctx.now)) return PredictionMode::kExternal;
  const bool moving = !h.is_static && h.speed_mps >= options_.static_speed_mps;
  const Vec2 to_robot = ctx.robot_pose.Position() - h.pose.Position();
  const double d = to_robot.Norm();
  // An encounter in progress keeps its prediction until the person has walked past the goal
  // chosen behind the robot: beside the robot the two no longer face each other, and a
  // constant-velocity prediction of a person stepping aside ran into the corridor's walls
  // (corridor seed 4: proposals through the wall, the person stepping back towards the robot
  // it was passing, 0.39 m). Walking, they must still be going towards that goal; standing,
  // the robot must still be between them and it: they are waiting for the robot, not staying,
  // and still mean to go on. Predicted standing for good, they were planned round like a post:
  // the proposal asked them to stay while the robot waited too, and in the confined corridor
  // the two stood face to face until the time limit. Once past the robot a person who stops
  // has arrived somewhere (the door's people stop at their own goal, short of the one behind
  // the robot).
  if (const std::optional<Vec2> goal = behind_.GoalOf(h.uid);
      goal && d <= options_.interaction_range_m) {
    const Vec2 to_goal = *goal - h.pose.Position();
    const Vec2 going = moving ? h.velocity_mps : to_robot;
    if (to_goal.Norm() > options_.goal_reached_m && to_goal.Dot(going) > 0.0) {
      return PredictionMode::kBehindRobot;
    }
  }
  if (moving && d > 1e-6 && d <= options_.interaction_range_m) {
    const double bearing = std::atan2(to_robot.y, to_robot.x);
    const double human_off = std::abs(NormalizeAngle(bearing - h.pose.theta));
    const double robot_off =
        std::abs(NormalizeAngle(bearing + std::numbers::pi - ctx.robot_pose.theta));
    if (human_off <= options_.facing_angle_rad && robot_off <= options_.facing_angle_rad &&
        IsConfined(h.pose.Position(), ctx.robot_pose.Position())) {
      return PredictionMode::kBehindRobot;
    }
  }
  if (goals_.MostLikelyGoal(h) >= 0) return PredictionMode::kKnownGoals;
  return PredictionMode::kConstantVelocity;
}

PredictionStrategy* HumanPredictor::StrategyFor(PredictionMode m) {
  switch (m) {
    case PredictionMode::kBehindRobot:
      return &behind_;
    case PredictionMode::kKnownGoals:
      return &goals_;
    case PredictionMode::kExternal:
      return &external_;
    case PredictionMode::kAuto:
    case PredictionMode::kConstantVelocity:
      return &constant_;
  }
  return &constant_;
}

void HumanPredictor::Predict(Time now, const Pose2D& robot_pose,
                             std::span<const FilteredTrack> tracks,
                             std::vector<HumanPrediction>& out) {
  PredictionContext ctx{now, robot_pose, grid_.has_map() ? &grid_ : nullptr};
  size_t n = 0;
  for (const FilteredTrack& t : tracks) n += t.state == TrackState::kLost ? 0 : 1;
  out.resize(n);
  size_t k = 0;
  for (const FilteredTrack& t : tracks) {
    if (t.state == TrackState::kLost) {
      behind_.Forget(t.uid);
      goals_.Forget(t.uid);
      continue;
    }
    HumanPrediction& p = out[k++];
    p.uid = t.uid;
    p.trajectory.human_id = t.id;
    PredictionMode m = options_.mode == PredictionMode::kAuto ? Select(ctx, t) : options_.mode;
    if (!StrategyFor(m)->Predict(ctx, t, p.trajectory)) {
      m = PredictionMode::kConstantVelocity;
      constant_.Predict(ctx, t, p.trajectory);
    }
    p.used = m;
  }
}

}  // namespace coopnav::perception
