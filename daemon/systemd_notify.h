// The sd_notify protocol (Type=notify services): READY once configuration is valid and the DDS
// entities exist, WATCHDOG pings from the planning loop itself, STOPPING on shutdown. Without
// NOTIFY_SOCKET (not started by systemd) every call is a cheap no-op.
#pragma once

#include <string>

#include "common/time.h"

namespace coopnav::daemon {

class SystemdNotifier {
 public:
  SystemdNotifier();

  bool enabled() const { return enabled_; }
  // Half of WatchdogSec (systemd's advice), or zero when the watchdog is off.
  Duration watchdog_ping_interval() const { return watchdog_interval_; }

  void Ready(const std::string& status);
  void Watchdog();
  void Stopping();
  void Status(const std::string& status);

 private:
  bool enabled_ = false;
  Duration watchdog_interval_;
};

}  // namespace coopnav::daemon
