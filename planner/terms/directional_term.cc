#include "planner/terms/directional_term.h"

#include "planner/social/directional.h"
#include "planner/terms/pair_motion.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

bool DirectionalTerm::Evaluate(const double* const* parameters, double* residuals,
                               double** jacobians) const {
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  PairMotion m;
  if (!ReadPairMotion(parameters, &m)) return false;
  const social::DirectionalMeasure c =
      social::ComputeDirectionalMeasure(m.c, m.v_robot - m.v_human);
  double k = 0.0;
  residuals[0] = PenaltyAbove(c.value, threshold_per_s_, epsilon_, &k);
  if (k != 0.0) WritePairMotionRow(m, k * c.d_c, k * c.d_v, -k * c.d_v, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
