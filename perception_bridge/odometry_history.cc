#include "perception_bridge/odometry_history.h"

#include <cassert>

namespace coopnav::perception {

Pose2D InterpolatePose(const Pose2D& a, const Pose2D& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
          NormalizeAngle(a.theta + s * NormalizeAngle(b.theta - a.theta))};
}

OdometryHistory::OdometryHistory(const OdometryHistoryOptions& options) : options_(options) {
  assert(options_.capacity >= 2);
  ring_.resize(options_.capacity);
}

CycleStatus OdometryHistory::Add(const OdometryMsg& odom) {
  return Add(odom.header.stamp, odom.pose);
}

CycleStatus OdometryHistory::Add(Time stamp, const Pose2D& pose_in_map) {
  if (!IsFinite(pose_in_map)) {
    ++counters_.non_finite;
    return CycleStatus::kInvalidInput;
  }
  if (size_ > 0 && (At(size_ - 1).stamp - stamp).Seconds() > options_.reset_if_older_by_s) {
    ++counters_.resets;
    start_ = 0;
    size_ = 0;
  }
  if (size_ > 0 && stamp <= At(size_ - 1).stamp) {
    ++counters_.out_of_order;
    return CycleStatus::kInvalidInput;
  }
  const size_t cap = ring_.size();
  ring_[(start_ + size_) % cap] = Entry{stamp, pose_in_map};
  if (size_ < cap) {
    ++size_;
  } else {
    start_ = (start_ + 1) % cap;
  }
  ++counters_.accepted;
  return CycleStatus::kOk;
}

void OdometryHistory::SetResetAge(double reset_if_older_by_s) {
  assert(reset_if_older_by_s > 0.0);
  options_.reset_if_older_by_s = reset_if_older_by_s;
}

std::optional<Pose2D> OdometryHistory::Newest() const {
  if (size_ == 0) return std::nullopt;
  return At(size_ - 1).pose;
}

std::optional<Pose2D> OdometryHistory::PoseAt(Time t) const {
  if (size_ == 0 || t < At(0).stamp) {
    ++counters_.lookups_failed;
    return std::nullopt;
  }
  const Entry& newest = At(size_ - 1);
  if (t >= newest.stamp) {
    const double ahead_s = (t - newest.stamp).Seconds();
    if (ahead_s > options_.max_extrapolation_s) {
      ++counters_.lookups_failed;
      return std::nullopt;
    }
    if (size_ < 2 || ahead_s == 0.0) return newest.pose;
    const Entry& prev = At(size_ - 2);
    const double span_s = (newest.stamp - prev.stamp).Seconds();
    if (span_s > options_.max_gap_s) return newest.pose;
    return InterpolatePose(prev.pose, newest.pose, 1.0 + ahead_s / span_s);
  }
  // Binary search for the first sample newer than t.
  size_t lo = 0, hi = size_ - 1;  // At(lo) <= t < At(hi)
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (At(mid).stamp <= t) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const Entry& a = At(lo);
  const Entry& b = At(hi);
  const double span_s = (b.stamp - a.stamp).Seconds();
  if (span_s > options_.max_gap_s) {
    ++counters_.lookups_failed;
    return std::nullopt;
  }
  return InterpolatePose(a.pose, b.pose, (t - a.stamp).Seconds() / span_s);
}

}  // namespace coopnav::perception
