#include "planner/terms/heading_alignment_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

bool HeadingAlignmentTerm::Evaluate(const double* const* parameters, double* residuals,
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
  const double tm = p1[2] + 0.5 * NormalizeAngle(p2[2] - p1[2]);
  const double c = std::cos(tm);
  const double s = std::sin(tm);
  residuals[0] = -dx * s + dy * c;
  // d r / d theta_m = -(dx cos + dy sin) = -forward; theta_m moves by 1/2 with each heading.
  const double dtm = -0.5 * (dx * c + dy * s);
  const double g1[3] = {s, -c, dtm};
  const double g2[3] = {-s, c, dtm};
  WriteRow(jacobians, 0, 0, 3, g1);
  WriteRow(jacobians, 1, 0, 3, g2);
  return true;
}

}  // namespace coopnav::planner
