// Time points and durations, and the injectable clock every time-dependent component takes.
//
// Why not std::chrono::time_point directly: stamps cross clock domains (message stamps from a
// sensor's clock, the loop's steady clock, a replay's recorded clock), so a time point here is
// just nanoseconds on *some* clock; which clock is the caller's contract. The Clock interface
// lets replays and simulations drive the daemon deterministically and faster than real time.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

namespace coopnav {

// A duration in integer nanoseconds (exact, no drift when summed).
struct Duration {
  int64_t ns = 0;

  static constexpr Duration FromSeconds(double s) {
    return Duration{static_cast<int64_t>(std::llround(s * 1e9))};
  }
  static constexpr Duration FromMilliseconds(double ms) { return FromSeconds(ms * 1e-3); }
  static constexpr Duration Zero() { return Duration{0}; }
  static constexpr Duration Max() { return Duration{std::numeric_limits<int64_t>::max()}; }
  constexpr double Seconds() const { return static_cast<double>(ns) * 1e-9; }
  constexpr double Milliseconds() const { return static_cast<double>(ns) * 1e-6; }

  friend constexpr Duration operator+(Duration a, Duration b) { return {a.ns + b.ns}; }
  friend constexpr Duration operator-(Duration a, Duration b) { return {a.ns - b.ns}; }
  friend constexpr Duration operator*(Duration a, int64_t k) { return {a.ns * k}; }
  friend constexpr auto operator<=>(Duration a, Duration b) = default;
};

// A point in time, nanoseconds since the epoch of the clock that produced it.
struct Time {
  int64_t ns = 0;

  static constexpr Time FromSeconds(double s) { return Time{Duration::FromSeconds(s).ns}; }
  static constexpr Time FromNanoseconds(int64_t ns) { return Time{ns}; }
  constexpr double Seconds() const { return static_cast<double>(ns) * 1e-9; }
  constexpr bool IsZero() const { return ns == 0; }

  friend constexpr Time operator+(Time t, Duration d) { return {t.ns + d.ns}; }
  friend constexpr Time operator-(Time t, Duration d) { return {t.ns - d.ns}; }
  friend constexpr Duration operator-(Time a, Time b) { return {a.ns - b.ns}; }
  friend constexpr auto operator<=>(Time a, Time b) = default;
};

// The clock a component reads. Implementations must be thread safe.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Time Now() const = 0;
};

// Monotonic wall time: for loop periods, timeouts and budgets on the robot.
class SteadyClock final : public Clock {
 public:
  Time Now() const override {
    return Time{std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count()};
  }
};

// Calendar time (UNIX epoch): for message stamps, which ROS 2 peers expect in system time.
class SystemClock final : public Clock {
 public:
  Time Now() const override {
    return Time{std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count()};
  }
};

// A clock that only moves when told to: simulations, replays and tests.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(Time start = Time{}) : now_ns_(start.ns) {}
  Time Now() const override { return Time{now_ns_.load(std::memory_order_acquire)}; }
  void Set(Time t) { now_ns_.store(t.ns, std::memory_order_release); }
  void Advance(Duration d) { now_ns_.fetch_add(d.ns, std::memory_order_acq_rel); }

 private:
  std::atomic<int64_t> now_ns_;
};

}  // namespace coopnav
