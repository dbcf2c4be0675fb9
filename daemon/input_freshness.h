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
  // A sample stamped more than this ahead of its arrival is dropped, and so is one whose stamp
  // is already older than its input's timeout when it arrives: freshness is about the data,
  // not only its delivery (the stamping clocks must agree within this).
  double max_stamp_lead_s = 0.5;
};

class InputFreshness {
 public:
  explicit InputFreshness(const FreshnessOptions& options) : options_(options) {}

  // Run-time parameter change; arrival times are kept.
  void SetOptions(const FreshnessOptions& options) { options_ = options; }
  const FreshnessOptions& options() const { return options_; }

  // Arrival times on the loop's clock; a zero Time means "never received".
  void OdomArrived(Time t) { odom_ = t; }
  void ScanArrived(Time t) { scan_ = t; }
  void TracksArrived(Time t) { tracks_ = t; }

  // Empty when everything required is fresh, otherwise which input is stale ("odometry stale
  // (0.40 s old, timeout 0.25 s)"). Not for the steady-state cycle's hot path when fresh: it
  // only builds a string when something is wrong.
  std::string StaleReason(Time now) const;
  // Whether a sample stamped `stamp` arriving at `arrival` may be used at all (see
  // max_stamp_lead_s); `timeout_s` is its input's timeout.
  bool StampUsable(Time stamp, Time arrival, double timeout_s) const {
    const double age_s = (arrival - stamp).Seconds();
    return age_s <= timeout_s && age_s >= -options_.max_stamp_lead_s;
  }
  bool AllFresh(Time now) const;

 private:
  FreshnessOptions options_;
  Time odom_, scan_, tracks_;
};

}  // namespace coopnav::daemon
