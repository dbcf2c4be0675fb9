// The perception pipeline in one object, fed by the daemon with our message value types (no DDS,
// no threads inside; the caller serialises calls). Inputs: odometry (map-frame poses), tracked
// humans, laser scans, the static map and external human paths. Outputs: filtered tracks, the
// local obstacle query for the optimiser, and human predictions.
//
// Deterministic: everything is driven by the inputs' stamps; no clock is read here.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/messages.h"
#include "common/status.h"
#include "perception_bridge/perception_options.h"

namespace coopnav::perception {

struct PerceptionCounters {
  TrackFilterCounters tracks;
  OdometryHistoryCounters odometry;
  ObstacleMapCounters obstacle_map;
  uint64_t scans_without_pose = 0;  // no robot pose at the scan's stamp: scan not inserted
};

class PerceptionBridge {
 public:
  explicit PerceptionBridge(const PerceptionOptions& options);

  CycleStatus OnOdometry(const OdometryMsg& odom) { return odometry_.Add(odom); }
  // Filters a tracker message; the robot pose at its stamp (if known) enables the inside-robot
  // and nearest-first checks.
  CycleStatus OnTrackedHumans(const TrackedHumansMsg& msg);
  // Replaces the static map of the obstacle map and of the prediction's grid search.
  CycleStatus OnStaticMap(const OccupancyGridMsg& grid);
  CycleStatus OnExternalPath(uint64_t human_id, const PathMsg& path, Time received) {
    return predictor_.SetExternalPath(human_id, path, received);
  }
  // Places the scan with the robot pose at its stamp, removes people, inserts it, and rebuilds
  // the local obstacles around that pose. status kStaleInput when there is no pose for its stamp.
  ScanInsertResult OnScan(const LaserScanMsg& scan);
  // Marks people lost when nothing was heard of them (call from the loop with the stamp clock).
  void Expire(Time now) { filter_.Expire(now); }

  // Predictions for every live person from `robot_pose` (the loop's snapshot). `out` is reused.
  void Predict(Time now, const Pose2D& robot_pose, std::vector<HumanPrediction>& out) {
    predictor_.Predict(now, robot_pose, filter_.tracks(), out);
  }
  void SetPredictionMode(PredictionMode mode) { predictor_.SetMode(mode); }
  // Run-time change of the odometry history's reset age (the daemon's odometry timeout).
  void SetOdometryResetAge(double seconds) { odometry_.SetResetAge(seconds); }

  const std::vector<FilteredTrack>& tracks() const { return filter_.tracks(); }
  const LocalObstacles& local_obstacles() const { return local_; }
  const ObstacleMap& obstacle_map() const { return map_; }
  const OdometryHistory& odometry() const { return odometry_; }
  PerceptionCounters counters() const;

 private:
  PerceptionOptions options_;
  TrackFilter filter_;
  OdometryHistory odometry_;
  ObstacleMap map_;
  LocalObstacles local_;
  HumanPredictor predictor_;
  uint64_t scans_without_pose_ = 0;
};

}  // namespace coopnav::perception
