// A fixed-rate loop on an injectable clock: ticks at start + k * period, counts overruns, and
// re-anchors after an overrun instead of firing the missed ticks in a burst.
#pragma once

#include <cstdint>

#include "common/time.h"

namespace coopnav::daemon {

// How the loop waits. The real one sleeps on the steady clock; a simulated one advances a
// ManualClock, so simulations and replays run faster than real time and deterministically.
class Sleeper {
 public:
  virtual ~Sleeper() = default;
  virtual void SleepUntil(Time t) = 0;
};

class RealSleeper final : public Sleeper {
 public:
  void SleepUntil(Time t) override;  // t on the steady clock
};

class ManualClockSleeper final : public Sleeper {
 public:
  explicit ManualClockSleeper(ManualClock* clock) : clock_(clock) {}
  void SleepUntil(Time t) override {
    if (clock_->Now() < t) clock_->Set(t);
  }

 private:
  ManualClock* clock_;
};

class FixedRateLoop {
 public:
  FixedRateLoop(const Clock* clock, Sleeper* sleeper, Duration period);

  struct Tick {
    Time scheduled;   // when this tick was due
    Time started;     // when it actually started
    uint64_t index;   // ticks so far, from 0
  };

  // Sleeps until the next tick is due and returns it. Call once per cycle.
  Tick WaitForNextTick();

  // A cycle overran if it ended after the next tick was due; the loop then skips the missed
  // ticks and schedules the next one a full period after now.
  uint64_t overruns() const { return overruns_; }
  uint64_t ticks() const { return ticks_; }
  Duration period() const { return period_; }

 private:
  const Clock* clock_;
  Sleeper* sleeper_;
  Duration period_;
  Time next_;
  bool started_ = false;
  uint64_t ticks_ = 0;
  uint64_t overruns_ = 0;
};

}  // namespace coopnav::daemon
