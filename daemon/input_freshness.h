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

// Arrival times and checks are on the loop's clock, which may step (NTP, a replay's clock).
// Ages are measured on a monotone version of it: a backward step, seen as a check earlier than
// the previous check, or as an arrival more than kLateArrivalTolerance earlier than it, is
// bridged by assuming one more period of the last length has passed. Without that, arrivals
// from before a step back of d would count as fresh for d + timeout after they arrived (a robot
// driving on for 1.15 s without odometry). Counting a bridged period too many errs towards an
// early stop, never a late one.
// An arrival a little before the previous check is no step: the loop reads the cycle's time
// before it drains, and some samples are drained after that check (scans that came within one
// poll before the tick wait until after the publication; a reader thread can be preempted
// between taking the arrival time and queuing the sample). Bridging on those made the monotone
// time run ahead of the clock by a period each time, up to twice as fast with scans at 200 Hz,
// so every age and the BLOCKED timer ran fast too (input_freshness_test,
// ScansDrainedAfterTheCheckAreNoClockStep).
class InputFreshness {
 public:
  explicit InputFreshness(const FreshnessOptions& options) : options_(options) {}

  // Run-time parameter change; arrival times are kept.
  void SetOptions(const FreshnessOptions& options) { options_ = options; }
  const FreshnessOptions& options() const { return options_; }

  // Arrival times on the loop's clock; a zero Time means "never received".
  void OdomArrived(Time t) { Record(t, &odom_); }
  void ScanArrived(Time t) { Record(t, &scan_); }
  void TracksArrived(Time t) { Record(t, &tracks_); }

  // Empty when everything required is fresh, otherwise which input is stale ("odometry stale
  // (0.40 s old, timeout 0.25 s)"). Not for the steady-state cycle's hot path when fresh: it
  // only builds a string when something is wrong. Both observe the loop clock (a step back is
  // noticed here too), so they are not const; calling both with the same `now` is consistent.
  std::string StaleReason(Time now);
  // Whether a sample stamped `stamp` arriving at `arrival` may be used at all (see
  // max_stamp_lead_s); `timeout_s` is its input's timeout.
  bool StampUsable(Time stamp, Time arrival, double timeout_s) const {
    const double age_s = (arrival - stamp).Seconds();
    return age_s <= timeout_s && age_s >= -options_.max_stamp_lead_s;
  }
  bool AllFresh(Time now);

  // `now` on the monotone loop time, remembered as a check (as AllFresh does): for every other
  // interval the loop measures between cycles (the status summary, the hand-over to the global
  // planner, the progress timer), so that a step of the stamp clock does not stall them. Calling
  // it and AllFresh/StaleReason with the same `now` gives the same time.
  Time LoopTime(Time now) { return Check(now); }
  // A time between cycles (a goal's arrival) on the monotone loop time; not a check.
  Time LoopTimeOf(Time t) { return Monotone(t); }

 private:
  struct Arrival {
    Time raw;       // as given, on the loop clock
    Time monotone;  // on the monotone loop time (see the class comment)
    bool received = false;
  };
  // `t` on the monotone loop time; notices a backward step.
  Time Monotone(Time t);
  // The same, counting only a step back of more than `tolerance` before the last check.
  Time Bridge(Time t, Duration tolerance);
  void Record(Time t, Arrival* a);
  Time Check(Time now);  // Monotone(now), and remembers it as the last check
  bool Stale(const Arrival& a, Time now, Time now_monotone, double timeout_s) const;
  std::string Describe(const char* what, const Arrival& a, Time now, Time now_monotone,
                       double timeout_s) const;

  FreshnessOptions options_;
  Arrival odom_, scan_, tracks_;
  Duration offset_;       // monotone = raw + offset_
  Time last_check_;       // monotone; zero before the first check
  Duration last_period_;  // between the last two checks that moved forward
};

}  // namespace coopnav::daemon
