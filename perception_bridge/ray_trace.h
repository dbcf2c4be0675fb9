// 2-D grid ray traversal (Amanatides & Woo): the cells a segment passes through, in order, from
// the start point's cell up to but not including the end point's cell (OcTree::computeRayKeys's
// convention, so the end cell can be marked a hit separately). Coordinates are in cell units
// (metres / resolution); cell (i, j) spans [i, i + 1) x [j, j + 1). Visits exactly
// |di| + |dj| cells, each a 4-neighbour of the previous one.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace coopnav::perception {

template <typename Visit>
void TraceRayCells(double gx0, double gy0, double gx1, double gy1, Visit&& visit) {
  int64_t cx = static_cast<int64_t>(std::floor(gx0));
  int64_t cy = static_cast<int64_t>(std::floor(gy0));
  const int64_t ex = static_cast<int64_t>(std::floor(gx1));
  const int64_t ey = static_cast<int64_t>(std::floor(gy1));
  const double dx = gx1 - gx0, dy = gy1 - gy0;
  const int64_t sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double tmax_x = dx != 0 ? (static_cast<double>(cx + (sx > 0 ? 1 : 0)) - gx0) / dx : kInf;
  double tmax_y = dy != 0 ? (static_cast<double>(cy + (sy > 0 ? 1 : 0)) - gy0) / dy : kInf;
  const double tdelta_x = dx != 0 ? static_cast<double>(sx) / dx : kInf;
  const double tdelta_y = dy != 0 ? static_cast<double>(sy) / dy : kInf;
  const int64_t steps = std::abs(ex - cx) + std::abs(ey - cy);
  for (int64_t n = 0; n < steps; ++n) {
    visit(cx, cy);
    // The step count fixes the end cell; the comparison only orders x and y steps.
    if (tmax_x < tmax_y) {
      cx += sx;
      tmax_x += tdelta_x;
    } else {
      cy += sy;
      tmax_y += tdelta_y;
    }
  }
}

}  // namespace coopnav::perception
