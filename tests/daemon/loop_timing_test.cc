#include "daemon/loop_timing.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace coopnav::daemon {
namespace {

// The buffer is sized once: records beyond its capacity are not taken (no growth in the loop),
// and the file has a header and one line per record, in order.
TEST(LoopTimingRecorder, BoundedBufferWrittenAsCsv) {
  const std::string path = "/tmp/coopnav_loop_timing_test_" + std::to_string(getpid()) + ".csv";
  LoopTimingRecorder rec(path, /*capacity=*/3);
  for (int k = 0; k < 5; ++k) {
    CycleTiming* t = rec.Begin();
    if (k >= 3) {
      EXPECT_EQ(t, nullptr) << k;
      continue;
    }
    ASSERT_NE(t, nullptr);
    t->stamp_ns = 1000 + k;
    t->plan_ns = 2'500'000;
    t->involuntary_switches = k;
  }
  ASSERT_TRUE(rec.Write());
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("stamp_ns,scheduled_ns,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(line.rfind(std::to_string(1000 + rows) + ",", 0), 0u) << line;
    EXPECT_NE(line.find(",2500000,"), std::string::npos) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  std::remove(path.c_str());
}

// The context-switch counters of this thread never go backwards; sleeping is a voluntary one.
TEST(LoopTimingRecorder, ContextSwitchesCountThisThread) {
  int64_t inv0 = 0, vol0 = 0, inv1 = 0, vol1 = 0;
  LoopTimingRecorder::ContextSwitches(&inv0, &vol0);
  usleep(1000);
  LoopTimingRecorder::ContextSwitches(&inv1, &vol1);
  EXPECT_GE(inv1, inv0);
  EXPECT_GE(vol1, vol0 + 1);
}

}  // namespace
}  // namespace coopnav::daemon
