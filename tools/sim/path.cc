#include "tools/sim/path.h"

#include <algorithm>

namespace coopnav::sim {

Polyline::Polyline(std::vector<Vec2> points) : points_(std::move(points)) {
  // Drop repeated points (zero-length segments have no tangent).
  std::vector<Vec2> unique;
  for (const Vec2& p : points_) {
    if (unique.empty() || (p - unique.back()).Norm() > 1e-9) unique.push_back(p);
  }
  points_ = std::move(unique);
  s_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i)
    s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).Norm();
}

size_t Polyline::Segment(double s) const {
  if (points_.size() < 2) return 0;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(1, it - s_.begin()));
  return std::min(i, points_.size() - 1) - 1;
}

Vec2 Polyline::At(double s) const {
  if (points_.empty()) return {};
  if (points_.size() == 1) return points_[0];
  s = std::clamp(s, 0.0, length());
  const size_t i = Segment(s);
  const double len = s_[i + 1] - s_[i];
  const double u = len > 0.0 ? (s - s_[i]) / len : 0.0;
  return points_[i] + u * (points_[i + 1] - points_[i]);
}

Vec2 Polyline::Tangent(double s) const {
  if (points_.size() < 2) return {1.0, 0.0};
  const size_t i = Segment(std::clamp(s, 0.0, length()));
  const Vec2 d = points_[i + 1] - points_[i];
  return (1.0 / d.Norm()) * d;
}

double Polyline::Project(Vec2 p, double s_min, double s_max) const {
  if (points_.size() < 2) return 0.0;
  double best_s = std::clamp(s_min, 0.0, length());
  double best_d = (At(best_s) - p).SquaredNorm();
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    if (s_[i + 1] < s_min || s_[i] > s_max) continue;
    const Vec2 a = points_[i], e = points_[i + 1] - points_[i];
    const double len2 = e.SquaredNorm();
    double u = std::clamp((p - a).Dot(e) / len2, 0.0, 1.0);
    double s = s_[i] + u * (s_[i + 1] - s_[i]);
    s = std::clamp(s, s_min, s_max);
    const double d = (At(s) - p).SquaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = s;
    }
  }
  return best_s;
}

double Polyline::Lateral(Vec2 p, double s) const { return Tangent(s).Cross(p - At(s)); }

}  // namespace coopnav::sim
