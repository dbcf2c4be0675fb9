#include "planner/social/footprint.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace coopnav::planner::social {

RobotFootprint RobotFootprint::Circle(double radius_m) {
  RobotFootprint f;
  f.radius_m_ = radius_m;
  f.circumscribed_radius_m_ = radius_m;
  return f;
}

RobotFootprint RobotFootprint::Polygon(std::vector<Vec2> vertices_in_robot_frame) {
  if (vertices_in_robot_frame.size() < 3) std::abort();
  RobotFootprint f;
  f.vertices_ = std::move(vertices_in_robot_frame);
  for (const Vec2& v : f.vertices_) {
    f.circumscribed_radius_m_ = std::max(f.circumscribed_radius_m_, v.Norm());
  }
  return f;
}

double PolygonSignedDistance(const std::vector<Vec2>& polygon, Vec2 q, Vec2* gradient) {
  const size_t n = polygon.size();
  double best_sq = std::numeric_limits<double>::infinity();
  Vec2 best_closest;
  Vec2 best_edge_normal;  // outward for a counter-clockwise polygon; sign fixed below
  bool inside = false;
  double signed_area2 = 0.0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[j];
    const Vec2 b = polygon[i];
    signed_area2 += a.Cross(b);
    // Even-odd crossing test on the horizontal ray from q.
    if ((a.y > q.y) != (b.y > q.y)) {
      const double x_cross = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (q.x < x_cross) inside = !inside;
    }
    const Vec2 ab = b - a;
    const double len_sq = ab.SquaredNorm();
    double t = len_sq > 0.0 ? (q - a).Dot(ab) / len_sq : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 closest = a + t * ab;
    const double dist_sq = (q - closest).SquaredNorm();
    if (dist_sq < best_sq) {
      best_sq = dist_sq;
      best_closest = closest;
      const double len = std::sqrt(len_sq);
      best_edge_normal = len > 0.0 ? Vec2{ab.y / len, -ab.x / len} : Vec2{0.0, 0.0};
    }
  }
  const double dist = std::sqrt(best_sq);
  const double sign = inside ? -1.0 : 1.0;
  if (gradient != nullptr) {
    if (dist > 1e-12) {
      *gradient = (sign / dist) * (q - best_closest);
    } else {
      // On the boundary: the outward edge normal (orientation from the polygon's signed area).
      *gradient = (signed_area2 >= 0.0 ? 1.0 : -1.0) * best_edge_normal;
    }
  }
  return sign * dist;
}

double RobotFootprint::SignedDistance(const double* pose, Vec2 point, double* d_pose,
                                      double* d_point) const {
  const double dx = point.x - pose[0];
  const double dy = point.y - pose[1];
  if (is_circle()) {
    const double n = std::sqrt(dx * dx + dy * dy);
    double gx = 0.0;
    double gy = 0.0;
    if (n > 1e-12) {
      gx = dx / n;
      gy = dy / n;
    }
    if (d_pose != nullptr) {
      d_pose[0] = -gx;
      d_pose[1] = -gy;
      d_pose[2] = 0.0;
    }
    if (d_point != nullptr) {
      d_point[0] = gx;
      d_point[1] = gy;
    }
    return n - radius_m_;
  }
  // q = R(theta)^T (point - position): the point in the robot frame.
  const double c = std::cos(pose[2]);
  const double s = std::sin(pose[2]);
  const Vec2 q{c * dx + s * dy, -s * dx + c * dy};
  Vec2 g;
  const double d = PolygonSignedDistance(vertices_, q, &g);
  // d/d point = R g; d/d position = -R g; d/d theta = g . dq/dtheta = g . (q.y, -q.x).
  const double gmx = c * g.x - s * g.y;
  const double gmy = s * g.x + c * g.y;
  if (d_pose != nullptr) {
    d_pose[0] = -gmx;
    d_pose[1] = -gmy;
    d_pose[2] = g.x * q.y - g.y * q.x;
  }
  if (d_point != nullptr) {
    d_point[0] = gmx;
    d_point[1] = gmy;
  }
  return d;
}

}  // namespace coopnav::planner::social
