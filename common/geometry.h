// Plain geometry value types shared by every component. Units are in the field names' suffixes
// only where a name alone would be ambiguous; all lengths are metres, angles radians, times
// seconds, in the frame the owning message states (the map frame unless said otherwise).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace coopnav {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double k) { return {k * a.x, k * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
  constexpr double Dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double Cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double SquaredNorm() const { return x * x + y * y; }
  double Norm() const { return std::hypot(x, y); }
};

// A planar pose: position and heading (yaw about +z).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  constexpr Vec2 Position() const { return {x, y}; }
  friend constexpr bool operator==(const Pose2D&, const Pose2D&) = default;
};

// A planar velocity. For a robot, expressed in its own base frame (vx forward, vy left); for a
// tracked human, in the map frame. The owning struct says which.
struct Twist2D {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;

  friend constexpr bool operator==(const Twist2D&, const Twist2D&) = default;
};

// Wraps an angle to (-pi, pi].
inline double NormalizeAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

// Yaw of a unit quaternion (x, y, z, w), ignoring roll and pitch.
inline double YawFromQuaternion(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

inline Quaternion QuaternionFromYaw(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

// Composes a with b: the pose b expressed in a's frame, returned in a's parent frame.
inline Pose2D Compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, NormalizeAngle(a.theta + b.theta)};
}

inline bool IsFinite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}
inline bool IsFinite(const Twist2D& t) {
  return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.omega);
}
inline bool IsFinite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// The point of a polyline nearest to p (the single point if it has one; p if it is empty).
inline Vec2 NearestPointOnPolyline(std::span<const Vec2> polyline, Vec2 p) {
  if (polyline.empty()) return p;
  Vec2 best = polyline.front();
  double best_d2 = (best - p).SquaredNorm();
  for (size_t k = 1; k < polyline.size(); ++k) {
    const Vec2 a = polyline[k - 1];
    const Vec2 ab = polyline[k] - a;
    const double len2 = ab.SquaredNorm();
    const double f = len2 > 1e-12 ? std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + f * ab;
    const double d2 = (q - p).SquaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

}  // namespace coopnav
