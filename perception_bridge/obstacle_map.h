// The human-free obstacle map: laser scans ray-cast into an OctoMap OcTree (one voxel layer at
// the laser plane) merged with the static map (OccupancyGrid).
//
// People must never become static obstacles (paper §3.3): a beam whose endpoint lies within
// (human radius + margin) of a tracked human, predicted to the scan's stamp with the track's
// velocity, is not inserted as a hit; its ray still clears free space, so the cells a person
// walked through are cleared as well. Clamping (`clamp_max`) bounds how confident a hit can get,
// so anything that moves away (an untracked person, a moved box) is cleared by a bounded number
// of scans: ceil(logodds(clamp_max) / -logodds(prob_miss)) = 9 with the defaults.
//
// The merged map is the union: a cell is an obstacle when the static map or the octree says so.
// Scans never erase static-map obstacles (the static map is what the site says is fixed).
//
// Speed: a 720-beam scan clearing out to 10 m touches ~165 k ray cells (~77 k distinct) per
// scan; a hash set plus one OcTree::updateNode per distinct cell costs 15 + 60 ms here. Almost
// all of those cells are already clamped, so the update would be a no-op (OctoMap's own early
// abort, after a full tree descent). A dense 2-D mirror of the laser layer's log-odds (the
// "shadow", same float arithmetic as the octree) deduplicates ray cells with a stamp array and
// skips exactly those no-op updates, so only cells whose value changes reach the octree. The
// octree stays the map of record; the shadow covers the static map (plus the insert range) or
// `shadow_size_m` around the first scan, and cells outside it take the plain OctoMap path.
#pragma once

#include <octomap/OcTree.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"
#include "common/time.h"
#include "perception_bridge/track_filter.h"

namespace coopnav::perception {

struct ObstacleMapOptions {
  double resolution_m = 0.05;
  Pose2D laser_mount_in_base{0.0, 0.0, 0.0};  // laser pose in the robot's base frame
  double max_insert_range_m = 10.0;           // hits farther away are only used for clearing
  bool clear_on_no_return = true;          // beams without a return clear up to max_insert_range_m
  double human_margin_m = 0.2;             // beams ending within radius + margin of a human: no hit
  double max_human_extrapolation_s = 0.5;  // track-to-scan time used for predicting humans
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamp_min = 0.12;
  double clamp_max = 0.97;
  double occupancy_threshold = 0.5;         // octree: occupied at or above this probability
  int static_occupied_threshold = 65;       // static map: values >= this are obstacles (0..100)
  bool static_unknown_is_obstacle = false;  // static map value -1
  double shadow_size_m = 60.0;              // fast-path area without a static map (square, metres)
  bool deskew_beams = true;  // per-beam robot pose from time_increment_s (see InsertScan)
};

struct ScanInsertResult {
  CycleStatus status = CycleStatus::kOk;
  size_t beams_hit = 0;         // inserted as obstacles
  size_t beams_human = 0;       // endpoint on a human: clearing only
  size_t beams_clear_only = 0;  // no return or beyond max_insert_range_m: clearing only
  size_t beams_invalid = 0;     // NaN, negative, below range_min
};

struct ObstacleMapCounters {
  uint64_t scans_inserted = 0;
  uint64_t scans_rejected = 0;
  uint64_t static_maps_rejected = 0;
  uint64_t beams_human = 0;
  uint64_t beams_invalid = 0;
};

class ObstacleMap {
 public:
  explicit ObstacleMap(const ObstacleMapOptions& options);

  // Replaces the static layer. kInvalidInput (and the old map kept) when the grid is malformed.
  CycleStatus SetStaticMap(const OccupancyGridMsg& grid);

  // Inserts a scan taken with the robot at `robot_pose_at_scan` (map frame, at the scan stamp).
  // `humans` are the filtered tracks (lost ones are ignored).
  // `robot_pose_at_last_beam` (optional, map frame): the pose when the last beam was taken
  // (stamp + (n - 1) * time_increment_s); beams in between then use poses interpolated between
  // the two (deskew: a 10 Hz scanner on a robot turning at 1 rad/s otherwise bends a wall 5 m
  // away by up to 50 cm).
  ScanInsertResult InsertScan(const LaserScanMsg& scan, const Pose2D& robot_pose_at_scan,
                              std::span<const FilteredTrack> humans,
                              const Pose2D* robot_pose_at_last_beam = nullptr);

  // Merged occupancy at a point (map frame).
  bool IsOccupied(Vec2 p) const;
  bool IsOccupiedInOctree(Vec2 p) const;
  bool IsOccupiedInStaticMap(Vec2 p) const;

  // Rasterises the merged map into a row-major window of nx * ny cells of the octree
  // resolution whose cell (0, 0) has its corner at `origin` (a multiple of the resolution):
  // occupied[iy * nx + ix] = 1 for obstacles, 0 otherwise. `occupied` is resized (reused).
  void RasterizeWindow(Vec2 origin, int nx, int ny, std::vector<uint8_t>& occupied) const;

  double resolution_m() const { return options_.resolution_m; }
  const octomap::OcTree& octree() const { return *tree_; }
  octomap::OcTree& mutable_octree() { return *tree_; }
  const ObstacleMapCounters& counters() const { return counters_; }
  bool has_static_map() const { return !static_.data.empty(); }
  // The z of the laser plane's voxel layer (every point is inserted at this height).
  double plane_z_m() const { return 0.5 * options_.resolution_m; }
  // Cells of the laser layer mirrored for the fast path (0 before the first scan).
  size_t shadow_cells() const { return shadow_.size(); }

 private:
  // (Re)allocates the shadow over the given key rectangle and fills it from the octree.
  void AllocateShadow(int kx0, int ky0, int nx, int ny);
  void EnsureShadow(Vec2 scan_origin);
  bool ShadowIndex(const octomap::OcTreeKey& k, size_t& idx) const {
    const int ix = static_cast<int>(k[0]) - shadow_kx0_;
    const int iy = static_cast<int>(k[1]) - shadow_ky0_;
    if (ix < 0 || iy < 0 || ix >= shadow_nx_ || iy >= shadow_ny_) return false;
    idx = static_cast<size_t>(iy) * static_cast<size_t>(shadow_nx_) + static_cast<size_t>(ix);
    return true;
  }
  void ApplyShadowed(size_t idx, bool hit);

  int StaticValueAt(Vec2 p) const;  // -2 outside the static map
  bool StaticCellIsObstacle(int value) const;

  ObstacleMapOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
  OccupancyGridMsg static_;
  double static_cos_ = 1.0, static_sin_ = 0.0;
  ObstacleMapCounters counters_;
  // Scratch, reused between scans.
  octomap::KeySet free_keys_;  // slow path (outside the shadow)
  octomap::KeySet hit_keys_;
  std::vector<float> shadow_;    // log-odds of the laser layer; NaN = never observed
  std::vector<uint32_t> stamp_;  // 2 * scan id: seen free this scan; 2 * scan id + 1: hit
  uint32_t scan_id_ = 0;
  int shadow_kx0_ = 0, shadow_ky0_ = 0, shadow_nx_ = 0, shadow_ny_ = 0;
  uint16_t plane_kz_ = 0;
  std::vector<uint32_t> free_cells_;
  std::vector<uint32_t> hit_cells_;
  std::vector<Vec2> human_pos_;
  std::vector<double> human_r2_;
};

}  // namespace coopnav::perception
