#include "global/human_costs.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coopnav::global {

double SafetyCost(double distance_m, const HumanCostOptions& o) {
  if (distance_m > o.safety_radius_m) return 0.0;
  return std::exp(-distance_m * distance_m / (2.0 * o.safety_sigma_m * o.safety_sigma_m));
}

double VisibilityCost(const Pose2D& human, Vec2 point, const HumanCostOptions& o) {
  const Vec2 rel = point - human.Position();
  const double d = rel.Norm();
  if (d > o.visibility_radius_m) return 0.0;
  if (d < 1e-9) return 0.0;  // at the centre the body zone decides
  const double angle = std::abs(NormalizeAngle(std::atan2(rel.y, rel.x) - human.theta));
  const double half_fov = 0.5 * o.field_of_view_rad;
  if (angle <= half_fov) return 0.0;
  const double behind = std::min(1.0, (angle - half_fov) / (std::numbers::pi - half_fov));
  return behind * std::exp(-d * d / (2.0 * o.visibility_sigma_m * o.visibility_sigma_m));
}

uint8_t HumanCellCost(const PlanningHuman& human, Vec2 point, double inscribed_radius_m,
                      const HumanCostOptions& o) {
  const double d = (point - human.track.pose.Position()).Norm();
  if (d <= human.track.radius_m) return kLethalCost;
  if (d <= human.track.radius_m + inscribed_radius_m) return kInscribedCost;
  const double c = o.safety_weight * SafetyCost(d, o) +
                   o.visibility_weight * VisibilityCost(human.track.pose, point, o);
  return static_cast<uint8_t>(std::lround(kMaxNonLethalCost * std::clamp(c, 0.0, 1.0)));
}

void PaintStaticHumans(std::span<const PlanningHuman> humans, const HumanCostOptions& o,
                       Costmap& costmap) {
  costmap.ResetOverlays();
  const double inscribed = costmap.options().inscribed_radius_m;
  for (const PlanningHuman& human : humans) {
    if (!human.is_static || !IsFinite(human.track.pose)) continue;
    double reach = human.track.radius_m + inscribed;
    if (o.enabled) reach = std::max({reach, o.safety_radius_m, o.visibility_radius_m});
    HumanCostOptions painted = o;
    if (!o.enabled) painted.safety_weight = painted.visibility_weight = 0.0;
    // Cells whose centre is within `reach`, found through the bounding box in the map frame.
    const Vec2 c = human.track.pose.Position();
    const double r = std::hypot(1.0, 1.0) * reach;
    const double res = costmap.resolution_m();
    const Vec2 g = costmap.ToGrid(c);
    const int hx = std::clamp(static_cast<int>(std::floor(g.x)), -1, costmap.width());
    const int hy = std::clamp(static_cast<int>(std::floor(g.y)), -1, costmap.height());
    const int cells = static_cast<int>(std::ceil(r / res)) + 1;
    const int x0 = std::max(0, hx - cells);
    const int y0 = std::max(0, hy - cells);
    const int x1 = std::min(costmap.width() - 1, hx + cells);
    const int y1 = std::min(costmap.height() - 1, hy + cells);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Vec2 p = costmap.CellCenter(x, y);
        if ((p - c).Norm() > reach) continue;
        costmap.RaiseCost(x, y, HumanCellCost(human, p, inscribed, painted));
      }
    }
  }
  costmap.CommitOverlays();
}

}  // namespace coopnav::global
