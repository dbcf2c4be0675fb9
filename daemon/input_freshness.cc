#include "daemon/input_freshness.h"

#include <cstdio>

namespace coopnav::daemon {
namespace {

// An arrival this far ahead of the loop clock means the clock stepped back by more than any
// delay between reading the loop's time and draining its inputs: stale at once, whatever the
// monotone age says (a large step is no moment to keep driving on old data).
constexpr Duration kMaxArrivalLead{1'000'000'000};  // 1 s
// How far before the previous check an arrival may lie without counting as a step back (see the
// class comment): a poll period (5 ms) plus a reader thread's preemption on a loaded machine.
// A real step back smaller than this makes arrivals look up to this much older than they are:
// an early stop at worst.
constexpr Duration kLateArrivalTolerance{100'000'000};  // 0.1 s

}  // namespace

Time InputFreshness::Monotone(Time t) { return Bridge(t, Duration{}); }

Time InputFreshness::Bridge(Time t, Duration tolerance) {
  Time m = t + offset_;
  if (!last_check_.IsZero() && m < last_check_ - tolerance) {
    const Time bridged = last_check_ + last_period_;
    offset_ = offset_ + (bridged - m);
    m = bridged;
  }
  return m;
}

void InputFreshness::Record(Time t, Arrival* a) {
  if (t.IsZero()) {
    *a = Arrival{};
    return;
  }
  *a = Arrival{t, Bridge(t, kLateArrivalTolerance), true};
}

Time InputFreshness::Check(Time now) {
  const Time m = Monotone(now);
  if (!last_check_.IsZero() && m > last_check_) last_period_ = m - last_check_;
  if (last_check_.IsZero() || m > last_check_) last_check_ = m;
  return m;
}

bool InputFreshness::Stale(const Arrival& a, Time now, Time now_monotone, double timeout_s) const {
  return !a.received || (now_monotone - a.monotone).Seconds() > timeout_s ||
         a.raw - now > kMaxArrivalLead;
}

std::string InputFreshness::Describe(const char* what, const Arrival& a, Time now,
                                     Time now_monotone, double timeout_s) const {
  char buf[128];
  if (!a.received) {
    std::snprintf(buf, sizeof(buf), "%s never received", what);
  } else if (a.raw - now > kMaxArrivalLead) {
    std::snprintf(buf, sizeof(buf), "%s stale (arrived %.2f s ahead of the loop clock)", what,
                  (a.raw - now).Seconds());
  } else {
    std::snprintf(buf, sizeof(buf), "%s stale (%.2f s old, timeout %.2f s)", what,
                  (now_monotone - a.monotone).Seconds(), timeout_s);
  }
  return buf;
}

bool InputFreshness::AllFresh(Time now) {
  const Time m = Check(now);
  return !Stale(odom_, now, m, options_.odom_timeout_s) &&
         !Stale(scan_, now, m, options_.scan_timeout_s) &&
         (!options_.tracks_required || !Stale(tracks_, now, m, options_.tracks_timeout_s));
}

std::string InputFreshness::StaleReason(Time now) {
  const Time m = Check(now);
  if (Stale(odom_, now, m, options_.odom_timeout_s)) {
    return Describe("odometry", odom_, now, m, options_.odom_timeout_s);
  }
  if (Stale(scan_, now, m, options_.scan_timeout_s)) {
    return Describe("laser scan", scan_, now, m, options_.scan_timeout_s);
  }
  if (options_.tracks_required && Stale(tracks_, now, m, options_.tracks_timeout_s)) {
    return Describe("human tracks", tracks_, now, m, options_.tracks_timeout_s);
  }
  return "";
}

}  // namespace coopnav::daemon
