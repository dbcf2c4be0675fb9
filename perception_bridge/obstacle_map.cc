#include "perception_bridge/obstacle_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "perception_bridge/odometry_history.h"
#include "perception_bridge/ray_trace.h"

namespace coopnav::perception {
namespace {

// OctoMap's key of cell index 0 (tree_max_val for the default depth of 16).
constexpr int64_t kKeyOffset = 32768;

}  // namespace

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
  free_cells_.reserve(1 << 17);
  hit_cells_.reserve(1 << 12);
  octomap::OcTreeKey k;
  tree_->coordToKeyChecked(octomap::point3d(0.0f, 0.0f, static_cast<float>(plane_z_m())), k);
  plane_kz_ = k[2];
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
  shadow_.clear();  // re-fitted to the new map (and refilled from the octree) at the next scan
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

void ObstacleMap::AllocateShadow(int kx0, int ky0, int nx, int ny) {
  shadow_kx0_ = kx0;
  shadow_ky0_ = ky0;
  shadow_nx_ = nx;
  shadow_ny_ = ny;
  const size_t cells = static_cast<size_t>(nx) * static_cast<size_t>(ny);
  shadow_.assign(cells, std::numeric_limits<float>::quiet_NaN());
  stamp_.assign(cells, 0);
  scan_id_ = 0;
  if (tree_->getRoot() == nullptr) return;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const int span = 1 << (tree_->getTreeDepth() - it.getDepth());
    if (plane_kz_ < k[2] || plane_kz_ >= k[2] + span) continue;
    for (int dy = 0; dy < span; ++dy) {
      for (int dx = 0; dx < span; ++dx) {
        size_t idx;
        const octomap::OcTreeKey c(static_cast<uint16_t>(k[0] + dx),
                                   static_cast<uint16_t>(k[1] + dy), plane_kz_);
        if (ShadowIndex(c, idx)) shadow_[idx] = it->getLogOdds();
      }
    }
  }
}

void ObstacleMap::EnsureShadow(Vec2 scan_origin) {
  if (!shadow_.empty()) return;
  double x0, y0, x1, y1;
  if (!static_.data.empty()) {
    // The static map's bounding box (it may be rotated), grown by the insert range.
    const double w = static_.width * static_.resolution_m,
                 h = static_.height * static_.resolution_m;
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -x0;
    for (const Vec2 c : {Vec2{0, 0}, Vec2{w, 0}, Vec2{0, h}, Vec2{w, h}}) {
      const double x = static_.origin.x + static_cos_ * c.x - static_sin_ * c.y;
      const double y = static_.origin.y + static_sin_ * c.x + static_cos_ * c.y;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
    const double m = options_.max_insert_range_m;
    x0 -= m;
    y0 -= m;
    x1 += m;
    y1 += m;
  } else {
    const double h = 0.5 * options_.shadow_size_m;
    x0 = scan_origin.x - h;
    y0 = scan_origin.y - h;
    x1 = scan_origin.x + h;
    y1 = scan_origin.y + h;
  }
  // At most 4096 x 4096 cells (64 MB with the stamps); beyond, the plain octree path is used.
  const double limit = 4096 * options_.resolution_m;
  auto fit = [&](double& lo, double& hi, double centre) {
    if (hi - lo > limit) {
      lo = centre - 0.5 * limit;
      hi = centre + 0.5 * limit;
    }
  };
  fit(x0, x1, scan_origin.x);
  fit(y0, y1, scan_origin.y);
  // coordToKeyChecked converts to int before its range check: a static map with a huge or
  // non-finite extent (origin 1e30, resolution 3e38) would be undefined behaviour there
  // (found by fuzz/cdr_fuzzer.cc; fuzz/regressions/cdr/). Such boxes take the slow path.
  const double key_range = 32000.0 * options_.resolution_m;
  for (const double v : {x0, y0, x1, y1}) {
    if (!(std::abs(v) < key_range)) return;  // also false for NaN
  }
  octomap::OcTreeKey k0, k1;
  const auto z = static_cast<float>(plane_z_m());
  if (!tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(x0), static_cast<float>(y0), z),
                                k0) ||
      !tree_->coordToKeyChecked(octomap::point3d(static_cast<float>(x1), static_cast<float>(y1), z),
                                k1)) {
    return;  // beyond the octree's range: slow path only
  }
  AllocateShadow(k0[0], k0[1], k1[0] - k0[0] + 1, k1[1] - k0[1] + 1);
}

void ObstacleMap::ApplyShadowed(size_t idx, bool hit) {
  float& v = shadow_[idx];
  const float lo = tree_->getClampingThresMinLog(), hi = tree_->getClampingThresMaxLog();
  // Exactly OctoMap's early abort: an update towards a clamp the cell is already at changes
  // nothing, so it is skipped without descending the tree.
  if (!std::isnan(v) && (hit ? v >= hi : v <= lo)) return;
  const float delta = hit ? tree_->getProbHitLog() : tree_->getProbMissLog();
  const int ix = static_cast<int>(idx % static_cast<size_t>(shadow_nx_));
  const int iy = static_cast<int>(idx / static_cast<size_t>(shadow_nx_));
  const octomap::OcTreeKey key(static_cast<uint16_t>(shadow_kx0_ + ix),
                               static_cast<uint16_t>(shadow_ky0_ + iy), plane_kz_);
  // Not lazy: only the changed cells' ancestors are refreshed (no whole-tree pass). With one
  // voxel layer no node ever has 8 equal children, so nothing is pruned.
  const octomap::OcTreeNode* n = tree_->updateNode(key, delta, false);
  v = n != nullptr ? n->getLogOdds() : std::clamp((std::isnan(v) ? 0.0f : v) + delta, lo, hi);
}

ScanInsertResult ObstacleMap::InsertScan(const LaserScanMsg& scan, const Pose2D& robot_pose,
                                         std::span<const FilteredTrack> humans,
                                         const Pose2D* robot_pose_at_last_beam) {
  ScanInsertResult result;
  const bool scan_ok = !scan.ranges_m.empty() && std::isfinite(scan.angle_min_rad) &&
                       std::isfinite(scan.angle_increment_rad) && std::isfinite(scan.range_max_m) &&
                       scan.range_max_m > 0.0f && std::isfinite(scan.range_min_m) &&
                       IsFinite(robot_pose);
  if (!scan_ok) {
    ++counters_.scans_rejected;
    result.status = CycleStatus::kInvalidInput;
    return result;
  }
  const Pose2D laser = Compose(robot_pose, options_.laser_mount_in_base);
  const bool deskew = robot_pose_at_last_beam != nullptr && IsFinite(*robot_pose_at_last_beam) &&
                      scan.ranges_m.size() > 1;
  const Pose2D laser_last =
      deskew ? Compose(*robot_pose_at_last_beam, options_.laser_mount_in_base) : laser;
  // The octree's keys span +-32768 cells; a pose whose rays could leave that range is bogus.
  const double reach = 32000.0 * options_.resolution_m - options_.max_insert_range_m;
  if (!(std::abs(laser.x) < reach && std::abs(laser.y) < reach && std::abs(laser_last.x) < reach &&
        std::abs(laser_last.y) < reach)) {
    ++counters_.scans_rejected;
    result.status = CycleStatus::kInvalidInput;
    return result;
  }
  const double inv_res = 1.0 / options_.resolution_m;
  EnsureShadow(laser.Position());
  if (++scan_id_ >= (1u << 31)) {  // stamps hold 2 * id + 1
    std::fill(stamp_.begin(), stamp_.end(), 0);
    scan_id_ = 1;
  }
  const uint32_t seen_free = 2 * scan_id_, seen_hit = 2 * scan_id_ + 1;

  human_pos_.clear();
  human_r2_.clear();
  for (const FilteredTrack& h : humans) {
    if (h.state == TrackState::kLost) continue;
    const double dt =
        std::clamp((scan.header.stamp - h.stamp).Seconds(), -options_.max_human_extrapolation_s,
                   options_.max_human_extrapolation_s);
    human_pos_.push_back(h.pose.Position() + dt * h.velocity_mps);
    const double r = h.radius_m + options_.human_margin_m;
    human_r2_.push_back(r * r);
  }

  free_keys_.clear();
  hit_keys_.clear();
  free_cells_.clear();
  hit_cells_.clear();
  const double range_max = scan.range_max_m;
  const double range_min = std::max(0.0, static_cast<double>(scan.range_min_m));
  const double clear_range = std::min(options_.max_insert_range_m, range_max);
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    const Pose2D beam_laser =
        deskew ? InterpolatePose(
                     laser, laser_last,
                     static_cast<double>(i) / static_cast<double>(scan.ranges_m.size() - 1))
               : laser;
    const double a =
        beam_laser.theta + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const Vec2 dir{std::cos(a), std::sin(a)};
    bool hit = false;
    double ray_len = 0.0;
    if (std::isnan(r) || r < range_min) {
      ++result.beams_invalid;
      continue;
    }
    if (r >= range_max) {  // no return (inf or at max range)
      ++result.beams_clear_only;
      if (!options_.clear_on_no_return) continue;
      ray_len = clear_range;
    } else if (r > options_.max_insert_range_m) {
      ray_len = options_.max_insert_range_m;
      ++result.beams_clear_only;
    } else {
      ray_len = r;
      const Vec2 end = beam_laser.Position() + r * dir;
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
    const Vec2 end = beam_laser.Position() + ray_len * dir;
    // 2-D DDA over the single voxel layer (cheaper than the 3-D computeRayKeys, same cells up to
    // ties at exact corners). The end voxel is not part of the ray: a human beam leaves it
    // untouched, so a wall right behind a person is neither confirmed nor erased by that beam.
    const double gx1 = end.x * inv_res, gy1 = end.y * inv_res;
    TraceRayCells(
        beam_laser.x * inv_res, beam_laser.y * inv_res, gx1, gy1, [&](int64_t cx, int64_t cy) {
          const int64_t kx = cx + kKeyOffset, ky = cy + kKeyOffset;
          const int64_t ix = kx - shadow_kx0_, iy = ky - shadow_ky0_;
          if (ix >= 0 && iy >= 0 && ix < shadow_nx_ && iy < shadow_ny_) {
            const size_t idx =
                static_cast<size_t>(iy) * static_cast<size_t>(shadow_nx_) + static_cast<size_t>(ix);
            if (stamp_[idx] < seen_free) {
              stamp_[idx] = seen_free;
              free_cells_.push_back(static_cast<uint32_t>(idx));
            }
          } else if (kx >= 0 && ky >= 0 && kx <= 0xFFFF && ky <= 0xFFFF) {
            free_keys_.insert(octomap::OcTreeKey(static_cast<uint16_t>(kx),
                                                 static_cast<uint16_t>(ky), plane_kz_));
          }
        });
    const int64_t ex = static_cast<int64_t>(std::floor(gx1));
    const int64_t ey = static_cast<int64_t>(std::floor(gy1));
    if (hit) {
      const int64_t kx = ex + kKeyOffset, ky = ey + kKeyOffset;
      const int64_t ix = kx - shadow_kx0_, iy = ky - shadow_ky0_;
      if (ix >= 0 && iy >= 0 && ix < shadow_nx_ && iy < shadow_ny_) {
        const size_t idx =
            static_cast<size_t>(iy) * static_cast<size_t>(shadow_nx_) + static_cast<size_t>(ix);
        if (stamp_[idx] != seen_hit) {
          stamp_[idx] = seen_hit;
          hit_cells_.push_back(static_cast<uint32_t>(idx));
        }
      } else if (kx >= 0 && ky >= 0 && kx <= 0xFFFF && ky <= 0xFFFF) {
        hit_keys_.insert(
            octomap::OcTreeKey(static_cast<uint16_t>(kx), static_cast<uint16_t>(ky), plane_kz_));
      }
    }
  }
  // A cell both passed through and hit in one scan is a hit (OctoMap's computeUpdate rule).
  for (const uint32_t idx : free_cells_) {
    if (stamp_[idx] != seen_hit) ApplyShadowed(idx, false);
  }
  for (const uint32_t idx : hit_cells_) ApplyShadowed(idx, true);
  if (!free_keys_.empty() || !hit_keys_.empty()) {
    for (const octomap::OcTreeKey& k : free_keys_) {
      if (hit_keys_.find(k) == hit_keys_.end()) tree_->updateNode(k, false, true);
    }
    for (const octomap::OcTreeKey& k : hit_keys_) tree_->updateNode(k, true, true);
    tree_->updateInnerOccupancy();
  }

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
  const double z = plane_z_m();
  octomap::OcTreeKey k0;
  size_t i0 = 0, i1 = 0;
  if (!shadow_.empty() &&
      tree_->coordToKeyChecked(
          octomap::point3d(static_cast<float>(origin.x + 0.5 * res),
                           static_cast<float>(origin.y + 0.5 * res), static_cast<float>(z)),
          k0) &&
      ShadowIndex(k0, i0) &&
      ShadowIndex(octomap::OcTreeKey(static_cast<uint16_t>(k0[0] + nx - 1),
                                     static_cast<uint16_t>(k0[1] + ny - 1), plane_kz_),
                  i1)) {
    // The window lies in the shadow, an exact mirror of the laser layer: read it directly.
    const float thres = tree_->getOccupancyThresLog();
    for (int iy = 0; iy < ny; ++iy) {
      const float* row = &shadow_[i0 + static_cast<size_t>(iy) * static_cast<size_t>(shadow_nx_)];
      uint8_t* out = &occupied[static_cast<size_t>(iy) * nx];
      for (int ix = 0; ix < nx; ++ix) {
        if (row[ix] >= thres) out[ix] = 1;  // false for NaN (never observed)
      }
    }
    return;
  }
  // Leaf iteration in the window's box (≈ 3x faster than a search() per cell, platform notes).
  const octomap::point3d lo(static_cast<float>(origin.x + 0.25 * res),
                            static_cast<float>(origin.y + 0.25 * res), static_cast<float>(z));
  const octomap::point3d hi(static_cast<float>(origin.x + (nx - 0.25) * res),
                            static_cast<float>(origin.y + (ny - 0.25) * res),
                            static_cast<float>(z));
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // A pruned leaf can cover several cells.
    const double half = 0.5 * it.getSize();
    const int x0 =
        std::max(0, static_cast<int>(std::floor((it.getX() - half - origin.x) / res + 0.5)));
    const int y0 =
        std::max(0, static_cast<int>(std::floor((it.getY() - half - origin.y) / res + 0.5)));
    const int x1 =
        std::min(nx, static_cast<int>(std::floor((it.getX() + half - origin.x) / res + 0.5)));
    const int y1 =
        std::min(ny, static_cast<int>(std::floor((it.getY() + half - origin.y) / res + 0.5)));
    for (int iy = y0; iy < y1; ++iy) {
      for (int ix = x0; ix < x1; ++ix) occupied[static_cast<size_t>(iy) * nx + ix] = 1;
    }
  }
}

}  // namespace coopnav::perception
