#include "daemon/input_freshness.h"

#include <cstdio>

namespace coopnav::daemon {
namespace {

bool Stale(Time last, Time now, double timeout_s) {
  return last.IsZero() || (now - last).Seconds() > timeout_s || (now - last).ns < -1'000'000'000;
}

std::string Describe(const char* what, Time last, Time now, double timeout_s) {
  char buf[128];
  if (last.IsZero()) {
    std::snprintf(buf, sizeof(buf), "%s never received", what);
  } else {
    std::snprintf(buf, sizeof(buf), "%s stale (%.2f s old, timeout %.2f s)", what,
                  (now - last).Seconds(), timeout_s);
  }
  return buf;
}

}  // namespace

bool InputFreshness::AllFresh(Time now) const {
  return !Stale(odom_, now, options_.odom_timeout_s) && !Stale(scan_, now, options_.scan_timeout_s) &&
         (!options_.tracks_required || !Stale(tracks_, now, options_.tracks_timeout_s));
}

std::string InputFreshness::StaleReason(Time now) const {
  if (Stale(odom_, now, options_.odom_timeout_s)) {
    return Describe("odometry", odom_, now, options_.odom_timeout_s);
  }
  if (Stale(scan_, now, options_.scan_timeout_s)) {
    return Describe("laser scan", scan_, now, options_.scan_timeout_s);
  }
  if (options_.tracks_required && Stale(tracks_, now, options_.tracks_timeout_s)) {
    return Describe("human tracks", tracks_, now, options_.tracks_timeout_s);
  }
  return "";
}

}  // namespace coopnav::daemon
