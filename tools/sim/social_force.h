// The social force model (Helbing & Molnár, in the Moussaïd form used by HuNavSim / lightsfm),
// with the parameters of ../shared/reference/evaluation.md:
//   F_goal     = k_d (v_desired ê − v) / τ                          (τ = 0.5 s, k_d = 2.0)
//   F_obstacle = k_o exp(−d / σ_o) · (unit vector away from the nearest obstacle point),
//                d = distance from the agent's surface                 (k_o = 10, σ_o = 0.2 m)
//   F_social   = Σ_j k_s (f_v t + f_θ n_left(t)),                     (k_s = 2.1)
//     I = λ (v_i − v_j) + ê_ij (ê_ij: unit vector from i to j), t = I / |I|, B = γ |I|,
//     θ = signed angle from t to ê_ij, d = |p_j − p_i|,
//     f_v = −exp(−d/B − (n′ B θ)²), f_θ = −sign(θ) exp(−d/B − (n B θ)²)   (λ 2, γ 0.35, n 2, n′ 3)
// Integration: v += F dt, |v| clamped to v_desired, p += v dt.
#pragma once

#include <span>

#include "common/geometry.h"

namespace coopnav::sim {

struct SocialForceParams {
  double relaxation_time_s = 0.5;
  double goal_factor = 2.0;
  double obstacle_factor = 10.0;
  double obstacle_sigma_m = 0.2;
  double social_factor = 2.1;
  double lambda = 2.0;
  double gamma = 0.35;
  double n = 2.0;
  double n_prime = 3.0;
};

struct SfmAgent {
  Vec2 position;
  Vec2 velocity;
};

Vec2 GoalForce(const SfmAgent& self, Vec2 direction_to_goal, double desired_speed_mps,
               const SocialForceParams& p);
// distance_m: from the agent's surface to the obstacle point; `away`: unit vector from the
// obstacle point to the agent.
Vec2 ObstacleForce(double distance_m, Vec2 away, const SocialForceParams& p);
// The interaction force another agent exerts on `self`.
Vec2 SocialForce(const SfmAgent& self, const SfmAgent& other, const SocialForceParams& p);
// v += F dt clamped to max_speed, p += v dt.
void IntegrateSfm(Vec2 force, double max_speed_mps, double dt_s, SfmAgent* agent);

}  // namespace coopnav::sim
