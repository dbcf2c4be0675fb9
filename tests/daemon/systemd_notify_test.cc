// The sd_notify protocol against a test NOTIFY_SOCKET.
#include "daemon/systemd_notify.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "daemon/signals.h"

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
