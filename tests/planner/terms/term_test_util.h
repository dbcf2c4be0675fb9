// Helpers shared by the term tests: evaluating a term on plain vectors, and checking its analytic
// Jacobian against central differences over many seeded random states.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "planner/solver/term.h"
#include "tests/planner/jacobian_check.h"

namespace coopnav::planner::testing {

using Blocks = std::vector<std::vector<double>>;

struct Evaluation {
  bool ok = false;
  std::vector<double> residuals;
};

inline Evaluation Eval(const Term& term, const Blocks& blocks) {
  std::vector<const double*> params;
  for (const auto& b : blocks) params.push_back(b.data());
  Evaluation e;
  e.residuals.assign(term.residual_dim(), NAN);
  e.ok = term.Evaluate(params.data(), e.residuals.data(), nullptr);
  return e;
}

inline double Residual(const Term& term, const Blocks& blocks, int row = 0) {
  const Evaluation e = Eval(term, blocks);
  EXPECT_TRUE(e.ok);
  return e.residuals[row];
}

inline bool AllFinite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// Random state generators.
inline double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline std::vector<double> RandomPose(std::mt19937& rng, double extent = 3.0) {
  return {Uniform(rng, -extent, extent), Uniform(rng, -extent, extent),
          Uniform(rng, -std::numbers::pi, std::numbers::pi)};
}
// The next pose of a band: a step of up to `step` metres in any direction and a heading change
// of up to `turn` radians.
inline std::vector<double> NextPose(std::mt19937& rng, const std::vector<double>& p,
                                    double step = 0.6, double turn = 1.0) {
  return {p[0] + Uniform(rng, -step, step), p[1] + Uniform(rng, -step, step),
          p[2] + Uniform(rng, -turn, turn)};
}
inline std::vector<double> RandomDt(std::mt19937& rng) { return {Uniform(rng, 0.15, 1.0)}; }

struct RandomCheckSummary {
  int states = 0;
  int active = 0;  // states with a non-zero residual
  double worst_error = 0.0;
  std::string worst;
};

// Checks the Jacobian at `count` random states drawn by `sample` (seeded), and that every
// residual is finite. Returns the summary so callers can also require that enough states were
// active (a Jacobian check over all-zero residuals would prove little).
inline RandomCheckSummary CheckJacobianAtRandomStates(
    const Term& term, const std::function<Blocks(std::mt19937&)>& sample, int count = 1000,
    unsigned seed = 12345, double tolerance = 1e-5) {
  std::mt19937 rng(seed);
  RandomCheckSummary s;
  for (int i = 0; i < count; ++i) {
    const Blocks blocks = sample(rng);
    const Evaluation e = Eval(term, blocks);
    EXPECT_TRUE(e.ok) << "state " << i;
    EXPECT_TRUE(AllFinite(e.residuals)) << "state " << i;
    bool active = false;
    for (double r : e.residuals) active = active || r != 0.0;
    if (active) ++s.active;
    const JacobianCheckResult j = CheckJacobian(term, blocks);
    if (j.max_abs_error > s.worst_error) {
      s.worst_error = j.max_abs_error;
      s.worst = "state " + std::to_string(i) + ": " + j.worst;
    }
    ++s.states;
  }
  EXPECT_LT(s.worst_error, tolerance) << term.name() << " worst " << s.worst;
  return s;
}

// The Jacobian must have been written for every requested block (even where it is zero): fills
// the buffers with NaN first and checks none is left.
inline void ExpectJacobianFullyWritten(const Term& term, const Blocks& blocks) {
  std::vector<const double*> params;
  for (const auto& b : blocks) params.push_back(b.data());
  std::vector<std::vector<double>> jac(term.num_blocks());
  std::vector<double*> ptrs;
  for (int b = 0; b < term.num_blocks(); ++b) {
    jac[b].assign(term.residual_dim() * term.block_sizes()[b], NAN);
    ptrs.push_back(jac[b].data());
  }
  std::vector<double> r(term.residual_dim(), NAN);
  term.Evaluate(params.data(), r.data(), ptrs.data());
  EXPECT_TRUE(AllFinite(r));
  for (int b = 0; b < term.num_blocks(); ++b) EXPECT_TRUE(AllFinite(jac[b])) << "block " << b;
}

}  // namespace coopnav::planner::testing
