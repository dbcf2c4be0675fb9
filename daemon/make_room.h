// Making room: a robot whose planner has no usable plan (infeasible, no global path) while a
// tracked person is in contact with it backs away from that person slowly, instead of standing
// still. Why: the planner rejects plans that go deeper into a contact, and a person standing in
// a doorway or a corridor blocks the global path, so both outcomes stop the robot; a person who
// is in turn waiting for the robot to move (at a door, in a narrow corridor) then faces a robot
// that never does. People step back when they find themselves body to body; the robot, which
// takes the effort, does the same and then waits.
//
// The motion: speed_mps straight away from the people within contact_m (surface distances; the
// sum of the unit vectors from each to the robot). An omnidirectional base moves along it; a
// differential drive along its heading axis, forwards or backwards, when that axis is within
// 60 degrees of it (else it does not move). Not taken when the robot's disc after horizon_s of
// it would come closer to an obstacle point than wall_clearance_m and closer than now, or
// closer to any of those people than now. Pure function: no state, no allocation.
#pragma once

#include <span>

#include "common/geometry.h"
#include "daemon/approach_guard.h"

namespace coopnav::daemon {

struct MakeRoomOptions {
  bool enabled = false;
  double contact_m = 0.15;         // a person this close (surface to surface) is in contact
  double speed_mps = 0.1;          // how fast the robot backs away
  double horizon_s = 1.0;          // the motion checked against walls and people
  double wall_clearance_m = 0.05;  // not into a wall
};

struct MakeRoomResult {
  bool active = false;  // a person is in contact and the motion is free
  Twist2D command;      // base frame (vx, vy, omega = 0)
};

MakeRoomResult MakeRoom(const MakeRoomOptions& options, const Pose2D& robot_pose_in_map,
                        double robot_radius_m, bool omnidirectional,
                        std::span<const GuardHuman> humans, std::span<const Vec2> obstacles_in_map);

}  // namespace coopnav::daemon
