// The obstacle query the optimiser consumes: the merged obstacles in a square window around the
// robot, as points (cell centres, map frame) and an exact 2-D Euclidean distance field with the
// nearest obstacle of every cell (feature transform), so the nearest-obstacle distance and
// direction of a band pose is one array lookup.
//
// Why a 2-D distance transform of the slice rather than DynamicEDT3D: measured in
// bench_perception (BM_LocalField_EDT2D vs BM_LocalField_DynamicEDT3D), rasterising the window
// and running the exact 2-D transform is several times cheaper than DynamicEDT3D on the same
// window, and the planner only needs the laser plane. See docs/perception.md for the numbers.
//
// A plain value type (no planner types, no octree pointer): copy it into a mailbox for the
// planning thread. Build() reuses its buffers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/geometry.h"
#include "common/time.h"

namespace coopnav::perception {

class ObstacleMap;

struct LocalObstaclesOptions {
  double window_half_size_m = 4.0;  // the window is a square of twice this side on the robot
};

struct NearestObstacle {
  bool found = false;         // false: no obstacle in the window
  bool inside_window = true;  // false: the query point was outside; the answer is approximate
  double distance_m = std::numeric_limits<double>::infinity();
  Vec2 direction;        // unit vector from the query point towards the obstacle
  Vec2 obstacle_in_map;  // the nearest obstacle cell's centre
};

class LocalObstacles {
 public:
  LocalObstacles() = default;

  // Rasterises `map` around `center_in_map` and recomputes the distance field.
  void Build(const ObstacleMap& map, Vec2 center_in_map, double window_half_size_m, Time stamp);
  // From an occupancy window directly (tests, other map sources): row-major nx * ny, cell (0, 0)
  // with its corner at origin.
  void BuildFromGrid(const std::vector<uint8_t>& occupied, int nx, int ny, double resolution_m,
                     Vec2 origin, Time stamp);

  // Exact to the cell centres: |p - nearest obstacle cell centre| with p's own cell's feature.
  // Outside the window the border cell's nearest obstacle is used (an upper bound).
  NearestObstacle Nearest(Vec2 p_in_map) const;
  double Distance(Vec2 p_in_map) const { return Nearest(p_in_map).distance_m; }

  const std::vector<Vec2>& points_in_map() const { return points_; }
  Time stamp() const { return stamp_; }
  Vec2 origin() const { return origin_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double resolution_m() const { return res_; }

 private:
  void ComputeFeatureTransform();

  Time stamp_;
  Vec2 origin_;
  int nx_ = 0;
  int ny_ = 0;
  double res_ = 0.05;
  std::vector<uint8_t> occupied_;
  std::vector<int32_t> nearest_;  // per cell: index of the nearest obstacle cell, or -1
  std::vector<Vec2> points_;
  // Scratch for the transform.
  std::vector<int32_t> col_nearest_row_;
  std::vector<int32_t> env_v_;
  std::vector<double> env_z_;
};

}  // namespace coopnav::perception
