// A last safety layer between the planner's command and the wheels, independent of the
// optimiser (like Nav2's collision monitor in "approach" mode, for people): the command is
// scaled down, as a whole so the robot keeps its arc, until the robot's own motion over the next
// horizon_s does not bring it closer than min_surface_distance_m to any tracked person, on
// constant-velocity predictions of the people.
//
// "Its own motion": for every person and every time t of the horizon the surface distance with
// the command, d(s, t), must be at least min(min_surface_distance_m, d(0, t)), where d(0, t) is
// the distance if the robot stopped now. A person walking into a standing robot does not make
// the robot freeze or flee: moving is allowed whenever it is no worse than stopping (moving away
// always is), and towards a person it is allowed until the margin is reached. Stopping (s = 0)
// always passes, so the guard never produces anything but a shorter version of the command.
//
// Why: the optimiser's social terms are soft and a cycle can end early (budget); whatever it
// returns, the robot must not be the one that drives into a person. The guard runs after the
// command limiter: scaling down is braking, which the limiter never bounds.
#pragma once

#include <span>

#include "common/geometry.h"

namespace coopnav::daemon {

struct ApproachGuardOptions {
  bool enabled = true;
  double horizon_s = 1.5;               // look-ahead of the command and of the people
  double step_s = 0.05;                 // time step of the look-ahead
  double min_surface_distance_m = 0.2;  // robot's own motion keeps at least this to a person
};

// A person as the guard sees it (map frame).
struct GuardHuman {
  Vec2 position_in_map;
  Vec2 velocity_in_map;  // constant over the horizon
  double radius_m = 0.3;
};

class ApproachGuard {
 public:
  ApproachGuard(const ApproachGuardOptions& options, double robot_radius_m);

  struct Result {
    Twist2D command;     // the guarded command (base frame)
    double scale = 1.0;  // what the input was multiplied by, 0..1
  };

  // command_in_base: vx, vy [m/s] in the base frame and omega [rad/s]. Does not allocate.
  Result Guard(const Twist2D& command_in_base, const Pose2D& robot_pose_in_map,
               std::span<const GuardHuman> humans) const;

  const ApproachGuardOptions& options() const { return options_; }

 private:
  // Whether the command times `scale` keeps the rule above for every person over the horizon.
  bool Passes(const Twist2D& command_in_base, double scale, const Pose2D& robot_pose_in_map,
              std::span<const GuardHuman> humans) const;

  ApproachGuardOptions options_;
  double robot_radius_m_;
};

}  // namespace coopnav::daemon
