#include "daemon/systemd_notify.h"

#include <systemd/sd-daemon.h>

#include <cstdlib>

namespace coopnav::daemon {

SystemdNotifier::SystemdNotifier() {
  enabled_ = std::getenv("NOTIFY_SOCKET") != nullptr;
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_interval_ = Duration{static_cast<int64_t>(usec) * 1000 / 2};
  }
}

void SystemdNotifier::Ready(const std::string& status) {
  if (enabled_) sd_notifyf(0, "READY=1\nSTATUS=%s", status.c_str());
}

void SystemdNotifier::Watchdog() {
  if (enabled_) sd_notify(0, "WATCHDOG=1");
}

void SystemdNotifier::Stopping() {
  if (enabled_) sd_notify(0, "STOPPING=1");
}

void SystemdNotifier::Status(const std::string& status) {
  if (enabled_) sd_notifyf(0, "STATUS=%s", status.c_str());
}

}  // namespace coopnav::daemon
