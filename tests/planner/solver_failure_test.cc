// The optimiser's failure paths through the CooperativePlanner (issue 9: "non-convergence,
// singular systems, timeouts -> documented fallback", docs/reliability.md): a budget that is
// gone before the first step, problems that cannot be solved, inputs that make the normal
// system non-finite or singular after passing validation, degenerate bands. Each asserts the
// status, that the command and the plan message are finite (and zero unless the status is
// usable), and that the same planner plans normally again once the problem is well posed.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "planner/cooperative_planner.h"
#include "tests/planner/planner_scenarios.h"

namespace coopnav::planner {
namespace {

using scenarios::Scene;
using scenarios::Walker;

const SteadyClock kSteady;

// A clock that moves by `step` every time it is read: the planner and the solver read it
// before every step, so a budget of one step is gone at the first check, deterministically.
class SteppingClock final : public Clock {
 public:
  explicit SteppingClock(Duration step) : step_ns_(step.ns) {}
  Time Now() const override {
    const int64_t step = step_ns_.load();
    return Time{now_ns_.fetch_add(step) + step};
  }
  void set_step(Duration step) { step_ns_.store(step.ns); }

 private:
  std::atomic<int64_t> step_ns_;
  mutable std::atomic<int64_t> now_ns_{1'000'000'000'000};
};

PlannerOptions Unbounded() {
  PlannerOptions o;
  o.cycle.budget = Duration::Max();
  return o;
}

bool IsZero(const Twist2D& t) { return t.vx == 0.0 && t.vy == 0.0 && t.omega == 0.0; }

// The command and every number of the plan message are finite, the command within the robot's
// limits, and zero unless the status may be sent to the motors.
void ExpectSafe(const PlannerOutput& out, const CooperativePlanner& planner,
                const std::string& what) {
  SCOPED_TRACE(what + ": status " + std::string(ToString(out.status)));
  EXPECT_TRUE(IsFinite(out.command_in_base));
  const RobotProfile robot = scenarios::DiffDriveRobot();
  EXPECT_LE(out.command_in_base.vx, robot.limits.max_forward_mps + 1e-9);
  EXPECT_GE(out.command_in_base.vx, -robot.limits.max_backward_mps - 1e-9);
  EXPECT_LE(std::abs(out.command_in_base.omega), robot.limits.max_angular_radps + 1e-9);
  if (!IsUsable(out.status)) {
    EXPECT_TRUE(IsZero(out.command_in_base));
  }
  CooperativePlanMsg plan;
  planner.FillPlanMessage(Header{Time::FromSeconds(100.0), "map"}, &plan);
  ASSERT_GE(plan.robot.size(), 2u);
  for (const TrajectoryPointMsg& p : plan.robot) {
    EXPECT_TRUE(IsFinite(p.pose)) << p.pose.x << " " << p.pose.y << " " << p.pose.theta;
    EXPECT_TRUE(IsFinite(p.velocity));
    EXPECT_GE(p.time_from_start.ns, 0);
  }
  for (const HumanTrajectoryMsg& h : plan.humans) {
    for (const TrajectoryPointMsg& p : h.points) {
      EXPECT_TRUE(IsFinite(p.pose));
      EXPECT_TRUE(IsFinite(p.velocity));
    }
  }
  for (const TermCostMsg& c : plan.costs) EXPECT_TRUE(std::isfinite(c.cost)) << c.name;
}

// After a failure the same planner, given the plain corridor problem, plans again within two
// cycles (a failure drops the warm start: the next cycle initialises afresh).
void ExpectRecovers(CooperativePlanner& planner) {
  Scene s = scenarios::StandardProblem(2);
  PlannerOutput out;
  for (int k = 0; k < 2; ++k) {
    out = planner.Plan(s.Input(Time::FromSeconds(200.0 + 0.1 * k)));
    if (out.status == CycleStatus::kOk) break;
  }
  EXPECT_EQ(out.status, CycleStatus::kOk) << ToString(out.status);
  EXPECT_GT(out.command_in_base.vx, 0.05);
  ExpectSafe(out, planner, "recovered");
}

// Timeout: the budget is gone before the first LM step. Documented fallback: kTimeout, usable,
// the best band so far (here the fresh straight-line initialisation, feasibility checked),
// no LM iteration; the command stays within the limits. Then a budget: kOk.
TEST(SolverFailure, BudgetGoneBeforeTheFirstStepIsATimeoutWithTheInitialBand) {
  SteppingClock clock(Duration::FromMilliseconds(5.0));
  PlannerOptions o;
  o.cycle.budget = Duration::FromMilliseconds(1.0);  // the smallest the configuration allows
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &clock);
  Scene s = scenarios::StandardProblem(2);
  const PlannerOutput out = planner.Plan(s.Input());
  EXPECT_EQ(out.status, CycleStatus::kTimeout);
  EXPECT_EQ(out.lm_iterations, 0);
  ExpectSafe(out, planner, "timeout");
  // The initial band drives straight at cruise speed along the path (+x).
  EXPECT_GT(out.command_in_base.vx, 0.0);
  EXPECT_NEAR(out.command_in_base.omega, 0.0, 1e-9);

  // The same planner with time: on a stepping clock the budget bounds the iterations, the
  // steady clock gives a full cycle.
  CooperativePlanner timed(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  ExpectSafe(timed.Plan(s.Input()), timed, "first");
  ExpectRecovers(timed);
}

// A timeout on a warm start: the previous cycle's optimised band (pruned, pose 0 := measured)
// is the best so far; kTimeout, no LM iteration, a command close to the previous cycle's.
TEST(SolverFailure, TimeoutOnAWarmStartKeepsThePreviousBand) {
  SteppingClock clock(Duration::FromMilliseconds(0.001));
  PlannerOptions o;
  o.cycle.budget = Duration::FromMilliseconds(1000.0);
  // The warm path: with the slow-band rule the second cycle may start a fresh band instead
  // (then the command is the fresh band's, see BudgetGoneBeforeTheFirstStep...).
  o.cycle.reinit_slow_factor = 0.0;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &clock);
  Scene s = scenarios::StandardProblem(2);
  const PlannerOutput first = planner.Plan(s.Input(Time::FromSeconds(100.0)));
  ASSERT_EQ(first.status, CycleStatus::kOk) << ToString(first.status);
  ASSERT_GT(first.lm_iterations, 0);
  // Every read of the clock now costs 2 s: the 1 s budget is over at the first check. The robot
  // has driven the first command for the 0.1 s (the pruned band's first interval is what is left
  // of it, so a robot that did not move would be asked to catch up).
  clock.set_step(Duration::FromSeconds(2.0));
  s.robot.x += 0.1 * first.command_in_base.vx;
  s.robot_velocity.vx = first.command_in_base.vx;
  const PlannerOutput timeout = planner.Plan(s.Input(Time::FromSeconds(100.1)));
  EXPECT_EQ(timeout.status, CycleStatus::kTimeout);
  EXPECT_EQ(timeout.lm_iterations, 0);
  ExpectSafe(timeout, planner, "timeout, warm");
  EXPECT_NEAR(timeout.command_in_base.vx, first.command_in_base.vx, 0.15);
  EXPECT_NEAR(timeout.command_in_base.omega, first.command_in_base.omega, 0.3);
  std::printf("warm timeout: vx %.3f omega %.3f (previous cycle %.3f %.3f)\n",
              timeout.command_in_base.vx, timeout.command_in_base.omega, first.command_in_base.vx,
              first.command_in_base.omega);
  clock.set_step(Duration::FromMilliseconds(0.001));
  ExpectRecovers(planner);
}

// Cannot converge to anything feasible: obstacle points all around the robot, inside its
// footprint. Documented fallback: kInfeasible, zero command; recovers when the points go.
TEST(SolverFailure, RobotBoxedInByObstaclesIsInfeasible) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / 24;
    s.obstacles.push_back({0.15 * std::cos(a), 0.15 * std::sin(a)});
  }
  for (int cycle = 0; cycle < 3; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    EXPECT_EQ(out.status, CycleStatus::kInfeasible) << "cycle " << cycle;
    ExpectSafe(out, planner, "boxed in");
  }
  ExpectRecovers(planner);
}

// Conflicting demands at huge weights (the via-point pulls one way, a wall of obstacles at
// weight 1e12 sits across the path, the time-optimal term at 1e12 wants it driven at once):
// whatever the solver ends with, the output is finite and safe, and the planner recovers.
TEST(SolverFailure, ConflictingTermsAtHugeWeightsStayFinite) {
  PlannerOptions o = Unbounded();
  o.terms.robot_obstacle.weight = 1e12;
  o.terms.robot_time_optimal.weight = 1e12;
  o.terms.robot_via_point.weight = 1e12;
  o.terms.kinematics.weight = 1e12;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kSteady);
  Scene s;
  scenarios::AddCrossWall(&s.obstacles, -3.0, 3.0, 1.0, 0.05);  // across the path at x = 1
  int statuses[8] = {};
  for (int cycle = 0; cycle < 5; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    ++statuses[static_cast<int>(out.status)];
    ExpectSafe(out, planner, "huge weights, cycle " + std::to_string(cycle));
  }
  std::printf("huge weights: ok %d timeout %d infeasible %d solver_failure %d\n", statuses[0],
              statuses[1], statuses[2], statuses[7]);
  Scene open = scenarios::StandardProblem(0);
  PlannerOutput out;
  for (int k = 0; k < 3 && out.status != CycleStatus::kOk; ++k) {
    out = planner.Plan(open.Input(Time::FromSeconds(200.0 + 0.1 * k)));
  }
  ExpectSafe(out, planner, "huge weights, open corridor");
}

// The measured robot velocity is validated as finite, but 1e300 m/s overflows the
// acceleration term (velocity differences squared): the normal system is not finite at the
// start point. Documented fallback: kSolverFailure, zero command, the plan message keeps the
// (finite) initial band; the next cycle with a sane velocity plans again.
TEST(SolverFailure, HugeFiniteVelocityGivesSolverFailureNotNaN) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s = scenarios::StandardProblem(2);
  s.robot_velocity = {1e300, 0.0, 1e300};
  const PlannerOutput out = planner.Plan(s.Input());
  EXPECT_EQ(out.status, CycleStatus::kSolverFailure) << ToString(out.status);
  ExpectSafe(out, planner, "velocity 1e300");
  ExpectRecovers(planner);
}

// Positions that are finite but so large that distances overflow (a human at 1e300 m, an
// obstacle at -1e300 m): finite output, never NaN, and recovery. The person is far beyond
// cycle.human_band_radius_m, so gets no band: the cycle plans around the standard problem's
// one person and the far one is at most a moving obstacle whose terms vanish.
TEST(SolverFailure, HugeFinitePositionsStayFinite) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s = scenarios::StandardProblem(1);
  s.obstacles.push_back({-1e300, 1e300});
  Walker far;
  far.id = 7;
  far.position = {1e300, -1e300};
  far.velocity = {1e300, 0.0};  // the prediction overflows to inf: caught by validation
  s.walkers.push_back(far);
  const PlannerOutput out = planner.Plan(s.Input());
  EXPECT_EQ(out.humans_in_band, 1);
  ExpectSafe(out, planner, "positions 1e300");
  ExpectRecovers(planner);
}

// A NaN where validation does not look: a predicted sample's time. The cycle's validation
// rejects it (kInvalidInput, zero); the plan message is the previous cycle's, finite.
TEST(SolverFailure, NaNInAPredictedPathIsInvalidInput) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s = scenarios::StandardProblem(1);
  PlannerInput in = s.Input();
  ASSERT_FALSE(s.predictions[0].empty());
  s.predictions[0][3].t_s = std::numeric_limits<double>::quiet_NaN();
  PlannerOutput out = planner.Plan(in);
  EXPECT_EQ(out.status, CycleStatus::kInvalidInput);
  // No plan yet: the plan message is of the empty band set; it must still be finite.
  CooperativePlanMsg plan;
  planner.FillPlanMessage(Header{Time::FromSeconds(100.0), "map"}, &plan);
  for (const TrajectoryPointMsg& p : plan.robot) EXPECT_TRUE(IsFinite(p.pose));
  EXPECT_TRUE(IsZero(out.command_in_base));
  s.predictions[0][3].t_s = 2.0;
  ExpectRecovers(planner);
}

// Degenerate band: the robot already at its goal (start = goal, a one-point path), so every
// interval of the fresh band has zero length. The band's intervals keep their lower bound;
// finite output, a (near) zero command, no failure.
TEST(SolverFailure, RobotAtItsGoalGivesAFiniteStandstill) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s;
  s.goal = s.robot;
  for (int cycle = 0; cycle < 3; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    EXPECT_TRUE(out.status == CycleStatus::kOk || out.status == CycleStatus::kTimeout)
        << ToString(out.status);
    ExpectSafe(out, planner, "at goal, cycle " + std::to_string(cycle));
    EXPECT_LT(std::abs(out.command_in_base.vx), 0.05);
    EXPECT_LT(std::abs(out.command_in_base.omega), 0.05);
  }
  ExpectRecovers(planner);
}

// A global path made of one point repeated (zero-length segments) ahead of the robot.
TEST(SolverFailure, GlobalPathOfRepeatedPointsStaysFinite) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s;
  PlannerInput in = s.Input();
  std::vector<Pose2D> repeated(20, Pose2D{2.0, 0.5, 0.0});
  in.global_path_in_map = repeated;
  in.goal_in_map = {2.0, 0.5, 0.0};
  const PlannerOutput out = planner.Plan(in);
  EXPECT_TRUE(IsUsable(out.status)) << ToString(out.status);
  ExpectSafe(out, planner, "repeated path points");
  ExpectRecovers(planner);
}

// A human exactly on the robot (same position, zero relative distance: the safety and TTC
// terms' distance gradients are 0/0 there). Documented fallback: kInfeasible (the human is
// inside the footprint), zero command, finite plan; recovers when the human is gone.
TEST(SolverFailure, HumanOnTheRobotIsInfeasibleNotNaN) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s;
  Walker w;
  w.id = 3;
  w.position = {0.0, 0.0};
  w.velocity = {0.0, 0.0};
  s.walkers.push_back(w);
  for (int cycle = 0; cycle < 3; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    EXPECT_EQ(out.status, CycleStatus::kInfeasible) << ToString(out.status);
    ExpectSafe(out, planner, "human on the robot, cycle " + std::to_string(cycle));
  }
  // Moving with the robot's heading at the same speed: the same zero distance all along.
  s.walkers[0].velocity = {0.7, 0.0};
  const PlannerOutput moving = planner.Plan(s.Input(Time::FromSeconds(101.0)));
  EXPECT_FALSE(IsUsable(moving.status)) << ToString(moving.status);
  ExpectSafe(moving, planner, "human on the robot, moving");
  ExpectRecovers(planner);
}

// Two humans on the same spot (the human-human terms' 0/0) next to the robot's path.
TEST(SolverFailure, TwoHumansOnTheSameSpotStayFinite) {
  CooperativePlanner planner(scenarios::DiffDriveRobot(), Unbounded(), &kSteady);
  Scene s;
  for (uint64_t id : {11u, 12u}) {
    Walker w;
    w.id = id;
    w.position = {3.0, 1.0};
    w.velocity = {-1.0, 0.0};
    s.walkers.push_back(w);
  }
  for (int cycle = 0; cycle < 3; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    ExpectSafe(out, planner, "coincident humans, cycle " + std::to_string(cycle));
    EXPECT_NE(out.status, CycleStatus::kSolverFailure);
  }
  ExpectRecovers(planner);
}

}  // namespace
}  // namespace coopnav::planner
