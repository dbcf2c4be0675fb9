#include "perception_bridge/obstacle_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::perception {

ObstacleMap::ObstacleMap(const ObstacleMapOptions& options)
    : options_(options), tree_(std::make_unique<octomap::OcTree>(options.resolution_m)) {
  assert(options_.resolution_m > 0.0);
  tree_->setProbHit(options_.prob_hit);
  tree_->setProbMiss(options_.prob_miss);
  tree_->setClampingThresMin(options_.clamp_min);
  tree_->setClampingThresMax(options_.clamp_max);
  tree_->setOccupancyThres(options_.occupancy_threshold);
  free_keys_.rehash(1 << 16);
  hit_keys_.rehash(1 << 12);
  human_pos_.reserve(64);
  human_r2_.reserve(64);
}

CycleStatus ObstacleMap::SetStaticMap(const OccupancyGridMsg& grid) {
  const bool ok = grid.width > 0 && grid.height > 0 && std::isfinite(grid.resolution_m) &&
                  grid.resolution_m > 0.0f && IsFinite(grid.origin) &&
                  grid.data.size() == static_cast<size_t>(grid.width) * grid.height;
  if (!ok) {
    ++counters_.static_maps_rejected;
    return CycleStatus::kInvalidInput;
  }
  static_ = grid;
  static_cos_ = std::cos(grid.origin.theta);
  static_sin_ = std::sin(grid.origin.theta);
  return CycleStatus::kOk;
}

int ObstacleMap::StaticValueAt(Vec2 p) const {
  if (static_.data.empty()) return -2;
  const double dx = p.x - static_.origin.x;
  const double dy = p.y - static_.origin.y;
  const double gx = static_cos_ * dx + static_sin_ * dy;  // into the grid's frame
  const double gy = -static_sin_ * dx + static_cos_ * dy;
  const double res = static_.resolution_m;
  const double fx = std::floor(gx / res);
  const double fy = std::floor(gy / res);
  if (fx < 0.0 || fy < 0.0 || fx >= static_.width || fy >= static_.height) return -2;
  return static_.data[static_cast<size_t>(fy) * static_.width + static_cast<size_t>(fx)];
}

bool ObstacleMap::StaticCellIsObstacle(int value) const {
  if (value == -1) return options_.static_unknown_is_obstacle;
  return value >= options_.static_occupied_threshold;
}

bool ObstacleMap::IsOccupiedInStaticMap(Vec2 p) const {
  return StaticCellIsObstacle(StaticValueAt(p));
}

bool ObstacleMap::IsOccupiedInOctree(Vec2 p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x, p.y, plane_z_m());
  return n != nullptr && tree_->isNodeOccupied(n);
}

bool ObstacleMap::IsOccupied(Vec2 p) const {
  return IsOccupiedInStaticMap(p) || IsOccupiedInOctree(p);
}

ScanInsertResult ObstacleMap::InsertScan(const LaserScanMsg& scan, const Pose2D& robot_pose,
                                         std::span<const FilteredTrack> humans) {
  ScanInsertResult result;
  const bool scan_ok = !scan.ranges_m.empty() && std::isfinite(scan.angle_min_rad) &&
                       std::isfinite(scan.angle_increment_rad) &&
                       std::isfinite(scan.range_max_m) && scan.range_max_m > 0.0f &&
                       std::isfinite(scan.range_min_m) && IsFinite(robot_pose);
  if (!scan_ok) {
    ++counters_.scans_rejected;
    result.status = CycleStatus::kInvalidInput;
    return result;
  }
  const Pose2D laser = Compose(robot_pose, options_.laser_mount_in_base);
  const double z = plane_z_m();
  const octomap::point3d origin(static_cast<float>(laser.x), static_cast<float>(laser.y),
                                static_cast<float>(z));

  human_pos_.clear();
  human_r2_.clear();
  for (const FilteredTrack& h : humans) {
    if (h.state == TrackState::kLost) continue;
    const double dt = std::clamp((scan.header.stamp - h.stamp).Seconds(),
                                 -options_.max_human_extrapolation_s,
                                 options_.max_human_extrapolation_s);
    human_pos_.push_back(h.pose.Position() + dt * h.velocity_mps);
    const double r = h.radius_m + options_.human_margin_m;
    human_r2_.push_back(r * r);
  }

  free_keys_.clear();
  hit_keys_.clear();
  const double range_max = scan.range_max_m;
  const double range_min = std::max(0.0, static_cast<double>(scan.range_min_m));
  const double clear_range = std::min(options_.max_insert_range_m, range_max);
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    const double a = laser.theta + scan.angle_min_rad +
                     static_cast<double>(i) * scan.angle_increment_rad;
    const Vec2 dir{std::cos(a), std::sin(a)};
    bool hit = false;
    double ray_len = 0.0;
    if (std::isnan(r) || r < range_min) {
      ++result.beams_invalid;
      continue;
    }
    if (r >= range_max) {  // no return (inf or at max range)
      if (!options_.clear_on_no_return) {
        ++result.beams_clear_only;
        continue;
      }
      ray_len = clear_range;
      ++result.beams_clear_only;
    } else if (r > options_.max_insert_range_m) {
      ray_len = options_.max_insert_range_m;
      ++result.beams_clear_only;
    } else {
      ray_len = r;
      const Vec2 end = laser.Position() + r * dir;
      bool on_human = false;
      for (size_t k = 0; k < human_pos_.size(); ++k) {
        if ((end - human_pos_[k]).SquaredNorm() <= human_r2_[k]) {
          on_human = true;
          break;
        }
      }
      if (on_human) {
        ++result.beams_human;
      } else {
        hit = true;
        ++result.beams_hit;
      }
    }
    const Vec2 end = laser.Position() + ray_len * dir;
    const octomap::point3d end3(static_cast<float>(end.x), static_cast<float>(end.y),
                                static_cast<float>(z));
    // The end voxel is not part of the ray: a human beam leaves it untouched, so a wall right
    // behind a person is neither confirmed nor erased by that beam.
    if (tree_->computeRayKeys(origin, end3, ray_)) {
      free_keys_.insert(ray_.begin(), ray_.end());
    }
    if (hit) {
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(end3, key)) hit_keys_.insert(key);
    }
  }
  for (const octomap::OcTreeKey& k : free_keys_) {
    if (hit_keys_.find(k) == hit_keys_.end()) tree_->updateNode(k, false, true);
  }
  for (const octomap::OcTreeKey& k : hit_keys_) tree_->updateNode(k, true, true);
  tree_->updateInnerOccupancy();

  ++counters_.scans_inserted;
  counters_.beams_human += result.beams_human;
  counters_.beams_invalid += result.beams_invalid;
  return result;
}

void ObstacleMap::RasterizeWindow(Vec2 origin, int nx, int ny,
                                  std::vector<uint8_t>& occupied) const {
  assert(nx > 0 && ny > 0);
  const double res = options_.resolution_m;
  occupied.assign(static_cast<size_t>(nx) * static_cast<size_t>(ny), 0);
  if (!static_.data.empty()) {
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const Vec2 c{origin.x + (ix + 0.5) * res, origin.y + (iy + 0.5) * res};
        if (StaticCellIsObstacle(StaticValueAt(c))) {
          occupied[static_cast<size_t>(iy) * nx + ix] = 1;
        }
      }
    }
  }
  if (tree_->getRoot() == nullptr) return;
  // Leaf iteration in the window's box (≈ 3x faster than a search() per cell, platform notes).
  const double z = plane_z_m();
  const octomap::point3d lo(static_cast<float>(origin.x + 0.25 * res),
                            static_cast<float>(origin.y + 0.25 * res), static_cast<float>(z));
  const octomap::point3d hi(static_cast<float>(origin.x + (nx - 0.25) * res),
                            static_cast<float>(origin.y + (ny - 0.25) * res),
                            static_cast<float>(z));
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // A pruned leaf can cover several cells.
    const double half = 0.5 * it.getSize();
    const int x0 = std::max(0, static_cast<int>(std::floor((it.getX() - half - origin.x) / res + 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor((it.getY() - half - origin.y) / res + 0.5)));
    const int x1 = std::min(nx, static_cast<int>(std::floor((it.getX() + half - origin.x) / res + 0.5)));
    const int y1 = std::min(ny, static_cast<int>(std::floor((it.getY() + half - origin.y) / res + 0.5)));
    for (int iy = y0; iy < y1; ++iy) {
      for (int ix = x0; ix < x1; ++ix) occupied[static_cast<size_t>(iy) * nx + ix] = 1;
    }
  }
}

}  // namespace coopnav::perception
