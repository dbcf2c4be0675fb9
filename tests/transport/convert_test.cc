#include "transport/convert.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coopnav::transport {
namespace {

TEST(Convert, TimeSplitsIntoRos2SecAndNanosec) {
  builtin_interfaces::msg::Time t;
  ToIdl(Time{1'700'000'000'250'000'000LL}, &t);
  EXPECT_EQ(t.sec(), 1'700'000'000);
  EXPECT_EQ(t.nanosec(), 250'000'000u);
  // Negative times keep nanosec in [0, 1e9): -0.25 s = -1 s + 0.75 s.
  ToIdl(Time{-250'000'000LL}, &t);
  EXPECT_EQ(t.sec(), -1);
  EXPECT_EQ(t.nanosec(), 750'000'000u);
  EXPECT_EQ(FromIdl(t).ns, -250'000'000LL);
}

TEST(Convert, PoseUsesYawQuaternionAndZeroZ) {
  geometry_msgs::msg::Pose p;
  ToIdl(Pose2D{1.0, 2.0, M_PI / 2}, &p);
  EXPECT_DOUBLE_EQ(p.position().z(), 0.0);
  EXPECT_NEAR(p.orientation().z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.orientation().w(), std::sqrt(0.5), 1e-12);
  Pose2D back;
  FromIdl(p, &back);
  EXPECT_NEAR(back.theta, M_PI / 2, 1e-12);
}

TEST(Convert, DefaultQuaternionIsIdentityAsInRos2) {
  geometry_msgs::msg::Quaternion q;
  EXPECT_EQ(q.w(), 1.0);
  EXPECT_EQ(q.x(), 0.0);
}

TEST(Convert, UnknownStateFromPeerBecomesFailed) {
  coopnav_msgs::msg::PlannerStatus s;
  s.state(200);
  PlannerStatusMsg out;
  FromIdl(s, &out);
  EXPECT_EQ(out.state, NavState::kFailed);
}

}  // namespace
}  // namespace coopnav::transport
