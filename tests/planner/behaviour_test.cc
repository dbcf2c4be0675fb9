// Behaviour of the cooperative planner on static snapshots (no simulator): the situations of
// the paper's Fig. 5-6 and of the issue, with numbers. Each scene is planned a few times at the
// same stamp (warm-started refinement of one snapshot) with the shipped default options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "planner/cooperative_planner.h"
#include "tests/planner/planner_scenarios.h"

namespace coopnav::planner {
namespace {

using scenarios::Scene;
using scenarios::Walker;

const SteadyClock kClock;
constexpr double kRobotRadius = 0.25;  // scenarios::DiffDriveRobot
constexpr double kHumanRadius = 0.3;
constexpr double kCruise = 0.7;

constexpr int kSnapshotCycles = 4;
PlannerOptions TestOptions() {
  PlannerOptions o;
  o.cycle.budget = Duration::Max();  // behaviour, not timing (timing is in bench_planner)
  // These tests judge the optimiser's answer to one snapshot (repeated cycles are warm starts
  // with no time passing). The slow-band re-initialisation is a closed-loop policy for a band
  // left slow after the reason is gone; on a frozen snapshot it would restart the band every
  // cycle. It is judged in closed loop (tests/tools/sim/sim_behaviour_test.cc).
  o.cycle.reinit_slow_factor = 0.0;
  return o;
}

PlannerOutput PlanSnapshot(CooperativePlanner& planner, Scene& scene,
                           int cycles = kSnapshotCycles) {
  PlannerOutput out;
  const PlannerInput input = scene.Input();
  for (int k = 0; k < cycles; ++k) out = planner.Plan(input);
  return out;
}

// A planner with these options after PlanSnapshot (a usable status expected), kept for the
// caller to read its bands.
std::unique_ptr<CooperativePlanner> PlanUsableSnapshot(const PlannerOptions& options,
                                                       Scene& scene) {
  auto planner =
      std::make_unique<CooperativePlanner>(scenarios::DiffDriveRobot(), options, &kClock);
  const PlannerOutput out = PlanSnapshot(*planner, scene);
  EXPECT_TRUE(IsUsable(out.status)) << ToString(out.status);
  return planner;
}

// The bands as text, printed when a test fails.
std::string Describe(const BandSet& b) {
  std::string s;
  char line[256];
  double t = 0.0;
  for (int i = 0; i < b.num_poses(); ++i) {
    std::snprintf(line, sizeof(line), "t=%5.2f", t);
    s += line;
    for (int a = 0; a < b.num_agents(); ++a) {
      if (i >= b.num_poses(a)) continue;  // human bands end at their prediction horizon
      std::snprintf(line, sizeof(line), "  [%d] %6.2f %6.2f %5.2f", a, b.pose(a, i)[0],
                    b.pose(a, i)[1], b.pose(a, i)[2]);
      s += line;
    }
    s += "\n";
    if (i + 1 < b.num_poses()) t += b.dt_value(i);
  }
  return s;
}

Scene Corridor(double width_m) {
  Scene s;
  scenarios::AddWall(&s.obstacles, -1.0, 11.0, 0.5 * width_m, 0.2);
  scenarios::AddWall(&s.obstacles, -1.0, 11.0, -0.5 * width_m, 0.2);
  // 5 cm off the centre line: a tracked person is never exactly on it, and the exactly
  // symmetric problem has no lateral gradient to start from.
  s.walkers.push_back(Walker{1, {5.0, 0.05}, {-1.0, 0.0}, kHumanRadius});
  return s;
}

TEST(Behaviour, CorridorHeadOnRobotKeepsRightAndSlowsWhilePassing) {
  Scene s = Corridor(2.2);
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = PlanSnapshot(planner, s);
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  ASSERT_EQ(out.humans_in_band, 1);
  const BandSet& b = planner.bands();
  SCOPED_TRACE(Describe(b));
  // The robot moves to its right (-y), the band proposed to the human to the other side.
  EXPECT_LT(scenarios::MinY(b, 0), -0.3);
  EXPECT_GT(scenarios::MaxY(b, 1), 0.3);
  // Same time, every pose: the surface distance respects d_s = 0.6 m.
  for (int i = 0; i < b.num_poses(1); ++i) {
    EXPECT_GE(scenarios::SurfaceDistance(b, 1, i, kRobotRadius, kHumanRadius), 0.6) << "pose " << i;
  }
  // Passing (closest approach): clearly below cruise speed (the passing_speed term's limit at
  // the passing distance; 0.37 m/s measured, where the converged band without the term passed
  // at 0.76, above the limit).
  const int pass = scenarios::PassingIndex(b, 1);
  ASSERT_GT(pass, 0);
  ASSERT_LT(pass, b.num_poses() - 1);
  EXPECT_LT(scenarios::Speed(b, 0, pass), 0.8 * kCruise);
  EXPECT_GT(scenarios::MinY(b, 0), -1.1 + kRobotRadius);  // and not into the wall
}

// Paper Fig. 1: the robot moves to its right well before the person is near. A person 7 m ahead
// walking towards the robot in a 2.5 m corridor: where the band has the person 3 m away, the
// robot is already >= 0.1 m to its right. On this one snapshot the optimiser finds that with
// or without pass_right_m (-0.53 / -0.45 m, printed); in closed loop it did not without it
// (re-planned every cycle, the robot kept postponing the move: corridor seeds 1-20 min 0.005 m
// aside at 3 m without, 0.385 m with; tests/tools/sim/sim_behaviour_test.cc).
double LateralWhenThreeMetresApart(double pass_right_m, std::string* bands) {
  Scene s = Corridor(2.5);
  s.walkers[0].position = {7.0, 0.05};
  s.robot_velocity = {0.7, 0.0, 0.0};
  PlannerOptions o = TestOptions();
  o.pass_right_m = pass_right_m;
  const auto planner = PlanUsableSnapshot(o, s);
  const BandSet& b = planner->bands();
  *bands = Describe(b);
  for (int i = 0; i < std::min(b.num_poses(0), b.num_poses(1)); ++i) {
    const double d =
        std::hypot(b.pose(1, i)[0] - b.pose(0, i)[0], b.pose(1, i)[1] - b.pose(0, i)[1]);
    if (d <= 3.0) return b.pose(0, i)[1];
  }
  ADD_FAILURE() << "the bands never come within 3 m\n" << *bands;
  return 0.0;
}

TEST(Behaviour, CorridorHeadOnRobotMovesRightBeforeThePersonIsWithinThreeMetres) {
  std::string with_bands, without_bands;
  const double with = LateralWhenThreeMetresApart(PlannerOptions{}.pass_right_m, &with_bands);
  const double without = LateralWhenThreeMetresApart(0.0, &without_bands);
  std::printf("lateral at 3 m: %.3f m with pass_right_m, %.3f m without\n", with, without);
  EXPECT_LT(with, -0.1) << with_bands;
}

// Two people walking head-on at 1 m/s from (6, y1) and (6, y2), the robot at cruise speed in the
// open: plans the snapshot and checks, for each person, the side of the robot they pass on
// (`left` true: the robot's left) and the room it leaves them (the safety distance less its
// band's slack). Returns the planner for further checks.
std::unique_ptr<CooperativePlanner> ExpectOpenAreaPass(double y1, double y2, bool left) {
  Scene s;
  s.robot_velocity = {0.7, 0.0, 0.0};
  s.walkers.push_back(Walker{1, {6.0, y1}, {-1.0, 0.0}, kHumanRadius});
  s.walkers.push_back(Walker{2, {6.0, y2}, {-1.0, 0.0}, kHumanRadius});
  auto planner = PlanUsableSnapshot(TestOptions(), s);
  const BandSet& b = planner->bands();
  SCOPED_TRACE(Describe(b));
  for (int a : {1, 2}) {
    const int pass = scenarios::PassingIndex(b, a);
    const double robot_y = b.pose(0, pass)[1];
    const double human_y = b.pose(a, pass)[1];
    const double surface = scenarios::SurfaceDistance(b, a, pass, kRobotRadius, kHumanRadius);
    std::printf("person %d: passes at t %.2f, robot y %.2f, person y %.2f, surface %.2f m\n", a,
                scenarios::TimeAt(b, pass), robot_y, human_y, surface);
    EXPECT_EQ(robot_y < human_y, left)
        << "person " << a << " is not on the robot's " << (left ? "left" : "right");
    EXPECT_GT(surface, 0.3) << "person " << a;
  }
  return planner;
}

// Open area, two people side by side 0.9 m apart walking head-on at the robot, its path
// between them (paper Fig. 5c: "the original plan suggested by the robot was to pass both
// persons on its right side"). The robot keeps right of the right-hand person's line, so both
// proposals pass on the robot's left, side by side; the robot does not stop between them and
// ask them to split around it (without the bulge of keep right of a group it did: robot at
// y -0.07 between the two at the pass).
TEST(Behaviour, OpenAreaTwoPeopleSideBySideArePassedOnTheRobotsRight) {
  const auto planner = ExpectOpenAreaPass(0.45, -0.45, /*left=*/true);
  // The robot is not waiting for them: at the pass it still drives at half its cruise speed.
  const BandSet& b = planner->bands();
  EXPECT_GT(scenarios::Speed(b, 0, scenarios::PassingIndex(b, 2)), 0.5 * kCruise);
}

// Two people side by side walking head-on, both well to the right of the robot's path (the
// open area after a refusing person took the robot's side): passing left of them is the
// shorter way round, so the robot keeps to their left instead of crossing their path to keep
// right of them. (The earlier rule, 0.4 m right of the path whatever the people's lines, got
// there too, 0.36 s later and with the nearer person asked to step 0.2 m aside, not 0.13 m.)
TEST(Behaviour, OpenAreaPeopleRightOfThePathArePassedOnTheirLeft) {
  ExpectOpenAreaPass(-0.3, -1.0, /*left=*/false);
}

// Keeping right is a commitment: a person who walked head-on towards the robot and now steps
// aside (following the proposal, so no longer head-on) is still passed on the right. Without
// it the robot went back to its path as soon as the person turned, and in the open area the
// via-points' shift was on and off from cycle to cycle (lockstep open area seed 19: the robot
// threaded between a pair, who split round it at 6 cm). The same planner first sees the person
// head-on, then 0.1 s later stepping to the robot's left at 30 degrees; a fresh planner sees
// only the second snapshot.
TEST(Behaviour, RobotKeepsRightOfAPersonWhoStepsAside) {
  Scene s;
  s.robot_velocity = {0.7, 0.0, 0.0};
  s.walkers.push_back(Walker{1, {6.0, 0.0}, {-1.0, 0.0}, kHumanRadius});
  CooperativePlanner committed(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  ASSERT_TRUE(IsUsable(PlanSnapshot(committed, s).status));
  const Time later = Time::FromSeconds(100.1);
  s.robot = {0.07, 0.0, 0.0};
  s.walkers[0] = Walker{1, {5.9, 0.0}, {-std::cos(0.52), std::sin(0.52)}, kHumanRadius};
  const PlannerInput turned = s.Input(later);
  PlannerOutput out;
  for (int k = 0; k < kSnapshotCycles; ++k) out = committed.Plan(turned);
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  CooperativePlanner fresh(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  for (int k = 0; k < kSnapshotCycles; ++k) out = fresh.Plan(turned);
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  const double kept = scenarios::MinY(committed.bands(), 0);
  const double alone = scenarios::MinY(fresh.bands(), 0);
  std::printf("right-most robot pose: %.3f m committed, %.3f m fresh\n", kept, alone);
  SCOPED_TRACE(Describe(committed.bands()));
  EXPECT_LT(kept, -0.15);  // -0.22 m measured, 0.00 fresh
  EXPECT_LT(kept, alone - 0.15);
}

TEST(Behaviour, ConfinedCorridorRobotYieldsWithoutBackingUp) {
  // 1.6 m: too narrow to pass side by side at 0.6 m; the robot has to make room.
  Scene s = Corridor(1.6);
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = PlanSnapshot(planner, s);
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  const BandSet& b = planner.bands();
  SCOPED_TRACE(Describe(b));
  for (int i = 0; i + 1 < b.num_poses(); ++i) {
    EXPECT_GE(scenarios::ForwardSpeed(b, i), -0.05)
        << "backward motion between poses " << i << " and " << i + 1;
    // Nor a retreat facing the other way: a differential-drive band can turn round and drive
    // back "forwards" (the converged optimum of this snapshot does, docs/planner.md). The
    // goal is along +x: no step back along the corridor beyond the same 0.05 m/s.
    const double dx = b.pose(0, i + 1)[0] - b.pose(0, i)[0];
    EXPECT_GE(dx / b.dt_value(i), -0.05)
        << "retreat along the corridor between poses " << i << " and " << i + 1;
  }
  const int pass = scenarios::PassingIndex(b, 1);
  std::printf("confined: pass %d at t %.2f robot x %.2f speed %.2f, min surface %.2f\n", pass,
              scenarios::TimeAt(b, pass), b.pose(0, pass)[0], scenarios::Speed(b, 0, pass),
              scenarios::SurfaceDistance(b, 1, pass, kRobotRadius, kHumanRadius));
  // Yielding: by the time the human is alongside, the robot has waited (driving on at cruise
  // it would be 0.7 m/s x t further) and moved aside towards its right-hand wall.
  const double t_pass = scenarios::TimeAt(b, pass);
  EXPECT_GT(t_pass, 3.0);
  EXPECT_LT(b.pose(0, pass)[0], 1.0);
  EXPECT_LT(b.pose(0, pass)[0], 0.4 * kCruise * t_pass);
  EXPECT_LT(scenarios::MinY(b, 0), -0.25);
  // The human band does get past the robot: at its last pose (its 5 s horizon) the human is
  // well behind the robot's position at that same time.
  const int last = b.num_poses(1) - 1;
  EXPECT_LT(b.pose(1, last)[0], b.pose(0, last)[0] - 1.0);
}

TEST(Behaviour, DoorRobotWaitsBeforeTheDoorWhileTheHumanPasses) {
  Scene s;
  s.goal = {8.0, 0.0, 0.0};
  // A wall at x = 3 with a 1 m door (|y| < 0.5).
  scenarios::AddCrossWall(&s.obstacles, 0.5, 3.0, 3.0, 0.1);
  scenarios::AddCrossWall(&s.obstacles, -3.0, -0.5, 3.0, 0.1);
  s.walkers.push_back(Walker{1, {5.5, 0.05}, {-1.0, 0.0}, kHumanRadius});
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = PlanSnapshot(planner, s);
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  const BandSet& b = planner.bands();
  SCOPED_TRACE(Describe(b));
  // The human band goes through the door: find when it is in the doorway (x = 3).
  int human_at_door = -1;
  for (int i = 0; i < b.num_poses(1) && human_at_door < 0; ++i) {
    if (b.pose(1, i)[0] <= 3.0) human_at_door = i;
  }
  ASSERT_GE(human_at_door, 0) << "the human band never reaches the door";
  EXPECT_LT(std::abs(b.pose(1, human_at_door)[1]), 0.5);
  // Meanwhile the robot is still before the door, clear of the human's way out of it.
  std::printf("door: human at door t %.2f, robot x %.2f\n", scenarios::TimeAt(b, human_at_door),
              b.pose(0, human_at_door)[0]);
  EXPECT_LT(b.pose(0, human_at_door)[0], 3.0 - 0.8);
  // The robot only goes through after the human has: at every pose with the robot past the
  // wall, the human band is already through (x < 3 - 0.5).
  // Past its horizon the human keeps walking away, so its last pose bounds where it is.
  for (int i = 0; i < b.num_poses(); ++i) {
    if (b.pose(0, i)[0] > 3.0) {
      EXPECT_LT(b.pose(1, std::min(i, b.num_poses(1) - 1))[0], 2.5) << "pose " << i;
    }
  }
}

struct Deviations {
  double robot = 0.0;
  double human = 0.0;
};

Deviations OpenSpaceHeadOn(EffortPreset preset) {
  Scene s;
  s.walkers.push_back(Walker{1, {5.0, 0.05}, {-1.0, 0.0}, kHumanRadius});
  PlannerOptions o = TestOptions();
  o.effort = preset;
  const auto planner = PlanUsableSnapshot(o, s);
  const BandSet& b = planner->bands();
  return {scenarios::MaxDeviation(b, 0, 0.0), scenarios::MaxDeviation(b, 1, 0.05)};
}

TEST(Behaviour, EffortPresetsShiftTheAvoidanceBetweenRobotAndHuman) {
  const Deviations load = OpenSpaceHeadOn(EffortPreset::kRobotTakesLoad);
  const Deviations equal = OpenSpaceHeadOn(EffortPreset::kEqual);
  const Deviations rude = OpenSpaceHeadOn(EffortPreset::kRude);
  std::printf("effort: robot %.3f / %.3f / %.3f, human %.3f / %.3f / %.3f\n", load.robot,
              equal.robot, rude.robot, load.human, equal.human, rude.human);
  EXPECT_GT(load.robot, equal.robot + 0.05);
  EXPECT_GT(equal.robot, rude.robot + 0.05);
  EXPECT_LT(load.human, equal.human - 0.05);
  EXPECT_LT(equal.human, rude.human - 0.05);
  // The default has the robot do most of the avoiding; rude expects it from the person.
  EXPECT_GT(load.robot, load.human);
  EXPECT_LT(rude.robot, rude.human);
}

// The directional cost of the planner's graph on a barely optimised snapshot (one outer, one
// inner iteration), robot 2.5 m from a person walking at 1 m/s.
double DirectionalCost(Vec2 human_position, Vec2 human_velocity) {
  Scene s;
  s.robot_velocity = {0.5, 0.0, 0.0};
  s.walkers.push_back(Walker{1, human_position, human_velocity, kHumanRadius});
  PlannerOptions o = TestOptions();
  o.cycle.outer_iterations = 1;
  o.cycle.inner_iterations = 1;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kClock);
  EXPECT_TRUE(IsUsable(planner.Plan(s.Input()).status));
  CooperativePlanMsg msg;
  planner.FillPlanMessage(Header{}, &msg);
  for (const TermCostMsg& c : msg.costs) {
    if (c.name == "directional") return c.cost;
  }
  ADD_FAILURE() << "no directional cost";
  return 0.0;
}

TEST(Behaviour, DirectionalCostHeadOnAboveCrossingAboveDiverging) {
  const double head_on = DirectionalCost({2.5, 0.0}, {-1.0, 0.0});
  const double crossing = DirectionalCost({2.5, -2.5}, {0.0, 1.0});
  const double diverging = DirectionalCost({1.5, 0.0}, {1.0, 0.0});
  std::printf("directional: head-on %.4f crossing %.4f diverging %.4f\n", head_on, crossing,
              diverging);
  EXPECT_GT(head_on, 2.0 * crossing);
  EXPECT_GT(crossing, diverging);
  EXPECT_GT(head_on, 0.0);
  EXPECT_DOUBLE_EQ(diverging, 0.0);
}

}  // namespace
}  // namespace coopnav::planner
