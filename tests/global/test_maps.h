// Occupancy grids generated in code for the global planner's tests and benchmark: a corridor
// with doors, an office of rooms, a maze, a map whose goal is sealed off, a hallway.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "common/messages.h"

namespace coopnav::global::testing {

class GridBuilder {
 public:
  GridBuilder(double width_m, double height_m, double resolution_m) {
    grid_.header.frame_id = "map";
    grid_.resolution_m = static_cast<float>(resolution_m);
    grid_.width = static_cast<uint32_t>(std::lround(width_m / resolution_m));
    grid_.height = static_cast<uint32_t>(std::lround(height_m / resolution_m));
    grid_.data.assign(static_cast<size_t>(grid_.width) * grid_.height, 0);
  }
  // Sets every cell whose centre lies in [x0, x1] x [y0, y1] (metres) to value.
  GridBuilder& Rect(double x0, double y0, double x1, double y1, int8_t value = 100) {
    const double r = grid_.resolution_m;
    for (uint32_t cy = 0; cy < grid_.height; ++cy) {
      const double y = (cy + 0.5) * r;
      if (y < std::min(y0, y1) || y > std::max(y0, y1)) continue;
      for (uint32_t cx = 0; cx < grid_.width; ++cx) {
        const double x = (cx + 0.5) * r;
        if (x < std::min(x0, x1) || x > std::max(x0, x1)) continue;
        grid_.data[static_cast<size_t>(cy) * grid_.width + cx] = value;
      }
    }
    return *this;
  }
  // A border wall of the given thickness around the whole map.
  GridBuilder& Border(double thickness_m) {
    const double w = grid_.width * grid_.resolution_m;
    const double h = grid_.height * grid_.resolution_m;
    Rect(0, 0, w, thickness_m);
    Rect(0, h - thickness_m, w, h);
    Rect(0, 0, thickness_m, h);
    Rect(w - thickness_m, 0, w, h);
    return *this;
  }
  // Horizontal wall from x0 to x1 at y, with door gaps given as (centre x, width).
  GridBuilder& HWall(double x0, double x1, double y, double t,
                     std::vector<std::pair<double, double>> doors = {}) {
    Rect(x0, y - t / 2, x1, y + t / 2);
    for (auto [c, w] : doors) Rect(c - w / 2, y - t, c + w / 2, y + t, 0);
    return *this;
  }
  GridBuilder& VWall(double y0, double y1, double x, double t,
                     std::vector<std::pair<double, double>> doors = {}) {
    Rect(x - t / 2, y0, x + t / 2, y1);
    for (auto [c, w] : doors) Rect(x - t, c - w / 2, x + t, c + w / 2, 0);
    return *this;
  }
  OccupancyGridMsg Build() const { return grid_; }

 private:
  OccupancyGridMsg grid_;
};

// 20 x 6 m corridor cut by three cross walls whose doors alternate between top and bottom.
inline OccupancyGridMsg CorridorWithDoors(double resolution_m = 0.05) {
  GridBuilder b(20.0, 6.0, resolution_m);
  b.Border(0.2);
  b.VWall(0, 6, 5.0, 0.2, {{4.8, 1.2}});
  b.VWall(0, 6, 10.0, 0.2, {{1.2, 1.2}});
  b.VWall(0, 6, 15.0, 0.2, {{4.8, 1.2}});
  return b.Build();
}

// An office: a ring of 2.5 m corridors plus a central cross, four blocks of 4 x 2 rooms, each
// room's door on its corridor side, and doors between some neighbouring rooms (so there are
// several ways round). `size_m` is the side of the square map (50 m for the benchmark).
inline OccupancyGridMsg Office(double size_m = 50.0, double resolution_m = 0.05) {
  GridBuilder b(size_m, size_m, resolution_m);
  const double t = 0.15;        // wall thickness
  const double corridor = 2.5;  // corridor width
  const double door = 1.2;
  b.Border(0.5);
  const double mid = size_m / 2;
  // Blocks between corridors: [lo, hi] along each axis.
  const double block_lo[2] = {0.5 + corridor, mid + corridor / 2};
  const double block_hi[2] = {mid - corridor / 2, size_m - 0.5 - corridor};
  for (int bx = 0; bx < 2; ++bx) {
    for (int by = 0; by < 2; ++by) {
      const double x0 = block_lo[bx], x1 = block_hi[bx];
      const double y0 = block_lo[by], y1 = block_hi[by];
      const double ym = 0.5 * (y0 + y1);
      const int columns = 4;
      const double room_w = (x1 - x0) / columns;
      // Outer walls of the block, with one door per room on the corridor side.
      std::vector<std::pair<double, double>> bottom_doors, top_doors;
      for (int c = 0; c < columns; ++c) {
        const double cx = x0 + (c + 0.5) * room_w;
        bottom_doors.push_back({cx, door});
        top_doors.push_back({cx, door});
      }
      b.HWall(x0, x1, y0, t, bottom_doors);
      b.HWall(x0, x1, y1, t, top_doors);
      b.VWall(y0, y1, x0, t);
      b.VWall(y0, y1, x1, t);
      b.HWall(x0, x1, ym, t);  // splits the block into a bottom and a top row of rooms
      for (int c = 1; c < columns; ++c) {
        const double x = x0 + c * room_w;
        // Every other partition has a connecting door in each row.
        std::vector<std::pair<double, double>> doors;
        if ((c + bx + by) % 2 == 1) {
          doors = {{0.5 * (y0 + ym), door}, {0.5 * (ym + y1), door}};
        }
        b.VWall(y0, y1, x, t, doors);
      }
    }
  }
  return b.Build();
}

// A perfect maze of cells x cells rooms of `cell_m`, carved by a seeded depth-first search.
inline OccupancyGridMsg Maze(int cells = 8, double cell_m = 2.0, uint32_t seed = 7,
                             double resolution_m = 0.05) {
  const double size = cells * cell_m;
  GridBuilder b(size, size, resolution_m);
  const double t = 0.15;
  // Walls: start with all, remove those carved.
  std::vector<bool> east(cells * cells, true), north(cells * cells, true), seen(cells * cells);
  std::mt19937 rng(seed);
  std::vector<int> stack{0};
  seen[0] = true;
  while (!stack.empty()) {
    const int c = stack.back();
    const int x = c % cells, y = c / cells;
    std::vector<int> options;
    if (x + 1 < cells && !seen[c + 1]) options.push_back(0);
    if (x > 0 && !seen[c - 1]) options.push_back(1);
    if (y + 1 < cells && !seen[c + cells]) options.push_back(2);
    if (y > 0 && !seen[c - cells]) options.push_back(3);
    if (options.empty()) {
      stack.pop_back();
      continue;
    }
    const int dir = options[rng() % options.size()];
    int n = c;
    if (dir == 0) { east[c] = false; n = c + 1; }
    if (dir == 1) { east[c - 1] = false; n = c - 1; }
    if (dir == 2) { north[c] = false; n = c + cells; }
    if (dir == 3) { north[c - cells] = false; n = c - cells; }
    seen[n] = true;
    stack.push_back(n);
  }
  b.Border(t);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const int c = y * cells + x;
      if (x + 1 < cells && east[c]) {
        b.VWall(y * cell_m - t / 2, (y + 1) * cell_m + t / 2, (x + 1) * cell_m, t);
      }
      if (y + 1 < cells && north[c]) {
        b.HWall(x * cell_m - t / 2, (x + 1) * cell_m + t / 2, (y + 1) * cell_m, t);
      }
    }
  }
  return b.Build();
}

// 12 x 8 m: an open area and, on the right, a closed room (no door): goals in it are unreachable.
inline OccupancyGridMsg SealedRoom(double resolution_m = 0.05) {
  GridBuilder b(12.0, 8.0, resolution_m);
  b.Border(0.2);
  b.VWall(0, 8, 8.0, 0.2);
  return b.Build();
}

// A straight hallway, `width_m` wide and 16 m long, walls 0.2 m.
inline OccupancyGridMsg Hallway(double width_m = 4.0, double resolution_m = 0.05) {
  GridBuilder b(16.0, width_m + 0.4, resolution_m);
  b.Border(0.2);
  return b.Build();
}

}  // namespace coopnav::global::testing
