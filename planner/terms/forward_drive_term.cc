#include "planner/terms/forward_drive_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

bool ForwardDriveTerm::Evaluate(const double* const* parameters, double* residuals,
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
  const double c = std::cos(p1[2]);
  const double s = std::sin(p1[2]);
  double d = 0.0;
  residuals[0] = PenaltyBelow(dx * c + dy * s, 0.0, epsilon_, &d);
  const double g1[3] = {-d * c, -d * s, d * (-dx * s + dy * c)};
  const double g2[3] = {d * c, d * s, 0.0};
  WriteRow(jacobians, 0, 0, 3, g1);
  WriteRow(jacobians, 1, 0, 3, g2);
  return true;
}

}  // namespace coopnav::planner
