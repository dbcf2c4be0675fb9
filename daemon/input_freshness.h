// Which inputs are too old to act on. The daemon stops the robot within one cycle when any
// required input is stale; tracks can be optional (a robot without a people tracker).
#pragma once

#include <string>

#include "common/time.h"

namespace coopnav::daemon {

struct FreshnessOptions {
  double odom_timeout_s = 0.25;
  double scan_timeout_s = 0.5;
  double tracks_timeout_s = 0.5;
  bool tracks_required = true;
};

class InputFreshness {
 public:
  explicit InputFreshness(const FreshnessOptions& options) : options_(options) {}

  // Arrival times on the loop's clock; a zero Time means "never received".
  void OdomArrived(Time t) { odom_ = t; }
  void ScanArrived(Time t) { scan_ = t; }
  void TracksArrived(Time t) { tracks_ = t; }

  // Empty when everything required is fresh, otherwise which input is stale ("odometry stale
  // (0.40 s old, timeout 0.25 s)"). Not for the steady-state cycle's hot path when fresh: it
  // only builds a string when something is wrong.
  std::string StaleReason(Time now) const;
  bool AllFresh(Time now) const;

 private:
  FreshnessOptions options_;
  Time odom_, scan_, tracks_;
};

}  // namespace coopnav::daemon
