// The robot's band and the human bands, all on ONE shared time grid.
//
// Why one grid: the social terms (safety, time to collision, directional) compare the robot
// and a human *at the same time*. The references give every band its own time intervals and
// pair poses by index, so after a few optimiser steps pose i of the robot and pose i of a human
// no longer belong to the same instant (the sums of their dt drift apart). Here there is one
// set of interval variables dt_0..dt_{n-2}, shared by every band: pose i of every agent is at
// t_i = dt_0 + ... + dt_{i-1}, always, so pairing by index *is* pairing by time, exactly, with
// no interpolation inside the terms. The price is that a human's band cannot stretch its time
// independently of the robot's; its speed is still free (its poses move), which is what the
// human terms (nominal speed, limits) act on. Resizing inserts or removes a pose in every band
// at once, so the grid stays shared.
//
// A human band covers only its prediction horizon (5 s in the references), i.e. the first
// num_poses(a) <= num_poses() poses of the grid: a robot band to a goal 10 m away has ~60
// poses, a human band over 5 s at dt_ref 0.3 s ~17, and the linear system shrinks accordingly.
// Pose i of a human, when it exists, is still at the grid time t_i.
//
// Storage is sized once (max agents x max poses) and reused: resizing moves values inside the
// arrays, never reallocates.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/geometry.h"

namespace coopnav::planner {

// A human's predicted path: positions at times after the cycle's start (seconds, ascending).
struct PredictedSample {
  double t_s = 0.0;
  Vec2 position;
};

// Below this speed between two poses a human band's step counts as standing: its heading is
// the previous pose's (InitializeHuman, ExtendHuman, HoldStandingHumanHeadings). The
// tracker's jitter of a standing person is ~0.01-0.03 m/s.
inline constexpr double kHumanStandingSpeedMps = 0.1;

class BandSet {
 public:
  BandSet(int max_agents, int max_poses);

  int max_agents() const { return max_agents_; }
  int max_poses() const { return max_poses_; }
  int num_agents() const { return num_agents_; }  // 1 (robot) + humans in the band set
  int num_poses() const { return num_poses_; }    // of the grid = of the robot band
  int num_poses(int agent) const { return agent == 0 ? num_poses_ : agent_poses_[agent]; }
  bool empty() const { return num_poses_ == 0; }

  // Pose i of agent a (0 = robot), 3 doubles x, y, theta; stable until the next resize.
  double* pose(int agent, int i) { return &poses_[Index(agent, i)]; }
  const double* pose(int agent, int i) const { return &poses_[Index(agent, i)]; }
  Pose2D pose2d(int agent, int i) const {
    const double* p = pose(agent, i);
    return {p[0], p[1], p[2]};
  }
  void SetPose(int agent, int i, const Pose2D& p);
  // Interval between poses i and i+1, shared by every band.
  double* dt(int i) { return &dts_[i]; }
  double dt_value(int i) const { return dts_[i]; }
  double duration_s() const;

  // Robot band: a straight line from start to goal, heading along the line (the goal heading on
  // the last pose), spaced so that cruising at cruise_speed_mps takes dt_ref_s per interval
  // (clamped to the capacity, with longer intervals). The human bands keep their slots but
  // must be initialised again (the grid changed).
  void InitializeRobot(const Pose2D& start, const Pose2D& goal, double cruise_speed_mps,
                       double dt_ref_s, int min_poses);
  // Sets the number of human bands (agents 1..humans); new ones span the grid and must be
  // initialised next.
  void SetNumHumans(int humans);
  // Human band a from its predicted path, sampled at the grid times t_i <= horizon_s (at
  // least 2 poses; linear interpolation, held at the last sample); pose 0 is the measured
  // pose, headings follow the motion.
  void InitializeHuman(int agent, const Pose2D& measured, std::span<const PredictedSample> path,
                       double horizon_s);
  // Warm start of a human band: appends poses from the prediction (times relative to now) at
  // the grid times up to horizon_s, after the poses it still has. Returns true if it grew.
  bool ExtendHuman(int agent, std::span<const PredictedSample> path, double horizon_s);
  // Warm start of a human band: every standing step (slower than kHumanStandingSpeedMps) takes
  // the previous pose's heading, so a standing person's band has the measured heading
  // throughout; walking steps keep the optimiser's headings. A standing step's heading means
  // nothing (it pointed along the prediction's millimetre jitter, or is left from the walk
  // before), but it is seen by the human angular limits, whose hinges are flat inside the
  // limits: the optimiser never straightens such a twist, it stretches the shared intervals,
  // the robot's pace (circle crossing: four standing people held the PR2 at 0.2-0.3 m/s).
  void HoldStandingHumanHeadings(int agent);
  // Shifts the interior poses of `agent`'s band to the right of its chord (first -> last pose)
  // by offset_m * sin(pi s), s = 0..1 along the band (0 at both ends): a passing-side
  // convention for a fresh band, so that re-initialisations all start in the same homotopy.
  void BulgeRight(int agent, double offset_m);

  // Keeps every interval near dt_ref: splits dt_i > dt_ref + hysteresis (a new pose in every
  // band at the midpoint), merges dt_i < dt_ref - hysteresis with its successor (removes pose
  // i+1 from every band). The first and the last pose are never removed. Returns true if any
  // pose was inserted or removed, also when a split and a merge leave the count unchanged:
  // the poses then moved to other indices, so the per-pose term data (via-points, nearest
  // obstacles) must be updated even when the structure is the same.
  // No split beyond max_poses (at most the capacity; -1: the capacity).
  bool Resize(double dt_ref_s, double hysteresis_s, int min_poses, int max_poses = -1);

  // Warm start: drops the poses the robot has passed in elapsed_s (the grid times t_i <=
  // elapsed_s, keeping at least min_poses), in every band, so the next cycle starts where time
  // is now, and shortens the interval the robot is part-way into to what is left of it at its
  // planned speed from robot_position_in_map (where pose 0 is about to be set). Returns true if
  // poses were removed.
  bool PrunePassed(double elapsed_s, int min_poses, Vec2 robot_position_in_map);

  // Moves a human band's slot (used when the set of humans changes): agent `to` takes the poses
  // of agent `from`.
  void CopyAgent(int from, int to);
  // Agent `to` takes agent `from`'s poses of another band set with the same capacity.
  void CopyAgentFrom(const BandSet& other, int from, int to);

 private:
  size_t Index(int agent, int i) const { return (static_cast<size_t>(agent) * max_poses_ + i) * 3; }
  void InsertPose(int after);  // a pose between `after` and `after + 1` in every band
  // Poses of the grid with t_i <= horizon_s (at least 2, at most num_poses_).
  int PosesWithin(double horizon_s) const;
  // Headings of human band `agent` from pose `from` on: along the step from the previous pose,
  // or the previous pose's heading where that step is standing (kHumanStandingSpeedMps); with
  // walking_steps false only the standing steps are set.
  void AlignHumanHeadings(int agent, int from, bool walking_steps);
  void RemovePose(int i);  // pose i from every band (0 < i < num_poses - 1)

  int max_agents_;
  int max_poses_;
  int num_agents_ = 1;
  int num_poses_ = 0;
  std::vector<double> poses_;     // [agent][pose][x, y, theta]
  std::vector<double> dts_;       // max_poses - 1
  std::vector<int> agent_poses_;  // band length per agent (entry 0 unused: the grid's)
};

}  // namespace coopnav::planner
