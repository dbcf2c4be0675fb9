#include "perception_bridge/grid_search.h"

#include <algorithm>
#include <cmath>

#include "perception_bridge/local_obstacles.h"

namespace coopnav::perception {

CycleStatus GridSearch::SetMap(const OccupancyGridMsg& grid) {
  if (grid.width == 0 || grid.height == 0 || !(grid.resolution_m > 0.0f) ||
      !IsFinite(grid.origin) || grid.data.size() != static_cast<size_t>(grid.width) * grid.height ||
      grid.width > 20000 || grid.height > 20000) {
    return CycleStatus::kInvalidInput;
  }
  width_ = static_cast<int>(grid.width);
  height_ = static_cast<int>(grid.height);
  res_ = grid.resolution_m;
  origin_ = grid.origin;
  cos_ = std::cos(origin_.theta);
  sin_ = std::sin(origin_.theta);
  const size_t cells = grid.data.size();
  wall_.resize(cells);
  for (size_t i = 0; i < cells; ++i) {
    const int v = grid.data[i];
    wall_[i] = (v < 0 ? options_.unknown_is_obstacle : v >= options_.occupied_threshold) ? 1 : 0;
  }
  // Inflation through the exact distance transform (start-up / map-change work only).
  LocalObstacles field;
  field.BuildFromGrid(wall_, width_, height_, res_, {0.0, 0.0}, Time{});
  blocked_.resize(cells);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const double d = field.Distance({(ix + 0.5) * res_, (iy + 0.5) * res_});
      blocked_[static_cast<size_t>(iy) * width_ + ix] = d < options_.inflation_m ? 1 : 0;
    }
  }
  g_.assign(cells, 0.0f);
  parent_.assign(cells, -1);
  visited_.assign(cells, 0);
  search_id_ = 0;
  return CycleStatus::kOk;
}

bool GridSearch::ToCell(Vec2 p, int& ix, int& iy) const {
  if (width_ == 0 || !IsFinite(p)) return false;
  const double dx = p.x - origin_.x, dy = p.y - origin_.y;
  const double fx = std::floor((cos_ * dx + sin_ * dy) / res_);
  const double fy = std::floor((-sin_ * dx + cos_ * dy) / res_);
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

Vec2 GridSearch::CellCenter(int ix, int iy) const {
  const double gx = (ix + 0.5) * res_, gy = (iy + 0.5) * res_;
  return {origin_.x + cos_ * gx - sin_ * gy, origin_.y + sin_ * gx + cos_ * gy};
}

bool GridSearch::IsWall(Vec2 p) const {
  int ix, iy;
  if (!ToCell(p, ix, iy)) return true;
  return wall_[static_cast<size_t>(iy) * width_ + ix] != 0;
}

double GridSearch::FreeDistance(Vec2 p, Vec2 d, double max_m) const {
  const double step = 0.5 * res_;
  for (double s = 0.0; s < max_m; s += step) {
    if (IsWall(p + s * d)) return s;
  }
  return max_m;
}

bool GridSearch::LineFree(int x0, int y0, int x1, int y1) const {
  // Supercover-ish Bresenham: every cell the segment steps through must be free.
  int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    if (Blocked(x0, y0)) return false;
    if (x0 == x1 && y0 == y1) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

bool GridSearch::FindPath(Vec2 start, Vec2 goal, std::vector<Vec2>& path) {
  keep_out_r2_cells_ = 0.0;
  return Search(start, goal, path);
}

bool GridSearch::FindPath(Vec2 start, Vec2 goal, Vec2 keep_out, double keep_out_radius_m,
                          std::vector<Vec2>& path) {
  int kx = 0, ky = 0;
  if (keep_out_radius_m > 0.0 && ToCell(keep_out, kx, ky)) {
    keep_out_x_cells_ = kx;
    keep_out_y_cells_ = ky;
    const double r = keep_out_radius_m / res_;
    keep_out_r2_cells_ = r * r;
  } else {
    keep_out_r2_cells_ = 0.0;
  }
  const bool found = Search(start, goal, path);
  keep_out_r2_cells_ = 0.0;
  return found;
}

bool GridSearch::Search(Vec2 start, Vec2 goal, std::vector<Vec2>& path) {
  path.clear();
  int sx, sy, gx, gy;
  if (!ToCell(start, sx, sy) || !ToCell(goal, gx, gy)) return false;
  if (Blocked(gx, gy)) {
    // Nearest free cell to the goal within the search radius (ring by ring, deterministic).
    const int rmax = static_cast<int>(std::ceil(options_.goal_search_radius_m / res_));
    int best = -1;
    int best_d2 = 0;
    for (int dy = -rmax; dy <= rmax; ++dy) {
      for (int dx = -rmax; dx <= rmax; ++dx) {
        const int x = gx + dx, y = gy + dy;
        const int d2 = dx * dx + dy * dy;
        if (x < 0 || y < 0 || x >= width_ || y >= height_ || d2 > rmax * rmax) continue;
        if (Blocked(x, y)) continue;
        if (best < 0 || d2 < best_d2) {
          best = y * width_ + x;
          best_d2 = d2;
        }
      }
    }
    if (best < 0) return false;
    gx = best % width_;
    gy = best / width_;
  }
  if (++search_id_ == 0) {  // wrapped: reset stamps
    std::fill(visited_.begin(), visited_.end(), 0);
    search_id_ = 1;
  }
  const int32_t start_cell = sy * width_ + sx, goal_cell = gy * width_ + gx;
  auto h = [&](int32_t c) {
    const float dx = static_cast<float>(std::abs(c % width_ - gx));
    const float dy = static_cast<float>(std::abs(c / width_ - gy));
    return std::max(dx, dy) + 0.41421356f * std::min(dx, dy);
  };
  auto cmp = [](const QueueEntry& a, const QueueEntry& b) {
    return a.f > b.f || (a.f == b.f && a.cell > b.cell);
  };
  heap_.clear();
  visited_[static_cast<size_t>(start_cell)] = search_id_;
  g_[static_cast<size_t>(start_cell)] = 0.0f;
  parent_[static_cast<size_t>(start_cell)] = -1;
  heap_.push_back({h(start_cell), start_cell});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr float kCost[8] = {1,           1,           1,           1,
                                     1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  size_t expansions = 0;
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const QueueEntry e = heap_.back();
    heap_.pop_back();
    const size_t ec = static_cast<size_t>(e.cell);
    if (e.f > g_[ec] + h(e.cell) + 1e-4f) continue;  // stale entry
    if (e.cell == goal_cell) {
      found = true;
      break;
    }
    if (++expansions > options_.max_expansions) break;
    const int x = e.cell % width_, y = e.cell / width_;
    // Leaving the inflated zone around the start is allowed (a person next to a wall).
    const bool from_blocked = Blocked(x, y);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const size_t nc = static_cast<size_t>(ny) * width_ + nx;
      if (wall_[nc]) continue;
      if (Blocked(nx, ny) && !from_blocked) continue;
      const float g = g_[ec] + kCost[k];
      if (visited_[nc] == search_id_ && g >= g_[nc]) continue;
      visited_[nc] = search_id_;
      g_[nc] = g;
      parent_[nc] = e.cell;
      heap_.push_back({g + h(static_cast<int32_t>(nc)), static_cast<int32_t>(nc)});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
  }
  if (!found) return false;
  cells_.clear();
  for (int32_t c = goal_cell; c >= 0; c = parent_[static_cast<size_t>(c)]) cells_.push_back(c);
  std::reverse(cells_.begin(), cells_.end());
  // Line-of-sight shortcutting (string pulling) over the inflated map.
  path.push_back(start);
  size_t anchor = 0;
  while (anchor + 1 < cells_.size()) {
    size_t next = anchor + 1;
    const int ax = cells_[anchor] % width_, ay = cells_[anchor] / width_;
    const bool anchor_blocked = Blocked(ax, ay);
    for (size_t j = cells_.size() - 1; j > anchor + 1 && !anchor_blocked; --j) {
      if (LineFree(ax, ay, cells_[j] % width_, cells_[j] / width_)) {
        next = j;
        break;
      }
    }
    if (next + 1 < cells_.size()) {
      path.push_back(CellCenter(cells_[next] % width_, cells_[next] / width_));
    }
    anchor = next;
  }
  // The exact goal when it was free, else the centre of the free cell found for it.
  int ogx = -1, ogy = -1;
  ToCell(goal, ogx, ogy);
  path.push_back(ogx == gx && ogy == gy ? goal : CellCenter(gx, gy));
  return true;
}

}  // namespace coopnav::perception
