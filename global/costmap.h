// A 2-D costmap on the static map, with the values Nav2 users know:
//   0 free, 1..252 inflation (and human) cost, 253 inscribed (the robot's centre here means a
//   collision), 254 lethal (an obstacle cell, or unknown when unknown_is_lethal).
// Inflation follows Nav2's inflation layer: d is the distance between cell centres to the nearest
// lethal cell; 254 at d = 0, 253 for d <= inscribed radius, 252 * exp(-k (d - inscribed)) up to
// the inflation radius, 0 beyond.
//
// Two layers: the static layer (map + inflation), rebuilt only when the map changes, and the
// combined layer = max(static, overlays), rebuilt from the static layer whenever the humans known
// at planning time change (human_costs.h paints them). Max, not sum, as Nav2's layered costmap
// does, so a human next to a wall is not "doubly" expensive.
//
// The robot is a disc: a position is traversable iff its cell's combined cost is below 253. The
// map may be rotated (origin yaw): all queries take map-frame positions.
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"

namespace coopnav::global {

inline constexpr uint8_t kFreeCost = 0;
inline constexpr uint8_t kMaxNonLethalCost = 252;
inline constexpr uint8_t kInscribedCost = 253;
inline constexpr uint8_t kLethalCost = 254;

struct CostmapOptions {
  // Radius of the largest circle inside the robot's footprint; centre closer than this to an
  // obstacle is a collision.
  double inscribed_radius_m = 0.34;
  // Beyond this distance from an obstacle the inflation cost is 0 (Nav2 inflation_radius).
  double inflation_radius_m = 1.0;
  // Exponential decay rate of the inflation cost beyond the inscribed radius, 1/m.
  double cost_scaling_factor = 3.0;
  // Occupancy values (0..100) at or above this are lethal (Nav2 lethal_cost_threshold).
  int lethal_threshold = 65;
  // Unknown cells (-1): lethal (and inflated) when true, free when false (Nav2's
  // track_unknown_space: false behaviour).
  bool unknown_is_lethal = true;
};

class Costmap {
 public:
  Costmap() = default;
  // The map must be valid (width * height == data.size(), resolution > 0); see ValidateGrid.
  Costmap(const OccupancyGridMsg& map, const CostmapOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const Pose2D& origin() const { return origin_; }
  const CostmapOptions& options() const { return options_; }
  // Increments whenever the combined layer changes (used to invalidate derived data).
  uint64_t version() const { return version_; }

  bool InBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  size_t Index(int cx, int cy) const { return static_cast<size_t>(cy) * width_ + cx; }
  // Cell containing a map-frame position; false when off the map.
  bool WorldToCell(Vec2 p_in_map, int& cx, int& cy) const;
  Vec2 CellCenter(int cx, int cy) const;
  // Map frame -> grid frame in cell units (x along columns, y along rows, 0 at the corner).
  Vec2 ToGrid(Vec2 p_in_map) const;
  // Axis-aligned bounding box of the map in the map frame.
  void Bounds(Vec2& min_in_map, Vec2& max_in_map) const;

  uint8_t static_cost(int cx, int cy) const { return static_[Index(cx, cy)]; }
  uint8_t cost(int cx, int cy) const { return combined_[Index(cx, cy)]; }
  // Combined cost at a position; off the map counts as lethal.
  uint8_t CostAt(Vec2 p_in_map) const;
  bool IsTraversable(Vec2 p_in_map) const { return CostAt(p_in_map) < kInscribedCost; }

  // Every cell a straight segment crosses (exact grid traversal, not sampling) is traversable.
  bool SegmentTraversable(Vec2 a_in_map, Vec2 b_in_map) const;
  // As above; when blocked, *last_valid_fraction is the fraction of the segment (0..1) up to the
  // first blocked cell.
  bool SegmentTraversable(Vec2 a_in_map, Vec2 b_in_map, double* last_valid_fraction) const;
  // Integral of the normalised cost (cost / 252) along the segment, in metres; exact per cell.
  // Only meaningful for traversable segments.
  double SegmentCostIntegral(Vec2 a_in_map, Vec2 b_in_map) const;

  // Overlay editing: reset the combined layer to the static one, then raise cells.
  void ResetOverlays();
  void RaiseCost(int cx, int cy, uint8_t value) {
    uint8_t& c = combined_[Index(cx, cy)];
    if (value > c) c = value;
  }
  // Call after a batch of RaiseCost (bumps version()).
  void CommitOverlays() { ++version_; }

  const std::vector<uint8_t>& combined() const { return combined_; }

 private:
  template <typename Visit>
  void Traverse(Vec2 a_in_map, Vec2 b_in_map, Visit&& visit) const;

  CostmapOptions options_;
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.05;
  Pose2D origin_;
  double cos_origin_ = 1.0;
  double sin_origin_ = 0.0;
  uint64_t version_ = 0;
  std::vector<uint8_t> static_;
  std::vector<uint8_t> combined_;
};

// Empty when the grid can be used, else what is wrong with it.
std::string ValidateGrid(const OccupancyGridMsg& map);

// Nav2's inflation cost for a distance (m) to the nearest lethal cell.
uint8_t InflationCost(double distance_m, const CostmapOptions& options);

// Exact Euclidean distance transform (Felzenszwalb-Huttenlocher): squared distance, in cells²,
// from every cell to the nearest cell with seed[i] true; +inf-like large value when none.
std::vector<double> SquaredDistanceTransform(const std::vector<uint8_t>& seed, int width,
                                             int height);

}  // namespace coopnav::global
