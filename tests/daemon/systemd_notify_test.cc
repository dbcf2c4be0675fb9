// The sd_notify protocol against a test NOTIFY_SOCKET.
#include "daemon/systemd_notify.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "daemon/fixed_rate_loop.h"
#include "daemon/signals.h"
#include "daemon/watchdog_schedule.h"

namespace coopnav::daemon {
namespace {

class NotifySocket {
 public:
  NotifySocket() {
    path_ = "/tmp/coopnav_notify_" + std::to_string(getpid());
    unlink(path_.c_str());
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof(addr.sun_path) - 1);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    timeval tv{2, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~NotifySocket() {
    close(fd_);
    unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::string Receive() {
    char buf[512];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  }

 private:
  std::string path_;
  int fd_ = -1;
};

TEST(SystemdNotifier, SpeaksTheProtocol) {
  NotifySocket sock;
  setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  setenv("WATCHDOG_USEC", "2000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  SystemdNotifier n;
  EXPECT_TRUE(n.enabled());
  EXPECT_EQ(n.watchdog_ping_interval(), Duration::FromSeconds(1.0));  // half of WatchdogSec
  n.Ready("planning at 10 Hz");
  EXPECT_EQ(sock.Receive(), "READY=1\nSTATUS=planning at 10 Hz");
  n.Watchdog();
  EXPECT_EQ(sock.Receive(), "WATCHDOG=1");
  n.Stopping();
  EXPECT_EQ(sock.Receive(), "STOPPING=1");
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
}

// The planning loop's pings over 6 s of simulated 10 Hz cycles (ManualClock: no wall-clock
// timing), through the real notifier to the test socket: WatchdogSec = 1.5 s asks for a ping
// every 0.75 s, which at 10 Hz is every 8th cycle (0.8 s); a late cycle delays the next ping
// and never causes two in a row.
TEST(SystemdNotifier, LoopPingsTheWatchdogAtTheConfiguredInterval) {
  NotifySocket sock;
  setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  setenv("WATCHDOG_USEC", "1500000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  SystemdNotifier n;
  ASSERT_EQ(n.watchdog_ping_interval(), Duration::FromSeconds(0.75));
  ManualClock clock(Time::FromSeconds(1000.0));
  ManualClockSleeper sleeper(&clock);
  FixedRateLoop loop(&clock, &sleeper, Duration::FromMilliseconds(100));
  WatchdogSchedule watchdog(n.watchdog_ping_interval());
  std::vector<Time> pings;
  for (int k = 0; k < 60; ++k) {
    const FixedRateLoop::Tick tick = loop.WaitForNextTick();
    if (watchdog.Due(tick.started)) {
      n.Watchdog();
      pings.push_back(tick.started);
    }
    // The cycle's work; cycle 30 overruns to 350 ms (the loop re-anchors).
    clock.Advance(Duration::FromMilliseconds(k == 30 ? 350 : 40));
  }
  ASSERT_GE(pings.size(), 7u);
  for (size_t i = 1; i < pings.size(); ++i) {
    const double gap_s = (pings[i] - pings[i - 1]).Seconds();
    EXPECT_GE(gap_s, 0.75 - 1e-9) << "ping " << i;
    // At most one period late, plus the overrun's 250 ms where it happened.
    EXPECT_LE(gap_s, 0.85 + 0.25 + 1e-9) << "ping " << i;
  }
  EXPECT_NEAR((pings[1] - pings[0]).Seconds(), 0.8, 1e-9);
  for (size_t i = 0; i < pings.size(); ++i) EXPECT_EQ(sock.Receive(), "WATCHDOG=1") << i;
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
  // Watchdog off: never due.
  WatchdogSchedule off(Duration{});
  EXPECT_FALSE(off.Due(Time::FromSeconds(1.0)));
  EXPECT_FALSE(off.Due(Time::FromSeconds(100.0)));
}

TEST(SystemdNotifier, WithoutSystemdIsANoOp) {
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  SystemdNotifier n;
  EXPECT_FALSE(n.enabled());
  EXPECT_EQ(n.watchdog_ping_interval(), Duration::Zero());
  n.Ready("x");  // must not crash or block
}

TEST(Signals, ArriveSynchronouslyAsEvents) {
  BlockDaemonSignals();
  EXPECT_EQ(WaitForSignal(Duration::FromMilliseconds(10)), SignalEvent::kNone);
  raise(SIGHUP);
  EXPECT_EQ(WaitForSignal(Duration::FromSeconds(1)), SignalEvent::kReload);
  raise(SIGTERM);
  EXPECT_EQ(WaitForSignal(Duration::FromSeconds(1)), SignalEvent::kShutdown);
}

}  // namespace
}  // namespace coopnav::daemon
