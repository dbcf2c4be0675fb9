#include "tools/sim/lockstep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/options.h"
#include "daemon/daemon_options.h"
#include "global/global_planner_options.h"
#include "global/ompl_log.h"
#include "perception_bridge/grid_search.h"
#include "perception_bridge/perception_options.h"
#include "planner/cooperative_planner.h"
#include "tools/sim/social_force.h"

namespace coopnav::sim {

const char* ToString(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kCooperative:
      return "cooperative";
    case PlannerKind::kReactive:
      return "reactive";
    case PlannerKind::kSocialForce:
      return "social-force";
  }
  return "?";
}

bool ParsePlannerKind(const std::string& name, PlannerKind* kind) {
  for (PlannerKind k :
       {PlannerKind::kCooperative, PlannerKind::kReactive, PlannerKind::kSocialForce}) {
    if (name == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

bool LoadNavigatorOptions(const std::string& config_path, const std::string& robot_profile,
                          PlannerKind kind, bool lockstep, daemon::NavigatorOptions* options,
                          std::string* error) {
  daemon::NavigatorOptions o;
  try {
    // Exactly coopnavd's LoadConfig: the same readers, the same checks.
    OptionsReader root = OptionsReader::FromFile(config_path);
    const std::string dir = std::filesystem::absolute(config_path).parent_path().string();
    o.daemon = daemon::ReadDaemonOptions(root, dir);
    OptionsReader perception = root.Child("perception");
    o.perception = perception::ReadPerceptionOptions(perception);
    OptionsReader global = root.Child("global_planner");
    o.global_planner = global::ReadGlobalPlannerOptions(global);
    OptionsReader planner_section = root.Child("planner");
    o.planner = planner::ReadPlannerOptions(planner_section);
    root.Finish();
    if (!robot_profile.empty() && robot_profile != o.daemon.robot_profile_name) {
      const std::string file = o.daemon.robot_profiles_dir + "/" + robot_profile + ".yaml";
      if (!std::filesystem::exists(file)) {
        *error = "robot.profile: no robot profile '" + robot_profile + "' (" + file + ")";
        return false;
      }
      OptionsReader pr = OptionsReader::FromFile(file);
      o.daemon.robot = ReadRobotProfile(pr);
      pr.Finish();
      o.daemon.robot_profile_name = robot_profile;
    }
  } catch (const ConfigError& e) {
    *error = std::string("invalid configuration: ") + e.what();
    return false;
  }
  if (kind == PlannerKind::kReactive) {
    o.planner.cycle.max_humans_in_band = 0;
    o.perception.prediction.mode = perception::PredictionMode::kConstantVelocity;
  }
  if (lockstep) {
    // The replay's deterministic global planner (a single-threaded planner, a seed, a work
    // budget; wall-clock budgets only as a backstop): with PRM*'s second thread and the
    // simplifier's wall-clock limit two runs of one seed differed (corridor seed 1: 9.54 vs
    // 9.00 m of robot path).
    auto& p = o.global_planner.planner;
    if (p.max_evaluations == 0) p.max_evaluations = kLockstepGlobalEvaluations;
    o.global_planner = global::Deterministic(o.global_planner);
  }
  *options = o;
  return true;
}

Twist2D SocialForceRobotCommand(const Simulation& sim, const Polyline& route, double period_s) {
  const RobotModel& robot = sim.robot();
  const RobotProfile& profile = robot.profile();
  const Vec2 p = robot.pose().Position();
  const Vec2 goal = route.empty() ? p : route.points().back();
  if ((goal - p).Norm() <= sim.log().goal_tolerance_m * 0.5) return {};
  const double s = route.Project(p);
  Vec2 target = route.At(s + 1.0);
  if ((goal - p).Norm() < 1.0) target = goal;
  const Vec2 to = target - p;
  const Vec2 dir = to.Norm() > 1e-9 ? (1.0 / to.Norm()) * to : Vec2{};
  SocialForceParams params;
  SfmAgent self{p, robot.velocity_in_map()};
  const double speed = profile.limits.max_forward_mps;
  // Slow down on the final metre so the goal is not overshot.
  const double desired = std::min(speed, std::max(0.1, (goal - p).Norm()));
  Vec2 force = GoalForce(self, dir, desired, params);
  Vec2 closest;
  const double d = sim.world().Distance(p, 3.0, &closest);
  if (d < 3.0 && (p - closest).Norm() > 1e-9) {
    force = force + ObstacleForce(d - profile.footprint.radius_m,
                                  (1.0 / (p - closest).Norm()) * (p - closest), params);
  }
  std::vector<Neighbour> people;
  sim.Neighbours(&people);
  for (const Neighbour& n : people) {
    if (n.present) force = force + SocialForce(self, {n.position, n.velocity}, params);
  }
  IntegrateSfm(force, desired, period_s, &self);
  const Vec2 v = self.velocity;
  const double th = robot.pose().theta;
  const double c = std::cos(th), sn = std::sin(th);
  Twist2D cmd;
  if (profile.drive == DriveType::kOmnidirectional) {
    cmd.vx = c * v.x + sn * v.y;
    cmd.vy = -sn * v.x + c * v.y;
    const double heading_error = v.Norm() > 0.05 ? NormalizeAngle(std::atan2(v.y, v.x) - th) : 0.0;
    cmd.omega = 1.5 * heading_error;
  } else {
    const double heading_error = v.Norm() > 1e-3 ? NormalizeAngle(std::atan2(v.y, v.x) - th) : 0.0;
    cmd.omega = 2.0 * heading_error;
    cmd.vx = v.Norm() * std::max(0.0, std::cos(heading_error));
  }
  return robot.ClampToLimits(cmd);
}

bool RunLockstep(const Scenario& scenario, const LockstepOptions& opts, RunResult* result,
                 std::string* error) {
  const auto wall_start = std::chrono::steady_clock::now();
  // OMPL's Debian build logs every plan on stdout otherwise; warnings and errors still show.
  global::InstallOmplLogToSpdlog();
  daemon::NavigatorOptions nav_options;
  if (!LoadNavigatorOptions(opts.config_path, scenario.robot.profile, opts.planner,
                            /*lockstep=*/true, &nav_options, error)) {
    return false;
  }
  Simulation sim;
  if (!sim.Init(scenario, nav_options.daemon.robot, ToString(opts.planner), opts.seed,
                nav_options.daemon.navigation.goal_tolerance_m, error)) {
    return false;
  }
  ManualClock clock(sim.Stamp());
  std::unique_ptr<daemon::Navigator> nav;
  Polyline route;  // social-force robot
  if (opts.planner == PlannerKind::kSocialForce) {
    perception::GridSearchOptions g;
    g.inflation_m = nav_options.daemon.robot.footprint.radius_m + 0.05;
    perception::GridSearch search(g);
    std::vector<Vec2> pts;
    if (search.SetMap(sim.map()) == CycleStatus::kOk &&
        search.FindPath(sim.log().robot_start_in_map.Position(),
                        sim.log().robot_goal_in_map.Position(), pts)) {
      route = Polyline(pts);
    } else {
      route = Polyline(
          {sim.log().robot_start_in_map.Position(), sim.log().robot_goal_in_map.Position()});
    }
  } else {
    nav = std::make_unique<daemon::Navigator>(nav_options, &clock, /*worker_threaded=*/false);
    nav->OnMap(sim.map());
    if (opts.sink != nullptr) {
      opts.sink->Begin(nav_options.daemon.topics);
      opts.sink->Map(sim.map(), sim.Stamp());
    }
  }

  const double period_s = 1.0 / nav_options.daemon.loop.rate_hz;
  const int64_t period_ns = Duration::FromSeconds(period_s).ns;
  int64_t next_tick_ns = 0;
  bool goal_sent = false;
  Twist2D command;
  OdometryMsg odom;
  LaserScanMsg scan;
  TrackedHumansMsg tracks;
  double next_second = 1.0;
  report::PlannerTiming& timing = sim.log().timing;
  while (!sim.Finished()) {
    const Time now = sim.Stamp();
    clock.Set(now);
    const int64_t t_ns = Duration::FromSeconds(sim.time_s()).ns;
    if (nav) {
      MessageSink* sink = opts.sink;
      if (sim.OdometryDue(&odom)) {
        nav->OnOdometry(odom, now);
        if (sink != nullptr) sink->Odometry(odom);
      }
      if (sim.ScanDue(&scan)) {
        nav->OnScan(scan, now);
        if (sink != nullptr) sink->Scan(scan);
      }
      if (sim.TracksDue(&tracks)) {
        nav->OnTrackedHumans(tracks, now);
        if (sink != nullptr) sink->Tracks(tracks);
      }
      if (!goal_sent) {
        nav->OnGoal(sim.Goal());
        if (sink != nullptr) sink->Goal(sim.Goal());
        goal_sent = true;
      }
    }
    if (t_ns >= next_tick_ns) {
      next_tick_ns += period_ns;
      const auto t0 = std::chrono::steady_clock::now();
      if (nav) {
        const daemon::TickOutput& out = nav->Tick(now);
        const auto t1 = std::chrono::steady_clock::now();
        command = out.command;
        if (out.publish_local_plan) sim.OnLocalPlan(out.local_plan);
        if (opts.sink != nullptr) {
          opts.sink->Command(command, now);
          if (out.publish_local_plan) opts.sink->LocalPlan(out.local_plan);
        }
        if (out.publish_status && opts.on_status) opts.on_status(sim.time_s(), out.status);
        if (nav->state() == NavState::kGoalReached) sim.SetRobotArrived(true);
        timing.plan_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      } else {
        command = SocialForceRobotCommand(sim, route, period_s);
        const auto t1 = std::chrono::steady_clock::now();
        timing.plan_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
      ++timing.cycles;
      if (timing.plan_ms.back() > period_s * 1e3) ++timing.overruns;
    }
    sim.Step(command);
    if (opts.on_second && sim.time_s() >= next_second) {
      opts.on_second(sim.time_s());
      next_second += 1.0;
    }
  }
  result->log = std::move(sim.log());
  result->stats = sim.stats();
  result->wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return true;
}

}  // namespace coopnav::sim
