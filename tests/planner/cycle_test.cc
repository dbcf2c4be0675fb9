#include "planner/cycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

// This binary counts heap allocations (for the steady-state test at the end).
#include "tests/planner/solver/counting_allocator.h"
#include "tests/planner/solver/test_terms.h"

namespace coopnav::planner {
namespace {

// Small stand-in terms for testing the cycle (the real ones live in planner/terms).

// r = dt (shorter is better); NaN when poisoned, to exercise the failure path.
class TimeStandIn final : public SizedTerm<1, kTimeBlockSize> {
 public:
  explicit TimeStandIn(const bool* poisoned) : poisoned_(poisoned) {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    r[0] = *poisoned_ ? std::nan("") : p[0][0];
    if (j != nullptr && j[0] != nullptr) j[0][0] = 1.0;
    return true;
  }
  const char* name() const override { return "time"; }

 private:
  const bool* poisoned_;
};

// r = |p1 - p0| - v dt: travel at speed v.
class SpeedStandIn final : public SizedTerm<1, kPoseBlockSize, kPoseBlockSize, kTimeBlockSize> {
 public:
  explicit SpeedStandIn(double v) : v_(v) {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    const double dx = p[1][0] - p[0][0];
    const double dy = p[1][1] - p[0][1];
    const double d = std::sqrt(dx * dx + dy * dy + 1e-12);
    r[0] = d - v_ * p[2][0];
    if (j != nullptr) {
      if (j[0] != nullptr) {
        j[0][0] = -dx / d;
        j[0][1] = -dy / d;
        j[0][2] = 0.0;
      }
      if (j[1] != nullptr) {
        j[1][0] = dx / d;
        j[1][1] = dy / d;
        j[1][2] = 0.0;
      }
      if (j[2] != nullptr) j[2][0] = -v_;
    }
    return true;
  }
  const char* name() const override { return "speed"; }

 private:
  double v_;
};

// r = lateral displacement in pose 0's frame (a differential drive does not move sideways).
class LateralStandIn final : public SizedTerm<1, kPoseBlockSize, kPoseBlockSize> {
 public:
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    const double dx = p[1][0] - p[0][0];
    const double dy = p[1][1] - p[0][1];
    const double s = std::sin(p[0][2]);
    const double c = std::cos(p[0][2]);
    r[0] = -s * dx + c * dy;
    if (j != nullptr) {
      if (j[0] != nullptr) {
        j[0][0] = s;
        j[0][1] = -c;
        j[0][2] = -c * dx - s * dy;
      }
      if (j[1] != nullptr) {
        j[1][0] = -s;
        j[1][1] = c;
        j[1][2] = 0.0;
      }
    }
    return true;
  }
  const char* name() const override { return "lateral"; }
};

// r = p0 + p2 - 2 p1 (positions): an even spacing.
class SmoothStandIn final : public SizedTerm<2, kPoseBlockSize, kPoseBlockSize, kPoseBlockSize> {
 public:
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    for (int k = 0; k < 2; ++k) r[k] = p[0][k] + p[2][k] - 2.0 * p[1][k];
    if (j != nullptr) {
      const double coeff[3] = {1.0, -2.0, 1.0};
      for (int b = 0; b < 3; ++b) {
        if (j[b] == nullptr) continue;
        for (int k = 0; k < 6; ++k) j[b][k] = 0.0;
        j[b][0] = coeff[b];
        j[b][4] = coeff[b];
      }
    }
    return true;
  }
  const char* name() const override { return "smooth"; }
};

// r = max(0, d_min - |p_robot - p_human|): the two at the same time stay apart.
class SeparationStandIn final : public SizedTerm<1, kPoseBlockSize, kPoseBlockSize> {
 public:
  explicit SeparationStandIn(double d_min) : d_min_(d_min) {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    const double dx = p[1][0] - p[0][0];
    const double dy = p[1][1] - p[0][1];
    const double d = std::sqrt(dx * dx + dy * dy + 1e-12);
    const bool active = d < d_min_;
    r[0] = active ? d_min_ - d : 0.0;
    if (j != nullptr) {
      for (int b = 0; b < 2; ++b) {
        if (j[b] == nullptr) continue;
        const double sign = b == 0 ? 1.0 : -1.0;
        j[b][0] = active ? sign * dx / d : 0.0;
        j[b][1] = active ? sign * dy / d : 0.0;
        j[b][2] = 0.0;
      }
    }
    return true;
  }
  const char* name() const override { return "separation"; }

 private:
  double d_min_;
};

class StandInProvider final : public BandTermProvider {
 public:
  double robot_speed_mps = 0.5;
  double human_speed_mps = 1.0;
  double separation_m = 0.8;
  double separation_weight = 0.0;  // off unless a test wants it
  bool feasible = true;
  bool poisoned = false;
  int add_calls = 0;
  int update_calls = 0;
  std::vector<int64_t> ids_seen;

  void AddTerms(const BandGraph& graph, Problem& problem) override {
    ++add_calls;
    terms_.clear();
    const int n = graph.num_poses();
    for (int i = 0; i + 1 < n; ++i)
      Add(problem, std::make_unique<TimeStandIn>(&poisoned), 1.0, {graph.dt_block(i)});
    for (int a = 0; a < graph.num_agents(); ++a) {
      const double v = a == 0 ? robot_speed_mps : human_speed_mps;
      const int m = graph.num_poses(a);
      const double scale = a == 0 ? graph.weight_scale().robot : graph.weight_scale().human;
      for (int i = 0; i + 1 < m; ++i) {
        Add(problem, std::make_unique<SpeedStandIn>(v), 10.0 * scale,
            {graph.pose_block(a, i), graph.pose_block(a, i + 1), graph.dt_block(i)});
        if (a == 0) {
          Add(problem, std::make_unique<LateralStandIn>(), 100.0,
              {graph.pose_block(a, i), graph.pose_block(a, i + 1)});
        }
        if (i + 2 < m) {
          Add(problem, std::make_unique<SmoothStandIn>(), 1.0 * scale,
              {graph.pose_block(a, i), graph.pose_block(a, i + 1), graph.pose_block(a, i + 2)});
        }
      }
      if (a > 0 && separation_weight > 0.0) {
        // Same index = same time on the shared grid.
        for (int i = 1; i < m; ++i) {
          Add(problem, std::make_unique<SeparationStandIn>(separation_m), separation_weight,
              {graph.pose_block(0, i), graph.pose_block(a, i)});
        }
      }
    }
  }
  void Update(const CycleInput&, const BandGraph& graph) override {
    ++update_calls;
    ids_seen.clear();
    for (int a = 1; a < graph.num_agents(); ++a) ids_seen.push_back(graph.human_track_id(a));
  }
  bool IsFeasible(const BandSet&, int) const override { return feasible; }

 private:
  void Add(Problem& problem, std::unique_ptr<Term> term, double weight,
           std::initializer_list<Problem::BlockId> blocks) {
    problem.AddTerm(term.get(), weight, blocks);
    terms_.push_back(std::move(term));
  }
  std::vector<std::unique_ptr<Term>> terms_;
};

CycleOptions Options() {
  CycleOptions options;
  options.max_speed_mps = 0.7;
  options.cruise_speed_mps = 0.5;
  options.budget = Duration::Max();
  return options;
}

CycleInput StraightInput(double goal_x = 3.0) {
  CycleInput input;
  input.stamp = Time::FromSeconds(100.0);
  input.robot_pose_in_map = {0.0, 0.0, 0.0};
  input.has_goal = true;
  input.goal_in_map = {goal_x, 0.0, 0.0};
  return input;
}

const SteadyClock kClock;

TEST(CyclePlannerTest, StraightToGoalDrivesForwardWithinLimits) {
  StandInProvider provider;
  CyclePlanner planner(Options(), &provider, &kClock);
  const CycleResult result = planner.Plan(StraightInput());
  ASSERT_EQ(result.status, CycleStatus::kOk) << ToString(result.status);
  EXPECT_TRUE(result.reinitialized);
  EXPECT_EQ(result.humans_in_band, 0);
  EXPECT_GT(result.command.linear_mps, 0.3);
  EXPECT_LE(result.command.linear_mps, 0.7);
  EXPECT_NEAR(result.command.angular_rps, 0.0, 1e-6);
  EXPECT_GE(result.outer_iterations, 1);
  const BandSet& bands = planner.bands();
  for (int i = 0; i < bands.num_poses(); ++i) EXPECT_NEAR(bands.pose(0, i)[1], 0.0, 1e-6);
  // The grid stays near dt_ref (resizing) and the ends are the measured pose and the goal.
  for (int i = 0; i + 1 < bands.num_poses(); ++i) EXPECT_LT(bands.dt_value(i), 0.3 + 0.1 + 1e-9);
  EXPECT_EQ(bands.pose(0, 0)[0], 0.0);
  EXPECT_EQ(bands.pose(0, bands.num_poses() - 1)[0], 3.0);
}

TEST(CyclePlannerTest, CommandIsClippedToTheSpeedLimits) {
  StandInProvider provider;
  provider.robot_speed_mps = 2.0;  // the terms ask for more than the robot may do
  CycleOptions options = Options();
  options.max_speed_mps = 0.25;
  CyclePlanner planner(options, &provider, &kClock);
  const CycleResult result = planner.Plan(StraightInput());
  ASSERT_EQ(result.status, CycleStatus::kOk);
  EXPECT_DOUBLE_EQ(result.command.linear_mps, 0.25);
}

TEST(CyclePlannerTest, TheKNearestHumansGetBandsInTrackIdOrder) {
  StandInProvider provider;
  CycleOptions options = Options();
  options.max_humans_in_band = 3;
  CyclePlanner planner(options, &provider, &kClock);
  std::vector<HumanInput> humans;
  // ids 100..109 at distances 10, 9, ..., 1 m: the nearest three are 107, 108, 109.
  for (int k = 0; k < 10; ++k) humans.push_back({100 + k, {0.0, 10.0 - k, 0.0}, {}});
  CycleInput input = StraightInput();
  input.humans = humans;
  const CycleResult result = planner.Plan(input);
  ASSERT_EQ(result.status, CycleStatus::kOk);
  EXPECT_EQ(result.humans_in_band, 3);
  EXPECT_EQ(provider.ids_seen, (std::vector<int64_t>{107, 108, 109}));
  EXPECT_EQ(planner.bands().num_agents(), 4);

  // Human 109 walks away, 106 comes closest: the set changes, the kept ones keep their slots'
  // order by id.
  humans[9].pose_in_map = {0.0, 20.0, 0.0};
  humans[6].pose_in_map = {0.0, 0.5, 0.0};
  input.stamp = input.stamp + Duration::FromSeconds(0.1);
  planner.Plan(input);
  EXPECT_EQ(provider.ids_seen, (std::vector<int64_t>{106, 107, 108}));
}

TEST(CyclePlannerTest, SocialTermPairsRobotAndHumanPosesByTime) {
  // A human standing next to the straight path: on the shared grid, robot pose i and human
  // pose i are the same instant, and the separation term keeps them apart at every instant.
  StandInProvider provider;
  provider.separation_weight = 200.0;
  provider.separation_m = 0.8;
  provider.human_speed_mps = 0.0;  // the human's band prefers to stand still
  CycleOptions options = Options();
  options.outer_iterations = 6;
  options.inner_iterations = 10;
  CyclePlanner planner(options, &provider, &kClock);
  const std::vector<PredictedSample> standing = {{5.0, {1.5, 0.1}}};
  const std::vector<HumanInput> humans = {{7, {1.5, 0.1, M_PI}, standing}};
  CycleInput input = StraightInput();
  input.humans = humans;
  const CycleResult result = planner.Plan(input);
  ASSERT_EQ(result.status, CycleStatus::kOk) << ToString(result.status);
  const BandSet& bands = planner.bands();
  double max_deviation = 0.0;
  for (int i = 0; i < bands.num_poses(); ++i) {
    const double dx = bands.pose(0, i)[0] - bands.pose(1, i)[0];
    const double dy = bands.pose(0, i)[1] - bands.pose(1, i)[1];
    EXPECT_GT(std::hypot(dx, dy), 0.8 - 0.05) << "pose " << i;
    max_deviation = std::max(max_deviation, std::abs(bands.pose(0, i)[1]));
  }
  EXPECT_GT(max_deviation, 0.2);  // the robot band moved around the human (who yields a bit)

  // Control: without the term the same bands pass within 0.8 m of each other.
  StandInProvider control_provider;
  control_provider.human_speed_mps = 0.0;
  CyclePlanner control(options, &control_provider, &kClock);
  ASSERT_EQ(control.Plan(input).status, CycleStatus::kOk);
  double min_distance = 1e9;
  for (int i = 0; i < control.bands().num_poses(); ++i) {
    min_distance = std::min(
        min_distance, std::hypot(control.bands().pose(0, i)[0] - control.bands().pose(1, i)[0],
                                 control.bands().pose(0, i)[1] - control.bands().pose(1, i)[1]));
  }
  EXPECT_LT(min_distance, 0.5);
}

// Robot deviation from its straight line and the human's from where it stands, after one
// cycle with a human standing next to the path, for an effort-sharing preset.
std::pair<double, double> Deviations(EffortSharing preset) {
  StandInProvider provider;
  provider.separation_weight = 200.0;
  provider.separation_m = 0.8;
  provider.human_speed_mps = 0.0;
  CycleOptions options = Options();
  options.outer_iterations = 6;
  options.inner_iterations = 10;
  options.effort_sharing = preset;
  CyclePlanner planner(options, &provider, &kClock);
  const std::vector<PredictedSample> standing = {{5.0, {1.5, 0.1}}};
  const std::vector<HumanInput> humans = {{7, {1.5, 0.1, M_PI}, standing}};
  CycleInput input = StraightInput();
  input.humans = humans;
  EXPECT_EQ(planner.Plan(input).status, CycleStatus::kOk);
  const BandSet& bands = planner.bands();
  double robot = 0.0;
  double human = 0.0;
  for (int i = 0; i < bands.num_poses(); ++i)
    robot = std::max(robot, std::abs(bands.pose(0, i)[1]));
  for (int i = 0; i < bands.num_poses(1); ++i) {
    human = std::max(human, std::hypot(bands.pose(1, i)[0] - 1.5, bands.pose(1, i)[1] - 0.1));
  }
  return {robot, human};
}

TEST(CyclePlannerTest, EffortSharingPresetsShiftWhoGivesWay) {
  const auto [robot_load, human_load] = Deviations(EffortSharing::kRobotTakesLoad);
  const auto [robot_equal, human_equal] = Deviations(EffortSharing::kEqual);
  const auto [robot_rude, human_rude] = Deviations(EffortSharing::kRude);
  EXPECT_GT(robot_load, robot_equal);
  EXPECT_GT(robot_equal, robot_rude);
  EXPECT_LT(human_load, human_equal);
  EXPECT_LT(human_equal, human_rude);
  // Both bands together still make room for the 0.8 m separation in every preset.
  EXPECT_GT(robot_load + human_load, 0.5);
  EXPECT_GT(robot_rude + human_rude, 0.5);
}

TEST(CyclePlannerTest, WarmStartKeepsTheBandAndReinitialisesWhenTheGoalJumps) {
  StandInProvider provider;
  CyclePlanner planner(Options(), &provider, &kClock);
  CycleInput input = StraightInput();
  ASSERT_EQ(planner.Plan(input).status, CycleStatus::kOk);
  const int poses = planner.bands().num_poses();
  // 0.1 s later (less than one interval: nothing to prune), robot slightly moved.
  input.stamp = input.stamp + Duration::FromSeconds(0.1);
  input.robot_pose_in_map = {0.05, 0.0, 0.0};
  CycleResult second = planner.Plan(input);
  EXPECT_EQ(second.status, CycleStatus::kOk);
  EXPECT_FALSE(second.reinitialized);
  EXPECT_EQ(planner.bands().pose(0, 0)[0], 0.05);
  EXPECT_NEAR(planner.bands().num_poses(), poses, 1);
  // 1 s later: about three intervals have passed and are pruned.
  input.stamp = input.stamp + Duration::FromSeconds(1.0);
  input.robot_pose_in_map = {0.5, 0.0, 0.0};
  const int before = planner.bands().num_poses();
  CycleResult third = planner.Plan(input);
  EXPECT_FALSE(third.reinitialized);
  EXPECT_GE(third.structure_rebuilds, 1);
  EXPECT_LT(planner.bands().num_poses(), before);
  // The goal jumps by 2 m: a fresh band.
  input.goal_in_map = {3.0, 2.0, 0.0};
  const CycleResult fourth = planner.Plan(input);
  EXPECT_TRUE(fourth.reinitialized);
  EXPECT_EQ(planner.bands().pose(0, planner.bands().num_poses() - 1)[1], 2.0);
}

TEST(CyclePlannerTest, UnchangedStructureIsNotRebuilt) {
  StandInProvider provider;
  CyclePlanner planner(Options(), &provider, &kClock);
  CycleInput input = StraightInput();
  planner.Plan(input);
  const int adds = provider.add_calls;
  input.stamp = input.stamp + Duration::FromSeconds(0.05);
  const CycleResult again = planner.Plan(input);
  EXPECT_EQ(again.structure_rebuilds, 0);
  EXPECT_EQ(provider.add_calls, adds);
}

TEST(CyclePlannerTest, BudgetExhaustionIsATimeoutWithAUsableCommand) {
  StandInProvider provider;
  CycleOptions options = Options();
  options.budget = Duration::FromMilliseconds(5.0);
  testing::SteppingClock clock(Duration::FromMilliseconds(1.0));
  CyclePlanner planner(options, &provider, &clock);
  const CycleResult result = planner.Plan(StraightInput());
  EXPECT_EQ(result.status, CycleStatus::kTimeout);
  EXPECT_TRUE(IsUsable(result.status));
  EXPECT_GT(result.command.linear_mps, 0.0);
}

// The stall of a loaded machine (coopnavd at x = 0.43 m with ~1e-15 commands): when the budget
// is gone before any solve, the command comes from the warm band as pruned. The robot part-way
// into the first interval must not make that interval slower (same duration, shorter distance).
TEST(CyclePlannerTest, CommandDoesNotDecayWhenNoSolverIterationsAreLeft) {
  StandInProvider provider;
  CycleOptions options = Options();
  options.budget = Duration::FromMilliseconds(5.0);
  testing::SteppingClock clock(Duration::FromMilliseconds(10.0));  // spent before any solve
  CyclePlanner planner(options, &provider, &clock);
  CycleInput input = StraightInput(6.0);
  CycleResult result = planner.Plan(input);
  ASSERT_EQ(result.status, CycleStatus::kTimeout);
  EXPECT_EQ(result.lm_iterations, 0);
  const double first = result.command.linear_mps;
  EXPECT_NEAR(first, 0.5, 1e-6);  // the fresh band at cruise
  for (int k = 0; k < 20; ++k) {  // 10 Hz, the robot drives the command
    input.stamp = input.stamp + Duration::FromSeconds(0.1);
    input.robot_pose_in_map.x += 0.1 * result.command.linear_mps;
    result = planner.Plan(input);
    ASSERT_TRUE(IsUsable(result.status));
    EXPECT_NEAR(result.command.linear_mps, first, 1e-6) << "cycle " << k;
  }
}

// A human heading is seen only by the human angular limits, whose hinges are flat inside the
// limits: a twist in a band's headings is never straightened, it stretches the shared intervals
// (circle crossing, rrt_star seeds 1-5: standing people held the PR2 at 0.2-0.3 m/s until the
// time-out in 4 of 5). A standing person's band keeps the measured heading, whatever the
// millimetre jitter of the prediction, and the warm start takes each cycle's measured heading
// instead of the last cycle's twist.
TEST(CyclePlannerTest, StandingHumanBandKeepsTheMeasuredHeading) {
  StandInProvider provider;
  provider.human_speed_mps = 0.0;  // standing: the stand-in keeps the band where it is
  CyclePlanner planner(Options(), &provider, &kClock);
  std::vector<PredictedSample> jitter;  // the tracker's noise of a standing person, 2-3 mm
  for (int s = 1; s <= 10; ++s) {
    const Vec2 at{2.0 + (s % 2 == 1 ? 0.003 : -0.002), 1.0 + (s % 3 == 0 ? 0.002 : -0.003)};
    jitter.push_back({0.5 * s, at});
  }
  std::vector<HumanInput> humans{{7, {2.0, 1.0, 0.5}, jitter}};
  CycleInput input = StraightInput();
  input.humans = humans;
  ASSERT_EQ(planner.Plan(input).status, CycleStatus::kOk);
  const BandSet& bands = planner.bands();
  ASSERT_EQ(bands.num_agents(), 2);
  ASSERT_GE(bands.num_poses(1), 3);
  for (int i = 0; i < bands.num_poses(1); ++i) EXPECT_NEAR(bands.pose(1, i)[2], 0.5, 1e-9) << i;

  // 0.1 s later the person has turned on the spot; the band is warm-started, not initialised.
  humans[0].pose_in_map.theta = 1.2;
  input.stamp = input.stamp + Duration::FromSeconds(0.1);
  const CycleResult second = planner.Plan(input);
  ASSERT_EQ(second.status, CycleStatus::kOk);
  EXPECT_FALSE(second.reinitialized);
  for (int i = 0; i < bands.num_poses(1); ++i) EXPECT_NEAR(bands.pose(1, i)[2], 1.2, 1e-9) << i;
}

TEST(CyclePlannerTest, InfeasibleStartSendsZero) {
  StandInProvider provider;
  provider.feasible = false;
  CyclePlanner planner(Options(), &provider, &kClock);
  const CycleResult result = planner.Plan(StraightInput());
  EXPECT_EQ(result.status, CycleStatus::kInfeasible);
  EXPECT_EQ(result.command.linear_mps, 0.0);
  EXPECT_EQ(result.command.angular_rps, 0.0);
}

TEST(CyclePlannerTest, SolverFailureSendsZeroAndStartsAfreshNextCycle) {
  StandInProvider provider;
  provider.poisoned = true;
  CyclePlanner planner(Options(), &provider, &kClock);
  CycleInput input = StraightInput();
  const CycleResult result = planner.Plan(input);
  EXPECT_EQ(result.status, CycleStatus::kSolverFailure);
  EXPECT_EQ(result.command.linear_mps, 0.0);
  provider.poisoned = false;
  input.stamp = input.stamp + Duration::FromSeconds(0.1);
  const CycleResult next = planner.Plan(input);
  EXPECT_EQ(next.status, CycleStatus::kOk);
  EXPECT_TRUE(next.reinitialized);
}

TEST(CyclePlannerTest, InvalidOrMissingInputIsReported) {
  StandInProvider provider;
  CyclePlanner planner(Options(), &provider, &kClock);
  CycleInput input = StraightInput();
  input.robot_pose_in_map.x = std::nan("");
  EXPECT_EQ(planner.Plan(input).status, CycleStatus::kInvalidInput);
  input = StraightInput();
  input.has_goal = false;
  EXPECT_EQ(planner.Plan(input).status, CycleStatus::kNoGoal);
  input = StraightInput();
  const std::vector<PredictedSample> backwards = {{1.0, {0.0, 0.0}}, {0.5, {1.0, 0.0}}};
  const std::vector<HumanInput> humans = {{1, {2.0, 0.0, 0.0}, backwards}};
  input.humans = humans;
  EXPECT_EQ(planner.Plan(input).status, CycleStatus::kInvalidInput);
}

TEST(CyclePlannerTest, SteadyStateWarmStartedCycleDoesNotAllocate) {
  StandInProvider provider;
  CycleOptions options = Options();
  CyclePlanner planner(options, &provider, &kClock);
  const std::vector<PredictedSample> path_a = {{5.0, {-2.0, 2.0}}};
  const std::vector<PredictedSample> path_b = {{5.0, {0.0, -3.0}}};
  const std::vector<HumanInput> humans = {{1, {3.0, 2.0, M_PI}, path_a},
                                          {2, {2.0, -1.0, 0.0}, path_b}};
  CycleInput input = StraightInput();
  input.humans = humans;
  // Let the structure settle (initialisation, resizing) over a few cycles.
  for (int k = 0; k < 5; ++k) {
    input.stamp = input.stamp + Duration::FromSeconds(0.02);
    ASSERT_TRUE(IsUsable(planner.Plan(input).status));
  }
  CycleResult result;
  input.stamp = input.stamp + Duration::FromSeconds(0.02);
  const auto counts = counting_allocator::CountAllocations([&] { result = planner.Plan(input); });
  ASSERT_EQ(result.status, CycleStatus::kOk);
  ASSERT_EQ(result.structure_rebuilds, 0);  // the steady state this test is about
  EXPECT_GE(result.lm_iterations, 1);
  EXPECT_EQ(result.humans_in_band, 2);
  EXPECT_EQ(counts.news, 0);
  EXPECT_EQ(counts.mallocs, 0);
  // The counter does see allocations (a structure change: a third human appears).
  const std::vector<HumanInput> three = {humans[0], humans[1], {3, {1.0, 3.0, 0.0}, path_b}};
  input.humans = three;
  input.stamp = input.stamp + Duration::FromSeconds(0.02);
  const auto rebuild = counting_allocator::CountAllocations([&] { result = planner.Plan(input); });
  EXPECT_GE(result.structure_rebuilds, 1);
  EXPECT_GT(rebuild.news + rebuild.mallocs, 0);
}

}  // namespace
}  // namespace coopnav::planner
