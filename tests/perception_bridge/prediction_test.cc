#include "perception_bridge/prediction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "tests/perception_bridge/map_fixtures.h"

namespace coopnav::perception {
namespace {

FilteredTrack Walking(uint64_t id, Vec2 p, Vec2 v) {
  FilteredTrack t;
  t.id = id;
  t.uid = 100 + id;
  t.state = TrackState::kUpdated;
  t.pose = {p.x, p.y, std::atan2(v.y, v.x)};
  t.velocity_mps = v;
  t.speed_mps = v.Norm();
  return t;
}

const TrajectoryPointMsg& At(const HumanTrajectoryMsg& tr, double t_s) {
  const size_t k = static_cast<size_t>(std::lround(t_s / 0.1));
  EXPECT_LT(k, tr.points.size());
  return tr.points[k];
}

TEST(ConstantVelocity, StraightLineOverFiveSeconds) {
  PredictionOptions o;  // 5 s, 0.1 s
  ConstantVelocityStrategy s(o);
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict({}, Walking(1, {1.0, 2.0}, {1.0, 0.5}), out));
  ASSERT_EQ(out.points.size(), 51u);
  EXPECT_NEAR(At(out, 2.0).pose.x, 3.0, 1e-9);
  EXPECT_NEAR(At(out, 2.0).pose.y, 3.0, 1e-9);
  EXPECT_NEAR(out.points.back().pose.x, 6.0, 1e-9);
  EXPECT_NEAR(out.points.back().pose.y, 4.5, 1e-9);
  EXPECT_EQ(out.points.back().time_from_start, Duration::FromSeconds(5.0));
  EXPECT_NEAR(out.points.back().velocity.vx, 1.0, 1e-12);
}

TEST(ConstantVelocity, ArcWhenTurning) {
  ConstantVelocityStrategy s(PredictionOptions{});
  FilteredTrack h = Walking(1, {0.0, 0.0}, {1.0, 0.0});
  h.turn_rate_radps = 0.5;  // a 2 m radius circle to the left
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict({}, h, out));
  // t = 3 s: heading 1.5 rad, (2 sin 1.5, 2 (1 - cos 1.5)) = (1.99499, 1.85853).
  EXPECT_NEAR(At(out, 3.0).pose.x, 1.99499, 1e-5);
  EXPECT_NEAR(At(out, 3.0).pose.y, 1.85853, 1e-5);
  EXPECT_NEAR(At(out, 3.0).pose.theta, 1.5, 1e-9);
  for (const auto& p : out.points) EXPECT_NEAR((p.pose.Position() - Vec2{0, 2}).Norm(), 2.0, 1e-9);
  // Below the turn-rate threshold (0.05 rad/s): a straight line.
  h.turn_rate_radps = 0.04;
  ASSERT_TRUE(s.Predict({}, h, out));
  EXPECT_NEAR(At(out, 3.0).pose.y, 0.0, 1e-12);
}

// With turn_time_constant_s the person finishes their turn: heading th0 + w tau (1 - e^-t/tau),
// at most w tau off the start; a very long time constant is the full arc again.
TEST(ConstantVelocity, ATurnDecaysWithTheTurnTimeConstant) {
  PredictionOptions o;
  o.turn_time_constant_s = 1.0;
  ConstantVelocityStrategy s(o);
  FilteredTrack h = Walking(1, {0.0, 0.0}, {1.0, 0.0});
  h.turn_rate_radps = 0.5;
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict({}, h, out));
  ASSERT_EQ(out.points.size(), 51u);
  EXPECT_EQ(out.points.front().pose, h.pose);
  EXPECT_NEAR(At(out, 5.0).pose.theta, 0.5 * (1.0 - std::exp(-5.0)), 1e-12);
  EXPECT_NEAR(At(out, 1.0).velocity.omega, 0.5 * std::exp(-1.0), 1e-12);
  // The position against a fine integration of the same heading (1e5 steps).
  Vec2 ref{0.0, 0.0};
  const int steps = 100000;
  for (int j = 0; j < steps; ++j) {
    const double u = 5.0 * (j + 0.5) / steps;
    const double th = 0.5 * (1.0 - std::exp(-u));
    ref = ref + (5.0 / steps) * Vec2{std::cos(th), std::sin(th)};
  }
  EXPECT_NEAR(At(out, 5.0).pose.x, ref.x, 1e-4);
  EXPECT_NEAR(At(out, 5.0).pose.y, ref.y, 1e-4);
  // Walking on at its speed: 1 m/s between points.
  for (size_t k = 1; k < out.points.size(); ++k) {
    EXPECT_NEAR((out.points[k].pose.Position() - out.points[k - 1].pose.Position()).Norm(), 0.1,
                1e-4);
  }
  // The full arc (ArcWhenTurning) at t = 3 s, within 1 mm, for a time constant of 1e6 s.
  o.turn_time_constant_s = 1e6;
  ConstantVelocityStrategy arc(o);
  ASSERT_TRUE(arc.Predict({}, h, out));
  EXPECT_NEAR(At(out, 3.0).pose.x, 1.99499, 1e-3);
  EXPECT_NEAR(At(out, 3.0).pose.y, 1.85853, 1e-3);
}

TEST(ConstantVelocity, StandingPersonStaysPut) {
  ConstantVelocityStrategy s(PredictionOptions{});
  FilteredTrack h = Walking(1, {4.0, 4.0}, {0.05, 0.0});  // below 0.1 m/s
  h.pose.theta = 2.0;
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict({}, h, out));
  for (const auto& p : out.points) {
    EXPECT_EQ(p.pose, (Pose2D{4.0, 4.0, 2.0}));
    EXPECT_EQ(p.velocity, Twist2D{});
  }
}

TEST(BehindRobot, GoalBehindTheRobotFixedAtFirstPrediction) {
  PredictionOptions o;  // 3 m behind
  BehindRobotStrategy s(o);
  PredictionContext ctx{Time::FromSeconds(1), {5.0, 0.0, std::numbers::pi}, nullptr};
  const FilteredTrack h = Walking(1, {0.0, 0.0}, {0.8, 0.0});
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict(ctx, h, out));
  ASSERT_TRUE(s.GoalOf(h.uid));
  EXPECT_NEAR(s.GoalOf(h.uid)->x, 8.0, 1e-12);
  EXPECT_NEAR(s.GoalOf(h.uid)->y, 0.0, 1e-12);
  EXPECT_NEAR(At(out, 2.5).pose.x, 2.0, 1e-9);    // at their own 0.8 m/s
  ctx.robot_pose = {4.0, 1.0, std::numbers::pi};  // the robot moves: the goal does not
  ASSERT_TRUE(s.Predict(ctx, h, out));
  EXPECT_NEAR(s.GoalOf(h.uid)->x, 8.0, 1e-12);
  s.Forget(h.uid);
  EXPECT_FALSE(s.GoalOf(h.uid));
}

TEST(BehindRobot, FollowsTheCorridorOnTheMap) {
  PredictionOptions o;
  o.horizon_s = 12.0;
  GridSearch grid(o.grid);
  ASSERT_EQ(grid.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  BehindRobotStrategy s(o);
  PredictionContext ctx{Time::FromSeconds(1), {8.0, 5.0, std::numbers::pi}, &grid};
  const FilteredTrack h = Walking(1, {3.0, 5.5}, {1.0, 0.0});
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict(ctx, h, out));
  // Goal (8, 5) + 3 * unit(5, -0.5) = (10.985, 4.701), 8.0 m away: reached after 8 s.
  EXPECT_NEAR(out.points.back().pose.x, 10.985, 1e-3);
  EXPECT_NEAR(out.points.back().pose.y, 4.701, 1e-3);
  EXPECT_NEAR(At(out, 8.1).pose.x, 10.985, 1e-3);
  EXPECT_LT(At(out, 7.0).pose.x, 10.0);
  for (const auto& p : out.points) {
    EXPECT_GE(p.pose.y, 4.3 - 1e-9);
    EXPECT_LE(p.pose.y, 5.7 + 1e-9);
  }
}

// A person close to a robot that stands aside in a corridor is predicted to walk past it where
// there is room, not into it; farther away than route_around_robot_within_m, or without room
// beside the robot, the route goes through where the robot is (it will have moved, or the
// person waits for it).
TEST(BehindRobot, RoutesBesideACloseRobotWhereThereIsRoom) {
  PredictionOptions o;
  o.robot_radius_m = 0.34;
  GridSearch grid(o.grid);  // corridor y in [4, 6]: free for a person in y [4.3, 5.7]
  ASSERT_EQ(grid.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  auto min_distance = [](const HumanTrajectoryMsg& tr, Vec2 p) {
    double d = 1e9;
    for (const auto& q : tr.points) d = std::min(d, (q.pose.Position() - p).Norm());
    return d;
  };
  const Vec2 robot{8.0, 4.6};  // aside, to the person's left
  const PredictionContext ctx{Time::FromSeconds(1), {robot.x, robot.y, std::numbers::pi}, &grid};
  FilteredTrack h = Walking(1, {6.0, 5.0}, {1.0, 0.0});
  h.radius_m = 0.3;
  BehindRobotStrategy near(o);
  HumanTrajectoryMsg out;
  ASSERT_TRUE(near.Predict(ctx, h, out));
  EXPECT_GE(min_distance(out, robot), 0.64 - 0.05);  // radii 0.34 + 0.3, less a grid cell
  EXPECT_GT(out.points.back().pose.x, 9.0);          // and on past it

  // The same robot 3.5 m away (beyond 3 m): the route goes where the robot is now.
  h.pose.x = 4.5;
  BehindRobotStrategy far(o);
  ASSERT_TRUE(far.Predict(ctx, h, out));
  EXPECT_LT(min_distance(out, robot), 0.5);

  // No room: a 0.6 m robot in the middle of the corridor (0.9 m from its centre needed, 0.7 m
  // free); the person waits for it, on the route through it (not no prediction at all).
  h.pose.x = 6.0;
  const PredictionContext middle{Time::FromSeconds(1), {8.0, 5.0, std::numbers::pi}, &grid};
  PredictionOptions wide = o;
  wide.robot_radius_m = 0.6;
  BehindRobotStrategy blocked(wide);
  ASSERT_TRUE(blocked.Predict(middle, h, out));
  EXPECT_LT(min_distance(out, {8.0, 5.0}), 0.5);

  // Off (0): through the robot even when close.
  o.route_around_robot_within_m = 0.0;
  BehindRobotStrategy off(o);
  ASSERT_TRUE(off.Predict(ctx, h, out));
  EXPECT_LT(min_distance(out, robot), 0.5);
}

TEST(KnownGoals, PicksTheGoalInTheHeadingAndFollowsTheMap) {
  PredictionOptions o;
  o.known_goals = {{11.0, 9.0}, {1.0, 5.0}};  // round the corner of the L, and behind
  o.horizon_s = 15.0;
  GridSearch grid(o.grid);
  ASSERT_EQ(grid.SetMap(testing::LCorridor()), CycleStatus::kOk);
  KnownGoalsStrategy s(o);
  PredictionContext ctx{Time::FromSeconds(1), {0.0, 0.0, 0.0}, &grid};
  const FilteredTrack h = Walking(1, {2.0, 5.0}, {1.2, 0.0});
  EXPECT_EQ(s.MostLikelyGoal(h), 0);
  HumanTrajectoryMsg out;
  ASSERT_TRUE(s.Predict(ctx, h, out));
  EXPECT_NEAR(out.points.back().pose.x, 11.0, 1e-9);
  EXPECT_NEAR(out.points.back().pose.y, 9.0, 1e-9);
  for (const auto& p : out.points) EXPECT_FALSE(grid.IsWall(p.pose.Position()));
  // Walking the other way: the goal behind them.
  const FilteredTrack back = Walking(2, {5.0, 5.0}, {-1.0, 0.0});
  EXPECT_EQ(s.MostLikelyGoal(back), 1);
  // Walking down into the wall (-y): neither goal is within 60 degrees.
  EXPECT_EQ(s.MostLikelyGoal(Walking(3, {5.0, 5.0}, {0.0, -1.0})), -1);
}

TEST(KnownGoals, ProgressBreaksAHeadingTie) {
  PredictionOptions o;
  o.known_goals = {{10.0, 0.0}, {0.0, 10.0}};
  KnownGoalsStrategy s(o);
  FilteredTrack h = Walking(1, {0.0, -4.0}, {0.0, 1.0});
  s.MostLikelyGoal(h);  // first seen at (0, -4)
  h.pose = {2.0, 2.0, std::numbers::pi / 4};
  h.velocity_mps = {0.7071, 0.7071};
  // Both goals 59 degrees off the heading, both 8.25 m away; progress 0.23 towards (10, 0)
  // against 0.41 towards (0, 10).
  EXPECT_EQ(s.MostLikelyGoal(h), 1);
}

TEST(ExternalPath, JoinsAtTheClosestPointAndFollows) {
  PredictionOptions o;  // timeout 1 s
  ExternalPathStrategy s(o);
  PathMsg path;
  for (double x : {0.0, 10.0}) {
    PoseStampedMsg p;
    p.pose = {x, 1.0, 0.0};
    path.poses.push_back(p);
  }
  ASSERT_EQ(s.SetPath(7, path, Time::FromSeconds(10.0)), CycleStatus::kOk);
  HumanTrajectoryMsg out;
  PredictionContext ctx{Time::FromSeconds(10.5), {}, nullptr};
  ASSERT_TRUE(s.Predict(ctx, Walking(7, {2.0, 0.0}, {1.0, 0.0}), out));
  EXPECT_NEAR(At(out, 1.0).pose.x, 2.0, 1e-9);
  EXPECT_NEAR(At(out, 1.0).pose.y, 1.0, 1e-9);
  EXPECT_NEAR(At(out, 3.0).pose.x, 4.0, 1e-9);
  EXPECT_NEAR(At(out, 3.0).pose.y, 1.0, 1e-9);
  EXPECT_FALSE(s.Predict(ctx, Walking(8, {2.0, 0.0}, {1.0, 0.0}), out));  // no path for 8
  ctx.now = Time::FromSeconds(11.5);
  EXPECT_FALSE(s.Predict(ctx, Walking(7, {2.0, 0.0}, {1.0, 0.0}), out));  // stale
  PathMsg bad = path;
  bad.poses[1].pose.x = std::nan("");
  EXPECT_EQ(s.SetPath(7, bad, Time::FromSeconds(12.0)), CycleStatus::kInvalidInput);
  EXPECT_EQ(s.SetPath(7, PathMsg{}, Time::FromSeconds(12.0)), CycleStatus::kInvalidInput);
}

// The default policy on hand-made situations.
struct PolicyFixture : ::testing::Test {
  PredictionOptions o;
  PredictionContext Ctx(Pose2D robot) { return {Time::FromSeconds(5.0), robot, nullptr}; }
  // Person 1 walking at the robot along the straight corridor, 5 m apart: an encounter whose
  // goal behind the robot is returned.
  Vec2 StartEncounter(HumanPredictor& p, const Pose2D& robot) {
    EXPECT_EQ(p.SetStaticMap(testing::StraightCorridor()), CycleStatus::kOk);
    const FilteredTrack first = Walking(1, {4.0, 5.2}, {1.0, 0.0});
    std::vector<HumanPrediction> out;
    p.Predict(Time::FromSeconds(5.0), robot, {&first, 1}, out);
    EXPECT_EQ(out.at(0).used, PredictionMode::kBehindRobot);
    return p.behind_robot().GoalOf(first.uid).value_or(Vec2{});
  }
};

TEST_F(PolicyFixture, FacingEachOtherInACorridorIsBehindRobot) {
  HumanPredictor p(o);
  ASSERT_EQ(p.SetStaticMap(testing::StraightCorridor()), CycleStatus::kOk);
  const Pose2D robot{9.0, 5.0, std::numbers::pi};              // facing -x
  const FilteredTrack h = Walking(1, {4.0, 5.2}, {1.0, 0.0});  // facing +x, 5 m apart
  EXPECT_EQ(p.Select(Ctx(robot), h), PredictionMode::kBehindRobot);
  std::vector<HumanPrediction> out;
  p.Predict(Time::FromSeconds(5.0), robot, {&h, 1}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].used, PredictionMode::kBehindRobot);
  EXPECT_EQ(out[0].trajectory.human_id, 1u);
  EXPECT_NEAR(p.behind_robot().GoalOf(h.uid)->x, 9.0 + 3.0 * 5.0 / std::hypot(5.0, 0.2), 1e-9);
}

// Beside the robot the two no longer face each other; the encounter keeps its goal behind the
// robot until the person has walked past it (a constant-velocity prediction of someone stepping
// aside runs into the wall).
TEST_F(PolicyFixture, EncounterKeepsBehindRobotWhileThePersonPasses) {
  HumanPredictor p(o);
  const Pose2D robot{9.0, 5.0, std::numbers::pi};
  const Vec2 goal = StartEncounter(p, robot);
  std::vector<HumanPrediction> out;
  // Stepping aside next to the robot, 95 degrees off the line to it (limit 45).
  const FilteredTrack beside = Walking(1, {8.7, 5.6}, {0.8, 0.5});
  EXPECT_EQ(p.Select(Ctx(robot), beside), PredictionMode::kBehindRobot);
  p.Predict(Time::FromSeconds(9.0), robot, {&beside, 1}, out);
  ASSERT_EQ(out[0].used, PredictionMode::kBehindRobot);
  for (const auto& q : out[0].trajectory.points) {
    EXPECT_GT(q.pose.y, 4.0) << q.time_from_start.Seconds();  // inside the corridor
    EXPECT_LT(q.pose.y, 6.0) << q.time_from_start.Seconds();
  }
  EXPECT_GT(out[0].trajectory.points.back().pose.x, 11.0);  // on towards the goal
  // A new person beside the robot has no encounter: constant velocity, as before.
  EXPECT_EQ(p.Select(Ctx(robot), Walking(2, {8.7, 5.6}, {0.8, 0.5})),
            PredictionMode::kConstantVelocity);
  // Turned back, or past the goal: the encounter is over.
  EXPECT_EQ(p.Select(Ctx(robot), Walking(1, {8.7, 5.6}, {-1.0, 0.0})),
            PredictionMode::kConstantVelocity);
  EXPECT_EQ(p.Select(Ctx(robot), Walking(1, {goal.x + 0.6, 5.0}, {1.0, 0.0})),
            PredictionMode::kConstantVelocity);
}

// A person who stops during the encounter is waiting for the robot (to make room, in the
// confined corridor): they still mean to go on, so the prediction walks them on to the goal
// behind the robot at the nominal pace. Predicted standing for good, the planner proposed that
// they stay while the robot waited too: the two stood face to face until the time limit.
TEST_F(PolicyFixture, StoppingDuringTheEncounterIsWaitingNotStaying) {
  HumanPredictor p(o);
  const Pose2D robot{9.0, 5.0, std::numbers::pi};
  const Vec2 goal = StartEncounter(p, robot);
  std::vector<HumanPrediction> out;
  FilteredTrack waiting = Walking(1, {7.6, 5.2}, {0.0, 0.0});
  waiting.pose.theta = 0.0;
  waiting.is_static = true;
  EXPECT_EQ(p.Select(Ctx(robot), waiting), PredictionMode::kBehindRobot);
  p.Predict(Time::FromSeconds(9.0), robot, {&waiting, 1}, out);
  ASSERT_EQ(out[0].used, PredictionMode::kBehindRobot);
  // On towards the goal at the nominal pace: 1 m/s for the first second.
  EXPECT_NEAR(At(out[0].trajectory, 1.0).pose.x, 7.6 + o.nominal_speed_mps, 0.15);
  EXPECT_GT(out[0].trajectory.points.back().pose.x, goal.x - 0.5);
  // Standing without an encounter, with the robot out of range, or at the goal: staying.
  FilteredTrack stranger = waiting;
  stranger.id = 2;
  stranger.uid = 102;
  EXPECT_EQ(p.Select(Ctx(robot), stranger), PredictionMode::kConstantVelocity);
  EXPECT_EQ(p.Select(Ctx({17.0, 5.0, std::numbers::pi}), waiting),
            PredictionMode::kConstantVelocity);
  FilteredTrack arrived = waiting;
  arrived.pose.x = goal.x + 0.3;
  arrived.pose.y = goal.y;
  EXPECT_EQ(p.Select(Ctx(robot), arrived), PredictionMode::kConstantVelocity);
  // Stopped past the robot, short of the goal behind it: arrived somewhere, not waiting.
  FilteredTrack past = waiting;
  past.pose.x = 10.5;
  ASSERT_GT((goal - past.pose.Position()).Norm(), o.goal_reached_m);
  EXPECT_EQ(p.Select(Ctx(robot), past), PredictionMode::kConstantVelocity);
}

TEST_F(PolicyFixture, SameEncounterInOpenSpaceIsConstantVelocity) {
  HumanPredictor p(o);
  ASSERT_EQ(p.SetStaticMap(testing::OpenSpace()), CycleStatus::kOk);
  EXPECT_EQ(p.Select(Ctx({9.0, 10.0, std::numbers::pi}), Walking(1, {4.0, 10.2}, {1.0, 0.0})),
            PredictionMode::kConstantVelocity);
  HumanPredictor no_map(o);  // without a map nothing is known to be confined
  EXPECT_EQ(no_map.Select(Ctx({9.0, 5.0, std::numbers::pi}), Walking(1, {4.0, 5.2}, {1.0, 0.0})),
            PredictionMode::kConstantVelocity);
}

TEST_F(PolicyFixture, NotFacingOrStandingOrFarIsConstantVelocity) {
  HumanPredictor p(o);
  ASSERT_EQ(p.SetStaticMap(testing::StraightCorridor()), CycleStatus::kOk);
  const Pose2D robot{9.0, 5.0, std::numbers::pi};
  // Walking away from the robot.
  EXPECT_EQ(p.Select(Ctx(robot), Walking(1, {4.0, 5.0}, {-1.0, 0.0})),
            PredictionMode::kConstantVelocity);
  // Robot facing away from the person (both going +x): following, not meeting.
  EXPECT_EQ(p.Select(Ctx({9.0, 5.0, 0.0}), Walking(1, {4.0, 5.0}, {1.0, 0.0})),
            PredictionMode::kConstantVelocity);
  // 50 degrees off the line between them (limit 45).
  const double a = 50.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(p.Select(Ctx(robot), Walking(1, {4.0, 5.0}, {std::cos(a), std::sin(a)})),
            PredictionMode::kConstantVelocity);
  // 40 degrees: still facing.
  const double b = 40.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(p.Select(Ctx(robot), Walking(1, {4.0, 5.0}, {std::cos(b), std::sin(b)})),
            PredictionMode::kBehindRobot);
  // Standing.
  FilteredTrack standing = Walking(1, {4.0, 5.0}, {0.0, 0.0});
  standing.is_static = true;
  EXPECT_EQ(p.Select(Ctx(robot), standing), PredictionMode::kConstantVelocity);
  // 9 m apart (range 8 m).
  EXPECT_EQ(p.Select(Ctx({13.0, 5.0, std::numbers::pi}), Walking(1, {4.0, 5.0}, {1.0, 0.0})),
            PredictionMode::kConstantVelocity);
}

TEST_F(PolicyFixture, ExternalPathWinsWhileFreshKnownGoalsInOpenSpace) {
  o.known_goals = {{18.0, 10.0}};
  HumanPredictor p(o);
  ASSERT_EQ(p.SetStaticMap(testing::OpenSpace()), CycleStatus::kOk);
  const FilteredTrack h = Walking(1, {4.0, 10.0}, {1.0, 0.1});
  const Pose2D robot{9.0, 3.0, 0.0};
  EXPECT_EQ(p.Select(Ctx(robot), h), PredictionMode::kKnownGoals);
  PathMsg path;
  path.poses.resize(2);
  path.poses[1].pose = {4.0, 0.0, 0.0};
  ASSERT_EQ(p.SetExternalPath(1, path, Time::FromSeconds(4.5)), CycleStatus::kOk);
  EXPECT_EQ(p.Select(Ctx(robot), h), PredictionMode::kExternal);
  PredictionContext later = Ctx(robot);
  later.now = Time::FromSeconds(5.6);  // 1.1 s old
  EXPECT_EQ(p.Select(later, h), PredictionMode::kKnownGoals);
}

TEST_F(PolicyFixture, ModeSwitchableAtRunTimeWithFallback) {
  HumanPredictor p(o);
  ASSERT_EQ(p.SetStaticMap(testing::StraightCorridor()), CycleStatus::kOk);
  const Pose2D robot{9.0, 5.0, std::numbers::pi};
  const FilteredTrack h = Walking(1, {4.0, 5.0}, {1.0, 0.0});
  FilteredTrack lost = Walking(2, {1.0, 5.0}, {1.0, 0.0});
  lost.state = TrackState::kLost;
  const std::vector<FilteredTrack> tracks{h, lost};
  std::vector<HumanPrediction> out;
  p.SetMode(PredictionMode::kConstantVelocity);
  p.Predict(Time::FromSeconds(5.0), robot, tracks, out);
  ASSERT_EQ(out.size(), 1u);  // lost tracks get no band
  EXPECT_EQ(out[0].used, PredictionMode::kConstantVelocity);
  EXPECT_NEAR(out[0].trajectory.points.back().pose.x, 9.0, 1e-9);
  p.SetMode(PredictionMode::kKnownGoals);  // no goals configured: constant velocity
  p.Predict(Time::FromSeconds(5.1), robot, tracks, out);
  EXPECT_EQ(out[0].used, PredictionMode::kConstantVelocity);
  p.SetMode(PredictionMode::kBehindRobot);
  p.Predict(Time::FromSeconds(5.2), robot, tracks, out);
  EXPECT_EQ(out[0].used, PredictionMode::kBehindRobot);
  EXPECT_NEAR(out[0].trajectory.points.back().pose.x, 9.0, 1e-9);  // 5 m at 1 m/s
}

}  // namespace
}  // namespace coopnav::perception
