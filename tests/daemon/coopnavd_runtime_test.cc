// coopnavd as a real process, its run-time behaviour: SIGHUP reloads (dynamic parameters
// applied at a cycle boundary, static changes and invalid files refused as a whole) and the
// sd_notify protocol over time (READY, WATCHDOG=1 at the configured interval, STOPPING).
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "tests/daemon/process_harness.h"

namespace coopnav {
namespace {

using process_test::Config;
using process_test::Daemon;
using process_test::FakeRobot;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A copy of the shipped configuration in /tmp (relative paths made absolute), edited in place.
class EditableConfig {
 public:
  EditableConfig() : path_("/tmp/coopnavd_runtime_" + std::to_string(getpid()) + ".yaml") {
    const std::string dir = std::string(COOPNAV_SOURCE_DIR) + "/config/";
    text_ = ReadFile(Config());
    for (const std::string key : {"profiles_file: ", "profiles_dir: "}) {
      text_.insert(text_.find(key) + key.size(), dir);
    }
    Write();
  }
  ~EditableConfig() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  void Set(const std::string& from, const std::string& to) {
    const size_t at = text_.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text_.replace(at, from.size(), to);
    Write();
  }

 private:
  void Write() { std::ofstream(path_) << text_; }
  std::string path_;
  std::string text_;
};

double MaxForwardSince(const FakeRobot& robot, std::chrono::steady_clock::time_point since) {
  double v = 0.0;
  for (const auto& c : robot.commands()) {
    if (c.at >= since) v = std::max(v, c.twist.vx);
  }
  return v;
}

bool SawReason(const FakeRobot& robot, const std::string& text) {
  for (const auto& s : robot.statuses()) {
    if (s.reason.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(CoopnavdReload, SighupAppliesDynamicParametersAndRefusesStaticOrInvalidFiles) {
  EditableConfig config;
  const std::string log = "/tmp/coopnavd_runtime_" + std::to_string(getpid()) + ".log";
  FakeRobot robot;
  Daemon daemon({}, config.path(), {}, log);
  robot.Run(1.5);
  robot.SendGoal(8.0, 0.0);
  auto fast = [&] { return !robot.commands().empty() && robot.commands().back().twist.vx > 0.4; };
  for (int k = 0; k < 60 && !fast(); ++k) robot.Run(0.5);
  ASSERT_TRUE(fast()) << "the robot never got up to speed";

  // Dynamic: a quarter of the PR2's 0.7 m/s, from the next cycle on (the commanded speed then
  // drops at once: slowing down is never acceleration-limited).
  const double slow = 0.25 * 0.7 + 1e-9;
  config.Set("max_speed_scale: 1.0", "max_speed_scale: 0.25");
  ASSERT_TRUE(daemon.Signal(SIGHUP));
  const auto applied = std::chrono::steady_clock::now();
  robot.Run(1.5);
  EXPECT_LE(MaxForwardSince(robot, applied + std::chrono::milliseconds(300)), slow);
  EXPECT_GT(MaxForwardSince(robot, applied + std::chrono::milliseconds(300)),
            0.1);  // still driving
  EXPECT_TRUE(SawReason(robot, "run-time parameters applied (reload 1)"));
  std::string err = ReadFile(log);
  EXPECT_NE(
      err.find("SIGHUP: reload 1: applying at the next cycle: safety.max_speed_scale: 1.0 -> 0.25"),
      std::string::npos)
      << err;

  // A static change with a dynamic one: nothing is applied, the log says why.
  config.Set("rate_hz: 10.0", "rate_hz: 20.0");
  config.Set("max_speed_scale: 0.25", "max_speed_scale: 1.0");
  ASSERT_TRUE(daemon.Signal(SIGHUP));
  const auto refused = std::chrono::steady_clock::now();
  robot.Run(1.5);
  EXPECT_LE(MaxForwardSince(robot, refused), slow);
  err = ReadFile(log);
  EXPECT_NE(
      err.find("static parameters changed (loop.rate_hz: 10.0 -> 20.0); they need a restart: "
               "nothing applied, not even the run-time ones (safety.max_speed_scale: 0.25 -> 1.0)"),
      std::string::npos)
      << err;

  // An invalid file: kept running on the old configuration, the key named.
  config.Set("rate_hz: 20.0", "rate_hz: 10.0");
  config.Set("max_speed_scale: 1.0", "max_speed_scale: 7");
  const size_t commands_before = robot.commands().size();
  ASSERT_TRUE(daemon.Signal(SIGHUP));
  const auto invalid = std::chrono::steady_clock::now();
  robot.Run(1.0);
  EXPECT_TRUE(daemon.Running());
  EXPECT_GT(robot.commands().size(), commands_before + 5);
  EXPECT_LE(MaxForwardSince(robot, invalid), slow);
  err = ReadFile(log);
  EXPECT_NE(err.find("is invalid, keeping the running configuration"), std::string::npos) << err;
  EXPECT_NE(err.find("safety.max_speed_scale: 7 is outside [0.05, 1]"), std::string::npos) << err;

  // Back to full speed: the second applied reload.
  config.Set("max_speed_scale: 7", "max_speed_scale: 1.0");
  ASSERT_TRUE(daemon.Signal(SIGHUP));
  const auto restored = std::chrono::steady_clock::now();
  robot.Run(2.0);
  EXPECT_GT(MaxForwardSince(robot, restored), 0.3);
  EXPECT_TRUE(SawReason(robot, "run-time parameters applied (reload 2)"));
  EXPECT_EQ(daemon.Stop(), 0);
  std::remove(log.c_str());
}

class NotifySocket {
 public:
  NotifySocket() : path_("/tmp/coopnavd_notify_" + std::to_string(getpid())) {
    unlink(path_.c_str());
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof(addr.sun_path) - 1);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  }
  ~NotifySocket() {
    close(fd_);
    unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // The next datagram, or "" after `timeout_s`.
  std::string Receive(double timeout_s) {
    timeval tv{static_cast<time_t>(timeout_s),
               static_cast<suseconds_t>(std::fmod(timeout_s, 1.0) * 1e6)};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    char buf[512];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  }

 private:
  std::string path_;
  int fd_ = -1;
};

TEST(CoopnavdNotify, ReadyWatchdogAtHalfTheWatchdogPeriodThenStopping) {
  NotifySocket sock;
  // WatchdogSec=1s: coopnavd promises a ping every 0.5 s, rounded up to whole 0.1 s cycles.
  Daemon daemon({}, Config(), {"NOTIFY_SOCKET=" + sock.path(), "WATCHDOG_USEC=1000000"});
  using Clock = std::chrono::steady_clock;
  bool ready = false;
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  while (!ready && Clock::now() < give_up) {
    const std::string m = sock.Receive(1.0);
    ready = m.rfind("READY=1", 0) == 0;
  }
  ASSERT_TRUE(ready) << "no READY=1";
  std::vector<double> pings;  // seconds since READY
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < std::chrono::milliseconds(3200)) {
    const std::string m = sock.Receive(0.3);
    if (m.empty()) continue;
    EXPECT_EQ(m, "WATCHDOG=1");
    pings.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  ASSERT_GE(pings.size(), 5u) << "too few pings in 3.2 s";
  for (size_t k = 1; k < pings.size(); ++k) {
    const double dt = pings[k] - pings[k - 1];
    // 0.5 s ping interval up to one more loop period, with scheduling slack on a loaded machine.
    EXPECT_GE(dt, 0.45) << "ping " << k;
    EXPECT_LE(dt, 0.75) << "ping " << k;
  }
  EXPECT_LE(pings.front(), 0.75);
  ASSERT_TRUE(daemon.Signal(SIGTERM));
  std::string last;
  for (int k = 0; k < 10 && last != "STOPPING=1"; ++k) last = sock.Receive(1.0);
  EXPECT_EQ(last, "STOPPING=1");
  EXPECT_EQ(daemon.Stop(), 0);
}

}  // namespace
}  // namespace coopnav
