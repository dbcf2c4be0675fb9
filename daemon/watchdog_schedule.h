// When the planning loop pings the systemd watchdog. The loop itself pings (not a helper thread),
// so a stuck loop stops the pings and systemd restarts the daemon. A ping goes out in the first
// cycle whose start is at least `interval` (half of WatchdogSec) after the last ping, on the
// steady clock (a system clock jump must not starve the watchdog): the intervals are the ping
// interval rounded up to whole loop periods, and a late cycle pings late, never twice.
#pragma once

#include "common/time.h"

namespace coopnav::daemon {

class WatchdogSchedule {
 public:
  // interval <= 0: the watchdog is off, Due() is always false.
  explicit WatchdogSchedule(Duration interval) : interval_(interval) {}

  // Whether the cycle that started at `cycle_start` pings; if so it is recorded as the last ping.
  bool Due(Time cycle_start) {
    if (interval_.ns <= 0) return false;
    if (pinged_ && (cycle_start - last_) < interval_) return false;
    pinged_ = true;
    last_ = cycle_start;
    return true;
  }

 private:
  Duration interval_;
  bool pinged_ = false;
  Time last_;
};

}  // namespace coopnav::daemon
