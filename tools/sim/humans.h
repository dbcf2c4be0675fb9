// The simulated people. Every scenario human walks its global path (the scenario's waypoints,
// or A* on the map) from its start, after its start delay, to its goal; the models differ in
// how they deviate from it:
//   path_follower  constant speed along the path, blind to the robot (paper §4's teleport
//                  controller);
//   cooperative    adopts the human band the robot proposes on rt/coopnav/local_plan as its new
//                  path when it is reasonable (starts where the person is, stays clear of walls,
//                  its end is ahead along the person's own path by at least half its length,
//                  no point is more than 0.3 m behind the person's progress or 1.5 m off the path),
//                  walked at the person's own constant speed, then rejoins its path (paper §4:
//                  "the human trajectories from the cooperative planner ... as new paths");
//   refusing       takes the other side: on the first proposal that asks it to move aside it
//                  commits to the opposite lateral offset (refuse_offset_m) until the robot is
//                  behind it (paper Fig. 1, bottom);
//   (cooperative and refusing people see the robot: a step that would bring them within 5 cm
//   of it, closer than they are, is not taken; after kDetourAfterS of such waiting they walk
//   around it, on an A* route to their goal that keeps clear of the robot where there is room,
//   as a person does around a robot that stands in their way; where there is none they wait)
//   social_force   the social force model (social_force.h) towards a point 1 m ahead on its
//                  path; walls, other people and the robot push it (the social term, plus the
//                  obstacle term on every body's surface distance).
// Replayed pedestrians (ETH/UCY) are in replay.h.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/geometry.h"
#include "tools/sim/path.h"
#include "tools/sim/scenario.h"
#include "tools/sim/social_force.h"
#include "tools/sim/world.h"

namespace coopnav::sim {

// Anyone a person can see: the robot, other people.
struct Neighbour {
  bool present = false;
  Vec2 position;
  Vec2 velocity;
  double radius_m = 0.3;
};

class SimHuman {
 public:
  // `spec` with its per-seed randomisation already applied.
  SimHuman(const HumanSpec& spec, Polyline global_path);

  // One step at simulation time t (the start of the step). `others`: every other agent the
  // person sees (the robot among them, when present).
  void Step(double t, double dt_s, const World& world, std::span<const Neighbour> others,
            const Neighbour& robot);
  // A human band proposed for this person at simulation time now_s: positions from now on and
  // their absolute simulation times (same length). A cooperative person who adopts it walks
  // its path on its timing (never faster than its own speed, never back): the proposal is a
  // trajectory, and a proposal that asks the person to slow down or wait is followed as such.
  void OnProposal(double now_s, std::span<const Vec2> band, std::span<const double> band_times_s,
                  const Neighbour& robot, const World& world);

  const HumanSpec& spec() const { return spec_; }
  Pose2D pose() const { return {position_.x, position_.y, heading_}; }
  Vec2 position() const { return position_; }
  Vec2 velocity() const { return velocity_; }
  double yaw_rate_radps() const { return yaw_rate_; }
  bool started() const { return started_; }
  bool done() const { return done_; }
  double start_time_s() const { return spec_.start_delay_s; }
  double goal_time_s() const { return goal_time_s_; }
  double path_length_m() const { return walked_m_; }
  int proposals_adopted() const { return adopted_; }
  int detours() const { return detours_; }  // routes taken around a robot that blocked them
  const Polyline& global_path() const { return global_; }

 private:
  // How many of the band's first points lie before the person's goal (the rest are beyond
  // the end of its path, along its last direction).
  size_t ProposalPartBeforeGoal(std::span<const Vec2> band) const;
  void FollowPath(double t_s, double dt_s, const Neighbour& robot);
  // A* from here to the goal keeping clear of the robot; replaces the global path when found.
  void DetourAround(const Neighbour& robot, const World& world);
  void SocialForceStep(double dt_s, const World& world, std::span<const Neighbour> others,
                       const Neighbour& robot);

  HumanSpec spec_;
  Polyline global_;
  double global_s_ = 0.0;  // progress along the global path
  // The path being walked (a proposal followed by the rest of the global path), if any.
  Polyline adopted_path_;
  double adopted_s_ = 0.0;
  bool on_adopted_ = false;
  // The adopted proposal's timing: arc length along adopted_path_ reached at each time
  // (ascending). Beyond the last time the person walks at its own speed.
  std::vector<double> adopted_timing_s_;
  std::vector<double> adopted_timing_arc_m_;
  // refusing: committed lateral offset (signed, left positive) and the current one.
  double refuse_target_m_ = 0.0;
  double refuse_offset_m_ = 0.0;
  bool refused_ = false;

  SocialForceParams sfm_;
  Vec2 position_;
  Vec2 velocity_;
  double heading_ = 0.0;
  double yaw_rate_ = 0.0;
  bool started_ = false;
  bool done_ = false;
  double goal_time_s_ = 0.0;
  double walked_m_ = 0.0;
  int adopted_ = 0;
  double blocked_s_ = 0.0;  // how long the robot has kept every step of this person back
  int detours_ = 0;
};

}  // namespace coopnav::sim
