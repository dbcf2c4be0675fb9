#include "tools/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "global/map_io.h"

namespace coopnav::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double DistanceToPolygonBoundary(Vec2 p, const std::vector<Vec2>& poly, Vec2* closest) {
  double best = kInf;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 c = ClosestOnSegment(p, poly[i], poly[(i + 1) % poly.size()]);
    const double d = (c - p).Norm();
    if (d < best) {
      best = d;
      if (closest != nullptr) *closest = c;
    }
  }
  return best;
}

}  // namespace

double RaySegment(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double denom = dir.Cross(e);
  if (std::abs(denom) < 1e-12) return kInf;  // parallel (grazing a wall end-on hits its ends)
  const Vec2 w = a - origin;
  const double t = w.Cross(e) / denom;    // along the ray
  const double u = w.Cross(dir) / denom;  // along the segment
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInf;
  return t;
}

double RayCircle(Vec2 origin, Vec2 dir, Vec2 centre, double radius) {
  const Vec2 m = origin - centre;
  const double c = m.SquaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = m.Dot(dir);
  if (b > 0.0) return kInf;  // moving away
  const double disc = b * b - c;
  if (disc < 0.0) return kInf;
  return -b - std::sqrt(disc);
}

Vec2 ClosestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double len2 = e.SquaredNorm();
  if (len2 <= 0.0) return a;
  const double u = std::clamp((p - a).Dot(e) / len2, 0.0, 1.0);
  return a + u * e;
}

bool PointInPolygon(Vec2 p, const std::vector<Vec2>& poly) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

bool World::Build(const WorldSpec& spec, std::string* error) {
  spec_ = spec;
  polygons_ = spec.polygons;
  for (const Rectangle& r : spec.rectangles) {
    polygons_.push_back({r.min_corner,
                         {r.max_corner.x, r.min_corner.y},
                         r.max_corner,
                         {r.min_corner.x, r.max_corner.y}});
  }
  have_file_map_ = false;
  if (!spec.map_file.empty()) {
    auto loaded = global::LoadMap(spec.map_file);
    if (!loaded.ok()) {
      *error = loaded.error;
      return false;
    }
    file_map_ = std::move(loaded.value);
    if (std::abs(file_map_.origin.theta) > 1e-9) {
      *error = spec.map_file + ": a rotated map origin is not supported by the simulator";
      return false;
    }
    have_file_map_ = true;
  }
  // The daemon's map: the bounds at the scenario's resolution; a cell is occupied when its
  // centre is inside an obstacle or within half a cell of one (thin walls stay walls).
  const double res = spec.resolution_m;
  grid_ = {};
  grid_.header.frame_id = "map";
  grid_.resolution_m = static_cast<float>(res);
  grid_.width = static_cast<uint32_t>(
      std::ceil((spec.max_corner_in_map.x - spec.min_corner_in_map.x) / res - 1e-9));
  grid_.height = static_cast<uint32_t>(
      std::ceil((spec.max_corner_in_map.y - spec.min_corner_in_map.y) / res - 1e-9));
  grid_.origin = {spec.min_corner_in_map.x, spec.min_corner_in_map.y, 0.0};
  grid_.data.assign(static_cast<size_t>(grid_.width) * grid_.height, 0);
  for (uint32_t iy = 0; iy < grid_.height; ++iy) {
    for (uint32_t ix = 0; ix < grid_.width; ++ix) {
      const Vec2 c{grid_.origin.x + (ix + 0.5) * res, grid_.origin.y + (iy + 0.5) * res};
      if (Distance(c, res) <= 0.5 * res)
        grid_.data[static_cast<size_t>(iy) * grid_.width + ix] = 100;
    }
  }
  return true;
}

bool World::MapCellOccupied(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= static_cast<int>(file_map_.width) ||
      iy >= static_cast<int>(file_map_.height)) {
    return false;
  }
  return file_map_.data[static_cast<size_t>(iy) * file_map_.width + ix] >= 65;
}

double World::CastRay(Vec2 origin, Vec2 dir, double max_range_m) const {
  double best = max_range_m;
  for (const auto& poly : polygons_) {
    for (size_t i = 0; i < poly.size(); ++i) {
      best = std::min(best, RaySegment(origin, dir, poly[i], poly[(i + 1) % poly.size()]));
    }
  }
  if (have_file_map_) {
    // March in quarter cells; a hit is the entry into an occupied cell (good to a few cm).
    const double res = file_map_.resolution_m;
    const double step = 0.25 * res;
    for (double t = 0.0; t < best; t += step) {
      const Vec2 p = origin + t * dir;
      const int ix = static_cast<int>(std::floor((p.x - file_map_.origin.x) / res));
      const int iy = static_cast<int>(std::floor((p.y - file_map_.origin.y) / res));
      if (MapCellOccupied(ix, iy)) {
        best = t;
        break;
      }
    }
  }
  return best;
}

double World::Distance(Vec2 p, double max_m, Vec2* closest) const {
  double best = max_m;
  for (const auto& poly : polygons_) {
    Vec2 c;
    const double d = DistanceToPolygonBoundary(p, poly, &c);
    const double signed_d = PointInPolygon(p, poly) ? -d : d;
    if (signed_d < best) {
      best = signed_d;
      if (closest != nullptr) *closest = c;
    }
  }
  if (have_file_map_) {
    const double res = file_map_.resolution_m;
    const int cx = static_cast<int>(std::floor((p.x - file_map_.origin.x) / res));
    const int cy = static_cast<int>(std::floor((p.y - file_map_.origin.y) / res));
    const int reach = static_cast<int>(std::ceil(std::max(0.0, best) / res)) + 1;
    for (int iy = cy - reach; iy <= cy + reach; ++iy) {
      for (int ix = cx - reach; ix <= cx + reach; ++ix) {
        if (!MapCellOccupied(ix, iy)) continue;
        // Closest point of the cell square.
        const double x0 = file_map_.origin.x + ix * res, y0 = file_map_.origin.y + iy * res;
        const Vec2 c{std::clamp(p.x, x0, x0 + res), std::clamp(p.y, y0, y0 + res)};
        const double d = (c - p).Norm();
        if (d < best) {
          best = d;
          if (closest != nullptr) *closest = c;
        }
      }
    }
  }
  return best;
}

bool World::Blocked(Vec2 p) const {
  if (p.x < spec_.min_corner_in_map.x || p.y < spec_.min_corner_in_map.y ||
      p.x > spec_.max_corner_in_map.x || p.y > spec_.max_corner_in_map.y) {
    return true;
  }
  return Distance(p, 1e-6) <= 0.0;
}

report::WorldGeometry World::Geometry() const {
  report::WorldGeometry g;
  g.min_corner_in_map = spec_.min_corner_in_map;
  g.max_corner_in_map = spec_.max_corner_in_map;
  for (const auto& poly : polygons_) g.obstacles.push_back({poly});
  if (have_file_map_) {
    // Occupied cells of the map file as squares (only those inside the bounds).
    const double res = file_map_.resolution_m;
    for (uint32_t iy = 0; iy < file_map_.height; ++iy) {
      for (uint32_t ix = 0; ix < file_map_.width; ++ix) {
        if (!MapCellOccupied(static_cast<int>(ix), static_cast<int>(iy))) continue;
        const double x0 = file_map_.origin.x + ix * res, y0 = file_map_.origin.y + iy * res;
        if (x0 < spec_.min_corner_in_map.x || y0 < spec_.min_corner_in_map.y ||
            x0 > spec_.max_corner_in_map.x || y0 > spec_.max_corner_in_map.y) {
          continue;
        }
        g.obstacles.push_back({{{x0, y0}, {x0 + res, y0}, {x0 + res, y0 + res}, {x0, y0 + res}}});
      }
    }
  }
  return g;
}

}  // namespace coopnav::sim
