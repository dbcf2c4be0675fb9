// The robot's footprint and the signed distance from it to a point, with gradients. Used by the
// robot obstacle term (point obstacles) and the human-robot safety term (human centre, minus the
// human's radius, gives the surface distance between footprint and human disc; paper §3.2).
//
// Signed distance: positive outside the footprint (distance to its boundary), negative inside
// (minus the distance to the boundary), so terms keep a gradient that pushes a point out even
// after an overlap.
//   circle of radius r:   d = |q - p| - r
//   polygon:              q expressed in the robot frame, d = +-min over edges of the distance to
//                         the edge, '-' when q is inside (even-odd rule).
#pragma once

#include <vector>

#include "common/geometry.h"

namespace coopnav::planner::social {

class RobotFootprint {
 public:
  // A disc centred on the robot's reference point.
  static RobotFootprint Circle(double radius_m);
  // A simple polygon (at least 3 vertices, in order, in the robot frame: x forward, y left).
  // Aborts on fewer than 3 vertices (a programmer error: the options reader checks it).
  static RobotFootprint Polygon(std::vector<Vec2> vertices_in_robot_frame);

  bool is_circle() const { return vertices_.empty(); }
  // The radius of the smallest disc about the reference point that holds the footprint; the
  // disc used where a term needs a disc robot (time to collision).
  double circumscribed_radius_m() const { return circumscribed_radius_m_; }
  const std::vector<Vec2>& vertices() const { return vertices_; }

  // Signed distance from the footprint at `pose` (x, y, theta) to `point`, both in the map
  // frame. Writes d/d pose (3) into d_pose and d/d point (2) into d_point when they are not
  // null. Where the distance has no gradient (point exactly at the circle's centre or on the
  // polygon's medial axis / boundary) a valid one-sided gradient or zero is written. Never
  // allocates.
  double SignedDistance(const double* pose, Vec2 point, double* d_pose, double* d_point) const;

 private:
  RobotFootprint() = default;

  double radius_m_ = 0.0;
  double circumscribed_radius_m_ = 0.0;
  std::vector<Vec2> vertices_;
};

// Signed distance from a simple polygon to point q (same frame), negative inside, and its
// gradient with respect to q. Exposed for tests.
double PolygonSignedDistance(const std::vector<Vec2>& polygon, Vec2 q, Vec2* gradient);

}  // namespace coopnav::planner::social
