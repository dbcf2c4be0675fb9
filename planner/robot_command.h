// The velocity command the robot executes now, from the first interval of its band.
//
// The command is the band's velocity between poses 0 and 1 in the frame of pose 0 (vx forward,
// vy left; a differential-drive robot moves along its heading, vy = 0, signed speed), clipped
// to the profile's limits. A slow backward drift is not commanded: when the first interval
// goes backwards (vx < 0) and the band's displacement along pose 0's heading over the next
// kCreepHorizonS is backwards but by less than backward_creep_mps * kCreepHorizonS, vx = 0.
// The forward-drive preference is a soft (quadratic) penalty, so a band that waits while a
// person comes towards it keeps a creep of a few cm/s away from them, which over seconds of
// waiting adds up (confined corridor: 0.16 m). A backward first step of a band that then goes
// forward (a turn on the spot, aligning with a door) is commanded, and so is a real move back:
// suppressing every slow backward command stalled the PR2 before the door (door seeds 3, 10
// and 19 of 1-20 timed out, none did without).
#pragma once

#include "common/geometry.h"
#include "common/robot_profile.h"
#include "planner/band.h"

namespace coopnav::planner {

inline constexpr double kCreepHorizonS = 1.0;

// Velocity of the robot between two band poses (x, y, theta), in the frame of the first.
Twist2D PairVelocityInBase(const double* p0, const double* p1, double dt, bool holonomic);

// How far the robot band goes along pose 0's heading within horizon_s (linear between poses;
// the whole band when it is shorter).
double ForwardDisplacementWithin(const BandSet& bands, double horizon_s);

// The command above; zero for a band of fewer than two poses. backward_creep_mps 0 = off.
Twist2D RobotCommandFromBand(const BandSet& bands, bool holonomic, const VelocityLimits& limits,
                             double backward_creep_mps);

}  // namespace coopnav::planner
