#include "planner/terms/ttc_term.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/geometry.h"
#include "tests/planner/terms/social_blocks.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::PairBlocks;
using testing::Residual;

constexpr double kR = 0.64;  // radius sum of MakeTerm
constexpr double kPi = std::numbers::pi;

// Robot radius 0.34, human radius 0.3 (R = 0.64), tau = 5 s, alpha = 1, graze band 0.1, eps 0.05.
TtcTerm MakeTerm(double alpha = 1.0, double graze_band = 0.1) {
  return TtcTerm(0.34, 0.3, 5.0, alpha, graze_band, 0.05);
}

TEST(TtcTerm, HeadOnHandValue) {
  const TtcTerm t = MakeTerm();
  // 5 m apart, closing at 2 m/s: ttc = (5 - 0.64) / 2 = 2.18 s; r = (5.05 - 2.18) / 25.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0)), (5.05 - 2.18) / 25.0, 1e-12);
  // Same geometry with different dts (the velocities are what matters).
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0, 0.3, 0.7)), (5.05 - 2.18) / 25.0,
              1e-12);
  // alpha scales the cost.
  EXPECT_NEAR(Residual(MakeTerm(2.0), PairBlocks(0, 0, 1, 0, 5, 0, -1, 0)),
              2.0 * (5.05 - 2.18) / 25.0, 1e-12);
  // Only the robot moving, 3 m apart at 1 m/s: ttc = 2.36 s; r = (5.05 - 2.36) / 9.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 1, 0, 3, 0, 0)), (5.05 - 2.36) / 9.0, 1e-12);
}

TEST(TtcTerm, ZeroWhenNoCollisionAheadOrLaterThanTau) {
  const TtcTerm t = MakeTerm();
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, -1, 0, 5, 0, 1, 0)), 0.0);     // diverging
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1, 0, 5, 2, -1, 0)), 0.0);     // passing 2 m apart
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1, 0, 20, 0, -1, 0)), 0.0);    // ttc = 9.68 s > 5.05
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0, 0, 5, 0, 0, 0)), 0.0);      // both standing
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1e-12, 0, 5, 0, 0, 0)), 0.0);  // creeping: finite, 0
}

TEST(TtcTerm, OverlapCostsTheMostAndStaysFinite) {
  const TtcTerm t = MakeTerm();
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 0.5, 0, 0, 0)), 5.05 / 0.25, 1e-12);
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, -1, 0, 0.5, 0, 0, 0)), 5.05 / 0.25, 1e-12);
  const auto coincident = testing::Eval(t, PairBlocks(1, 1, 0, 0, 1, 1, 0, 0));
  EXPECT_TRUE(coincident.ok);
  EXPECT_TRUE(std::isfinite(coincident.residuals[0]));
  EXPECT_GT(coincident.residuals[0], 5.05 / 0.25);
  testing::ExpectJacobianFullyWritten(t, PairBlocks(1, 1, 0, 0, 1, 1, 0, 0));
  testing::ExpectJacobianFullyWritten(t, PairBlocks(0, 0, 1, 0, 0.5, 0, 0, 0));
  EXPECT_FALSE(testing::Eval(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0, 0.0, 1.0)).ok);
}

TEST(TtcTerm, ContinuousThroughAGrazingPass) {
  // Sweep the human's lateral offset through R = 0.64 (collision -> near miss).
  const TtcTerm tapered = MakeTerm(1.0, 0.1);
  const TtcTerm printed = MakeTerm(1.0, 0.0);
  double max_step_tapered = 0.0;
  double max_step_printed = 0.0;
  double prev_t = Residual(tapered, PairBlocks(0, 0, 1, 0, 5, 0.5, -1, 0));
  double prev_p = Residual(printed, PairBlocks(0, 0, 1, 0, 5, 0.5, -1, 0));
  for (double y = 0.5; y <= 0.8; y += 1e-4) {
    const double rt = Residual(tapered, PairBlocks(0, 0, 1, 0, 5, y, -1, 0));
    const double rp = Residual(printed, PairBlocks(0, 0, 1, 0, 5, y, -1, 0));
    max_step_tapered = std::max(max_step_tapered, std::abs(rt - prev_t));
    max_step_printed = std::max(max_step_printed, std::abs(rp - prev_p));
    prev_t = rt;
    prev_p = rp;
  }
  EXPECT_EQ(prev_t, 0.0);
  EXPECT_LT(max_step_tapered, 1e-3);
  // The printed eq. 5 jumps by about (5.05 - 2.5) / 25.4 at the grazing point.
  EXPECT_GT(max_step_printed, 0.08);
  // Away from grazing the taper changes nothing.
  EXPECT_EQ(Residual(tapered, PairBlocks(0, 0, 1, 0, 5, 0.1, -1, 0)),
            Residual(printed, PairBlocks(0, 0, 1, 0, 5, 0.1, -1, 0)));
}

// Inside the overlap the cost fades in over the first 0.1 m of penetration from the value just
// outside (0 for a pair moving apart, ~P for one approaching squarely) to P = 5.05 / |C|^2.
// |C| = 0.6: depth 0.04, S = smoothstep(0.4) = 0.352.
TEST(TtcTerm, OverlapFadesInFromTheOutsideValue) {
  const TtcTerm t = MakeTerm();
  const double p = 5.05 / 0.36;
  const double s = 0.4 * 0.4 * (3.0 - 0.8);
  // Moving apart: A = 0.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, -1, 0, 0.6, 0, 0, 0)), p * s, 1e-12);
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 0, 0.6, 0, 0.7, 0)), p * s, 1e-12);
  // Sideways (u = 0): A = 0 as well.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 1, 0.6, 0, 0, 0)), p * s, 1e-12);
  // Head-on: h = 0.36 / 0.4096 > graze band, A = 1, the full overlap cost.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 0.6, 0, 0, 0)), p, 1e-12);
  // Head-on but creeping at 0.05 m/s: W = smoothstep(0.5) = 0.5.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0.05, 0, 0.6, 0, 0, 0)), p * (s + (1 - s) * 0.5), 1e-12);
  // Oblique at 1 m/s with h = cos^2 * 0.36 / 0.4096 = 0.05: G = smoothstep(0.5) = 0.5.
  const double cos_a = std::sqrt(0.05 * 0.4096 / 0.36);
  const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, cos_a, sin_a, 0.6, 0, 0, 0)), p * (s + (1 - s) * 0.5),
              1e-12);
  // Deeper than the band: P whatever the motion (standing, apart, approaching).
  for (double vx : {-1.0, 0.0, 0.02, 1.0}) {
    EXPECT_NEAR(Residual(t, PairBlocks(0, 0, vx, 0, 0.54, 0, 0, 0)), 5.05 / (0.54 * 0.54), 1e-12);
  }
  // The printed-formula setting (graze band 0) fades in the same way.
  EXPECT_NEAR(Residual(MakeTerm(1.0, 0.0), PairBlocks(0, 0, -1, 0, 0.6, 0, 0, 0)), p * s, 1e-12);
}

// Just outside, at 1e-4 m from contact, the direction and the speed of the relative motion
// decide between 0 and P; just inside the overlap the cost must be the same.
TEST(TtcTerm, ContinuousAcrossTheOverlapBoundary) {
  const TtcTerm t = MakeTerm();
  double max_jump = 0.0;
  double max_step = 0.0;
  double largest = 0.0;
  for (double speed : {0.0, 0.05, 0.2, 1.0, 2.0}) {
    for (int k = 0; k < 36; ++k) {
      const double a = 2.0 * kPi * k / 36.0;
      const double vx = speed * std::cos(a);
      const double vy = speed * std::sin(a);
      const double out = Residual(t, PairBlocks(0, 0, vx, vy, kR + 1e-10, 0, 0, 0));
      const double in = Residual(t, PairBlocks(0, 0, vx, vy, kR - 1e-10, 0, 0, 0));
      max_jump = std::max(max_jump, std::abs(out - in));
      largest = std::max(largest, out);
      // Radial sweep from 0.12 m outside to 0.12 m inside (beyond the band) in 20 um steps.
      double prev = Residual(t, PairBlocks(0, 0, vx, vy, kR + 0.12, 0, 0, 0));
      for (double x = kR + 0.12; x >= kR - 0.12; x -= 2e-5) {
        const double r = Residual(t, PairBlocks(0, 0, vx, vy, x, 0, 0, 0));
        max_step = std::max(max_step, std::abs(r - prev));
        prev = r;
      }
    }
  }
  // At contact the cost ranges over [0, P(R) = 12.3]: both sides were exercised.
  EXPECT_GT(largest, 12.0);
  EXPECT_LT(max_jump, 1e-7);
  // Steepest slope: the grazing taper just outside an oblique contact, about P(R) * 1.5 /
  // graze_band * 2 / R = 580 per metre (inside, P / band * 1.5 = 185): 0.012 per 20 um step.
  // Before: a jump of 12.3 for pairs moving apart.
  EXPECT_LT(max_step, 0.015);
  // Turning the relative velocity inside the band is continuous too (through u = 0, where the
  // outside value switches from approaching to moving apart).
  for (double speed : {0.05, 1.0}) {
    double prev = Residual(t, PairBlocks(0, 0, speed, 0, kR - 0.03, 0, 0, 0));
    double turn_step = 0.0;
    for (double a = 0.0; a <= 2.0 * kPi; a += 1e-4) {
      const double r = Residual(
          t, PairBlocks(0, 0, speed * std::cos(a), speed * std::sin(a), kR - 0.03, 0, 0, 0));
      turn_step = std::max(turn_step, std::abs(r - prev));
      prev = r;
    }
    EXPECT_LT(turn_step, 0.02) << speed;  // measured 0.007 per 1e-4 rad
  }
  // Moving apart across the boundary: 0 outside, about 0 just inside.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, -1, 0, kR + 1e-9, 0, 0, 0)), 0.0);
  EXPECT_LT(Residual(t, PairBlocks(0, 0, -1, 0, kR - 1e-9, 0, 0, 0)), 1e-12);
}

// Largest entry of the analytic Jacobian.
double MaxJacobianEntry(const TtcTerm& t, const Blocks& blocks) {
  std::vector<const double*> params;
  for (const auto& b : blocks) params.push_back(b.data());
  std::vector<std::vector<double>> jac(t.num_blocks());
  std::vector<double*> ptrs;
  for (int b = 0; b < t.num_blocks(); ++b) {
    jac[b].assign(t.block_sizes()[b], 0.0);
    ptrs.push_back(jac[b].data());
  }
  double r = 0.0;
  EXPECT_TRUE(t.Evaluate(params.data(), &r, ptrs.data()));
  double worst = 0.0;
  for (const auto& j : jac) {
    for (double e : j) worst = std::max(worst, std::abs(e));
  }
  return worst;
}

// Near contact and near standstill, where the direction of a vanishing relative velocity
// decided between 0 and the overlap cost, the Jacobian stays bounded: the same bound for a
// relative speed of 1 um/s as for 1 cm/s (a 1 / |V| growth would be x 10^4).
TEST(TtcTerm, JacobianBoundedNearContactAndStandstill) {
  const TtcTerm t = MakeTerm();
  auto worst_at = [&](double speed) {
    double worst = 0.0;
    for (double gap : {-0.05, -1e-3, -1e-6, 1e-6, 1e-3, 0.01, 0.05}) {
      for (int k = 0; k < 72; ++k) {
        const double a = 2.0 * kPi * (k + 0.5) / 72.0;
        worst = std::max(
            worst, MaxJacobianEntry(t, PairBlocks(0, 0, speed * std::cos(a), speed * std::sin(a),
                                                  kR + gap, 0, 0, 0)));
      }
    }
    return worst;
  };
  const double at_fast = worst_at(1.0);
  const double at_cm = worst_at(1e-2);
  const double at_um = worst_at(1e-6);
  // Bound from the formula (ttc_term.h) with P(R) = 12.3, band 0.1, graze band 0.1,
  // v0 0.1 m/s, dt 1: about 12.3 (3.1 + 15 + 150) = 2 100.
  EXPECT_LT(at_fast, 2100.0);
  EXPECT_LT(at_cm, 2100.0);
  EXPECT_LE(at_um, at_cm);  // measured 495 / 242 / 242; before: 495 / 7 600 / 3.8e7
}

// Robot and human within 0.15 m of contact, relative speeds from 0 to 2 m/s (a third of them
// below the 0.1 m/s fade-out), 0.1 mm or more away from the boundary itself (a kink: the value
// is continuous, its slope is not). The smoothsteps are C1, not C2: central differences over
// their ends are off by about step * (jump of the second derivative), hence 1e-4.
Blocks NearContactBlocks(std::mt19937& rng) {
  const double x = testing::Uniform(rng, -1.0, 1.0);
  const double y = testing::Uniform(rng, -1.0, 1.0);
  const double a = testing::Uniform(rng, -kPi, kPi);
  double gap = testing::Uniform(rng, 1e-4, 0.15);
  if (testing::Uniform(rng, 0.0, 1.0) < 0.5) gap = -gap;
  const double hx = x + (kR + gap) * std::cos(a);
  const double hy = y + (kR + gap) * std::sin(a);
  const double max_speed = testing::Uniform(rng, 0.0, 1.0) < 0.33 ? 0.12 : 2.0;
  auto velocity = [&]() {
    const double s = testing::Uniform(rng, 0.0, max_speed);
    const double b = testing::Uniform(rng, -kPi, kPi);
    return Vec2{s * std::cos(b), s * std::sin(b)};
  };
  const Vec2 vr = velocity();
  const Vec2 vh = testing::Uniform(rng, 0.0, 1.0) < 0.5 ? velocity() : Vec2{};
  return PairBlocks(x, y, vr.x, vr.y, hx, hy, vh.x, vh.y, testing::RandomDt(rng)[0],
                    testing::RandomDt(rng)[0]);
}

TEST(TtcTerm, JacobianMatchesCentralDifferencesNearContact) {
  const TtcTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, NearContactBlocks, 3000, 7, 1e-4);
  EXPECT_GT(s.active, 1500);
}

TEST(TtcTerm, JacobianMatchesCentralDifferences) {
  for (double graze_band : {0.1, 0.0}) {
    const TtcTerm t = MakeTerm(1.0, graze_band);
    const auto s = testing::CheckJacobianAtRandomStates(t, testing::RandomPairBlocks, 1500, 99,
                                                        graze_band > 0 ? 1e-5 : 1e-3);
    EXPECT_GT(s.active, 150);
  }
}

}  // namespace
}  // namespace coopnav::planner
