#include "tools/sim/social_force.h"

#include <cmath>

namespace coopnav::sim {

Vec2 GoalForce(const SfmAgent& self, Vec2 direction_to_goal, double desired_speed_mps,
               const SocialForceParams& p) {
  return (p.goal_factor / p.relaxation_time_s) *
         (desired_speed_mps * direction_to_goal - self.velocity);
}

Vec2 ObstacleForce(double distance_m, Vec2 away, const SocialForceParams& p) {
  return p.obstacle_factor * std::exp(-distance_m / p.obstacle_sigma_m) * away;
}

Vec2 SocialForce(const SfmAgent& self, const SfmAgent& other, const SocialForceParams& p) {
  const Vec2 diff = other.position - self.position;
  const double d = diff.Norm();
  if (d < 1e-9) return {};
  const Vec2 e = (1.0 / d) * diff;
  const Vec2 interaction = p.lambda * (self.velocity - other.velocity) + e;
  const double len = interaction.Norm();
  if (len < 1e-12) return {};
  const Vec2 t = (1.0 / len) * interaction;
  const double theta = std::atan2(t.Cross(e), t.Dot(e));  // from t to e
  const double b = p.gamma * len;
  const double fv = -std::exp(-d / b - std::pow(p.n_prime * b * theta, 2));
  const double sign = theta > 0.0 ? 1.0 : (theta < 0.0 ? -1.0 : 0.0);
  const double ftheta = -sign * std::exp(-d / b - std::pow(p.n * b * theta, 2));
  const Vec2 left{-t.y, t.x};
  return p.social_factor * (fv * t + ftheta * left);
}

void IntegrateSfm(Vec2 force, double max_speed_mps, double dt_s, SfmAgent* a) {
  a->velocity = a->velocity + dt_s * force;
  const double speed = a->velocity.Norm();
  if (speed > max_speed_mps) a->velocity = (max_speed_mps / speed) * a->velocity;
  a->position = a->position + dt_s * a->velocity;
}

}  // namespace coopnav::sim
