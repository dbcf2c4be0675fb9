// Hinge penalties shared by every bounded term, with their derivatives.
//
// These are the reference planners' penalty helpers (planner-formulas.md, "Penalty helpers"):
//   below(x, a, eps)          = a + eps - x   if x < a + eps,  else 0
//   above(x, a, eps)          = x - (a - eps) if x > a - eps,  else 0
//   interval(x, lo, hi, eps)  = below(x, lo, eps) if x < lo + eps,
//                               above(x, hi, eps) if x > hi - eps, else 0
// and the paper's obstacle penalty (eq. 3, parameter S >= 0):
//   obstacle(d, d_o, eps, S)  = (d_o + eps - d) / (S d + 1)  if 0 <= d < d_o + eps,
//                               d_o + eps - d                 if d < 0,  else 0.
// Each writes d value / d x into *derivative (never null). The derivative at a hinge's kink is
// taken from the zero side; such points are measure-zero in the optimisation.
//   smoothstep(x)             = 3 x^2 - 2 x^3 on [0, 1], 0 below, 1 above: a C1 fade-in (zero
//                               slope at both ends), for terms that must switch on continuously.
#pragma once

namespace coopnav::planner {

inline double PenaltyBelow(double x, double a, double epsilon, double* derivative) {
  const double bound = a + epsilon;
  if (x < bound) {
    *derivative = -1.0;
    return bound - x;
  }
  *derivative = 0.0;
  return 0.0;
}

inline double PenaltyAbove(double x, double a, double epsilon, double* derivative) {
  const double bound = a - epsilon;
  if (x > bound) {
    *derivative = 1.0;
    return x - bound;
  }
  *derivative = 0.0;
  return 0.0;
}

// If the interval is narrower than 2 eps the lower branch wins, as in the references.
inline double PenaltyInterval(double x, double lo, double hi, double epsilon, double* derivative) {
  if (x < lo + epsilon) {
    *derivative = -1.0;
    return lo + epsilon - x;
  }
  if (x > hi - epsilon) {
    *derivative = 1.0;
    return x - (hi - epsilon);
  }
  *derivative = 0.0;
  return 0.0;
}

// Paper eq. 3. Continuous at d = 0 (both branches equal d_o + eps there) and at d = d_o + eps;
// for S > 0 the penalty between 0 and d_o + eps is smaller than the plain hinge, so the robot
// accepts being closer to a wall than to a person (whose safety term has no such softening).
// Requires S >= 0 (checked by the options reader), so S d + 1 >= 1 on the branch that divides.
inline double PenaltyObstacle(double d, double min_distance, double epsilon, double shape_s,
                              double* derivative) {
  const double bound = min_distance + epsilon;
  if (d >= bound) {
    *derivative = 0.0;
    return 0.0;
  }
  if (d < 0.0) {
    *derivative = -1.0;
    return bound - d;
  }
  const double denom = shape_s * d + 1.0;
  *derivative = -(1.0 + shape_s * bound) / (denom * denom);
  return (bound - d) / denom;
}

inline double Smoothstep(double x, double* derivative) {
  if (!(x > 0.0)) {
    *derivative = 0.0;
    return 0.0;
  }
  if (x >= 1.0) {
    *derivative = 0.0;
    return 1.0;
  }
  *derivative = 6.0 * x * (1.0 - x);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace coopnav::planner
