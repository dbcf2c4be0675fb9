#include "global/costmap.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace coopnav::global {
namespace {

constexpr double kInfDistance = 1e20;

// 1-D squared distance transform of f (lower envelope of parabolas), written into d.
void Dt1D(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
          (2.0 * (q - p));
      if (s <= z[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

// The message carries float32 (as ROS does): 0.05f is 0.0500000007. Recover the decimal the map
// file states (7 significant digits) so that cell edges and distances are where users expect.
double DecimalResolution(float resolution) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.7g", static_cast<double>(resolution));
  return std::strtod(text, nullptr);
}

}  // namespace

std::string ValidateGrid(const OccupancyGridMsg& map) {
  if (!(map.resolution_m > 0.0f) || !std::isfinite(map.resolution_m)) {
    return "map resolution must be positive";
  }
  if (map.width == 0 || map.height == 0) return "map is empty";
  if (static_cast<size_t>(map.width) * map.height != map.data.size()) {
    return "map data has " + std::to_string(map.data.size()) + " cells, expected width*height = " +
           std::to_string(static_cast<size_t>(map.width) * map.height);
  }
  if (!IsFinite(map.origin)) return "map origin is not finite";
  return {};
}

uint8_t InflationCost(double distance_m, const CostmapOptions& options) {
  if (distance_m <= 0.0) return kLethalCost;
  if (distance_m <= options.inscribed_radius_m) return kInscribedCost;
  if (distance_m > options.inflation_radius_m) return kFreeCost;
  const double factor =
      std::exp(-options.cost_scaling_factor * (distance_m - options.inscribed_radius_m));
  return static_cast<uint8_t>(static_cast<double>(kMaxNonLethalCost) * factor);
}

std::vector<double> SquaredDistanceTransform(const std::vector<uint8_t>& seed, int width,
                                             int height) {
  assert(seed.size() == static_cast<size_t>(width) * height);
  std::vector<double> grid(seed.size());
  for (size_t i = 0; i < seed.size(); ++i) grid[i] = seed[i] ? 0.0 : kInfDistance;
  const int n = std::max(width, height);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Columns, then rows.
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = grid[static_cast<size_t>(y) * width + x];
    Dt1D(f.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) grid[static_cast<size_t>(y) * width + x] = d[y];
  }
  for (int y = 0; y < height; ++y) {
    double* row = grid.data() + static_cast<size_t>(y) * width;
    std::copy(row, row + width, f.begin());
    Dt1D(f.data(), width, d.data(), v.data(), z.data());
    std::copy(d.begin(), d.begin() + width, row);
  }
  return grid;
}

Costmap::Costmap(const OccupancyGridMsg& map, const CostmapOptions& options)
    : options_(options),
      width_(static_cast<int>(map.width)),
      height_(static_cast<int>(map.height)),
      resolution_m_(DecimalResolution(map.resolution_m)),
      origin_(map.origin),
      cos_origin_(std::cos(map.origin.theta)),
      sin_origin_(std::sin(map.origin.theta)) {
  assert(ValidateGrid(map).empty());
  std::vector<uint8_t> lethal(map.data.size(), 0);
  for (size_t i = 0; i < map.data.size(); ++i) {
    const int8_t v = map.data[i];
    lethal[i] = v < 0 ? options.unknown_is_lethal : v >= options.lethal_threshold;
  }
  const std::vector<double> d2 = SquaredDistanceTransform(lethal, width_, height_);
  static_.resize(map.data.size());
  for (size_t i = 0; i < d2.size(); ++i) {
    static_[i] = lethal[i] ? kLethalCost : InflationCost(std::sqrt(d2[i]) * resolution_m_, options);
  }
  combined_ = static_;
}

Vec2 Costmap::ToGrid(Vec2 p) const {
  const double dx = p.x - origin_.x;
  const double dy = p.y - origin_.y;
  return {(cos_origin_ * dx + sin_origin_ * dy) / resolution_m_,
          (-sin_origin_ * dx + cos_origin_ * dy) / resolution_m_};
}

bool Costmap::WorldToCell(Vec2 p, int& cx, int& cy) const {
  const Vec2 g = ToGrid(p);
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < width_ && g.y < height_)) return false;
  cx = static_cast<int>(g.x);
  cy = static_cast<int>(g.y);
  return InBounds(cx, cy);
}

Vec2 Costmap::CellCenter(int cx, int cy) const {
  const double gx = (cx + 0.5) * resolution_m_;
  const double gy = (cy + 0.5) * resolution_m_;
  return {origin_.x + cos_origin_ * gx - sin_origin_ * gy,
          origin_.y + sin_origin_ * gx + cos_origin_ * gy};
}

void Costmap::Bounds(Vec2& lo, Vec2& hi) const {
  lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  hi = -1.0 * lo;
  const double w = width_ * resolution_m_;
  const double h = height_ * resolution_m_;
  for (const Vec2 corner : {Vec2{0, 0}, Vec2{w, 0}, Vec2{0, h}, Vec2{w, h}}) {
    const Vec2 p{origin_.x + cos_origin_ * corner.x - sin_origin_ * corner.y,
                 origin_.y + sin_origin_ * corner.x + cos_origin_ * corner.y};
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
}

uint8_t Costmap::CostAt(Vec2 p) const {
  int cx = 0;
  int cy = 0;
  if (!WorldToCell(p, cx, cy)) return kLethalCost;
  return combined_[Index(cx, cy)];
}

// Amanatides-Woo traversal: calls visit(cx, cy, fraction_of_segment_in_cell) for every cell the
// segment crosses, in order; stops early when visit returns false. Cells off the map are
// reported with cx/cy out of bounds.
template <typename Visit>
void Costmap::Traverse(Vec2 a, Vec2 b, Visit&& visit) const {
  const Vec2 ga = ToGrid(a);
  const Vec2 gb = ToGrid(b);
  int cx = static_cast<int>(std::floor(ga.x));
  int cy = static_cast<int>(std::floor(ga.y));
  const int end_x = static_cast<int>(std::floor(gb.x));
  const int end_y = static_cast<int>(std::floor(gb.y));
  const double dx = gb.x - ga.x;
  const double dy = gb.y - ga.y;
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double t_delta_x = step_x != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = step_y != 0 ? 1.0 / std::abs(dy) : kInf;
  double t_max_x = step_x > 0   ? (cx + 1 - ga.x) / dx
                   : step_x < 0 ? (ga.x - cx) / -dx
                                : kInf;
  double t_max_y = step_y > 0   ? (cy + 1 - ga.y) / dy
                   : step_y < 0 ? (ga.y - cy) / -dy
                                : kInf;
  double t = 0.0;
  // A segment crosses at most |end - start| + 1 cells per axis.
  const int max_steps = std::abs(end_x - cx) + std::abs(end_y - cy) + 1;
  for (int i = 0; i < max_steps; ++i) {
    const double t_next = std::min({t_max_x, t_max_y, 1.0});
    if (!visit(cx, cy, t_next - t)) return;
    if (t_next >= 1.0) return;
    t = t_next;
    if (t_max_x < t_max_y) {
      cx += step_x;
      t_max_x += t_delta_x;
    } else {
      cy += step_y;
      t_max_y += t_delta_y;
    }
  }
}

bool Costmap::SegmentTraversable(Vec2 a, Vec2 b) const {
  bool ok = true;
  Traverse(a, b, [&](int cx, int cy, double) {
    if (!InBounds(cx, cy) || combined_[Index(cx, cy)] >= kInscribedCost) {
      ok = false;
      return false;
    }
    return true;
  });
  return ok;
}

bool Costmap::SegmentTraversable(Vec2 a, Vec2 b, double* last_valid_fraction) const {
  bool ok = true;
  double t = 0.0;
  Traverse(a, b, [&](int cx, int cy, double fraction) {
    if (!InBounds(cx, cy) || combined_[Index(cx, cy)] >= kInscribedCost) {
      ok = false;
      return false;
    }
    t += fraction;
    return true;
  });
  if (!ok && last_valid_fraction != nullptr) *last_valid_fraction = std::max(0.0, t - 1e-9);
  return ok;
}

double Costmap::SegmentCostIntegral(Vec2 a, Vec2 b) const {
  const double length = (b - a).Norm();
  double integral = 0.0;
  Traverse(a, b, [&](int cx, int cy, double fraction) {
    const uint8_t c = InBounds(cx, cy) ? combined_[Index(cx, cy)] : kLethalCost;
    integral += fraction * std::min<double>(c, kMaxNonLethalCost);
    return true;
  });
  return integral * length / kMaxNonLethalCost;
}

void Costmap::ResetOverlays() { combined_ = static_; }

}  // namespace coopnav::global
