// Velocities between two successive band poses, with their gradients, shared by the velocity and
// acceleration terms of the robot and of the humans. Poses are x, y, theta in the map frame; dt is
// the time between them (> 0; callers reject dt <= 0 before calling).
#pragma once

#include <cmath>

#include "common/geometry.h"

namespace coopnav::planner {

// A scalar rate with its gradient with respect to the first pose, the second pose and dt.
struct RateGradient {
  double value = 0.0;
  double d_pose1[3] = {0.0, 0.0, 0.0};
  double d_pose2[3] = {0.0, 0.0, 0.0};
  double d_dt = 0.0;
};

// Signed forward speed of a differential-drive base: the displacement projected on the mean
// heading, theta_m = theta1 + normalize(theta2 - theta1) / 2, divided by dt.
//   v = (dx cos theta_m + dy sin theta_m) / dt
// Why the mean heading: when the non-holonomic constraint holds (the pose pair lies on a circular
// arc) the chord is exactly along theta_m, so |v| equals chord / dt like the references'
// sign * |dp| / dt, but unlike that form it is smooth at dp = 0 and its sign never jumps.
inline RateGradient SignedProjectedSpeed(const double* p1, const double* p2, double dt) {
  const double dx = p2[0] - p1[0];
  const double dy = p2[1] - p1[1];
  const double theta_m = p1[2] + 0.5 * NormalizeAngle(p2[2] - p1[2]);
  const double c = std::cos(theta_m);
  const double s = std::sin(theta_m);
  const double proj = dx * c + dy * s;
  const double d_theta_m = -dx * s + dy * c;
  RateGradient g;
  g.value = proj / dt;
  g.d_pose1[0] = -c / dt;
  g.d_pose1[1] = -s / dt;
  g.d_pose1[2] = 0.5 * d_theta_m / dt;
  g.d_pose2[0] = c / dt;
  g.d_pose2[1] = s / dt;
  g.d_pose2[2] = 0.5 * d_theta_m / dt;
  g.d_dt = -g.value / dt;
  return g;
}

// Lateral speed (robot-frame vy, left positive) of a holonomic base, in the same mean-heading
// frame: v_lat = (-dx sin theta_m + dy cos theta_m) / dt.
inline RateGradient LateralSpeed(const double* p1, const double* p2, double dt) {
  const double dx = p2[0] - p1[0];
  const double dy = p2[1] - p1[1];
  const double theta_m = p1[2] + 0.5 * NormalizeAngle(p2[2] - p1[2]);
  const double c = std::cos(theta_m);
  const double s = std::sin(theta_m);
  const double lat = -dx * s + dy * c;
  const double d_theta_m = -dx * c - dy * s;
  RateGradient g;
  g.value = lat / dt;
  g.d_pose1[0] = s / dt;
  g.d_pose1[1] = -c / dt;
  g.d_pose1[2] = 0.5 * d_theta_m / dt;
  g.d_pose2[0] = -s / dt;
  g.d_pose2[1] = c / dt;
  g.d_pose2[2] = 0.5 * d_theta_m / dt;
  g.d_dt = -g.value / dt;
  return g;
}

// Speed of a walking human, direction-agnostic: v = |dp| / dt. At dp = 0 the norm has no
// gradient; the zero subgradient is used there (the value, 0, stays exact and finite).
inline RateGradient EuclideanSpeed(const double* p1, const double* p2, double dt) {
  const double dx = p2[0] - p1[0];
  const double dy = p2[1] - p1[1];
  const double n = std::sqrt(dx * dx + dy * dy);
  RateGradient g;
  g.value = n / dt;
  if (n > 1e-12) {
    g.d_pose1[0] = -dx / (n * dt);
    g.d_pose1[1] = -dy / (n * dt);
    g.d_pose2[0] = dx / (n * dt);
    g.d_pose2[1] = dy / (n * dt);
  }
  g.d_dt = -g.value / dt;
  return g;
}

// Angular speed: omega = normalize(theta2 - theta1) / dt (normalised so a turn across +-pi is
// the short way round, not a full revolution).
inline RateGradient AngularSpeed(const double* p1, const double* p2, double dt) {
  RateGradient g;
  g.value = NormalizeAngle(p2[2] - p1[2]) / dt;
  g.d_pose1[2] = -1.0 / dt;
  g.d_pose2[2] = 1.0 / dt;
  g.d_dt = -g.value / dt;
  return g;
}

// The acceleration between the rates of two successive pose pairs (poses 0-1 over dt1, poses 1-2
// over dt2): a = 2 (r2 - r1) / (dt1 + dt2). Writes the gradient with respect to the three poses
// and the two dts.
struct AccelerationGradient {
  double value = 0.0;
  double d_pose[3][3] = {};
  double d_dt[2] = {0.0, 0.0};
};

inline AccelerationGradient AccelerationFromRates(const RateGradient& r1, const RateGradient& r2,
                                                  double dt1, double dt2) {
  const double total = dt1 + dt2;
  AccelerationGradient a;
  a.value = 2.0 * (r2.value - r1.value) / total;
  const double k = 2.0 / total;
  for (int c = 0; c < 3; ++c) {
    a.d_pose[0][c] = -k * r1.d_pose1[c];
    a.d_pose[1][c] = k * (r2.d_pose1[c] - r1.d_pose2[c]);
    a.d_pose[2][c] = k * r2.d_pose2[c];
  }
  a.d_dt[0] = -k * r1.d_dt - a.value / total;
  a.d_dt[1] = k * r2.d_dt - a.value / total;
  return a;
}

// True when every value is finite and dt is positive: the precondition of the rates above.
inline bool ValidTimeStep(double dt) { return std::isfinite(dt) && dt > 0.0; }
inline bool FinitePose(const double* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Writes a scalar's gradient as row `row` of a row-major jacobian block, if that block is wanted.
inline void WriteRow(double** jacobians, int block, int row, int block_size, const double* grad) {
  if (jacobians == nullptr || jacobians[block] == nullptr) return;
  for (int c = 0; c < block_size; ++c) jacobians[block][row * block_size + c] = grad[c];
}
inline void WriteScaledRow(double** jacobians, int block, int row, int block_size,
                           const double* grad, double scale) {
  if (jacobians == nullptr || jacobians[block] == nullptr) return;
  for (int c = 0; c < block_size; ++c) jacobians[block][row * block_size + c] = scale * grad[c];
}
// Zeroes every requested block (used before filling sparse rows, and on rejected evaluations).
inline void ZeroJacobians(double** jacobians, int num_blocks, const int* block_sizes,
                          int residual_dim) {
  if (jacobians == nullptr) return;
  for (int b = 0; b < num_blocks; ++b) {
    if (jacobians[b] == nullptr) continue;
    for (int i = 0; i < residual_dim * block_sizes[b]; ++i) jacobians[b][i] = 0.0;
  }
}

}  // namespace coopnav::planner
