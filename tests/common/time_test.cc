#include "common/time.h"

#include <gtest/gtest.h>

#include "common/geometry.h"
#include "common/mailbox.h"

namespace coopnav {
namespace {

TEST(Time, SecondsRoundTripExactlyToNanoseconds) {
  EXPECT_EQ(Duration::FromSeconds(0.1).ns, 100'000'000);
  EXPECT_EQ((Time::FromSeconds(2.5) - Time::FromSeconds(1.0)).ns, 1'500'000'000);
  EXPECT_DOUBLE_EQ((Time::FromSeconds(3.0) + Duration::FromMilliseconds(250)).Seconds(), 3.25);
}

TEST(ManualClock, OnlyMovesWhenTold) {
  ManualClock clock(Time::FromSeconds(10));
  EXPECT_EQ(clock.Now(), Time::FromSeconds(10));
  clock.Advance(Duration::FromSeconds(0.1));
  EXPECT_EQ(clock.Now().ns, 10'100'000'000);
}

TEST(Geometry, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(0.5 - 4.0 * std::numbers::pi), 0.5, 1e-12);
}

TEST(Geometry, QuaternionYawRoundTrip) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.7, 3.1}) {
    const Quaternion q = QuaternionFromYaw(yaw);
    EXPECT_NEAR(YawFromQuaternion(q.x, q.y, q.z, q.w), yaw, 1e-12);
  }
}

TEST(Geometry, ComposeAppliesRotationThenTranslation) {
  const Pose2D a{1.0, 2.0, std::numbers::pi / 2};
  const Pose2D c = Compose(a, {1.0, 0.0, 0.0});
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 3.0, 1e-12);
  EXPECT_NEAR(c.theta, std::numbers::pi / 2, 1e-12);
}

TEST(LatestValueMailbox, DeliversOnlyNewerValues) {
  LatestValueMailbox<int> box;
  uint64_t seen = 0;
  int out = 0;
  EXPECT_FALSE(box.CopyIfNewer(&seen, &out));
  box.Put(1);
  box.Put(2);
  EXPECT_TRUE(box.CopyIfNewer(&seen, &out));
  EXPECT_EQ(out, 2);
  EXPECT_FALSE(box.CopyIfNewer(&seen, &out));
  EXPECT_EQ(box.sequence(), 2u);
}

TEST(BoundedQueue, DropsOldestWhenFullAndCounts) {
  BoundedQueue<int> q(2);
  EXPECT_TRUE(q.Push(1));
  EXPECT_TRUE(q.Push(2));
  EXPECT_FALSE(q.Push(3));
  EXPECT_EQ(q.dropped(), 1u);
  EXPECT_EQ(q.TryPop(), 2);
  EXPECT_EQ(q.TryPop(), 3);
  EXPECT_EQ(q.TryPop(), std::nullopt);
}

}  // namespace
}  // namespace coopnav
