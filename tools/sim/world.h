// The simulated static world: obstacle polygons (the scenario's rectangles and polygons) and,
// optionally, the occupied cells of a map_server map. Answers ray casts (the laser), distance
// queries (collisions, the social force model's obstacle force) and renders the occupancy grid
// the daemon receives on rt/map and the geometry the pictures draw.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "tools/report/run_log.h"
#include "tools/sim/scenario.h"

namespace coopnav::sim {

// Geometry helpers (free functions, unit tested).
// Distance along the unit direction `dir` from `origin` to segment ab; +inf when missed.
double RaySegment(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b);
// Distance along `dir` to the circle (centre, radius); +inf when missed or behind. An origin
// inside the circle gives 0.
double RayCircle(Vec2 origin, Vec2 dir, Vec2 centre, double radius);
// Closest point of segment ab to p.
Vec2 ClosestOnSegment(Vec2 p, Vec2 a, Vec2 b);
bool PointInPolygon(Vec2 p, const std::vector<Vec2>& polygon);

class World {
 public:
  // False with `error` when the map file cannot be loaded.
  bool Build(const WorldSpec& spec, std::string* error);

  // Distance to the first obstacle along the unit direction, capped at max_range_m (returned
  // when nothing is hit).
  double CastRay(Vec2 origin, Vec2 dir, double max_range_m) const;
  // Signed distance from p to the nearest obstacle (negative inside one), and that point.
  // Searches up to max_m; returns max_m (and leaves `closest` unset) when nothing is nearer.
  double Distance(Vec2 p, double max_m, Vec2* closest = nullptr) const;
  // Inside an obstacle or outside the bounds.
  bool Blocked(Vec2 p) const;

  const OccupancyGridMsg& grid() const { return grid_; }  // ROS convention, 0 / 100
  report::WorldGeometry Geometry() const;

 private:
  bool MapCellOccupied(int ix, int iy) const;

  WorldSpec spec_;
  std::vector<std::vector<Vec2>> polygons_;
  // Occupied cells of the map file (resolution and origin of that file), row-major.
  OccupancyGridMsg file_map_;
  bool have_file_map_ = false;
  OccupancyGridMsg grid_;
};

}  // namespace coopnav::sim
