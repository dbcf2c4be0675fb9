// Numerical guards shared by the social geometry.
#pragma once

namespace coopnav::planner::social {

// Centre distances are floored here wherever a measure divides by them (1/|C|, 1/|C|^2), so the
// measures stay finite when a robot and a human centre coincide; the gradient w.r.t. the centre
// offset is zero below the floor.
inline constexpr double kMinCentreDistanceM = 0.05;

// Width of the smooth norm sqrt(|v|^2 + delta^2) - delta used for speeds that appear inside a
// cost (differentiable at a standing agent; the value differs from |v| by less than delta).
inline constexpr double kSmoothSpeedDeltaMps = 0.01;

}  // namespace coopnav::planner::social
