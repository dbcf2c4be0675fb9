#include "global/path_utils.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coopnav::global {

double PolylineLength(std::span<const Vec2> points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).Norm();
  return length;
}

double PolylineLength(std::span<const Pose2D> poses) {
  double length = 0.0;
  for (size_t i = 1; i < poses.size(); ++i) {
    length += (poses[i].Position() - poses[i - 1].Position()).Norm();
  }
  return length;
}

double PathObjective(const Costmap& costmap, std::span<const Vec2> points, double cost_weight) {
  double total = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    if (!costmap.SegmentTraversable(points[i - 1], points[i])) {
      return std::numeric_limits<double>::infinity();
    }
    total += (points[i] - points[i - 1]).Norm() +
             cost_weight * costmap.SegmentCostIntegral(points[i - 1], points[i]);
  }
  return total;
}

std::vector<Pose2D> ResamplePath(std::span<const Vec2> points, double spacing_m,
                                 double final_heading, const Costmap* costmap) {
  std::vector<Pose2D> out;
  if (points.empty()) return out;
  // Samples with the index of the polyline segment [k, k+1] each lies on.
  std::vector<Vec2> samples{points.front()};
  std::vector<size_t> segment{0};
  double carried = 0.0;  // arc length since the last emitted sample
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1];
    const Vec2 b = points[i];
    const double seg = (b - a).Norm();
    if (seg <= 0.0) continue;
    double s = spacing_m - carried;  // position along this segment of the next sample
    while (s < seg - 1e-9) {
      samples.push_back(a + (s / seg) * (b - a));
      segment.push_back(i - 1);
      s += spacing_m;
    }
    carried = seg - (s - spacing_m);
  }
  if (points.size() > 1 && (samples.back() - points.back()).Norm() > 1e-9) {
    samples.push_back(points.back());
    segment.push_back(points.size() - 1);
  }
  std::vector<Vec2> kept{samples.front()};
  for (size_t i = 1; i < samples.size(); ++i) {
    if (costmap != nullptr && segment[i] > segment[i - 1] &&
        !costmap->SegmentTraversable(samples[i - 1], samples[i])) {
      for (size_t k = segment[i - 1] + 1; k <= segment[i] && k < points.size(); ++k) {
        if ((points[k] - kept.back()).Norm() > 1e-9) kept.push_back(points[k]);
      }
    }
    if ((samples[i] - kept.back()).Norm() > 1e-9 || i + 1 == samples.size()) {
      kept.push_back(samples[i]);
    }
  }
  out.reserve(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    double heading = final_heading;
    if (i + 1 < kept.size()) {
      const Vec2 d = kept[i + 1] - kept[i];
      heading = std::atan2(d.y, d.x);
    }
    out.push_back({kept[i].x, kept[i].y, NormalizeAngle(heading)});
  }
  return out;
}

namespace {
double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.SquaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).Norm();
}
}  // namespace

double DistanceToPath(Vec2 p, std::span<const Pose2D> path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  if (path.size() == 1) return (p - path[0].Position()).Norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < path.size(); ++i) {
    best = std::min(best, PointSegmentDistance(p, path[i - 1].Position(), path[i].Position()));
  }
  return best;
}

size_t ClosestSegment(Vec2 p, std::span<const Pose2D> path) {
  size_t best_index = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < path.size(); ++i) {
    const double d = PointSegmentDistance(p, path[i - 1].Position(), path[i].Position());
    if (d < best) {
      best = d;
      best_index = i - 1;
    }
  }
  return best_index;
}

bool IsPathBlocked(const Costmap& costmap, std::span<const Pose2D> path, size_t from_index) {
  if (from_index >= path.size()) return false;
  if (path.size() - from_index == 1) return !costmap.IsTraversable(path[from_index].Position());
  for (size_t i = from_index + 1; i < path.size(); ++i) {
    if (!costmap.SegmentTraversable(path[i - 1].Position(), path[i].Position())) return true;
  }
  return false;
}

PathMsg ToPathMsg(std::span<const Pose2D> path, const Header& header) {
  PathMsg msg;
  msg.header = header;
  msg.poses.reserve(path.size());
  for (const Pose2D& pose : path) msg.poses.push_back({header, pose});
  return msg;
}

}  // namespace coopnav::global
