// A short history of robot poses in the map frame, so a scan (or a track sample) can be placed
// using the robot pose *at its own timestamp* rather than the newest one: at 0.5 rad/s a 50 ms
// old scan placed with the newest pose smears a wall 5 m away by 12 cm.
//
// The daemon feeds poses already in the map frame (odometry corrected by localisation). Poses
// are interpolated linearly in position and along the shortest arc in heading; a short
// extrapolation past the newest sample uses the last two samples' motion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"
#include "common/time.h"

namespace coopnav::perception {

struct OdometryHistoryOptions {
  size_t capacity = 512;              // samples kept (5 s at 100 Hz)
  double max_extrapolation_s = 0.05;  // newer queries than the newest sample by more: no pose
  double max_gap_s = 0.5;             // interpolation across a larger gap: no pose
  // A sample older than the newest by more than this means the stamp clock stepped back (NTP,
  // a driver restart), not a late sample: the history restarts from it, else every sample
  // would be rejected until the clock caught up (the robot stopped for as long as the step).
  // Not a YAML key: the daemon sets it to its odometry timeout (daemon/config_loader.cc, and
  // SetResetAge on a run-time change of the timeout), so a step shorter than that costs no stop
  // and a longer one a stop of about the timeout.
  double reset_if_older_by_s = 0.25;
};

struct OdometryHistoryCounters {
  uint64_t accepted = 0;
  uint64_t non_finite = 0;
  uint64_t out_of_order = 0;  // older than or equal to the newest sample
  uint64_t resets = 0;        // older than the newest by more than reset_if_older_by_s
  uint64_t lookups_failed = 0;
};

class OdometryHistory {
 public:
  explicit OdometryHistory(const OdometryHistoryOptions& options);

  // kOk, or kInvalidInput for non-finite or non-increasing stamps (dropped, counted). A stamp
  // older than the newest by more than reset_if_older_by_s clears the history and is kept.
  CycleStatus Add(const OdometryMsg& odom);
  CycleStatus Add(Time stamp, const Pose2D& pose_in_map);

  // The pose at `t`, or nullopt when `t` is outside the history (before the oldest sample, past
  // the newest by more than max_extrapolation_s, or inside a gap longer than max_gap_s).
  std::optional<Pose2D> PoseAt(Time t) const;
  // Run-time change of reset_if_older_by_s (> 0); the samples are kept.
  void SetResetAge(double reset_if_older_by_s);
  double reset_age_s() const { return options_.reset_if_older_by_s; }
  std::optional<Pose2D> Newest() const;
  size_t size() const { return size_; }
  const OdometryHistoryCounters& counters() const { return counters_; }

 private:
  struct Entry {
    Time stamp;
    Pose2D pose;
  };
  const Entry& At(size_t i) const { return ring_[(start_ + i) % ring_.size()]; }

  OdometryHistoryOptions options_;
  std::vector<Entry> ring_;
  size_t start_ = 0;
  size_t size_ = 0;
  mutable OdometryHistoryCounters counters_;
};

// Pose interpolation between a (at s = 0) and b (at s = 1); heading along the shortest arc.
Pose2D InterpolatePose(const Pose2D& a, const Pose2D& b, double s);

}  // namespace coopnav::perception
