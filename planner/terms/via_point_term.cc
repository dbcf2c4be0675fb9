#include "planner/terms/via_point_term.h"

#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

bool ViaPointTerm::Evaluate(const double* const* parameters, double* residuals,
                            double** jacobians) const {
  const double* p = parameters[0];
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    const double j[6] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    for (int i = 0; i < 6; ++i) jacobians[0][i] = j[i];
  }
  if (!FinitePose(p)) {
    residuals[0] = residuals[1] = 0.0;
    return false;
  }
  residuals[0] = p[0] - via_point_.x;
  residuals[1] = p[1] - via_point_.y;
  return true;
}

}  // namespace coopnav::planner
