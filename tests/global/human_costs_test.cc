#include "global/human_costs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace coopnav::global {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SafetyCostTest, DecreasesWithDistanceAndVanishesBeyondRadius) {
  HumanCostOptions o;  // sigma 0.8, radius 2.0
  EXPECT_DOUBLE_EQ(SafetyCost(0.0, o), 1.0);
  EXPECT_NEAR(SafetyCost(0.8, o), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(SafetyCost(1.6, o), std::exp(-2.0), 1e-12);
  EXPECT_EQ(SafetyCost(2.01, o), 0.0);
  for (double d = 0.0; d < 2.0; d += 0.05) EXPECT_GT(SafetyCost(d, o), SafetyCost(d + 0.05, o));
}

TEST(VisibilityCostTest, ZeroInFieldOfViewHighestBehind) {
  HumanCostOptions o;  // fov 120 deg, sigma 1.5, radius 3
  const Pose2D human{2.0, 1.0, kPi / 2};  // facing +y
  const double falloff = std::exp(-1.0 / (2.0 * 1.5 * 1.5));  // d = 1
  EXPECT_EQ(VisibilityCost(human, {2.0, 2.0}, o), 0.0);               // straight ahead
  EXPECT_EQ(VisibilityCost(human, {2.0 + 0.5, 1.0 + 0.866}, o), 0.0);  // 30 deg off, inside
  EXPECT_NEAR(VisibilityCost(human, {2.0, 0.0}, o), falloff, 1e-12);  // directly behind
  // At the side (90 deg off the gaze): (90 - 60) / (180 - 60) = 0.25 of the way to "behind".
  EXPECT_NEAR(VisibilityCost(human, {3.0, 1.0}, o), 0.25 * falloff, 1e-12);
  EXPECT_NEAR(VisibilityCost(human, {1.0, 1.0}, o), 0.25 * falloff, 1e-12);
  EXPECT_EQ(VisibilityCost(human, {2.0, -2.1}, o), 0.0);  // beyond the radius
  // Behind costs more than in front at every distance inside the radius.
  for (double d = 0.5; d < 3.0; d += 0.25) {
    EXPECT_GT(VisibilityCost(human, {2.0, 1.0 - d}, o), VisibilityCost(human, {2.0, 1.0 + d}, o));
  }
}

TEST(HumanCellCostTest, BodyLethalThenSocialCost) {
  HumanCostOptions o;
  PlanningHuman h;
  h.track.pose = {0.0, 0.0, 0.0};
  h.track.radius_m = 0.3;
  EXPECT_EQ(HumanCellCost(h, {0.2, 0.0}, 0.34, o), kLethalCost);
  EXPECT_EQ(HumanCellCost(h, {0.5, 0.0}, 0.34, o), kInscribedCost);
  // In front at 1 m: safety only. exp(-1 / 1.28) = 0.4578 -> 252 * 0.4578 = 115.4
  EXPECT_EQ(HumanCellCost(h, {1.0, 0.0}, 0.34, o), 115);
  // Behind at 1 m: safety + visibility exp(-1 / 4.5) = 0.8007, clamped at 1.
  EXPECT_EQ(HumanCellCost(h, {-1.0, 0.0}, 0.34, o), kMaxNonLethalCost);
  EXPECT_EQ(HumanCellCost(h, {3.5, 0.0}, 0.34, o), 0);
}

OccupancyGridMsg Open(double size_m) {
  OccupancyGridMsg g;
  g.resolution_m = 0.05f;
  g.width = g.height = static_cast<uint32_t>(size_m / 0.05);
  g.data.assign(static_cast<size_t>(g.width) * g.height, 0);
  return g;
}

TEST(PaintStaticHumansTest, PaintsStaticHumansOnlyAndResetsBetweenCalls) {
  Costmap map(Open(10.0), CostmapOptions{});
  PlanningHuman standing;
  standing.track.pose = {3.0, 5.0, 0.0};
  PlanningHuman walking;
  walking.track.pose = {7.0, 5.0, 0.0};
  walking.is_static = false;
  const std::vector<PlanningHuman> humans{standing, walking};
  PaintStaticHumans(humans, HumanCostOptions{}, map);
  EXPECT_EQ(map.CostAt({3.0, 5.0}), kLethalCost);
  EXPECT_EQ(map.CostAt({7.0, 5.0}), kFreeCost);
  EXPECT_GT(map.CostAt({2.0, 5.0}), map.CostAt({4.0, 5.0}));  // behind > in front
  EXPECT_GT(map.CostAt({4.0, 5.0}), 0);
  const uint64_t version = map.version();
  PaintStaticHumans({}, HumanCostOptions{}, map);
  EXPECT_GT(map.version(), version);
  EXPECT_EQ(map.CostAt({3.0, 5.0}), kFreeCost);
}

TEST(PaintStaticHumansTest, DisabledCostsStillBlockTheBody) {
  Costmap map(Open(6.0), CostmapOptions{});
  PlanningHuman h;
  h.track.pose = {3.0, 3.0, 0.0};
  HumanCostOptions o;
  o.enabled = false;
  const std::vector<PlanningHuman> humans{h};
  PaintStaticHumans(humans, o, map);
  EXPECT_EQ(map.CostAt({3.0, 3.0}), kLethalCost);
  EXPECT_EQ(map.CostAt({3.5, 3.0}), kInscribedCost);
  EXPECT_EQ(map.CostAt({4.0, 3.0}), kFreeCost);
  EXPECT_EQ(map.CostAt({2.0, 3.0}), kFreeCost);
}

}  // namespace
}  // namespace coopnav::global
