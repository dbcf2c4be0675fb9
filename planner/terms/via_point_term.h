// Via-point attraction: pulls a band pose towards a point of the global plan (robot) or of the
// predicted path (human).
//
//   r = [x_i - via_x, y_i - via_y]
// The references use the scalar |p_i - via|; its square is the same cost weight * |p_i - via|^2,
// and the vector form is differentiable where the scalar is not (at the via-point itself, which
// is exactly where the optimiser drives it). Blocks: pose i (3).
#pragma once

#include "common/geometry.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class ViaPointTerm final : public SizedTerm<2, 3> {
 public:
  // `name` must outlive the term (a string literal): "robot_via_point" or "human_via_point".
  explicit ViaPointTerm(const char* name = "robot_via_point") : name_(name) {}

  void set_via_point(Vec2 via_point_in_map) { via_point_ = via_point_in_map; }
  Vec2 via_point() const { return via_point_; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return name_; }

 private:
  const char* name_;
  Vec2 via_point_;
};

}  // namespace coopnav::planner
