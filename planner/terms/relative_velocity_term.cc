#include "planner/terms/relative_velocity_term.h"

#include "planner/social/directional.h"
#include "planner/terms/pair_motion.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

bool RelativeVelocityTerm::Evaluate(const double* const* parameters, double* residuals,
                                    double** jacobians) const {
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  PairMotion m;
  if (!ReadPairMotion(parameters, &m)) return false;
  const social::RelativeVelocityMeasure c =
      social::ComputeRelativeVelocityMeasure(m.c, m.v_robot, m.v_human);
  double k = 0.0;
  residuals[0] = PenaltyAbove(c.value, threshold_, epsilon_, &k);
  if (k != 0.0) WritePairMotionRow(m, k * c.d_c, k * c.d_v_robot, k * c.d_v_human, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
