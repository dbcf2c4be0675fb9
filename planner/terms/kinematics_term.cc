#include "planner/terms/kinematics_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

bool KinematicsTerm::Evaluate(const double* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* p1 = parameters[0];
  const double* p2 = parameters[1];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!FinitePose(p1) || !FinitePose(p2)) {
    residuals[0] = 0.0;
    return false;
  }
  const double dx = p2[0] - p1[0];
  const double dy = p2[1] - p1[1];
  const double c1 = std::cos(p1[2]);
  const double s1 = std::sin(p1[2]);
  const double c2 = std::cos(p2[2]);
  const double s2 = std::sin(p2[2]);
  residuals[0] = (c1 + c2) * dy - (s1 + s2) * dx;
  const double g1[3] = {s1 + s2, -(c1 + c2), -s1 * dy - c1 * dx};
  const double g2[3] = {-(s1 + s2), c1 + c2, -s2 * dy - c2 * dx};
  WriteRow(jacobians, 0, 0, 3, g1);
  WriteRow(jacobians, 1, 0, 3, g2);
  return true;
}

}  // namespace coopnav::planner
