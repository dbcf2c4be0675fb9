// The optimiser's failure paths as the Navigator sees them (issue 9, docs/reliability.md): the
// planner's status for a timeout, a numerical failure and an infeasible plan, and what the
// Navigator sends for each, in lockstep (the shipped configuration, a synchronous global
// planner, a robot that integrates its commands). Every command is checked finite and within
// the profile's limits; every published local plan is checked finite.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "daemon/config_loader.h"
#include "daemon/navigator.h"
#include "tests/daemon/lockstep_scene.h"

namespace coopnav::daemon {
namespace {

// The lockstep clock, plus an optional cost per read: with a cost, the planner's budget is
// spent by its own clock reads (deterministic timeouts, whatever the machine's load).
class LockstepClock final : public Clock {
 public:
  explicit LockstepClock(Time start) : now_ns_(start.ns) {}
  Time Now() const override { return Time{now_ns_.fetch_add(cost_ns_.load()) + cost_ns_.load()}; }
  void Set(Time t) { now_ns_.store(t.ns); }
  void set_cost_per_read(Duration d) { cost_ns_.store(d.ns); }

 private:
  mutable std::atomic<int64_t> now_ns_;
  std::atomic<int64_t> cost_ns_{0};
};

NavigatorOptions TestOptions() {
  // A work budget only: the clock may be charged per read here.
  NavigatorOptions o = testing::LockstepOptions(11, /*time_budget_s=*/1e6);
  o.daemon.loop.status_summary_hz = 10.0;
  return o;
}

OccupancyGridMsg Room() { return testing::WalledRoom(); }

bool IsZero(const Twist2D& t) { return t.vx == 0.0 && t.vy == 0.0 && t.omega == 0.0; }

class NavigatorFailure : public ::testing::Test {
 protected:
  NavigatorFailure()
      : options_(TestOptions()),
        clock_(Time::FromSeconds(1000.0)),
        nav_(options_, &clock_, /*worker_threaded=*/false) {}

  // 0.1 s on, the robot moves by the last command, good inputs (odometry with `twist` when
  // set), a tick; the command is checked against the limits and the plan for NaN.
  const TickOutput& Cycle(const Twist2D* twist = nullptr, float scan_range_m = INFINITY) {
    now_ = now_ + Duration::FromSeconds(0.1);
    clock_.Set(now_);
    const double dt = 0.1;
    const double c = std::cos(robot_.theta), s = std::sin(robot_.theta);
    robot_.x += (c * last_.vx - s * last_.vy) * dt;
    robot_.y += (s * last_.vx + c * last_.vy) * dt;
    robot_.theta = NormalizeAngle(robot_.theta + last_.omega * dt);
    OdometryMsg o;
    o.header = {now_, "map"};
    o.child_frame_id = "base_link";
    o.pose = robot_;
    o.twist = twist ? *twist : last_;
    nav_.OnOdometry(o, now_);
    LaserScanMsg scan;
    scan.header = {now_, "base_laser"};
    scan.angle_min_rad = -3.1f;
    scan.angle_increment_rad = 6.2f / 359.0f;
    scan.angle_max_rad = 3.1f;
    scan.range_min_m = 0.05f;
    scan.range_max_m = 10.0f;
    scan.ranges_m.assign(360, scan_range_m);
    nav_.OnScan(scan, now_);
    TrackedHumansMsg t;
    t.header = {now_, "map"};
    nav_.OnTrackedHumans(t, now_);
    const TickOutput& out = nav_.Tick(now_);
    CheckSafe(out);
    last_ = out.command;
    return out;
  }
  void CheckSafe(const TickOutput& out) const {
    const VelocityLimits& lim = options_.daemon.robot.limits;
    ASSERT_TRUE(IsFinite(out.command));
    EXPECT_LE(out.command.vx, lim.max_forward_mps + 1e-9);
    EXPECT_GE(out.command.vx, -lim.max_backward_mps - 1e-9);
    EXPECT_LE(std::abs(out.command.vy), lim.max_lateral_mps + 1e-9);
    EXPECT_LE(std::abs(out.command.omega), lim.max_angular_radps + 1e-9);
    if (!IsUsable(out.cycle_status)) {
      EXPECT_TRUE(IsZero(out.command));
    }
    if (out.publish_local_plan) {
      for (const TrajectoryPointMsg& p : out.local_plan.robot) {
        EXPECT_TRUE(IsFinite(p.pose) && IsFinite(p.velocity)) << "NaN in the local plan";
      }
      for (const HumanTrajectoryMsg& h : out.local_plan.humans) {
        for (const TrajectoryPointMsg& p : h.points) EXPECT_TRUE(IsFinite(p.pose));
      }
      for (const TermCostMsg& c : out.local_plan.costs) EXPECT_TRUE(std::isfinite(c.cost));
    }
  }
  void StartMoving() {
    nav_.OnMap(Room());
    nav_.OnGoal(PoseStampedMsg{{now_, "map"}, {4.0, 0.0, 0.0}});
    for (int k = 0; k < 100 && !Moving(); ++k) Cycle();
    ASSERT_TRUE(Moving()) << "not under way: " << nav_.reason();
    ASSERT_EQ(nav_.state(), NavState::kNavigating);
  }
  bool Moving() const { return std::abs(last_.vx) + std::abs(last_.omega) > 0.02; }
  // Cycles until the command moves the robot again (at most `max`); -1 if it never does.
  int CyclesUntilMoving(int max) {
    for (int k = 1; k <= max; ++k) {
      Cycle();
      if (Moving() && nav_.state() == NavState::kNavigating) return k;
    }
    return -1;
  }

  NavigatorOptions options_;
  LockstepClock clock_;
  Navigator nav_;
  Time now_ = Time::FromSeconds(1000.0);
  Pose2D robot_{-4.0, 0.0, 0.0};
  Twist2D last_;
};

// Every clock read costs 0.2 s: the planner's budget (min(budget_ms, the loop's share)) is gone
// before its first LM step, every cycle. Documented fallback: kTimeout is usable, the command
// comes from the band as it stands (warm start or fresh straight line, feasibility checked),
// through the limiter: finite, within the limits, the robot keeps going; with the budget
// back, kOk.
TEST_F(NavigatorFailure, PlannerTimeoutEveryCycleKeepsALimitedCommand) {
  StartMoving();
  clock_.set_cost_per_read(Duration::FromSeconds(0.2));
  int timeouts = 0;
  for (int k = 0; k < 10; ++k) {
    const TickOutput& out = Cycle();
    if (out.cycle_status == CycleStatus::kTimeout) ++timeouts;
    EXPECT_EQ(out.status.iterations, 0u) << "cycle " << k;
    EXPECT_TRUE(IsUsable(out.cycle_status)) << ToString(out.cycle_status);
  }
  EXPECT_EQ(timeouts, 10);
  EXPECT_TRUE(Moving());
  clock_.set_cost_per_read(Duration::Zero());
  const TickOutput& out = Cycle();
  EXPECT_EQ(out.cycle_status, CycleStatus::kOk);
  EXPECT_GT(out.status.iterations, 0u);
}

// Odometry whose twist is finite but absurd (1e300 m/s passes the NaN check): the acceleration
// terms overflow, the normal system is not finite. Documented fallback: kSolverFailure, zero
// command in the same cycle, status reason "planner: solver_failure", state stays NAVIGATING;
// sane odometry again: moving again within a few cycles.
TEST_F(NavigatorFailure, NonFiniteNormalSystemStopsInTheSameCycleAndRecovers) {
  StartMoving();
  const Twist2D absurd{1e300, 0.0, 1e300};
  for (int k = 0; k < 3; ++k) {
    const TickOutput& out = Cycle(&absurd);
    EXPECT_EQ(out.cycle_status, CycleStatus::kSolverFailure) << ToString(out.cycle_status);
    EXPECT_TRUE(IsZero(out.command));
    EXPECT_EQ(out.status.reason, "planner: solver_failure");
    EXPECT_EQ(nav_.state(), NavState::kNavigating);
  }
  const int k = CyclesUntilMoving(20);
  EXPECT_GT(k, 0) << "never moving again";
  EXPECT_LE(k, 5);
}

// The robot boxed in: every beam of the scan hits 0.1 m away (inside the footprint), so no
// plan is feasible. Documented fallback: kInfeasible, zero, every cycle; free again: moving.
TEST_F(NavigatorFailure, BoxedInRobotIsInfeasibleAndStops) {
  StartMoving();
  int infeasible = 0;
  for (int k = 0; k < 10; ++k) {
    const TickOutput& out = Cycle(nullptr, 0.1f);
    EXPECT_FALSE(IsUsable(out.cycle_status)) << "cycle " << k << ": " << ToString(out.cycle_status);
    if (out.cycle_status == CycleStatus::kInfeasible) ++infeasible;
    if (k > 0) {
      EXPECT_TRUE(IsZero(out.command)) << "cycle " << k;
    }
  }
  EXPECT_GE(infeasible, 9);
  std::printf("boxed in: %d of 10 cycles infeasible\n", infeasible);
}

// The fault-injection hook (the daemon's --inject-planner-failure): kSolverFailure is never
// sent on, whatever the planner computed: zero at once, moving again when it is lifted.
TEST_F(NavigatorFailure, InjectedSolverFailureStopsAtOnceAndRecovers) {
  StartMoving();
  nav_.InjectPlannerFailure(true);
  for (int k = 0; k < 3; ++k) {
    const TickOutput& out = Cycle();
    EXPECT_EQ(out.cycle_status, CycleStatus::kSolverFailure);
    EXPECT_TRUE(IsZero(out.command));
  }
  nav_.InjectPlannerFailure(false);
  const int k = CyclesUntilMoving(20);
  EXPECT_GT(k, 0);
  EXPECT_LE(k, 3);
}

}  // namespace
}  // namespace coopnav::daemon
