// Test helper: a 2-D laser simulator over circles (people) and segments (walls, boxes).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"

namespace coopnav::perception::testing {

struct Circle {
  Vec2 c;
  double r;
};
struct Segment {
  Vec2 a, b;
};

struct World {
  std::vector<Circle> circles;
  std::vector<Segment> segments;
  void AddBox(double x0, double y0, double x1, double y1) {
    segments.push_back({{x0, y0}, {x1, y0}});
    segments.push_back({{x1, y0}, {x1, y1}});
    segments.push_back({{x1, y1}, {x0, y1}});
    segments.push_back({{x0, y1}, {x0, y0}});
  }
};

inline double RayHit(Vec2 o, Vec2 d, const World& w) {
  double best = std::numeric_limits<double>::infinity();
  for (const Circle& c : w.circles) {
    const Vec2 oc = o - c.c;
    const double b = oc.Dot(d);
    const double disc = b * b - (oc.SquaredNorm() - c.r * c.r);
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0 && t < best) best = t;
  }
  for (const Segment& s : w.segments) {
    const Vec2 e = s.b - s.a;
    const double den = d.Cross(e);
    if (std::abs(den) < 1e-12) continue;
    const Vec2 ao = s.a - o;
    const double t = ao.Cross(e) / den;
    const double u = ao.Cross(d) / den;
    if (t > 0 && u >= 0 && u <= 1 && t < best) best = t;
  }
  return best;
}

// A scan from the laser at `laser_in_map` (already including the mount pose), n beams over
// 270 degrees, range_max 20 m (no return: +inf).
inline LaserScanMsg SimulateScan(const Pose2D& laser_in_map, const World& w, int n, Time stamp,
                                 double fov_rad = 1.5 * std::numbers::pi) {
  LaserScanMsg s;
  s.header.stamp = stamp;
  s.header.frame_id = "laser";
  s.angle_min_rad = static_cast<float>(-0.5 * fov_rad);
  s.angle_increment_rad = static_cast<float>(fov_rad / (n - 1));
  s.angle_max_rad = static_cast<float>(0.5 * fov_rad);
  s.range_min_m = 0.05f;
  s.range_max_m = 20.0f;
  s.ranges_m.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = laser_in_map.theta + static_cast<double>(s.angle_min_rad) +
                     i * static_cast<double>(s.angle_increment_rad);
    const double r = RayHit(laser_in_map.Position(), {std::cos(a), std::sin(a)}, w);
    s.ranges_m[static_cast<size_t>(i)] =
        r > 20.0 ? std::numeric_limits<float>::infinity() : static_cast<float>(r);
  }
  return s;
}

}  // namespace coopnav::perception::testing
