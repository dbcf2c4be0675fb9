// A polyline parameterised by arc length: the humans' global paths and the paths they adopt
// from proposals.
#pragma once

#include <vector>

#include "common/geometry.h"

namespace coopnav::sim {

class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Vec2> points);

  bool empty() const { return points_.empty(); }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  const std::vector<Vec2>& points() const { return points_; }
  // Point at arc length s (clamped to [0, length]).
  Vec2 At(double s) const;
  // Unit tangent at s (the last segment's beyond the end; +x for a single point).
  Vec2 Tangent(double s) const;
  // Arc length of the point of the polyline closest to p, searched within [s_min, s_max].
  double Project(Vec2 p, double s_min = 0.0, double s_max = 1e18) const;
  // Signed lateral offset of p from the polyline at arc length s (positive = left of travel).
  double Lateral(Vec2 p, double s) const;

 private:
  size_t Segment(double s) const;
  std::vector<Vec2> points_;
  std::vector<double> s_;  // cumulative arc length at each point
};

}  // namespace coopnav::sim
