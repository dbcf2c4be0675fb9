#include "daemon/working_sleeper.h"

#include <gtest/gtest.h>

#include <vector>

namespace coopnav::daemon {
namespace {

TEST(WorkingSleeper, WorksEveryPollButNotWithinAPollOfTheTick) {
  ManualClock clock(Time::FromSeconds(10));
  ManualClockSleeper inner(&clock);
  std::vector<Time> at;
  WorkingSleeper sleeper(&clock, &inner, Duration::FromMilliseconds(5),
                         [&] { at.push_back(clock.Now()); });
  sleeper.SleepUntil(Time::FromSeconds(10) + Duration::FromMilliseconds(12));
  // Now and +5; the wake-up at +10 is within a poll of the tick (+12), so no work starts there
  // that could delay the cycle; the sleeper returns at the tick without working.
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0], Time::FromSeconds(10));
  EXPECT_EQ(at[1], Time::FromSeconds(10) + Duration::FromMilliseconds(5));
  EXPECT_EQ(clock.Now(), Time::FromSeconds(10) + Duration::FromMilliseconds(12));
  EXPECT_EQ(sleeper.runs(), 2u);
  // The last wake-up was at the tick (coopnavd --loop-timing).
  EXPECT_EQ(sleeper.last_wake(), Time::FromSeconds(10) + Duration::FromMilliseconds(12));
}

TEST(WorkingSleeper, LongWorkStillSleepsAPollAndAPastTickRunsItOnce) {
  ManualClock clock(Time::FromSeconds(0));
  ManualClockSleeper inner(&clock);
  int runs = 0;
  // Each run takes 30 ms of the 5 ms poll: the sleeper may run late, never in a burst.
  WorkingSleeper sleeper(&clock, &inner, Duration::FromMilliseconds(5), [&] {
    ++runs;
    clock.Advance(Duration::FromMilliseconds(30));
  });
  sleeper.SleepUntil(Time::FromSeconds(0.1));
  // Runs at 0, 35 and 70 ms (a poll's sleep after each), the third ending at the tick (100 ms).
  EXPECT_EQ(runs, 3);
  EXPECT_EQ(clock.Now(), Time::FromSeconds(0.1));
  sleeper.SleepUntil(Time::FromSeconds(0.05));  // already past: one run, no sleep
  EXPECT_EQ(runs, 4);
  EXPECT_EQ(clock.Now(), Time::FromSeconds(0.13));
}

// Inside the FixedRateLoop: the work happens between cycles, the ticks keep their schedule.
TEST(WorkingSleeper, DrivesAFixedRateLoopWithoutMovingItsTicks) {
  ManualClock clock(Time::FromSeconds(0));
  ManualClockSleeper inner(&clock);
  int runs = 0;
  WorkingSleeper sleeper(&clock, &inner, Duration::FromMilliseconds(5), [&] { ++runs; });
  FixedRateLoop loop(&clock, &sleeper, Duration::FromMilliseconds(100));
  for (int k = 0; k < 5; ++k) {
    const auto tick = loop.WaitForNextTick();
    EXPECT_EQ(tick.started, Time::FromSeconds(0) + Duration::FromMilliseconds(100) * k);
    clock.Advance(Duration::FromMilliseconds(60));  // the cycle
  }
  // 40 ms of waiting per cycle after the first: a run at its start and every 5 ms up to 5 ms
  // before the tick (60, 65, ..., 95 ms), none at the tick.
  EXPECT_EQ(runs, 4 * (40 / 5));
  EXPECT_EQ(loop.overruns(), 0u);
}

}  // namespace
}  // namespace coopnav::daemon
