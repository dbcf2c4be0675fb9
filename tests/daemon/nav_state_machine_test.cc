#include "daemon/nav_state_machine.h"

#include <gtest/gtest.h>

namespace coopnav::daemon {
namespace {

Time T(double s) { return Time::FromSeconds(s); }

TEST(NavStateMachine, GoalThenArrival) {
  NavStateMachine sm(NavStateOptions{});
  EXPECT_EQ(sm.state(), NavState::kIdle);
  sm.OnGoal({5.0, 0.0, 0.0}, T(0));
  EXPECT_EQ(sm.state(), NavState::kNavigating);
  EXPECT_TRUE(sm.TakeChanged());
  EXPECT_FALSE(sm.TakeChanged());
  sm.OnRobotPose({2.0, 0.0, 0.0}, T(3));
  EXPECT_EQ(sm.state(), NavState::kNavigating);
  sm.OnRobotPose({4.85, 0.05, 0.0}, T(6));
  EXPECT_EQ(sm.state(), NavState::kGoalReached);
  EXPECT_TRUE(sm.TakeChanged());
}

TEST(NavStateMachine, NoProgressBlocksThenProgressResumes) {
  NavStateOptions o;
  o.blocked_after_s = 10.0;
  NavStateMachine sm(o);
  sm.OnGoal({5.0, 0.0, 0.0}, T(0));
  for (double t = 0; t <= 9.5; t += 0.5) sm.OnRobotPose({1.0, 0.0, 0.0}, T(t));
  EXPECT_EQ(sm.state(), NavState::kNavigating);  // waiting for a person is fine for a while
  sm.OnRobotPose({1.1, 0.0, 0.0}, T(10.5));      // less than progress_min_m: still no progress
  EXPECT_EQ(sm.state(), NavState::kBlocked);
  EXPECT_EQ(sm.reason(), "no progress for 10 s");
  sm.OnRobotPose({2.0, 0.0, 0.0}, T(11));
  EXPECT_EQ(sm.state(), NavState::kNavigating);
}

TEST(NavStateMachine, NoGlobalPathFailsAndCancelGoesIdle) {
  NavStateMachine sm(NavStateOptions{});
  sm.OnGoal({5.0, 0.0, 0.0}, T(0));
  sm.OnNoGlobalPath("goal unreachable");
  EXPECT_EQ(sm.state(), NavState::kFailed);
  EXPECT_EQ(sm.reason(), "no global path: goal unreachable");
  sm.OnGoal({1.0, 1.0, 0.0}, T(1));
  EXPECT_EQ(sm.state(), NavState::kNavigating);
  sm.OnCancel();
  EXPECT_EQ(sm.state(), NavState::kIdle);
  EXPECT_FALSE(sm.has_goal());
}

TEST(NavStateMachine, YawToleranceWhenAsked) {
  NavStateOptions o;
  o.check_goal_yaw = true;
  NavStateMachine sm(o);
  sm.OnGoal({1.0, 0.0, 1.5}, T(0));
  sm.OnRobotPose({1.0, 0.0, 0.0}, T(1));
  EXPECT_EQ(sm.state(), NavState::kNavigating);
  sm.OnRobotPose({1.0, 0.0, 1.4}, T(2));
  EXPECT_EQ(sm.state(), NavState::kGoalReached);
}

}  // namespace
}  // namespace coopnav::daemon
