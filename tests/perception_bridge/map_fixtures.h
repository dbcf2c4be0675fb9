// Test helper: hand-made occupancy grids (corridors, rooms, open space).
#pragma once

#include <functional>

#include "common/messages.h"

namespace coopnav::perception::testing {

// A grid of w x h metres at `res` with cells marked by `is_wall(x, y)` (cell centres, map frame).
inline OccupancyGridMsg MakeGrid(double w, double h, double res,
                                 const std::function<bool(double, double)>& is_wall) {
  OccupancyGridMsg g;
  g.resolution_m = static_cast<float>(res);
  g.width = static_cast<uint32_t>(w / res + 0.5);
  g.height = static_cast<uint32_t>(h / res + 0.5);
  g.origin = {0.0, 0.0, 0.0};
  g.data.resize(static_cast<size_t>(g.width) * g.height);
  for (uint32_t iy = 0; iy < g.height; ++iy) {
    for (uint32_t ix = 0; ix < g.width; ++ix) {
      const double x = (ix + 0.5) * res, y = (iy + 0.5) * res;
      g.data[static_cast<size_t>(iy) * g.width + ix] = is_wall(x, y) ? 100 : 0;
    }
  }
  return g;
}

// 20 x 10 m, a 2 m wide corridor along x between y = 4 and y = 6.
inline OccupancyGridMsg StraightCorridor() {
  return MakeGrid(20.0, 10.0, 0.05, [](double, double y) { return y < 4.0 || y > 6.0; });
}

// 20 x 20 m of open floor with a border wall.
inline OccupancyGridMsg OpenSpace() {
  return MakeGrid(20.0, 20.0, 0.05,
                  [](double x, double y) { return x < 0.1 || y < 0.1 || x > 19.9 || y > 19.9; });
}

// An L: corridor y in [4, 6] for x in [0, 12], then up x in [10, 12] for y in [4, 10].
inline OccupancyGridMsg LCorridor() {
  return MakeGrid(14.0, 12.0, 0.05, [](double x, double y) {
    const bool horizontal = y >= 4.0 && y <= 6.0 && x <= 12.0;
    const bool vertical = x >= 10.0 && x <= 12.0 && y >= 4.0 && y <= 10.0;
    return !(horizontal || vertical);
  });
}

}  // namespace coopnav::perception::testing
