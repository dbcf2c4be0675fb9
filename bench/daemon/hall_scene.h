// The hall both daemon process benchmarks drive a real coopnavd in: a 20 x 10 m room with
// walls on its border, and the laser's range to the walls or the nearest person in it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"

namespace coopnav::bench_hall {

constexpr double kX0 = -2.0, kX1 = 18.0, kY0 = -5.0, kY1 = 5.0;

inline OccupancyGridMsg HallMap() {
  OccupancyGridMsg m;
  m.header.frame_id = "map";
  m.resolution_m = 0.05f;
  m.width = static_cast<uint32_t>(std::lround((kX1 - kX0) / 0.05));
  m.height = static_cast<uint32_t>(std::lround((kY1 - kY0) / 0.05));
  m.origin = {kX0, kY0, 0.0};
  m.data.assign(static_cast<size_t>(m.width) * m.height, 0);
  for (uint32_t x = 0; x < m.width; ++x) m.data[x] = m.data[(m.height - 1) * m.width + x] = 100;
  for (uint32_t y = 0; y < m.height; ++y)
    m.data[y * m.width] = m.data[y * m.width + m.width - 1] = 100;
  return m;
}

// Range along a beam to the walls or the nearest person (discs of radius 0.3 m); beyond 10 m
// nothing is seen (+inf, as a laser reports no return).
inline float HallRange(Vec2 from, double angle, const std::vector<Vec2>& people) {
  const double c = std::cos(angle), s = std::sin(angle);
  double d = 1e9;
  if (c > 1e-9) d = std::min(d, (kX1 - from.x) / c);
  if (c < -1e-9) d = std::min(d, (kX0 - from.x) / c);
  if (s > 1e-9) d = std::min(d, (kY1 - from.y) / s);
  if (s < -1e-9) d = std::min(d, (kY0 - from.y) / s);
  for (const Vec2& h : people) {
    const double ahead = (h.x - from.x) * c + (h.y - from.y) * s;
    const double off2 = (h - from).SquaredNorm() - ahead * ahead;
    if (ahead > 0 && off2 < 0.09) d = std::min(d, ahead - std::sqrt(0.09 - off2));
  }
  return d > 10.0 ? INFINITY : static_cast<float>(d);
}

}  // namespace coopnav::bench_hall
