#include "perception_bridge/local_obstacles.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "perception_bridge/obstacle_map.h"

namespace coopnav::perception {

void LocalObstacles::Build(const ObstacleMap& map, Vec2 center, double half_size_m, Time stamp) {
  const double res = map.resolution_m();
  const int n = std::max(1, static_cast<int>(std::lround(2.0 * half_size_m / res)));
  // Snap to the octree's voxel grid so every window cell is exactly one voxel.
  const Vec2 origin{std::floor((center.x - half_size_m) / res + 0.5) * res,
                    std::floor((center.y - half_size_m) / res + 0.5) * res};
  map.RasterizeWindow(origin, n, n, occupied_);
  stamp_ = stamp;
  origin_ = origin;
  nx_ = n;
  ny_ = n;
  res_ = res;
  ComputeFeatureTransform();
}

void LocalObstacles::BuildFromGrid(const std::vector<uint8_t>& occupied, int nx, int ny,
                                   double resolution_m, Vec2 origin, Time stamp) {
  assert(nx > 0 && ny > 0 && occupied.size() == static_cast<size_t>(nx) * ny);
  occupied_ = occupied;
  stamp_ = stamp;
  origin_ = origin;
  nx_ = nx;
  ny_ = ny;
  res_ = resolution_m;
  ComputeFeatureTransform();
}

// Exact Euclidean feature transform in two separable passes (Felzenszwalb & Huttenlocher):
// per column, the nearest obstacle row; per row, the lower envelope of the parabolas
// (x - x')^2 + dy(x')^2, remembering which obstacle each parabola stands for.
void LocalObstacles::ComputeFeatureTransform() {
  const int nx = nx_, ny = ny_;
  const size_t cells = static_cast<size_t>(nx) * ny;
  nearest_.assign(cells, -1);
  col_nearest_row_.assign(cells, -1);
  points_.clear();
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      if (occupied_[static_cast<size_t>(iy) * nx + ix]) {
        points_.push_back({origin_.x + (ix + 0.5) * res_, origin_.y + (iy + 0.5) * res_});
      }
    }
  }
  if (points_.empty()) return;

  // Pass 1: per column, nearest obstacle row (two sweeps).
  for (int ix = 0; ix < nx; ++ix) {
    int last = -1;
    for (int iy = 0; iy < ny; ++iy) {
      if (occupied_[static_cast<size_t>(iy) * nx + ix]) last = iy;
      col_nearest_row_[static_cast<size_t>(iy) * nx + ix] = last;
    }
    last = -1;
    for (int iy = ny - 1; iy >= 0; --iy) {
      const size_t c = static_cast<size_t>(iy) * nx + ix;
      if (occupied_[c]) last = iy;
      const int up = col_nearest_row_[c];
      if (last >= 0 && (up < 0 || last - iy < iy - up)) col_nearest_row_[c] = last;
    }
  }

  // Pass 2: per row, lower envelope over columns that have an obstacle somewhere.
  env_v_.resize(static_cast<size_t>(nx));
  env_z_.resize(static_cast<size_t>(nx) + 1);
  for (int iy = 0; iy < ny; ++iy) {
    const int32_t* rows = &col_nearest_row_[static_cast<size_t>(iy) * nx];
    auto f = [&](int x) {
      const double d = static_cast<double>(rows[x] - iy);
      return d * d;
    };
    int k = -1;
    for (int q = 0; q < nx; ++q) {
      if (rows[q] < 0) continue;
      if (k < 0) {
        k = 0;
        env_v_[0] = q;
        env_z_[0] = -std::numeric_limits<double>::infinity();
        env_z_[1] = std::numeric_limits<double>::infinity();
        continue;
      }
      // z[0] = -inf, so the loop stops at k = 0 at the latest.
      double s = 0.0;
      while (true) {
        const int v = env_v_[static_cast<size_t>(k)];
        s = ((f(q) + static_cast<double>(q) * q) - (f(v) + static_cast<double>(v) * v)) /
            (2.0 * (q - v));
        if (s > env_z_[static_cast<size_t>(k)]) break;
        --k;
      }
      ++k;
      env_v_[static_cast<size_t>(k)] = q;
      env_z_[static_cast<size_t>(k)] = s;
      env_z_[static_cast<size_t>(k) + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) continue;
    int j = 0;
    for (int q = 0; q < nx; ++q) {
      while (env_z_[static_cast<size_t>(j) + 1] < q) ++j;
      const int v = env_v_[static_cast<size_t>(j)];
      nearest_[static_cast<size_t>(iy) * nx + q] = rows[v] * nx + v;
    }
  }
}

NearestObstacle LocalObstacles::Nearest(Vec2 p) const {
  NearestObstacle r;
  if (nx_ == 0 || points_.empty()) {
    r.inside_window = nx_ > 0 && p.x >= origin_.x && p.y >= origin_.y &&
                      p.x < origin_.x + nx_ * res_ && p.y < origin_.y + ny_ * res_;
    return r;
  }
  const double fx = std::floor((p.x - origin_.x) / res_);
  const double fy = std::floor((p.y - origin_.y) / res_);
  r.inside_window =
      std::isfinite(fx) && std::isfinite(fy) && fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_;
  if (!std::isfinite(fx) || !std::isfinite(fy)) return r;
  const int ix = static_cast<int>(std::clamp(fx, 0.0, static_cast<double>(nx_ - 1)));
  const int iy = static_cast<int>(std::clamp(fy, 0.0, static_cast<double>(ny_ - 1)));
  const int32_t idx = nearest_[static_cast<size_t>(iy) * nx_ + ix];
  if (idx < 0) return r;
  const int ox = idx % nx_;
  const int oy = idx / nx_;
  r.found = true;
  r.obstacle_in_map = {origin_.x + (ox + 0.5) * res_, origin_.y + (oy + 0.5) * res_};
  const Vec2 d = r.obstacle_in_map - p;
  r.distance_m = d.Norm();
  r.direction = r.distance_m > 1e-12 ? (1.0 / r.distance_m) * d : Vec2{0.0, 0.0};
  return r;
}

}  // namespace coopnav::perception
