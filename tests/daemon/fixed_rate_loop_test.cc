#include "daemon/fixed_rate_loop.h"

#include <gtest/gtest.h>

namespace coopnav::daemon {
namespace {

TEST(FixedRateLoop, TicksAtStartPlusKPeriods) {
  ManualClock clock(Time::FromSeconds(100));
  ManualClockSleeper sleeper(&clock);
  FixedRateLoop loop(&clock, &sleeper, Duration::FromMilliseconds(100));
  for (int k = 0; k < 10; ++k) {
    const auto tick = loop.WaitForNextTick();
    EXPECT_EQ(tick.scheduled, Time::FromSeconds(100) + Duration::FromMilliseconds(100) * k);
    EXPECT_EQ(tick.index, static_cast<uint64_t>(k));
    clock.Advance(Duration::FromMilliseconds(30));  // the cycle's work
  }
  EXPECT_EQ(loop.overruns(), 0u);
}

TEST(FixedRateLoop, OverrunIsCountedAndReanchoredWithoutBurst) {
  ManualClock clock(Time::FromSeconds(0));
  ManualClockSleeper sleeper(&clock);
  FixedRateLoop loop(&clock, &sleeper, Duration::FromMilliseconds(100));
  loop.WaitForNextTick();                          // t = 0
  clock.Advance(Duration::FromMilliseconds(350));  // a cycle that took 3.5 periods
  const auto late = loop.WaitForNextTick();        // starts at once, at 350 ms
  EXPECT_EQ(late.started, Time::FromSeconds(0.35));
  EXPECT_EQ(loop.overruns(), 1u);
  clock.Advance(Duration::FromMilliseconds(10));
  const auto next = loop.WaitForNextTick();  // one period after the re-anchor, not 3 quick ones
  EXPECT_EQ(next.started, Time::FromSeconds(0.45));
  EXPECT_EQ(loop.overruns(), 1u);
}

TEST(FixedRateLoop, RealClockKeepsRate) {
  SteadyClock clock;
  RealSleeper sleeper;
  FixedRateLoop loop(&clock, &sleeper, Duration::FromMilliseconds(5));
  const Time start = loop.WaitForNextTick().started;
  for (int k = 0; k < 20; ++k) loop.WaitForNextTick();
  // 20 periods of 5 ms: at least 100 ms must have passed (the loop never runs early).
  EXPECT_GE((clock.Now() - start).Seconds(), 0.1 - 1e-4);
}

}  // namespace
}  // namespace coopnav::daemon
