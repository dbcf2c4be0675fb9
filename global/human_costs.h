// Human-aware costs around humans known at planning time (paper §3.3: its costmap layer adds the
// safety and visibility costs of Sisbot et al. around static humans). Moving humans are the local
// planner's job: only humans flagged static are painted.
//
// For a point at distance d from a human's centre and angle a = |angle between the human's
// heading and the direction from the human to the point| in [0, pi]:
//   safety(d)        = exp(-d² / (2 sigma_s²))                              for d <= safety_radius
//   visibility(d, a) = clamp((a - fov/2) / (pi - fov/2), 0, 1) * exp(-d² / (2 sigma_v²))
//                                                                           for d <= visibility_radius
// safety decreases with distance (proxemics); visibility is zero inside the field of view, grows
// towards the person's back and fades with distance (a robot out of sight close behind someone
// startles them, Sisbot's "hidden zone"). Cell value = 252 * min(1, w_s safety + w_v visibility).
// The person's body (their radius, plus the robot's inscribed radius) is lethal / inscribed so a
// path never goes through a standing person.
#pragma once

#include <numbers>
#include <span>

#include "common/messages.h"
#include "global/costmap.h"

namespace coopnav::global {

// A human known at planning time; `is_static` is the caller's decision (e.g. from the tracker's
// speed): moving humans are ignored here and left to the local planner.
struct PlanningHuman {
  HumanTrack track;
  bool is_static = true;
};

struct HumanCostOptions {
  bool enabled = true;
  double safety_weight = 1.0;       // w_s, dimensionless
  double safety_sigma_m = 0.8;      // sigma_s
  double safety_radius_m = 2.0;     // safety cost is 0 beyond
  double visibility_weight = 1.0;   // w_v
  double visibility_sigma_m = 1.5;  // sigma_v
  double visibility_radius_m = 3.0; // visibility cost is 0 beyond
  // Full angle the person sees without turning (120 deg).
  double field_of_view_rad = 120.0 * std::numbers::pi / 180.0;
};

double SafetyCost(double distance_m, const HumanCostOptions& options);
// `point_in_map` relative to `human_in_map` (uses the human's heading).
double VisibilityCost(const Pose2D& human_in_map, Vec2 point_in_map,
                      const HumanCostOptions& options);
// 0..252 (or 253/254 inside the body zone) for one human at one point.
uint8_t HumanCellCost(const PlanningHuman& human, Vec2 point_in_map, double inscribed_radius_m,
                      const HumanCostOptions& options);

// Resets the costmap's overlays and paints every static human (max with the static layer).
void PaintStaticHumans(std::span<const PlanningHuman> humans, const HumanCostOptions& options,
                       Costmap& costmap);

}  // namespace coopnav::global
