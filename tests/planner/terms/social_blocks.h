// Builds the six blocks of a pair-motion social term (robot pose i, robot pose i+1, dt_r,
// human pose i, human pose i+1, dt_h) from positions and velocities, for readable tests.
#pragma once

#include <random>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner::testing {

inline Blocks PairBlocks(double rx, double ry, double rvx, double rvy, double hx, double hy,
                         double hvx, double hvy, double dt_r = 1.0, double dt_h = 1.0) {
  return Blocks{{rx, ry, 0.0}, {rx + rvx * dt_r, ry + rvy * dt_r, 0.0}, {dt_r},
                {hx, hy, 3.0}, {hx + hvx * dt_h, hy + hvy * dt_h, 3.0}, {dt_h}};
}

// Random robot and human within a few metres, each moving at up to ~2 m/s.
inline Blocks RandomPairBlocks(std::mt19937& rng) {
  const auto r0 = RandomPose(rng, 1.0);
  const auto h0 = RandomPose(rng, 2.5);
  const auto dtr = RandomDt(rng);
  const auto dth = RandomDt(rng);
  return Blocks{r0, NextPose(rng, r0, 0.7, 0.5), dtr, h0, NextPose(rng, h0, 0.7, 0.5), dth};
}

}  // namespace coopnav::planner::testing
