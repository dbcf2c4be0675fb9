#include "daemon/fixed_rate_loop.h"

#include <cassert>
#include <chrono>
#include <thread>

namespace coopnav::daemon {

void RealSleeper::SleepUntil(Time t) {
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t.ns)));
}

FixedRateLoop::FixedRateLoop(const Clock* clock, Sleeper* sleeper, Duration period)
    : clock_(clock), sleeper_(sleeper), period_(period) {
  assert(period.ns > 0);
}

FixedRateLoop::Tick FixedRateLoop::WaitForNextTick() {
  Time now = clock_->Now();
  if (!started_) {
    started_ = true;
    next_ = now;
  } else if (now > next_) {
    // The previous cycle ended after this tick was due: an overrun. Re-anchor on now so the
    // loop does not try to catch up with a burst of back-to-back cycles.
    ++overruns_;
    next_ = now;
  } else {
    sleeper_->SleepUntil(next_);
    now = clock_->Now();
  }
  Tick tick{next_, now, ticks_++};
  next_ = next_ + period_;
  return tick;
}

}  // namespace coopnav::daemon
