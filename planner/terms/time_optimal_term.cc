#include "planner/terms/time_optimal_term.h"

#include <cmath>

namespace coopnav::planner {

bool TimeOptimalTerm::Evaluate(const double* const* parameters, double* residuals,
                               double** jacobians) const {
  const double dt = parameters[0][0];
  if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 1.0;
  if (!std::isfinite(dt)) {
    residuals[0] = 0.0;
    return false;
  }
  residuals[0] = dt;
  return true;
}

}  // namespace coopnav::planner
