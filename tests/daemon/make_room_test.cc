// Making room (daemon/make_room.h) with hand-computed commands: away from a person in contact,
// along the heading axis for a differential drive, never into a wall or another person.
#include "daemon/make_room.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace coopnav::daemon {
namespace {

constexpr double kRobotRadius = 0.34;
constexpr double kPi = 3.14159265358979323846;

GuardHuman Person(double x, double y) { return {{x, y}, {0.0, 0.0}, 0.3}; }

MakeRoomOptions Enabled() {  // off by default (config/coopnavd.yaml says why)
  MakeRoomOptions o;
  o.enabled = true;
  return o;
}

TEST(MakeRoom, OmnidirectionalBacksStraightAwayFromAPersonInContact) {
  const MakeRoomOptions o = Enabled();
  // Centres 0.7 m apart: surface 0.06 m, in contact.
  const std::vector<GuardHuman> people{Person(0.7, 0.0)};
  MakeRoomResult r = MakeRoom(o, {0.0, 0.0, 0.0}, kRobotRadius, true, people, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, -0.1, 1e-12);
  EXPECT_NEAR(r.command.vy, 0.0, 1e-12);
  EXPECT_EQ(r.command.omega, 0.0);
  // Facing +y, the person on the robot's right: it moves to its left (base +y).
  r = MakeRoom(o, {0.0, 0.0, 0.5 * kPi}, kRobotRadius, true, people, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, 0.0, 1e-12);
  EXPECT_NEAR(r.command.vy, 0.1, 1e-12);
}

TEST(MakeRoom, NobodyInContactOrDisabledMeansNoMotion) {
  const MakeRoomOptions o = Enabled();
  // Surface 0.16 m: beyond contact_m (0.15).
  EXPECT_FALSE(MakeRoom(o, {}, kRobotRadius, true, std::vector{Person(0.8, 0.0)}, {}).active);
  EXPECT_FALSE(MakeRoom(o, {}, kRobotRadius, true, {}, {}).active);
  const MakeRoomOptions off;  // the default
  EXPECT_FALSE(MakeRoom(off, {}, kRobotRadius, true, std::vector{Person(0.7, 0.0)}, {}).active);
}

TEST(MakeRoom, DifferentialDriveMovesAlongItsAxisOnly) {
  const MakeRoomOptions o = Enabled();
  const std::vector<GuardHuman> ahead{Person(0.7, 0.0)};
  MakeRoomResult r = MakeRoom(o, {0.0, 0.0, 0.0}, kRobotRadius, false, ahead, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, -0.1, 1e-12);  // backwards
  EXPECT_EQ(r.command.vy, 0.0);
  // Person behind the robot: forwards.
  r = MakeRoom(o, {0.0, 0.0, kPi}, kRobotRadius, false, ahead, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, 0.1, 1e-12);
  // Person beside it (90 degrees off the axis): no motion along the axis moves it away.
  EXPECT_FALSE(MakeRoom(o, {0.0, 0.0, 0.5 * kPi}, kRobotRadius, false, ahead, {}).active);
  // 50 degrees off the axis: still (within 60).
  const double a = 50.0 * kPi / 180.0;
  r = MakeRoom(o, {0.0, 0.0, a}, kRobotRadius, false, ahead, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, -0.1, 1e-12);
}

TEST(MakeRoom, NotIntoAWallNorTowardsAnotherPersonInContact) {
  const MakeRoomOptions o = Enabled();
  const std::vector<GuardHuman> ahead{Person(0.7, 0.0)};
  // A wall point 0.4 m behind the centre: after 1 s at 0.1 m/s it would be 0.3 m away, inside
  // the footprint + 5 cm.
  const std::vector<Vec2> wall{{-0.4, 0.0}};
  EXPECT_FALSE(MakeRoom(o, {}, kRobotRadius, true, ahead, wall).active);
  // 0.6 m behind: 0.5 m after the motion, clear.
  const std::vector<Vec2> far_wall{{-0.6, 0.0}};
  EXPECT_TRUE(MakeRoom(o, {}, kRobotRadius, true, ahead, far_wall).active);
  // A wall point the motion leaves behind does not matter however close it is.
  const std::vector<Vec2> front{{0.35, 0.3}};
  EXPECT_TRUE(MakeRoom(o, {}, kRobotRadius, true, ahead, front).active);
  // Sandwiched between two people in contact: nowhere to go.
  const std::vector<GuardHuman> both{Person(0.7, 0.0), Person(-0.7, 0.0)};
  EXPECT_FALSE(MakeRoom(o, {}, kRobotRadius, true, both, {}).active);
  // Two people at right angles: away from both (down and left, at 0.1 m/s).
  const std::vector<GuardHuman> corner{Person(0.7, 0.0), Person(0.0, 0.7)};
  const MakeRoomResult r = MakeRoom(o, {}, kRobotRadius, true, corner, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.command.vx, -0.1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.command.vy, -0.1 / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace coopnav::daemon
