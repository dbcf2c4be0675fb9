// The CooperativePlanner facade: options, local goal, command frames, the crowd beyond the
// band slots, the plan message.
#include "planner/cooperative_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/cooperative_terms.h"
#include "tests/planner/planner_scenarios.h"

namespace coopnav::planner {
namespace {

using scenarios::Scene;
using scenarios::Walker;

const SteadyClock kClock;
const std::string kShippedConfig = std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml";

std::string FinishError(OptionsReader& r) {
  try {
    r.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerOptions, ShippedConfigEqualsTheStructDefaults) {
  OptionsReader root = OptionsReader::FromFile(kShippedConfig);
  root.SkipAllExcept("planner");
  OptionsReader section = root.Child("planner");
  const PlannerOptions o = ReadPlannerOptions(section);
  EXPECT_EQ(FinishError(root), "");
  const PlannerOptions d;
  EXPECT_TRUE(o.terms == d.terms);
  EXPECT_EQ(o.effort, d.effort);
  EXPECT_EQ(o.effort_ratio, d.effort_ratio);
  EXPECT_EQ(o.local_window_m, d.local_window_m);
  EXPECT_EQ(o.obstacles_per_pose, d.obstacles_per_pose);
  EXPECT_EQ(o.moving_obstacles_per_pose, d.moving_obstacles_per_pose);
  EXPECT_EQ(o.human_pair_relevance_m, d.human_pair_relevance_m);
  EXPECT_EQ(o.human_pair_hysteresis_m, d.human_pair_hysteresis_m);
  EXPECT_EQ(o.obstacle_crossing_radius_m, d.obstacle_crossing_radius_m);
  EXPECT_EQ(o.pass_right_m, d.pass_right_m);
  EXPECT_EQ(o.backward_creep_mps, d.backward_creep_mps);
  EXPECT_EQ(o.max_tracked_humans, d.max_tracked_humans);
  EXPECT_EQ(o.prediction_horizon_s, d.prediction_horizon_s);
  EXPECT_EQ(o.prediction_samples, d.prediction_samples);
  const CycleOptions& c = o.cycle;
  const CycleOptions& dc = d.cycle;
  EXPECT_EQ(c.max_humans_in_band, dc.max_humans_in_band);
  EXPECT_EQ(c.max_poses, dc.max_poses);
  EXPECT_EQ(c.min_poses, dc.min_poses);
  EXPECT_EQ(c.reach_pose_factor, dc.reach_pose_factor);
  EXPECT_EQ(c.dt_ref_s, dc.dt_ref_s);
  EXPECT_EQ(c.dt_hysteresis_s, dc.dt_hysteresis_s);
  EXPECT_EQ(c.min_dt_s, dc.min_dt_s);
  EXPECT_EQ(c.outer_iterations, dc.outer_iterations);
  EXPECT_EQ(c.inner_iterations, dc.inner_iterations);
  EXPECT_EQ(c.budget, dc.budget);
  EXPECT_EQ(c.cruise_speed_mps, dc.cruise_speed_mps);
  EXPECT_EQ(c.reinit_goal_moved_m, dc.reinit_goal_moved_m);
  EXPECT_EQ(c.human_jump_m, dc.human_jump_m);
  EXPECT_EQ(c.feasibility_check_poses, dc.feasibility_check_poses);
  EXPECT_EQ(c.solver.gradient_tolerance, dc.solver.gradient_tolerance);
  EXPECT_EQ(c.solver.step_tolerance, dc.solver.step_tolerance);
  EXPECT_EQ(c.solver.relative_cost_tolerance, dc.solver.relative_cost_tolerance);
  EXPECT_EQ(c.solver.initial_damping_factor, dc.solver.initial_damping_factor);
  EXPECT_EQ(c.solver.initial_damping_quantile, dc.solver.initial_damping_quantile);
  EXPECT_EQ(c.solver.initial_damping_outlier_ratio, dc.solver.initial_damping_outlier_ratio);
  EXPECT_EQ(c.solver.keep_damping, dc.solver.keep_damping);
  EXPECT_EQ(c.solver.line_search_steps, dc.solver.line_search_steps);
  EXPECT_EQ(c.solver.structure_cache_size, dc.solver.structure_cache_size);
  EXPECT_EQ(c.solver.linear_solver, dc.solver.linear_solver);
  EXPECT_EQ(c.solver.ordering, dc.solver.ordering);
  // Spot checks against the documented values.
  EXPECT_EQ(o.cycle.outer_iterations, 4);
  EXPECT_EQ(o.cycle.inner_iterations, 20);
  EXPECT_EQ(o.cycle.max_humans_in_band, 8);
  EXPECT_DOUBLE_EQ(o.terms.directional.threshold_per_s, 1.0);
}

TEST(PlannerOptions, OutOfRangeAndUnknownKeysAreReportedWithTheirPath) {
  OptionsReader root = OptionsReader::FromString(
      "planner:\n"
      "  effort: polite\n"
      "  effort_ratio: 0.5\n"
      "  local_window_m: 4.0\n"
      "  obstacles_per_pose: 3\n"
      "  moving_obstacles_per_pose: 2\n"
      "  max_tracked_humans: 64\n"
      "  prediction_horizon_s: 5.0\n"
      "  prediction_samples: 10\n"
      "  pass_right_m: 2.5\n"
      "  bogus: 1\n");
  OptionsReader section = root.Child("planner");
  ReadPlannerOptions(section);
  const std::string err = FinishError(root);
  EXPECT_NE(err.find("planner.effort: 'polite' is not one of"), std::string::npos) << err;
  EXPECT_NE(err.find("planner.effort_ratio"), std::string::npos) << err;
  EXPECT_NE(err.find("planner.bogus"), std::string::npos) << err;
  EXPECT_NE(err.find("planner.pass_right_m"), std::string::npos) << err;  // [0, 2] m
  EXPECT_NE(err.find("planner.cycle"), std::string::npos) << err;         // missing section
}

PlannerOptions TestOptions() {
  PlannerOptions o;
  o.cycle.budget = Duration::Max();
  return o;
}

TEST(CooperativeTerms, PolylineTangentNearIsTheNearestSegmentsDirection) {
  const std::vector<Vec2> l{{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {2.0, 3.0}};  // one repeat point
  const Vec2 a = PolylineTangentNear(l, {0.5, -0.4});
  EXPECT_DOUBLE_EQ(a.x, 1.0);
  EXPECT_DOUBLE_EQ(a.y, 0.0);
  const Vec2 b = PolylineTangentNear(l, {2.3, 1.0});
  EXPECT_DOUBLE_EQ(b.x, 0.0);
  EXPECT_DOUBLE_EQ(b.y, 1.0);
  const Vec2 c = PolylineTangentNear(std::vector<Vec2>{{1.0, 1.0}}, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(c.x, 1.0);  // fewer than two points: +x
  EXPECT_DOUBLE_EQ(c.y, 0.0);
}

TEST(CooperativePlanner, LocalGoalIsTheEndOfTheWindowOnTheGlobalPath) {
  Scene s;  // straight path to x = 10
  PlannerOptions o = TestOptions();
  o.local_window_m = 3.0;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kClock);
  const PlannerOutput out = planner.Plan(s.Input());
  ASSERT_EQ(out.status, CycleStatus::kOk) << ToString(out.status);
  EXPECT_NEAR(planner.local_goal().x, 3.0, 1e-6);
  EXPECT_NEAR(planner.local_goal().y, 0.0, 1e-6);
  const BandSet& b = planner.bands();
  EXPECT_NEAR(b.pose(0, b.num_poses() - 1)[0], 3.0, 1e-9);  // the band's last pose
  EXPECT_GT(out.command_in_base.vx, 0.1);
  EXPECT_LE(out.command_in_base.vx, 0.7);
  EXPECT_EQ(out.command_in_base.vy, 0.0);  // differential drive
  // Near the end of the path the local goal is the goal itself, with its heading.
  s.robot = {8.5, 0.0, 0.0};
  s.goal = {10.0, 0.0, 0.5};
  planner.Plan(s.Input());
  EXPECT_EQ(planner.local_goal(), s.goal);
}

TEST(CooperativePlanner, OmnidirectionalRobotGetsALateralCommand) {
  Scene s;
  s.goal = {0.0, 2.0, 0.0};  // to the robot's left, same heading
  // The base-frame vy mapping, without the heading-alignment preference (which, on, makes a
  // 2 m sideways move cheaper by turning: its own test is in planner_terms_test).
  PlannerOptions o = TestOptions();
  o.terms.heading_alignment.enabled = false;
  CooperativePlanner planner(scenarios::OmniRobot(), o, &kClock);
  PlannerOutput out;
  for (int k = 0; k < 3; ++k) out = planner.Plan(s.Input());
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  EXPECT_GT(out.command_in_base.vy, 0.1);
  EXPECT_LE(out.command_in_base.vy, 0.4 + 1e-12);  // the profile's lateral limit
  EXPECT_LT(std::abs(out.command_in_base.vx), 0.1);
}

TEST(CooperativePlanner, HumansBeyondTheBandSlotsAreAvoidedAsMovingObstacles) {
  // No band slots at all: a person standing on the path must still be avoided.
  Scene s;
  Walker w{7, {2.0, 0.0}, {0.0, 0.0}, 0.3};
  s.walkers.push_back(w);
  PlannerOptions o = TestOptions();
  o.cycle.max_humans_in_band = 0;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kClock);
  PlannerOutput out;
  for (int k = 0; k < 4; ++k) out = planner.Plan(s.Input());
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  EXPECT_EQ(out.humans_in_band, 0);
  const BandSet& b = planner.bands();
  double closest = 1e9;
  for (int i = 0; i < b.num_poses(); ++i) {
    closest = std::min(closest, std::hypot(b.pose(0, i)[0] - 2.0, b.pose(0, i)[1]) - 0.25 - 0.3);
  }
  EXPECT_GT(closest, 0.5);
  // Without the crowd terms the band would drive straight through the person.
  PlannerOptions off = o;
  off.moving_obstacles_per_pose = 0;
  CooperativePlanner blind(scenarios::DiffDriveRobot(), off, &kClock);
  for (int k = 0; k < 4; ++k) blind.Plan(s.Input());
  double blind_closest = 1e9;
  for (int i = 0; i < blind.bands().num_poses(); ++i) {
    const double* p = blind.bands().pose(0, i);
    blind_closest = std::min(blind_closest, std::hypot(p[0] - 2.0, p[1]) - 0.25 - 0.3);
  }
  EXPECT_LT(blind_closest, 0.0);
}

// Human-human safety terms in the structure between human bands k < l.
int HumanPairTerms(const CooperativePlanner& planner) {
  int count = 0;
  for (Problem::TermId t = 0; t < planner.problem().num_terms(); ++t) {
    count += std::string(planner.problem().term(t).term->name()) == "human_human_safety";
  }
  return count;
}

TEST(CooperativePlanner, HumanPairsGetSafetyTermsOnlyWhenTheirBandsComeNear) {
  PlannerOptions o = TestOptions();
  o.human_pair_relevance_m = 1.0;
  // Side by side, 0.9 m between centres (0.3 m surface distance): within reach.
  Scene near;
  near.walkers.push_back({1, {6.0, 0.45}, {-1.0, 0.0}, 0.3});
  near.walkers.push_back({2, {6.0, -0.45}, {-1.0, 0.0}, 0.3});
  CooperativePlanner a(scenarios::DiffDriveRobot(), o, &kClock);
  ASSERT_TRUE(IsUsable(a.Plan(near.Input()).status));
  EXPECT_EQ(a.bands().num_agents(), 3);
  EXPECT_GT(HumanPairTerms(a), 0);
  // 4 m apart and walking in parallel: never within 1 m, no pair terms.
  Scene far;
  far.walkers.push_back({1, {6.0, 2.0}, {-1.0, 0.0}, 0.3});
  far.walkers.push_back({2, {6.0, -2.0}, {-1.0, 0.0}, 0.3});
  CooperativePlanner b(scenarios::DiffDriveRobot(), o, &kClock);
  ASSERT_TRUE(IsUsable(b.Plan(far.Input()).status));
  EXPECT_EQ(b.bands().num_agents(), 3);
  EXPECT_EQ(HumanPairTerms(b), 0);
  // Apart now but converging within the prediction: the pair is relevant.
  Scene converging;
  converging.walkers.push_back({1, {6.0, 2.0}, {-1.0, -0.8}, 0.3});
  converging.walkers.push_back({2, {6.0, -2.0}, {-1.0, 0.8}, 0.3});
  CooperativePlanner c(scenarios::DiffDriveRobot(), o, &kClock);
  ASSERT_TRUE(IsUsable(c.Plan(converging.Input()).status));
  EXPECT_GT(HumanPairTerms(c), 0);
  // Every pair, whatever the distance, with a relevance beyond the scene.
  o.human_pair_relevance_m = 100.0;
  CooperativePlanner d(scenarios::DiffDriveRobot(), o, &kClock);
  ASSERT_TRUE(IsUsable(d.Plan(far.Input()).status));
  EXPECT_GT(HumanPairTerms(d), 0);
}

TEST(CooperativePlanner, ObstacleInsideTheFootprintIsInfeasibleWithZeroCommand) {
  Scene s;
  s.obstacles.push_back({0.1, 0.0});
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = planner.Plan(s.Input());
  EXPECT_EQ(out.status, CycleStatus::kInfeasible);
  EXPECT_EQ(out.command_in_base, Twist2D{});
}

// The robot grazing a wall (a surface point 3 cm inside its footprint at its side, as after a
// turn close to a wall): the plan is usable, its first poses go no deeper into that point, and
// the robot drives on. Before, the contact alone made every plan infeasible and the robot stood
// at the wall for good. A point 15 cm inside stays infeasible (the test above).
TEST(CooperativePlanner, ContactWithAWallDoesNotFreezeTheRobot) {
  Scene s;
  const Vec2 wall_point{0.0, 0.22};  // DiffDriveRobot: radius 0.25 m
  for (int k = -10; k <= 10; ++k) s.obstacles.push_back({wall_point.x + 0.05 * k, wall_point.y});
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = planner.Plan(s.Input());
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  EXPECT_GT(out.command_in_base.vx, 0.0);
  const BandSet& b = planner.bands();
  for (int i = 1; i < std::min(3, b.num_poses()); ++i) {
    for (const Vec2& o : s.obstacles) {
      const double now = std::hypot(b.pose(0, 0)[0] - o.x, b.pose(0, 0)[1] - o.y);
      const double d = std::hypot(b.pose(0, i)[0] - o.x, b.pose(0, i)[1] - o.y);
      if (d < 0.25) {
        EXPECT_GE(d, now - 1e-9) << "pose " << i << ", point " << o.x;
      }
    }
  }
}

// A person standing in contact with the robot (their disc overlaps its footprint by 6 cm, their
// centre is outside it): the plan is usable and takes the robot no closer to them. Before, the
// feasibility check failed on the overlap itself whatever the plan, the command was zero every
// cycle and a person waiting for the robot to make room stood there for good (open area seed
// 2: a 30 s stand-off until the time limit).
TEST(CooperativePlanner, PersonInContactDoesNotFreezeTheRobot) {
  Scene s;
  Walker w;
  w.position = {0.45, 0.2};  // 0.492 m from the centre: 0.058 m inside robot + person radii
  w.velocity = {0.0, 0.0};
  s.walkers.push_back(w);
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  for (int cycle = 0; cycle < 3; ++cycle) {
    const PlannerOutput out = planner.Plan(s.Input(Time::FromSeconds(100.0 + 0.1 * cycle)));
    ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status) << ", cycle " << cycle;
    const BandSet& b = planner.bands();
    const double now = std::hypot(b.pose(0, 0)[0] - w.position.x, b.pose(0, 0)[1] - w.position.y);
    for (int i = 1; i < std::min(3, b.num_poses()); ++i) {
      const double d = std::hypot(b.pose(0, i)[0] - w.position.x, b.pose(0, i)[1] - w.position.y);
      EXPECT_GE(d, now - 1e-9) << "pose " << i << ", cycle " << cycle;
    }
  }
  // The same person with their centre inside the footprint: infeasible, zero command.
  s.walkers[0].position = {0.2, 0.0};
  CooperativePlanner inside(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  const PlannerOutput out = inside.Plan(s.Input());
  EXPECT_EQ(out.status, CycleStatus::kInfeasible);
  EXPECT_EQ(out.command_in_base, Twist2D{});
}

// A person standing but predicted to walk on (waiting for the robot, perception's
// behind-robot prediction) is proposed to walk on at the nominal pace, not asked to stay: the
// nominal-speed term of a standing person is 0 only when their prediction stays put too.
TEST(CooperativePlanner, AStandingPersonPredictedToWalkOnIsProposedToWalk) {
  auto walked = [](bool walks_on) {
    Scene s;
    Walker w;
    w.position = {6.0, 2.5};  // well clear of the robot's way
    w.velocity = {0.0, 0.0};
    s.walkers.push_back(w);
    CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
    PlannerInput in = s.Input();
    std::vector<PlannerHuman> humans(in.humans.begin(), in.humans.end());
    std::vector<PredictedSample> path;
    for (int k = 1; k <= 10; ++k) {
      const double t = 0.5 * k;
      path.push_back({t, {6.0 - (walks_on ? 1.0 : 0.0) * t, 2.5}});
    }
    humans[0].is_static = true;
    humans[0].pose_in_map.theta = std::numbers::pi;
    humans[0].predicted_path = path;
    in.humans = humans;
    PlannerOutput out;
    for (int cycle = 0; cycle < 3; ++cycle) out = planner.Plan(in);
    EXPECT_TRUE(IsUsable(out.status)) << ToString(out.status);
    const BandSet& b = planner.bands();
    const int last = b.num_poses(1) - 1;
    double t = 0.0;
    for (int i = 0; i < last; ++i) t += b.dt_value(i);
    std::printf("walks on %d: band walked %.2f m in %.2f s\n", walks_on, 6.0 - b.pose(1, last)[0],
                t);
    return (6.0 - b.pose(1, last)[0]) / t;  // mean pace along the prediction
  };
  EXPECT_GT(walked(true), 0.9);  // the nominal 1.1 m/s against the prediction's 1.0 m/s
  EXPECT_LT(std::abs(walked(false)), 0.05);
}

// The pace the band proposed to a person keeps (planner.terms.human_nominal_speed: nominal
// 1.1 m/s, min_pace_fraction 0.5), by hand: their own pace as perception saw them walk, the
// configured nominal while it is not known, not below half of it when they have slowed down.
TEST(CooperativePlanner, APersonIsProposedTheirOwnPaceNotTheOneTheyJustStartedOrSlowedTo) {
  std::vector<PredictedSample> walking_on, staying;
  for (int k = 1; k <= 10; ++k) {
    walking_on.push_back({0.5 * k, {6.0 - 0.5 * k, 2.5}});
    staying.push_back({0.5 * k, {6.0, 2.5}});
  }
  auto pace = [&](double tracked_mps, double pace_mps, bool is_static, bool walks_on) {
    PlannerHuman h;
    h.pose_in_map = {6.0, 2.5, std::numbers::pi};
    h.velocity_in_map = {-tracked_mps, 0.0, 0.0};
    h.pace_mps = pace_mps;
    h.is_static = is_static;
    h.predicted_path = walks_on ? walking_on : staying;
    return ProposedPaceMps(h, 1.1, 0.5);
  };
  // Just started: the velocity fit says 0.28 m/s and the pace is not known yet. The old rule
  // (the tracked speed) proposed 0.28, which a cooperative person then walks at.
  EXPECT_DOUBLE_EQ(pace(0.28, 0.0, false, true), 1.1);
  // Seen walking at 1.0 m/s, slowed to 0.2 (by an earlier proposal): half their pace.
  EXPECT_DOUBLE_EQ(pace(0.2, 1.0, false, true), 0.5);
  EXPECT_DOUBLE_EQ(pace(0.8, 1.0, false, true), 0.8);  // above half: the tracked speed
  // A slow walker at their own 0.6 m/s is not hurried to the configured nominal.
  EXPECT_DOUBLE_EQ(pace(0.6, 0.6, false, true), 0.6);
  // Fast walkers are capped at the configured nominal.
  EXPECT_DOUBLE_EQ(pace(1.4, 1.4, false, true), 1.1);
  // Waiting (standing, predicted to walk on): their pace, or the nominal if never seen walking.
  EXPECT_DOUBLE_EQ(pace(0.0, 0.7, true, true), 0.7);
  EXPECT_DOUBLE_EQ(pace(0.05, 0.7, false, true), 0.7);  // below 0.1 m/s is standing
  EXPECT_DOUBLE_EQ(pace(0.0, 0.0, true, true), 1.1);
  // Standing with a prediction that stays: 0, whatever their pace.
  EXPECT_DOUBLE_EQ(pace(0.0, 0.7, true, false), 0.0);
  EXPECT_DOUBLE_EQ(pace(0.0, 0.0, false, false), 0.0);
}

TEST(CooperativePlanner, NonFiniteInputIsRejected) {
  Scene s;
  s.obstacles.push_back({std::nan(""), 0.0});
  CooperativePlanner planner(scenarios::DiffDriveRobot(), TestOptions(), &kClock);
  EXPECT_EQ(planner.Plan(s.Input()).status, CycleStatus::kInvalidInput);
}

TEST(CooperativePlanner, PlanMessageHasEveryBandWithTimesVelocitiesAndTermCosts) {
  Scene s = scenarios::StandardProblem(3);
  PlannerOptions o = TestOptions();
  o.cycle.human_band_radius_m = 20.0;  // all three people (4-9 m away) in bands
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kClock);
  const PlannerOutput out = planner.Plan(s.Input());
  ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
  CooperativePlanMsg msg;
  planner.FillPlanMessage(Header{Time::FromSeconds(100.0), "map"}, &msg);
  const BandSet& b = planner.bands();
  ASSERT_EQ(static_cast<int>(msg.robot.size()), b.num_poses());
  ASSERT_EQ(msg.humans.size(), 3u);
  EXPECT_EQ(msg.header.frame_id, "map");
  for (size_t i = 1; i < msg.robot.size(); ++i) {
    EXPECT_GT(msg.robot[i].time_from_start, msg.robot[i - 1].time_from_start);
  }
  EXPECT_NEAR(msg.robot.back().time_from_start.Seconds(), b.duration_s(), 1e-6);
  EXPECT_GT(msg.robot[1].velocity.vx, 0.0);
  for (size_t k = 0; k < msg.humans.size(); ++k) {
    const HumanTrajectoryMsg& h = msg.humans[k];
    EXPECT_GE(h.human_id, 100u);
    // A human band covers its prediction horizon only, never the stale storage beyond it.
    ASSERT_EQ(static_cast<int>(h.points.size()), b.num_poses(static_cast<int>(k) + 1));
    ASSERT_LE(h.points.size(), msg.robot.size());
    EXPECT_LT(h.points[1].velocity.vx, -0.5);  // walking towards the robot, map frame
  }
  double total = 0.0;
  bool has_safety = false;
  for (const TermCostMsg& c : msg.costs) {
    total += c.cost;
    has_safety = has_safety || c.name == "human_robot_safety";
    EXPECT_GE(c.cost, 0.0) << c.name;
  }
  EXPECT_TRUE(has_safety);
  EXPECT_NEAR(total, out.final_cost, 1e-6 * std::max(1.0, out.final_cost));
}

}  // namespace
}  // namespace coopnav::planner
