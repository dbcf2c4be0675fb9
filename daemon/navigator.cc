#include "daemon/navigator.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "global/path_utils.h"

namespace coopnav::daemon {
namespace {

// Outcomes after which trying again cannot help until the goal or the map changes. With static
// people in the costmap (their bodies are lethal there), "unreachable" and "goal in collision"
// may only mean someone stands in the way: people move, so the worker keeps retrying and the
// robot waits (no path: zero command; BLOCKED after navigation.blocked_after_s) instead of
// failing the goal for good.
bool IsDefinitiveFailure(global::GlobalPlanStatus s, bool static_people_in_costmap) {
  using S = global::GlobalPlanStatus;
  if (static_people_in_costmap && (s == S::kUnreachable || s == S::kGoalInCollision)) return false;
  return s == S::kUnreachable || s == S::kGoalInCollision || s == S::kGoalOffMap ||
         s == S::kStartOffMap || s == S::kInvalidInput;
}

constexpr double kWorkerUpdatePeriodS = 0.2;  // robot pose and static humans to the planner

// loop.planning_budget_fraction bounds the optimiser's budget to that share of the loop period
// (planner.cycle.budget_ms is the planner's own bound; the smaller one applies).
planner::PlannerOptions WithLoopBudget(planner::PlannerOptions p, const LoopOptions& loop) {
  const Duration share =
      Duration::FromSeconds(loop.planning_budget_fraction / loop.rate_hz);
  if (share < p.cycle.budget) p.cycle.budget = share;
  return p;
}

// Perception's prediction routes people around the robot's footprint (prediction.h).
perception::PerceptionOptions WithRobotRadius(perception::PerceptionOptions o, double radius_m) {
  o.prediction.robot_radius_m = radius_m;
  return o;
}

}  // namespace

Navigator::Navigator(const NavigatorOptions& options, const Clock* clock, bool worker_threaded)
    : options_(options),
      clock_(clock),
      worker_threaded_(worker_threaded),
      perception_(WithRobotRadius(options.perception, options.daemon.robot.footprint.radius_m)),
      worker_(options.global_planner, clock),
      planner_(std::make_unique<planner::CooperativePlanner>(
          options.daemon.robot, WithLoopBudget(options.planner, options.daemon.loop), clock)),
      limiter_(options.daemon.robot.drive, options.daemon.robot.limits),
      guard_(options.daemon.approach_guard, options.daemon.robot.footprint.radius_m),
      freshness_(options.daemon.freshness),
      state_(options.daemon.navigation),
      runtime_(RuntimeParametersOf(options)) {
  limiter_.SetSpeedScale(runtime_.max_speed_scale);
  if (worker_threaded_) worker_.Start(Duration::FromSeconds(0.1));
  predictions_.reserve(64);
  planner_humans_.reserve(64);
  // Every live track (the filter keeps at most max_humans), so the guard sees them all.
  guard_humans_.reserve(std::max<size_t>(options.perception.track_filter.max_humans, 1));
  predicted_paths_.resize(64);
}

Navigator::~Navigator() { worker_.Stop(); }

void Navigator::OnOdometry(const OdometryMsg& msg, Time arrival) {
  if (!IsFinite(msg.pose) || !IsFinite(msg.twist)) return;  // never let NaN reach the planner
  // A future stamp would also lock every later sample out of the odometry history (it only
  // accepts increasing stamps), an old one is no measurement of where the robot is now.
  if (!freshness_.StampUsable(msg.header.stamp, arrival, freshness_.options().odom_timeout_s)) return;
  if (perception_.OnOdometry(msg) != CycleStatus::kOk) return;
  robot_pose_ = msg.pose;
  robot_velocity_ = msg.twist;
  have_odom_ = true;
  freshness_.OdomArrived(arrival);
}

void Navigator::OnScan(const LaserScanMsg& msg, Time arrival) {
  if (!freshness_.StampUsable(msg.header.stamp, arrival, freshness_.options().scan_timeout_s)) return;
  const auto result = perception_.OnScan(msg);
  // A scan that could not be placed (no pose at its stamp) does not count as fresh.
  if (result.status == CycleStatus::kOk) freshness_.ScanArrived(arrival);
}

void Navigator::OnTrackedHumans(const TrackedHumansMsg& msg, Time arrival) {
  if (!freshness_.StampUsable(msg.header.stamp, arrival, freshness_.options().tracks_timeout_s)) {
    return;
  }
  if (perception_.OnTrackedHumans(msg) == CycleStatus::kOk) freshness_.TracksArrived(arrival);
}

void Navigator::OnHumanPaths(const CooperativePlanMsg& msg, Time arrival) {
  for (const HumanTrajectoryMsg& h : msg.humans) {
    external_path_.header = msg.header;
    external_path_.poses.resize(h.points.size());
    for (size_t k = 0; k < h.points.size(); ++k) {
      external_path_.poses[k].header = msg.header;
      external_path_.poses[k].pose = h.points[k].pose;
    }
    perception_.OnExternalPath(h.human_id, external_path_, arrival);  // rejects NaN and empty
  }
}

void Navigator::OnMap(const OccupancyGridMsg& msg) {
  perception_.OnStaticMap(msg);
  worker_.SetMap(msg);
}

void Navigator::OnGoal(const PoseStampedMsg& msg) {
  if (!IsFinite(msg.pose)) return;
  ++goal_sequence_;
  static_people_handed_over_ = false;
  state_.OnGoal(msg.pose, freshness_.LoopTimeOf(clock_->Now()));
  worker_.SetGoal(msg.pose, goal_sequence_);
}

void Navigator::OnCancel() {
  ++goal_sequence_;
  state_.OnCancel();
  worker_.ClearGoal(goal_sequence_);
}

void Navigator::ApplyRuntime(const RuntimeParameters& params) {
  runtime_ = params;
  planner_->SetEffort(params.effort);
  perception_.SetPredictionMode(params.prediction_mode);
  freshness_.SetOptions(params.freshness);
  // One number, as at start-up (daemon/config_loader.cc): a step back of the odometry stamps
  // beyond the odometry timeout restarts the history.
  perception_.SetOdometryResetAge(params.freshness.odom_timeout_s);
  limiter_.SetSpeedScale(params.max_speed_scale);
  state_.SetOptions(params.navigation);
  options_.daemon.loop.status_summary_hz = params.status_summary_hz;
  runtime_applied_ = true;
}

void Navigator::FillStatus(Time now, const std::string& reason) {
  out_.status.header.stamp = now;
  out_.status.header.frame_id = "map";
  out_.status.state = state_.state();
  out_.status.reason = reason;
  out_.status.cycle_status = static_cast<uint8_t>(out_.cycle_status);
  out_.status.cycle_count = cycles_;
}

const TickOutput& Navigator::Tick(Time now) {
  TickCommand(now);
  return CompleteTick();
}

const TickOutput& Navigator::CompleteTick() {
  if (plan_message_due_) {
    plan_message_due_ = false;
    planner_->FillPlanMessage(Header{plan_stamp_, "map"}, &out_.local_plan);
  }
  return out_;
}

void Navigator::FillGuardHumans() {
  guard_humans_.clear();
  for (const auto& t : perception_.tracks()) {
    assert(guard_humans_.size() < guard_humans_.capacity());  // max_humans caps the tracks
    guard_humans_.push_back({t.pose.Position(), t.velocity_mps, t.radius_m});
  }
}

const TickOutput& Navigator::TickCommand(Time now) {
  assert(!plan_message_due_ && "CompleteTick() was not called after the previous TickCommand()");
  ++cycles_;
  out_.publish_local_plan = false;
  out_.publish_global_plan = false;
  out_.publish_status = false;
  out_.before_plan = out_.plan_elapsed = out_.after_plan = Duration::Zero();
  // Intervals between cycles are measured on the monotone loop time (InputFreshness::LoopTime):
  // the stamp clock may step (NTP), and a step back of d would otherwise stall the status
  // summary, the global planner's robot updates and the progress timer for d.
  const Time loop_time = freshness_.LoopTime(now);
  const double dt_s = last_tick_.IsZero() ? 0.0 : (loop_time - last_tick_).Seconds();
  last_tick_ = loop_time;

  perception_.Expire(now);
  if (!worker_threaded_) worker_.Step();

  // The newest global path; a definitive failure for the current goal fails navigation.
  if (worker_.paths().CopyIfNewer(&path_seen_, &path_) && path_.goal_sequence == goal_sequence_) {
    // A goal off the map or in collision fails even when a path is still carried: ReplanPolicy
    // drops another goal's path after a failed plan, but keeps this goal's own unblocked path
    // after a failed replan, e.g. when a new map puts the goal off it or into a wall; the robot
    // must not follow that path towards the bad goal (tests/daemon/bad_input_test.cc).
    const bool goal_itself_bad = path_.status == global::GlobalPlanStatus::kGoalOffMap ||
                                 path_.status == global::GlobalPlanStatus::kGoalInCollision;
    if (path_.has_result && IsDefinitiveFailure(path_.status, static_people_handed_over_) &&
        (path_.path.empty() || goal_itself_bad)) {
      state_.OnNoGlobalPath(path_.message);
    }
    if (!path_.path.empty()) {
      out_.publish_global_plan = true;
      out_.global_plan = global::ToPathMsg(path_.path, Header{now, "map"});
    }
  }
  if (have_odom_) state_.OnRobotPose(robot_pose_, loop_time);

  if (have_odom_ && (loop_time - last_worker_update_).Seconds() >= kWorkerUpdatePeriodS) {
    last_worker_update_ = loop_time;
    std::vector<global::PlanningHuman> humans;  // 5 Hz, off the hot path of the optimiser
    bool static_people = false;
    for (const auto& t : perception_.tracks()) {
      HumanTrack h;
      h.id = t.id;
      h.pose = t.pose;
      h.velocity = {t.velocity_mps.x, t.velocity_mps.y, t.turn_rate_radps};
      h.radius_m = t.radius_m;
      humans.push_back({h, t.is_static});
      static_people = static_people || t.is_static;
    }
    worker_.UpdateRobot(robot_pose_, std::move(humans));
    // Sticky for the goal: a path result may come from the costmap of an earlier hand-over.
    static_people_handed_over_ = static_people_handed_over_ || static_people;
  }

  Twist2D desired;
  bool usable = false;
  Time plan_end;  // stays zero without a plan
  std::string reason;
  if (!state_.has_goal()) {
    out_.cycle_status = CycleStatus::kNoGoal;
  } else if (!freshness_.AllFresh(now)) {
    out_.cycle_status = CycleStatus::kStaleInput;
    reason = freshness_.StaleReason(now);
  } else if (path_.goal_sequence != goal_sequence_ || path_.path.empty()) {
    out_.cycle_status = CycleStatus::kNoPath;
    reason = path_.message.empty() ? "waiting for a global path" : path_.message;
  } else {
    perception_.Predict(now, robot_pose_, predictions_);
    planner_humans_.clear();
    if (predicted_paths_.size() < predictions_.size()) predicted_paths_.resize(predictions_.size());
    const auto& tracks = perception_.tracks();
    for (size_t k = 0; k < predictions_.size(); ++k) {
      const auto& pred = predictions_[k];
      auto& samples = predicted_paths_[k];
      samples.clear();
      for (const auto& p : pred.trajectory.points) {
        samples.push_back({p.time_from_start.Seconds(), p.pose.Position()});
      }
      planner::PlannerHuman h;
      h.id = pred.trajectory.human_id;
      for (const auto& t : tracks) {
        if (t.uid == pred.uid) {
          h.pose_in_map = t.pose;
          h.velocity_in_map = {t.velocity_mps.x, t.velocity_mps.y, t.turn_rate_radps};
          h.radius_m = t.radius_m;
          h.is_static = t.is_static;
          h.pace_mps = t.pace_mps;
          break;
        }
      }
      h.predicted_path = samples;
      planner_humans_.push_back(h);
    }
    planner::PlannerInput in;
    in.stamp = now;
    in.robot_pose_in_map = robot_pose_;
    in.robot_velocity_in_base = robot_velocity_;
    in.goal_in_map = state_.goal();
    in.global_path_in_map = path_.path;
    in.humans = planner_humans_;
    in.obstacles_in_map = perception_.local_obstacles().points_in_map();
    const Time plan_start = clock_->Now();
    out_.before_plan = plan_start - now;
    const planner::PlannerOutput result = planner_->Plan(in);
    plan_end = clock_->Now();
    out_.plan_elapsed = plan_end - plan_start;
    out_.cycle_status = inject_failure_ ? CycleStatus::kSolverFailure : result.status;
    out_.status.cycle_time_ms = result.elapsed.Milliseconds();
    out_.status.iterations = static_cast<uint32_t>(result.lm_iterations);
    usable = IsUsable(out_.cycle_status);
    if (usable) desired = result.command_in_base;
    if (!usable) reason = std::string("planner: ") + std::string(ToString(out_.cycle_status));
    plan_stamp_ = now;
    plan_message_due_ = true;  // filled by CompleteTick, after the command is out
    out_.publish_local_plan = true;
  }

  // The final limiter: a stop is immediate; everything else respects velocity and
  // acceleration limits relative to the previous command.
  Twist2D command =
      usable ? limiter_.Limit(desired, last_command_, dt_s).command : CommandLimiter::Stop();
  // Then the approach guard: whatever the optimiser said, the robot does not drive itself into a
  // person it tracks (approach_guard.h). Scaling down is braking, which the limiter never bounds.
  last_guard_scale_ = 1.0;
  if (usable) {
    FillGuardHumans();
    const ApproachGuard::Result guarded = guard_.Guard(command, robot_pose_, guard_humans_);
    command = guarded.command;
    last_guard_scale_ = guarded.scale;
  }
  // No plan, a person in contact: back away from them (make_room.h) rather than stand still.
  if (!usable && state_.has_goal() && have_odom_ && options_.daemon.make_room.enabled) {
    FillGuardHumans();
    const MakeRoomResult room =
        MakeRoom(options_.daemon.make_room, robot_pose_, options_.daemon.robot.footprint.radius_m,
                 options_.daemon.robot.drive == DriveType::kOmnidirectional, guard_humans_,
                 perception_.local_obstacles().points_in_map());
    if (room.active) {
      command = limiter_.Limit(room.command, last_command_, dt_s).command;
      reason += reason.empty() ? "making room for a person in contact"
                               : "; making room for a person in contact";
    }
  }
  last_command_ = command;
  out_.command = command;

  const bool changed = state_.TakeChanged();
  const double summary_period = 1.0 / options_.daemon.loop.status_summary_hz;
  if (changed || runtime_applied_ || last_summary_.IsZero() ||
      (loop_time - last_summary_).Seconds() >= summary_period) {
    last_summary_ = loop_time;
    out_.publish_status = true;
    if (runtime_applied_) {
      // Once per reload (not the steady state): says which parameter generation is in force.
      runtime_applied_ = false;
      reason = "run-time parameters applied (reload " + std::to_string(runtime_.generation) + ")" +
               (reason.empty() ? "" : "; " + reason);
    }
    FillStatus(now, reason.empty() ? state_.reason() : reason);
  }
  if (!plan_end.IsZero()) out_.after_plan = clock_->Now() - plan_end;
  return out_;
}

}  // namespace coopnav::daemon
