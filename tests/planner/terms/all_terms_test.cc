// Properties every term must have, checked on all of them at once: finite residuals and
// Jacobians at degenerate states (coincident poses, tiny dt, far-away coordinates, zero motion),
// rejection of non-finite inputs, and no heap allocation inside Evaluate (it runs in the
// real-time cycle).
// GCC 12 flags malloc/free inside a replaced global operator new/delete as mismatched once it
// inlines them; the pairing is correct (both replaced together here).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <vector>

#include "planner/social/footprint.h"
#include "planner/terms/directional_term.h"
#include "planner/terms/forward_drive_term.h"
#include "planner/terms/human_acceleration_term.h"
#include "planner/terms/human_human_safety_term.h"
#include "planner/terms/human_nominal_speed_term.h"
#include "planner/terms/human_obstacle_term.h"
#include "planner/terms/human_progress_term.h"
#include "planner/terms/human_robot_safety_term.h"
#include "planner/terms/human_start_acceleration_term.h"
#include "planner/terms/human_velocity_term.h"
#include "planner/terms/kinematics_term.h"
#include "planner/terms/passing_speed_term.h"
#include "planner/terms/relative_velocity_term.h"
#include "planner/terms/robot_acceleration_term.h"
#include "planner/terms/robot_goal_acceleration_term.h"
#include "planner/terms/robot_holonomic_acceleration_term.h"
#include "planner/terms/robot_holonomic_boundary_acceleration_term.h"
#include "planner/terms/robot_holonomic_velocity_term.h"
#include "planner/terms/robot_obstacle_term.h"
#include "planner/terms/robot_start_acceleration_term.h"
#include "planner/terms/robot_velocity_term.h"
#include "planner/terms/terms_options.h"
#include "planner/terms/time_optimal_term.h"
#include "planner/terms/ttc_term.h"
#include "planner/terms/via_point_term.h"
#include "planner/terms/visibility_term.h"

// Counting global allocator: counts only while g_counting is set.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace coopnav::planner {
namespace {

using social::RobotFootprint;

const RobotFootprint kCircle = RobotFootprint::Circle(0.34);
const RobotFootprint kPolygon =
    RobotFootprint::Polygon({{0.4, 0.3}, {-0.2, 0.3}, {-0.2, -0.3}, {0.4, -0.3}});

std::vector<std::unique_ptr<Term>> AllTerms() {
  const TermsOptions o;
  const double eps = o.penalty_epsilon;
  std::vector<std::unique_ptr<Term>> t;
  const auto& rv = o.robot_velocity;
  t.push_back(std::make_unique<RobotVelocityTerm>(rv.max_forward_mps, rv.max_backward_mps,
                                                  rv.max_angular_radps, eps));
  t.push_back(std::make_unique<RobotHolonomicVelocityTerm>(
      rv.max_forward_mps, rv.max_backward_mps, rv.max_lateral_mps, rv.max_angular_radps, eps));
  const auto& ra = o.robot_acceleration;
  t.push_back(
      std::make_unique<RobotAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps));
  auto start =
      std::make_unique<RobotStartAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps);
  start->set_start_velocity(0.5, 0.2);
  t.push_back(std::move(start));
  t.push_back(
      std::make_unique<RobotGoalAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps));
  t.push_back(std::make_unique<RobotHolonomicAccelerationTerm>(ra.max_linear_mps2,
                                                               ra.max_angular_radps2, eps));
  t.push_back(std::make_unique<RobotHolonomicBoundaryAccelerationTerm>(
      RobotHolonomicBoundaryAccelerationTerm::Boundary::kStart, ra.max_linear_mps2,
      ra.max_angular_radps2, eps));
  t.push_back(std::make_unique<KinematicsTerm>());
  t.push_back(std::make_unique<ForwardDriveTerm>(0.0));
  t.push_back(std::make_unique<TimeOptimalTerm>());
  t.push_back(std::make_unique<ViaPointTerm>());
  for (const RobotFootprint* f : {&kCircle, &kPolygon}) {
    t.push_back(std::make_unique<RobotObstacleTerm>(f, o.robot_obstacle.min_distance_m,
                                                    o.robot_obstacle.shape_s, eps));
    t.push_back(std::make_unique<HumanRobotSafetyTerm>(f, o.human_radius_m,
                                                       o.human_robot_safety.min_distance_m, eps));
  }
  t.push_back(std::make_unique<HumanObstacleTerm>(o.human_radius_m, o.human_obstacle.min_distance_m,
                                                  o.human_obstacle.shape_s, eps));
  t.push_back(std::make_unique<HumanVelocityTerm>(o.human_velocity.max_speed_mps,
                                                  o.human_velocity.max_angular_radps, eps));
  t.push_back(std::make_unique<HumanNominalSpeedTerm>(o.human_nominal_speed.nominal_speed_mps));
  auto progress = std::make_unique<HumanProgressTerm>(o.human_progress.max_backward_mps);
  progress->set_direction({0.6, -0.8});
  t.push_back(std::move(progress));
  t.push_back(std::make_unique<HumanAccelerationTerm>(
      o.human_acceleration.max_linear_mps2, o.human_acceleration.max_angular_radps2, eps));
  auto human_start = std::make_unique<HumanStartAccelerationTerm>(
      o.human_acceleration.max_linear_mps2, o.human_acceleration.max_angular_radps2, eps);
  human_start->set_start_velocity(1.0, -0.2);
  t.push_back(std::move(human_start));
  t.push_back(std::make_unique<HumanHumanSafetyTerm>(o.human_radius_m, o.human_radius_m,
                                                     o.human_human_safety.min_distance_m, eps));
  const auto& ttc = o.time_to_collision;
  t.push_back(std::make_unique<TtcTerm>(kCircle.circumscribed_radius_m(), o.human_radius_m,
                                        ttc.threshold_s, ttc.alpha, ttc.graze_band, eps));
  t.push_back(std::make_unique<DirectionalTerm>(o.directional.threshold_per_s, eps));
  t.push_back(std::make_unique<RelativeVelocityTerm>(o.relative_velocity.threshold, eps));
  const auto& ps = o.passing_speed;
  t.push_back(std::make_unique<PassingSpeedTerm>(kCircle.circumscribed_radius_m(),
                                                 o.human_radius_m, ps.near_distance_m,
                                                 ps.far_distance_m, ps.near_speed_mps, 0.7, eps));
  t.push_back(
      std::make_unique<VisibilityTerm>(o.visibility.field_of_view_rad, o.visibility.range_m, eps));
  return t;
}

// Storage for one evaluation, sized once for a term.
struct Buffers {
  std::vector<std::vector<double>> blocks;
  std::vector<const double*> params;
  std::vector<double> residuals;
  std::vector<std::vector<double>> jac;
  std::vector<double*> jac_ptrs;

  explicit Buffers(const Term& term) {
    for (int b = 0; b < term.num_blocks(); ++b) {
      blocks.emplace_back(term.block_sizes()[b], 0.0);
      jac.emplace_back(term.residual_dim() * term.block_sizes()[b], NAN);
    }
    for (int b = 0; b < term.num_blocks(); ++b) {
      params.push_back(blocks[b].data());
      jac_ptrs.push_back(jac[b].data());
    }
    residuals.assign(term.residual_dim(), NAN);
  }
  bool Evaluate(const Term& term) {
    return term.Evaluate(params.data(), residuals.data(), jac_ptrs.data());
  }
  bool AllFinite() const {
    for (double r : residuals) {
      if (!std::isfinite(r)) return false;
    }
    for (const auto& j : jac) {
      for (double v : j) {
        if (!std::isfinite(v)) return false;
      }
    }
    return true;
  }
};

// Fills every pose block with `pose` plus `step` times its index, every dt block with `dt`.
void Fill(Buffers& b, const Term& term, double x, double y, double theta, double step, double dt) {
  int pose_index = 0;
  for (int k = 0; k < term.num_blocks(); ++k) {
    if (term.block_sizes()[k] == 1) {
      b.blocks[k][0] = dt;
    } else {
      b.blocks[k] = {x + step * pose_index, y, theta};
      ++pose_index;
    }
  }
}

TEST(AllTerms, FiniteAtDegenerateStates) {
  struct State {
    double x, y, theta, step, dt;
  };
  const State states[] = {
      {0, 0, 0, 0, 1e-9},      // everything coincident, tiny dt
      {0, 0, 0, 0, 1.0},       // standing still
      {1e6, -1e6, 0, 0, 0.3},  // far from the origin
      {0, 0, 3.14159, 1e-12, 0.3}, {0.3, 0.1, -3.14159, 5.0, 1e-6},  // enormous speed
      {0, 0, 100.0, 0.1, 1e3},  // unnormalised heading, huge dt
  };
  for (const auto& term : AllTerms()) {
    Buffers b(*term);
    for (const State& s : states) {
      Fill(b, *term, s.x, s.y, s.theta, s.step, s.dt);
      EXPECT_TRUE(b.Evaluate(*term)) << term->name();
      EXPECT_TRUE(b.AllFinite()) << term->name() << " at x=" << s.x << " step=" << s.step;
    }
  }
}

TEST(AllTerms, RejectNonFiniteInputsWithFiniteOutputs) {
  for (const auto& term : AllTerms()) {
    Buffers b(*term);
    Fill(b, *term, 0, 0, 0, 0.2, 0.5);
    b.blocks[0][0] = NAN;
    EXPECT_FALSE(b.Evaluate(*term)) << term->name();
    EXPECT_TRUE(b.AllFinite()) << term->name();
  }
}

TEST(AllTerms, EvaluateDoesNotAllocate) {
  for (const auto& term : AllTerms()) {
    Buffers b(*term);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    long allocations = 0;
    for (int i = 0; i < 200; ++i) {
      for (auto& block : b.blocks) {
        for (double& v : block) v = u(rng);
      }
      for (int k = 0; k < term->num_blocks(); ++k) {
        if (term->block_sizes()[k] == 1) b.blocks[k][0] = 0.1 + std::abs(b.blocks[k][0]);
      }
      g_allocations = 0;
      g_counting = true;
      b.Evaluate(*term);
      g_counting = false;
      allocations += g_allocations;
    }
    EXPECT_EQ(allocations, 0) << term->name();
  }
  // The counter works: a vector allocation is seen.
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(10);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

}  // namespace
}  // namespace coopnav::planner
