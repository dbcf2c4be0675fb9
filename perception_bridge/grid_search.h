// A small A* over the static occupancy grid, for predicting where a person walks (behind-the-
// robot and known-goal strategies). Not the robot's global planner (that is global/, OMPL):
// people only need a plausible route around walls, so an 8-connected grid search on the map,
// inflated by a person's radius, with line-of-sight shortcutting, is enough and deterministic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"

namespace coopnav::perception {

struct GridSearchOptions {
  double inflation_m = 0.3;           // clearance a walking person keeps from walls
  int occupied_threshold = 65;        // grid values >= this are walls
  bool unknown_is_obstacle = true;    // people do not walk through unmapped space
  size_t max_expansions = 200000;     // bound on one search (a 20 x 20 m map at 0.05 m: 160 k)
  double goal_search_radius_m = 1.0;  // a blocked goal moves to the nearest free cell within
};

class GridSearch {
 public:
  explicit GridSearch(const GridSearchOptions& options) : options_(options) {}

  // kInvalidInput for a malformed grid (the previous one is kept).
  CycleStatus SetMap(const OccupancyGridMsg& grid);
  bool has_map() const { return width_ > 0; }

  // A path from start to goal (map frame), start and goal included, shortcut where the
  // inflated map allows. False when there is none (or no map). A start inside the inflation
  // (a person next to a wall) is allowed; a blocked goal moves to the nearest free cell.
  bool FindPath(Vec2 start, Vec2 goal, std::vector<Vec2>& path);
  // The same, keeping every point of the route at least `keep_out_radius_m` from `keep_out`
  // (a body that is not on the static map, such as the robot). A start inside the disc may
  // leave it.
  bool FindPath(Vec2 start, Vec2 goal, Vec2 keep_out, double keep_out_radius_m,
                std::vector<Vec2>& path);

  // Raw (not inflated) obstacle test; outside the map counts as an obstacle.
  bool IsWall(Vec2 p) const;
  // Distance from p along unit direction d to the first wall, capped at max_m.
  double FreeDistance(Vec2 p, Vec2 d, double max_m) const;

 private:
  bool ToCell(Vec2 p, int& ix, int& iy) const;
  Vec2 CellCenter(int ix, int iy) const;
  bool Blocked(int ix, int iy) const {
    return blocked_[static_cast<size_t>(iy) * width_ + ix] != 0 || InKeepOut(ix, iy);
  }
  bool InKeepOut(int ix, int iy) const {
    if (keep_out_r2_cells_ <= 0.0) return false;
    const double dx = ix - keep_out_x_cells_, dy = iy - keep_out_y_cells_;
    return dx * dx + dy * dy < keep_out_r2_cells_;
  }
  bool Search(Vec2 start, Vec2 goal, std::vector<Vec2>& path);
  bool LineFree(int x0, int y0, int x1, int y1) const;

  GridSearchOptions options_;
  int width_ = 0;
  int height_ = 0;
  double res_ = 0.05;
  Pose2D origin_;
  double cos_ = 1.0, sin_ = 0.0;
  std::vector<uint8_t> wall_;
  std::vector<uint8_t> blocked_;
  // The keep-out disc of the current search, in cell units (r2 <= 0: none).
  double keep_out_x_cells_ = 0.0, keep_out_y_cells_ = 0.0, keep_out_r2_cells_ = 0.0;
  // Search buffers, reused.
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> visited_;  // stamp of the search that touched the cell
  uint32_t search_id_ = 0;
  struct QueueEntry {
    float f;
    int32_t cell;
  };
  std::vector<QueueEntry> heap_;
  std::vector<int32_t> cells_;
};

}  // namespace coopnav::perception
