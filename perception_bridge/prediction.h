// Human prediction: the initial human bands the cooperative planner optimises (paper §3.3).
//
// Strategies, each a small class behind PredictionStrategy:
//   constant_velocity  straight line, or an arc when the track turns (|turn rate| above a
//                      threshold); standing people stay where they are.
//   behind_robot       the corridor heuristic: a person facing the robot wants to reach the other
//                      end, so their goal is placed behind the robot (fixed when first predicted
//                      for that person), reached along a grid path on the static map.
//   known_goals        the most likely goal of a configured set, by heading and progress.
//   external           paths per human id received from another process.
//
// Default policy (mode auto), per person, first match wins:
//   1. a fresh external path for this id                                 -> external
//   2. moving, within interaction_range_m of the robot, person and robot facing each other
//      (each one's heading within facing_angle_rad of the direction to the other) and the space
//      confined (free width across the line between them, measured on the static map at the
//      person and halfway to the robot, below confined_width_m)       -> behind_robot
//      (an encounter in progress keeps it until the person walks past its goal; a person who
//      stops during it, the robot still within interaction_range_m and between them and the
//      goal, is waiting for the robot and keeps it too: walked on at nominal_speed_mps, not
//      predicted standing for good); within route_around_robot_within_m of the robot the
//      route passes beside it where there is room, not through it
//   3. known goals configured and one of them is likely (heading within the goal cone)
//                                                                       -> known_goals
//   4. otherwise                                                        -> constant_velocity
// A forced mode whose strategy has no answer (no map, no goal, no external path) falls back to
// constant velocity, so every live person always gets a band.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"
#include "common/time.h"
#include "perception_bridge/grid_search.h"
#include "perception_bridge/track_filter.h"

namespace coopnav::perception {

enum class PredictionMode : uint8_t {
  kAuto = 0,
  kConstantVelocity = 1,
  kBehindRobot = 2,
  kKnownGoals = 3,
  kExternal = 4,
};
std::string_view ToString(PredictionMode m);

struct PredictionOptions {
  PredictionMode mode = PredictionMode::kAuto;
  double horizon_s = 5.0;
  double dt_s = 0.1;                  // spacing of predicted points
  double static_speed_mps = 0.1;      // slower: the person stands still
  double min_turn_rate_radps = 0.05;  // constant velocity: arc above, straight line below
  // Constant velocity: a turning person finishes their turn, the turn rate decaying as
  // exp(-t / this), so the heading changes by at most turn rate x this (0 = a full arc at the
  // measured turn rate over the whole horizon). A person stepping aside turns at 0.3-0.6 rad/s
  // for a second; the full arc predicted them walking a quarter circle or more, across the
  // robot's path, and the band proposed to them followed it (open area, docs/planner.md).
  double turn_time_constant_s = 0.0;
  double nominal_speed_mps = 1.0;     // walking speed when a strategy moves a standing person
  // behind_robot
  double behind_distance_m = 3.0;  // goal this far behind the robot, away from the person
  double interaction_range_m = 8.0;
  double facing_angle_rad = 0.7854;  // 45 degrees
  double confined_width_m = 3.0;
  // behind_robot: a person within this distance of the robot is routed around it (its disc, of
  // robot_radius_m + their radius, kept out of the grid search) when there is room, and
  // through it when there is none (they wait for it); 0 = never. Farther away the robot will
  // have moved by the time they meet.
  double route_around_robot_within_m = 3.0;
  double robot_radius_m = 0.0;  // the robot profile's footprint radius: not configuration
  // known_goals
  std::vector<Vec2> known_goals;  // map frame
  double goal_cone_rad = 1.0472;  // 60 degrees: a goal farther off the heading is unlikely
  double progress_weight = 1.0;   // score = cos(angle to goal) + weight * progress
  double goal_reached_m = 0.5;    // goals this close are not candidates
  // external
  double external_timeout_s = 1.0;
  GridSearchOptions grid;
};

// What every strategy sees.
struct PredictionContext {
  Time now;
  Pose2D robot_pose;           // map frame
  GridSearch* grid = nullptr;  // static-map search; null when there is no map
};

class PredictionStrategy {
 public:
  virtual ~PredictionStrategy() = default;
  virtual PredictionMode mode() const = 0;
  // Fills `out` with points at 0, dt, ..., horizon from the person's current pose. False when
  // this strategy has nothing to say about this person (no map, no goal, no path).
  virtual bool Predict(const PredictionContext& ctx, const FilteredTrack& human,
                       HumanTrajectoryMsg& out) = 0;
  // The person left (lost): forget per-person state.
  virtual void Forget(uint64_t /*uid*/) {}
};

// Samples walking along a polyline at `speed` from its first point; stays at its end.
void SamplePolyline(std::span<const Vec2> polyline, double speed_mps, double dt_s, double horizon_s,
                    double start_heading, HumanTrajectoryMsg& out);

class ConstantVelocityStrategy final : public PredictionStrategy {
 public:
  explicit ConstantVelocityStrategy(const PredictionOptions& o) : o_(o) {}
  PredictionMode mode() const override { return PredictionMode::kConstantVelocity; }
  bool Predict(const PredictionContext& ctx, const FilteredTrack& human,
               HumanTrajectoryMsg& out) override;

 private:
  PredictionOptions o_;
};

class BehindRobotStrategy final : public PredictionStrategy {
 public:
  explicit BehindRobotStrategy(const PredictionOptions& o) : o_(o) {}
  PredictionMode mode() const override { return PredictionMode::kBehindRobot; }
  bool Predict(const PredictionContext& ctx, const FilteredTrack& human,
               HumanTrajectoryMsg& out) override;
  void Forget(uint64_t uid) override;
  // The goal chosen for a person (after their first prediction).
  std::optional<Vec2> GoalOf(uint64_t uid) const;

 private:
  PredictionOptions o_;
  std::vector<std::pair<uint64_t, Vec2>> goals_;
  std::vector<Vec2> path_;
  std::vector<Vec2> around_;  // the route beside the robot
};

class KnownGoalsStrategy final : public PredictionStrategy {
 public:
  explicit KnownGoalsStrategy(const PredictionOptions& o) : o_(o) {}
  PredictionMode mode() const override { return PredictionMode::kKnownGoals; }
  bool Predict(const PredictionContext& ctx, const FilteredTrack& human,
               HumanTrajectoryMsg& out) override;
  void Forget(uint64_t uid) override;
  // Index into known_goals of the most likely goal, or -1. Records the first position seen.
  int MostLikelyGoal(const FilteredTrack& human);

 private:
  PredictionOptions o_;
  std::vector<std::pair<uint64_t, Vec2>> first_seen_;
  std::vector<Vec2> path_;
};

class ExternalPathStrategy final : public PredictionStrategy {
 public:
  explicit ExternalPathStrategy(const PredictionOptions& o) : o_(o) {}
  PredictionMode mode() const override { return PredictionMode::kExternal; }
  // kInvalidInput for an empty path or non-finite poses (ignored).
  CycleStatus SetPath(uint64_t human_id, const PathMsg& path, Time received);
  bool HasFreshPath(uint64_t human_id, Time now) const;
  bool Predict(const PredictionContext& ctx, const FilteredTrack& human,
               HumanTrajectoryMsg& out) override;

 private:
  struct Entry {
    uint64_t id;
    Time received;
    std::vector<Vec2> points;
  };
  const Entry* Find(uint64_t id) const;
  PredictionOptions o_;
  std::vector<Entry> paths_;
  std::vector<Vec2> scratch_;
};

struct HumanPrediction {
  uint64_t uid = 0;
  PredictionMode used = PredictionMode::kConstantVelocity;
  HumanTrajectoryMsg trajectory;  // human_id = the tracker's id
};

class HumanPredictor {
 public:
  explicit HumanPredictor(const PredictionOptions& options);

  void SetMode(PredictionMode mode) { options_.mode = mode; }  // switchable at run time
  PredictionMode mode() const { return options_.mode; }
  CycleStatus SetStaticMap(const OccupancyGridMsg& grid);
  CycleStatus SetExternalPath(uint64_t human_id, const PathMsg& path, Time received) {
    return external_.SetPath(human_id, path, received);
  }

  // The auto rule's choice for one person (see the header comment).
  PredictionMode Select(const PredictionContext& ctx, const FilteredTrack& human);

  // One prediction per live track (lost tracks are forgotten). `out` is resized and reused.
  void Predict(Time now, const Pose2D& robot_pose, std::span<const FilteredTrack> tracks,
               std::vector<HumanPrediction>& out);

  BehindRobotStrategy& behind_robot() { return behind_; }
  KnownGoalsStrategy& known_goals() { return goals_; }

 private:
  bool IsConfined(Vec2 human, Vec2 robot) const;
  PredictionStrategy* StrategyFor(PredictionMode m);

  PredictionOptions options_;
  GridSearch grid_;
  ConstantVelocityStrategy constant_;
  BehindRobotStrategy behind_;
  KnownGoalsStrategy goals_;
  ExternalPathStrategy external_;
};

}  // namespace coopnav::perception
