// Test helper: compares a term's analytic Jacobian with central differences.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/solver/term.h"

namespace coopnav::planner::testing {

struct JacobianCheckResult {
  double max_abs_error = 0.0;
  std::string worst;  // "block b, row r, col c: analytic a vs numeric n"
};

// Central differences with step h on every parameter of every block; returns the worst
// absolute mismatch, scaled by max(1, |numeric|) so large entries are compared relatively.
// Points where the residual is not differentiable (a hinge exactly at its threshold) are
// measure-zero under random sampling; callers sample random states.
inline JacobianCheckResult CheckJacobian(const Term& term, std::vector<std::vector<double>> blocks,
                                         double h = 1e-6) {
  const int nr = term.residual_dim();
  const int nb = term.num_blocks();
  std::vector<const double*> params(nb);
  for (int b = 0; b < nb; ++b) params[b] = blocks[b].data();
  std::vector<std::vector<double>> jac(nb);
  std::vector<double*> jac_ptrs(nb);
  for (int b = 0; b < nb; ++b) {
    jac[b].assign(nr * term.block_sizes()[b], 0.0);
    jac_ptrs[b] = jac[b].data();
  }
  std::vector<double> r0(nr), rp(nr), rm(nr);
  JacobianCheckResult result;
  if (!term.Evaluate(params.data(), r0.data(), jac_ptrs.data())) {
    result.max_abs_error = INFINITY;
    result.worst = "Evaluate returned false";
    return result;
  }
  for (int b = 0; b < nb; ++b) {
    for (int c = 0; c < term.block_sizes()[b]; ++c) {
      const double saved = blocks[b][c];
      blocks[b][c] = saved + h;
      const bool okp = term.Evaluate(params.data(), rp.data(), nullptr);
      blocks[b][c] = saved - h;
      const bool okm = term.Evaluate(params.data(), rm.data(), nullptr);
      blocks[b][c] = saved;
      if (!okp || !okm) continue;
      for (int r = 0; r < nr; ++r) {
        const double numeric = (rp[r] - rm[r]) / (2.0 * h);
        const double analytic = jac[b][r * term.block_sizes()[b] + c];
        const double err = std::abs(numeric - analytic) / std::max(1.0, std::abs(numeric));
        if (err > result.max_abs_error) {
          result.max_abs_error = err;
          result.worst = "block " + std::to_string(b) + ", row " + std::to_string(r) + ", col " +
                         std::to_string(c) + ": analytic " + std::to_string(analytic) +
                         " vs numeric " + std::to_string(numeric);
        }
      }
    }
  }
  return result;
}

}  // namespace coopnav::planner::testing
