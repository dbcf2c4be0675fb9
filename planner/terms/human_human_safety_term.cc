#include "planner/terms/human_human_safety_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanHumanSafetyTerm::HumanHumanSafetyTerm(double radius_k_m, double radius_l_m,
                                           double min_distance_m, double penalty_epsilon)
    : radius_k_m_(radius_k_m),
      radius_l_m_(radius_l_m),
      min_distance_m_(min_distance_m),
      epsilon_(penalty_epsilon) {}

bool HumanHumanSafetyTerm::Evaluate(const double* const* parameters, double* residuals,
                                    double** jacobians) const {
  const double* pk = parameters[0];
  const double* pl = parameters[1];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!FinitePose(pk) || !FinitePose(pl)) {
    residuals[0] = 0.0;
    return false;
  }
  const double dx = pk[0] - pl[0];
  const double dy = pk[1] - pl[1];
  const double n = std::sqrt(dx * dx + dy * dy);
  double k = 0.0;
  residuals[0] = PenaltyBelow(n - radius_k_m_ - radius_l_m_, min_distance_m_, epsilon_, &k);
  if (n > 1e-12) {
    const double gk[3] = {k * dx / n, k * dy / n, 0.0};
    const double gl[3] = {-gk[0], -gk[1], 0.0};
    WriteRow(jacobians, 0, 0, 3, gk);
    WriteRow(jacobians, 1, 0, 3, gl);
  }
  return true;
}

}  // namespace coopnav::planner
