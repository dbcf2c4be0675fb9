// Geometry on planned paths: length, cost on the costmap, resampling at a fixed spacing (the
// local planner's via-points), distance from the robot to the path, blocked-path checks.
#pragma once

#include <span>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "global/costmap.h"

namespace coopnav::global {

double PolylineLength(std::span<const Vec2> points);
double PolylineLength(std::span<const Pose2D> poses);

// The planning objective evaluated on a polyline: sum over segments of
// length + cost_weight * integral(cost / 252) ds. +inf when a segment is not traversable.
double PathObjective(const Costmap& costmap, std::span<const Vec2> points, double cost_weight);

// Points every `spacing_m` of arc length from the first point, plus the last point (the final
// gap is in (0, spacing]). Headings follow the path's tangent; the last pose takes
// `final_heading` (the goal's). An input of one point gives one pose.
// With a costmap, a chord between two samples that cuts a corner of the polyline into a cell the
// robot cannot be in gets the polyline's vertices in between re-inserted, so the resampled path
// is exactly as collision free as the input (spacing is then shorter there).
std::vector<Pose2D> ResamplePath(std::span<const Vec2> points, double spacing_m,
                                 double final_heading, const Costmap* costmap = nullptr);

// Shortest distance from p to the polyline through the poses' positions (inf when empty).
double DistanceToPath(Vec2 p, std::span<const Pose2D> path);
// Index of the path segment [i, i+1] closest to p (0 for paths shorter than two poses).
size_t ClosestSegment(Vec2 p, std::span<const Pose2D> path);

// True when any segment from `from_index` on crosses a cell the robot cannot be in.
bool IsPathBlocked(const Costmap& costmap, std::span<const Pose2D> path, size_t from_index = 0);

PathMsg ToPathMsg(std::span<const Pose2D> path, const Header& header);

}  // namespace coopnav::global
