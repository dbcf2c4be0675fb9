// Shared by the social terms over the six blocks (robot pose i, robot pose i+1, dt_r,
// human pose i, human pose i+1, dt_h): the centre offset and the two velocities at time i, and
// the chain rule from gradients w.r.t. those vectors back to the blocks.
//   C   = p_H,i - p_R,i
//   v_R = (p_R,i+1 - p_R,i) / dt_r,   v_H = (p_H,i+1 - p_H,i) / dt_h
#pragma once

#include "common/geometry.h"
#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

struct PairMotion {
  Vec2 c;
  Vec2 v_robot;
  Vec2 v_human;
  double dt_robot = 0.0;
  double dt_human = 0.0;
};

// False if a dt is not positive or a value is not finite.
inline bool ReadPairMotion(const double* const* parameters, PairMotion* m) {
  const double* r0 = parameters[0];
  const double* r1 = parameters[1];
  const double* h0 = parameters[3];
  const double* h1 = parameters[4];
  m->dt_robot = parameters[2][0];
  m->dt_human = parameters[5][0];
  if (!ValidTimeStep(m->dt_robot) || !ValidTimeStep(m->dt_human) || !FinitePose(r0) ||
      !FinitePose(r1) || !FinitePose(h0) || !FinitePose(h1)) {
    return false;
  }
  m->c = {h0[0] - r0[0], h0[1] - r0[1]};
  m->v_robot = {(r1[0] - r0[0]) / m->dt_robot, (r1[1] - r0[1]) / m->dt_robot};
  m->v_human = {(h1[0] - h0[0]) / m->dt_human, (h1[1] - h0[1]) / m->dt_human};
  return true;
}

// Writes row `row` of the six Jacobian blocks from the gradient of a scalar w.r.t. C, v_R, v_H.
// Heading components are zero (none of these quantities depends on theta).
inline void WritePairMotionRow(const PairMotion& m, Vec2 d_c, Vec2 d_v_robot, Vec2 d_v_human,
                               double** jacobians, int row) {
  if (jacobians == nullptr) return;
  const double ir = 1.0 / m.dt_robot;
  const double ih = 1.0 / m.dt_human;
  const double r0[3] = {-d_c.x - d_v_robot.x * ir, -d_c.y - d_v_robot.y * ir, 0.0};
  const double r1[3] = {d_v_robot.x * ir, d_v_robot.y * ir, 0.0};
  const double dtr = -d_v_robot.Dot(m.v_robot) * ir;
  const double h0[3] = {d_c.x - d_v_human.x * ih, d_c.y - d_v_human.y * ih, 0.0};
  const double h1[3] = {d_v_human.x * ih, d_v_human.y * ih, 0.0};
  const double dth = -d_v_human.Dot(m.v_human) * ih;
  WriteRow(jacobians, 0, row, 3, r0);
  WriteRow(jacobians, 1, row, 3, r1);
  WriteRow(jacobians, 2, row, 1, &dtr);
  WriteRow(jacobians, 3, row, 3, h0);
  WriteRow(jacobians, 4, row, 3, h1);
  WriteRow(jacobians, 5, row, 1, &dth);
}

}  // namespace coopnav::planner
