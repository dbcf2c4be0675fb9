// A Sleeper for FixedRateLoop that does the loop thread's between-cycle work while it waits:
// until the next tick it runs `work` every `poll` (not in the last poll before it), so that work is
// done while the loop would otherwise sleep instead of between a cycle's input snapshot and its
// command. coopnavd uses it for perception: inserting scans into the OctoMap and filtering
// tracks as they arrive (docs/daemon.md, "Where the time between input and command goes").
//
// Why not a perception thread: on the 2-core target the optimiser is the loop's critical path,
// and a second busy thread would compete with it for a core exactly while it plans; between
// cycles the loop's core is idle anyway (the optimiser's budget is 70 % of the period). One
// thread also keeps the Navigator single-threaded, so lockstep runs and replays (which feed it
// the same inputs at the tick) stay deterministic.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include "common/time.h"
#include "daemon/fixed_rate_loop.h"

namespace coopnav::daemon {

class WorkingSleeper final : public Sleeper {
 public:
  // `clock` is the clock of the times passed to SleepUntil; `inner` does the actual sleeping
  // (RealSleeper, or ManualClockSleeper in tests). `work` must be short compared with `poll`.
  WorkingSleeper(const Clock* clock, Sleeper* inner, Duration poll, std::function<void()> work)
      : clock_(clock), inner_(inner), poll_(poll), work_(std::move(work)) {}

  // Runs `work` now, then every `poll` while at least one `poll` is left before `t`, then
  // sleeps until `t` and returns without working: work started closer to the tick than that
  // would run into it and delay the cycle's start (1-4 ms of scan insertion at 10x input rates
  // made the loop period's p99 102-104 ms under SCHED_FIFO, bench_soak, docs/reliability.md).
  // What arrived in the last one to two polls is worked off right after the cycle's
  // publication. Work that overruns `t` delays the tick; it never makes it earlier.
  void SleepUntil(Time t) override {
    work_();
    ++runs_;
    while (true) {
      const Time now = clock_->Now();
      if (now >= t) break;
      const Time wake = now + poll_ < t ? now + poll_ : t;
      inner_->SleepUntil(wake);
      last_wake_ = clock_->Now();
      if (t - last_wake_ < poll_) continue;  // too close to the tick
      work_();
      ++runs_;
    }
  }

  uint64_t runs() const { return runs_; }
  // When the inner sleeper last returned (before that poll's work): the last one before a tick
  // says how late the scheduler woke the thread (coopnavd --loop-timing).
  Time last_wake() const { return last_wake_; }

 private:
  const Clock* clock_;
  Sleeper* inner_;
  Duration poll_;
  std::function<void()> work_;
  uint64_t runs_ = 0;
  Time last_wake_;
};

}  // namespace coopnav::daemon
