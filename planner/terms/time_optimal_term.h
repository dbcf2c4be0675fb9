// Time optimality: every time interval of a band costs its length, so the band is as fast as
// the other terms allow.
//
//   r = dt_i
// Blocks: dt_i (1). Used for the robot band ("robot_time_optimal") and, with its own weight, for
// the human bands ("human_time_optimal"); the name is given at construction.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class TimeOptimalTerm final : public SizedTerm<1, 1> {
 public:
  // `name` must outlive the term (a string literal).
  explicit TimeOptimalTerm(const char* name = "robot_time_optimal") : name_(name) {}

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return name_; }

 private:
  const char* name_;
};

}  // namespace coopnav::planner
