#include "global/replan_policy.h"

#include <gtest/gtest.h>

#include <vector>

namespace coopnav::global {
namespace {

std::vector<Pose2D> StraightPath() { return {{0, 0, 0}, {5, 0, 0}, {10, 0, 0}}; }

class ReplanPolicyTest : public ::testing::Test {
 protected:
  ReplanPolicyTest() : policy_(Options(), clock_) {}
  static ReplanOptions Options() {
    ReplanOptions o;
    o.periodic_replan_period_s = 5.0;
    o.stray_distance_m = 1.0;
    o.min_replan_interval_s = 0.5;
    o.failure_retry_period_s = 2.0;
    return o;
  }
  // Runs one successful plan with the given path.
  void PlanOk(std::vector<Pose2D> path = StraightPath()) {
    policy_.BeginPlan();
    clock_.Advance(Duration::FromMilliseconds(50));
    policy_.FinishPlan(GlobalPlanStatus::kOk, std::move(path));
  }
  ManualClock clock_{Time::FromSeconds(100.0)};
  ReplanPolicy policy_;
  const Pose2D on_path_{2.0, 0.1, 0.0};
};

TEST_F(ReplanPolicyTest, NothingWithoutAGoal) {
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNone);
  clock_.Advance(Duration::FromSeconds(60));
  EXPECT_EQ(policy_.Check(on_path_, true), ReplanReason::kNone);
}

TEST_F(ReplanPolicyTest, NewGoalPlansAtOnceAndOnlyOnce) {
  policy_.SetGoal({10, 0, 0});
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNewGoal);
  PlanOk();
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNone);
  EXPECT_EQ(policy_.current_path().size(), 3u);
}

TEST_F(ReplanPolicyTest, KeepsOldPathWhileComputing) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  policy_.SetGoal({10, 5, 0});
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNewGoal);
  policy_.BeginPlan();
  EXPECT_TRUE(policy_.planning());
  EXPECT_EQ(policy_.current_path(), StraightPath());
  // Nothing triggers while a plan is in flight, not even a blocked path.
  clock_.Advance(Duration::FromSeconds(10));
  EXPECT_EQ(policy_.Check(on_path_, true), ReplanReason::kNone);
  const std::vector<Pose2D> new_path{{0, 0, 0}, {10, 5, 0}};
  policy_.FinishPlan(GlobalPlanStatus::kOk, new_path);
  EXPECT_EQ(policy_.current_path(), new_path);
}

TEST_F(ReplanPolicyTest, PeriodicAfterThePeriod) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();  // started at t = 100
  clock_.Set(Time::FromSeconds(104.9));
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNone);
  clock_.Set(Time::FromSeconds(105.0));
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kPeriodic);
}

TEST_F(ReplanPolicyTest, BlockedPathRateLimited) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();  // started at 100.0, finished 100.05
  clock_.Set(Time::FromSeconds(100.3));
  EXPECT_EQ(policy_.Check(on_path_, true), ReplanReason::kNone);  // within 0.5 s of the start
  clock_.Set(Time::FromSeconds(100.5));
  EXPECT_EQ(policy_.Check(on_path_, true), ReplanReason::kPathBlocked);
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNone);
}

TEST_F(ReplanPolicyTest, StrayedRobot) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  clock_.Advance(Duration::FromSeconds(1));
  EXPECT_EQ(policy_.Check({3.0, 0.99, 0}, false), ReplanReason::kNone);
  EXPECT_EQ(policy_.Check({3.0, 1.01, 0}, false), ReplanReason::kStrayed);
  EXPECT_EQ(policy_.Check({-1.2, 0.0, 0}, false), ReplanReason::kStrayed);
}

TEST_F(ReplanPolicyTest, FailureRetriesAfterPeriodAndKeepsUnblockedOldPath) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  clock_.Advance(Duration::FromSeconds(5));
  ASSERT_EQ(policy_.Check(on_path_, false), ReplanReason::kPeriodic);
  policy_.BeginPlan();
  policy_.FinishPlan(GlobalPlanStatus::kNoSolutionInTime, {});
  EXPECT_EQ(policy_.last_status(), GlobalPlanStatus::kNoSolutionInTime);
  EXPECT_EQ(policy_.current_path(), StraightPath());  // not blocked: still worth following
  clock_.Advance(Duration::FromSeconds(1.9));
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNone);
  clock_.Advance(Duration::FromSeconds(0.1));
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kRetryAfterFailure);
}

TEST_F(ReplanPolicyTest, FailedReplanOfBlockedPathDropsIt) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  clock_.Advance(Duration::FromSeconds(1));
  ASSERT_EQ(policy_.Check(on_path_, true), ReplanReason::kPathBlocked);
  policy_.BeginPlan();
  policy_.FinishPlan(GlobalPlanStatus::kUnreachable, {});
  EXPECT_TRUE(policy_.current_path().empty());
  EXPECT_EQ(policy_.last_status(), GlobalPlanStatus::kUnreachable);
}

// The previous goal's path leads somewhere the robot no longer should go: a failed first plan
// for a new goal drops it (a failed replan for the same goal keeps its unblocked path, above).
TEST_F(ReplanPolicyTest, FailedPlanForANewGoalDropsThePreviousGoalsPath) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  ASSERT_EQ(policy_.current_path(), StraightPath());
  policy_.SetGoal({0, 10, 0});
  ASSERT_EQ(policy_.Check(on_path_, false), ReplanReason::kNewGoal);
  policy_.BeginPlan();
  EXPECT_EQ(policy_.current_path(), StraightPath());  // unchanged while computing
  policy_.FinishPlan(GlobalPlanStatus::kGoalInCollision, {});
  EXPECT_TRUE(policy_.current_path().empty());
  EXPECT_EQ(policy_.last_status(), GlobalPlanStatus::kGoalInCollision);
  // Once the new goal has its own path, a failed replan keeps that one.
  clock_.Advance(Duration::FromSeconds(2));
  ASSERT_EQ(policy_.Check(on_path_, false), ReplanReason::kRetryAfterFailure);
  const std::vector<Pose2D> north{{0, 0, 0}, {0, 5, 0}, {0, 10, 0}};
  PlanOk(north);
  clock_.Advance(Duration::FromSeconds(5));
  ASSERT_EQ(policy_.Check({0.1, 2.0, 0.0}, false), ReplanReason::kPeriodic);
  policy_.BeginPlan();
  policy_.FinishPlan(GlobalPlanStatus::kNoSolutionInTime, {});
  EXPECT_EQ(policy_.current_path(), north);
}

TEST_F(ReplanPolicyTest, ResultForAnOutdatedGoalIsDiscarded) {
  policy_.SetGoal({10, 0, 0});
  policy_.BeginPlan();
  policy_.SetGoal({0, 10, 0});  // user changed their mind mid-plan
  policy_.FinishPlan(GlobalPlanStatus::kOk, StraightPath());
  EXPECT_TRUE(policy_.current_path().empty());
  EXPECT_EQ(policy_.Check(on_path_, false), ReplanReason::kNewGoal);
}

TEST_F(ReplanPolicyTest, ClearGoalDropsPath) {
  policy_.SetGoal({10, 0, 0});
  PlanOk();
  policy_.ClearGoal();
  EXPECT_FALSE(policy_.has_goal());
  EXPECT_TRUE(policy_.current_path().empty());
  clock_.Advance(Duration::FromSeconds(60));
  EXPECT_EQ(policy_.Check(on_path_, true), ReplanReason::kNone);
}

TEST(ReplanPolicyOptionsTest, ZeroDisablesPeriodicAndStray) {
  ManualClock clock;
  ReplanOptions o;
  o.periodic_replan_period_s = 0.0;
  o.stray_distance_m = 0.0;
  ReplanPolicy policy(o, clock);
  policy.SetGoal({10, 0, 0});
  policy.BeginPlan();
  policy.FinishPlan(GlobalPlanStatus::kOk, StraightPath());
  clock.Advance(Duration::FromSeconds(1000));
  EXPECT_EQ(policy.Check({5, 50, 0}, false), ReplanReason::kNone);
}

}  // namespace
}  // namespace coopnav::global
