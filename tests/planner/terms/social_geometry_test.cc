// The pure geometry of planner/social against independent brute-force computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "planner/social/directional.h"
#include "planner/social/footprint.h"
#include "planner/social/ttc.h"
#include "planner/social/visibility.h"

namespace coopnav::planner::social {
namespace {

double U(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A random centre offset and a relative velocity roughly towards it (so that about half the
// samples collide ahead, the rest pass, diverge or overlap).
void RandomEncounter(std::mt19937& rng, Vec2* c, Vec2* v) {
  *c = {U(rng, -4, 4), U(rng, -4, 4)};
  const double heading = std::atan2(c->y, c->x) + U(rng, -0.6, 0.6);
  const double speed = U(rng, -0.5, 2.0);
  *v = {speed * std::cos(heading), speed * std::sin(heading)};
}

TEST(TimeToCollision, ClosedFormMatchesStepping) {
  std::mt19937 rng(11);
  int ahead = 0;
  for (int i = 0; i < 300; ++i) {
    Vec2 c;
    Vec2 v;
    RandomEncounter(rng, &c, &v);
    const double r = U(rng, 0.3, 0.8);
    const TimeToCollision t = ComputeTimeToCollision(c, v, r);
    // Step the relative motion |C - V s| for s in [0, 30] s.
    double first_contact = std::numeric_limits<double>::infinity();
    double min_gap = std::numeric_limits<double>::infinity();
    for (double s = 0.0; s <= 15.0; s += 1e-4) {
      const double gap = (c - s * v).Norm() - r;
      min_gap = std::min(min_gap, gap);
      if (gap <= 0.0) {
        first_contact = s;
        break;
      }
    }
    if (c.Norm() <= r) {
      EXPECT_EQ(t.kind, TimeToCollision::Kind::kOverlapping);
    } else if (t.kind == TimeToCollision::Kind::kAhead) {
      ++ahead;
      if (t.ttc_s < 14.0) {
        EXPECT_NEAR(t.ttc_s, first_contact, 2e-4) << i;
      }
    } else {
      EXPECT_EQ(t.kind, TimeToCollision::Kind::kNone);
      EXPECT_GT(min_gap, -1e-9) << i;
    }
  }
  EXPECT_GT(ahead, 60);
}

TEST(TimeToCollision, HandValuesAndGraze) {
  // 5 m apart closing at 2 m/s, R = 0.64: 2.18 s, squarely (h = 1).
  const TimeToCollision t = ComputeTimeToCollision({5, 0}, {2, 0}, 0.64);
  ASSERT_EQ(t.kind, TimeToCollision::Kind::kAhead);
  EXPECT_NEAR(t.ttc_s, 2.18, 1e-12);
  EXPECT_NEAR(t.graze, 1.0, 1e-12);
  // Lateral offset 0.5: h = (R^2 - 0.25) / R^2.
  const TimeToCollision g = ComputeTimeToCollision({5, 0.5}, {2, 0}, 0.64);
  EXPECT_NEAR(g.graze, (0.4096 - 0.25) / 0.4096, 1e-12);
  EXPECT_NEAR(g.ttc_s, (5.0 - std::sqrt(0.4096 - 0.25)) / 2.0, 1e-12);
  EXPECT_EQ(ComputeTimeToCollision({5, 0}, {0, 0}, 0.64).kind, TimeToCollision::Kind::kNone);
  EXPECT_EQ(ComputeTimeToCollision({0.1, 0}, {0, 0}, 0.64).kind,
            TimeToCollision::Kind::kOverlapping);
}

TEST(TimeToCollision, GradientsMatchCentralDifferences) {
  std::mt19937 rng(12);
  const double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < 5000 && checked < 1000; ++i) {
    Vec2 c;
    Vec2 v;
    RandomEncounter(rng, &c, &v);
    const TimeToCollision t = ComputeTimeToCollision(c, v, 0.6);
    if (t.kind != TimeToCollision::Kind::kAhead || t.graze < 1e-3) continue;
    ++checked;
    const Vec2 e[2] = {{h, 0}, {0, h}};
    for (int k = 0; k < 2; ++k) {
      const auto cp = ComputeTimeToCollision(c + e[k], v, 0.6);
      const auto cm = ComputeTimeToCollision(c - e[k], v, 0.6);
      const auto vp = ComputeTimeToCollision(c, v + e[k], 0.6);
      const auto vm = ComputeTimeToCollision(c, v - e[k], 0.6);
      const double an_c = k == 0 ? t.d_ttc_d_c.x : t.d_ttc_d_c.y;
      const double an_v = k == 0 ? t.d_ttc_d_v.x : t.d_ttc_d_v.y;
      const double ag_c = k == 0 ? t.d_graze_d_c.x : t.d_graze_d_c.y;
      const double ag_v = k == 0 ? t.d_graze_d_v.x : t.d_graze_d_v.y;
      const double scale_c = std::max(1.0, std::abs(an_c));
      const double scale_v = std::max(1.0, std::abs(an_v));
      EXPECT_NEAR(an_c, (cp.ttc_s - cm.ttc_s) / (2 * h), 1e-4 * scale_c);
      EXPECT_NEAR(an_v, (vp.ttc_s - vm.ttc_s) / (2 * h), 1e-4 * scale_v);
      EXPECT_NEAR(ag_c, (cp.graze - cm.graze) / (2 * h), 1e-4 * std::max(1.0, std::abs(ag_c)));
      EXPECT_NEAR(ag_v, (vp.graze - vm.graze) / (2 * h), 1e-4 * std::max(1.0, std::abs(ag_v)));
    }
  }
  EXPECT_EQ(checked, 1000);
}

TEST(DirectionalMeasure, Eq7HandValues) {
  // C = (2, 0), V = (2, 0): 4 / 4 = 1. Crossing V = (1, -1): 0.5. Diverging V = (-2, 0): -1.
  EXPECT_NEAR(ComputeDirectionalMeasure({2, 0}, {2, 0}).value, 1.0, 1e-15);
  EXPECT_NEAR(ComputeDirectionalMeasure({2, 0}, {1, -1}).value, 0.5, 1e-15);
  EXPECT_NEAR(ComputeDirectionalMeasure({2, 0}, {-2, 0}).value, -1.0, 1e-15);
  EXPECT_TRUE(std::isfinite(ComputeDirectionalMeasure({0, 0}, {1, 0}).value));
}

double BruteForcePolygonDistance(const std::vector<Vec2>& poly, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.size()];
    for (int k = 0; k <= 20000; ++k) {
      best = std::min(best, (q - (a + (k / 20000.0) * (b - a))).Norm());
    }
  }
  return best;
}

TEST(PolygonSignedDistance, MatchesBruteForceWithSignInside) {
  // An L-shaped (non-convex) polygon.
  const std::vector<Vec2> poly = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::mt19937 rng(13);
  for (int i = 0; i < 200; ++i) {
    const Vec2 q{U(rng, -1, 3), U(rng, -1, 3)};
    const bool inside =
        (q.x > 0 && q.x < 2 && q.y > 0 && q.y < 1) || (q.x > 0 && q.x < 1 && q.y > 0 && q.y < 2);
    Vec2 g;
    const double d = PolygonSignedDistance(poly, q, &g);
    EXPECT_NEAR(std::abs(d), BruteForcePolygonDistance(poly, q), 1e-4);
    EXPECT_EQ(d < 0.0, inside) << q.x << ", " << q.y;
    EXPECT_NEAR(g.Norm(), 1.0, 1e-9);
  }
  // In the notch: 0.5 from both inner edges; beyond the outer corner (2, 1): sqrt(0.5).
  EXPECT_NEAR(PolygonSignedDistance(poly, {1.5, 1.5}, nullptr), 0.5, 1e-12);
  EXPECT_NEAR(PolygonSignedDistance(poly, {2.5, 1.5}, nullptr), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(PolygonSignedDistance(poly, {0.5, 0.5}, nullptr), -0.5, 1e-12);
}

TEST(RobotFootprint, CircumscribedRadius) {
  EXPECT_DOUBLE_EQ(RobotFootprint::Circle(0.34).circumscribed_radius_m(), 0.34);
  EXPECT_DOUBLE_EQ(RobotFootprint::Polygon({{0.4, 0.3}, {-0.2, 0.3}, {-0.2, -0.3}, {0.4, -0.3}})
                       .circumscribed_radius_m(),
                   0.5);
}

TEST(VisibilityAngle, BearingFromTheHumansHeading) {
  const double human[3] = {1.0, 1.0, std::numbers::pi / 2};  // facing +y
  EXPECT_NEAR(ComputeVisibilityAngle(human, {1.0, 3.0}).phi, 0.0, 1e-15);
  EXPECT_NEAR(ComputeVisibilityAngle(human, {0.0, 1.0}).phi, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(std::abs(ComputeVisibilityAngle(human, {1.0, 0.0}).phi), std::numbers::pi, 1e-15);
  EXPECT_NEAR(ComputeVisibilityAngle(human, {1.0, 0.0}).distance_m, 1.0, 1e-15);
}

}  // namespace
}  // namespace coopnav::planner::social
