// Real pedestrians replayed from an ETH/UCY annotation file (tools/coopnav/crowd_import.h:
// C1 Hermite curves through the 0.4 s annotations), inside a time window of the file, rotated
// and offset into the map. Non-reactive: the robot cannot change what they do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "tools/sim/scenario.h"

namespace coopnav::sim {

class ReplayCrowd {
 public:
  struct State {
    bool active = false;
    Pose2D pose_in_map;
    Vec2 velocity_in_map;
    double yaw_rate_radps = 0.0;
  };

  // `window_start_s`: the file time that becomes simulation time 0 (the scenario's, with its
  // per-seed jitter applied). Only pedestrians present in the window are kept.
  bool Load(const ReplaySpec& spec, double window_start_s, std::string* error);

  size_t size() const { return ids_.size(); }
  uint64_t track_id(size_t k) const { return ids_[k]; }
  double radius_m() const { return radius_m_; }
  // Pedestrian k at simulation time t (linear between samples 1/20 s apart on the curve).
  State At(size_t k, double t) const;

 private:
  static constexpr double kRateHz = 20.0;
  double radius_m_ = 0.3;
  double window_length_s_ = 0.0;
  std::vector<uint64_t> ids_;
  // samples_[k][n]: pedestrian k at simulation time n / kRateHz (inactive outside its track).
  std::vector<std::vector<State>> samples_;
};

}  // namespace coopnav::sim
