#include "perception_bridge/perception_bridge.h"

#include <cmath>
#include <optional>

namespace coopnav::perception {

PerceptionBridge::PerceptionBridge(const PerceptionOptions& options)
    : options_(options),
      filter_(options.track_filter),
      odometry_(options.odometry),
      map_(options.obstacle_map),
      predictor_(options.prediction) {}

CycleStatus PerceptionBridge::OnTrackedHumans(const TrackedHumansMsg& msg) {
  // Without a pose at the stamp (odometry lagging), the newest one: the inside-robot test has
  // a whole robot radius of tolerance, and skipping it would let a bogus person through.
  std::optional<Pose2D> robot = odometry_.PoseAt(msg.header.stamp);
  if (!robot) robot = odometry_.Newest();
  return filter_.Update(msg, robot);
}

CycleStatus PerceptionBridge::OnStaticMap(const OccupancyGridMsg& grid) {
  const CycleStatus s = map_.SetStaticMap(grid);
  if (s != CycleStatus::kOk) return s;
  return predictor_.SetStaticMap(grid);
}

ScanInsertResult PerceptionBridge::OnScan(const LaserScanMsg& scan) {
  const std::optional<Pose2D> pose = odometry_.PoseAt(scan.header.stamp);
  if (!pose) {
    ++scans_without_pose_;
    ScanInsertResult r;
    r.status = CycleStatus::kStaleInput;
    return r;
  }
  std::optional<Pose2D> last;
  const size_t n = scan.ranges_m.size();
  if (options_.obstacle_map.deskew_beams && n > 1 && std::isfinite(scan.time_increment_s) &&
      scan.time_increment_s > 0.0f && scan.time_increment_s * static_cast<float>(n) < 1.0f) {
    last = odometry_.PoseAt(scan.header.stamp +
                            Duration::FromSeconds(static_cast<double>(scan.time_increment_s) *
                                                  static_cast<double>(n - 1)));
  }
  ScanInsertResult r = map_.InsertScan(scan, *pose, filter_.tracks(), last ? &*last : nullptr);
  if (r.status == CycleStatus::kOk) {
    local_.Build(map_, pose->Position(), options_.local_obstacles.window_half_size_m,
                 scan.header.stamp);
  }
  return r;
}

PerceptionCounters PerceptionBridge::counters() const {
  return {filter_.counters(), odometry_.counters(), map_.counters(), scans_without_pose_};
}

}  // namespace coopnav::perception
