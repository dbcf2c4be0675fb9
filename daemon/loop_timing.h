// Per-cycle timing of the planning loop, for investigations (coopnavd --loop-timing FILE): where
// a cycle's time between its wake-up and its command goes, and whether the loop thread was
// preempted on the way. Records go into a buffer sized once at start-up (no allocation, no lock,
// no I/O in the cycle); the file is written when the loop ends. Off unless asked for.
#pragma once

#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "common/time.h"

namespace coopnav::daemon {

struct CycleTiming {
  int64_t stamp_ns = 0;      // the cycle's stamp (stamp clock): joins with the command's stamp
  // Steady clock, ns.
  int64_t scheduled_ns = 0;  // when the tick was due
  int64_t woke_ns = 0;       // the sleeper's last wake-up before the tick (before its last feed)
  int64_t started_ns = 0;    // the tick returned (after the sleeper's last perception feed)
  int64_t stamped_ns = 0;    // the stamp was read (steady time of stamp_ns)
  int64_t snapshot_ns = 0;   // inputs drained (map, odometry, tracks, goals): TickCommand starts
  int64_t command_ns = 0;     // TickCommand returned
  int64_t published_ns = 0;   // the command's Write returned
  int64_t done_ns = 0;        // plans, status and the after-publication perception feed done
  // The loop thread's context switches during the cycle (getrusage RUSAGE_THREAD), from the
  // stamp to the command's publication: involuntary = preempted by another thread.
  int32_t involuntary_switches = 0;
  int32_t voluntary_switches = 0;
  int32_t overruns = 0;       // the loop's overrun counter at this cycle
  // From the Navigator (TickOutput, on the stamp clock), 0 in a cycle without a plan: stamp ->
  // the optimiser's start, the optimiser's own time, its end -> TickCommand's end.
  int64_t before_plan_ns = 0;
  int64_t plan_ns = 0;
  int64_t after_plan_ns = 0;
};

class LoopTimingRecorder {
 public:
  explicit LoopTimingRecorder(std::string path, size_t capacity = 1 << 15)
      : path_(std::move(path)) {
    records_.reserve(capacity);
  }

  // Null when the buffer is full (the rest is not recorded).
  CycleTiming* Begin() {
    if (records_.size() == records_.capacity()) return nullptr;
    records_.emplace_back();
    return &records_.back();
  }

  static void ContextSwitches(int64_t* involuntary, int64_t* voluntary) {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    *involuntary = u.ru_nivcsw;
    *voluntary = u.ru_nvcsw;
  }

  // Writes every record as CSV; false if the file cannot be written.
  bool Write() const {
    FILE* f = std::fopen(path_.c_str(), "w");
    if (f == nullptr) return false;
    std::fprintf(f,
                 "stamp_ns,scheduled_ns,woke_ns,started_ns,stamped_ns,snapshot_ns,command_ns,"
                 "published_ns,done_ns,involuntary_switches,voluntary_switches,overruns,"
                 "before_plan_ns,plan_ns,after_plan_ns\n");
    for (const CycleTiming& r : records_) {
      std::fprintf(f, "%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%d,%d,%d,%lld,%lld,%lld\n",
                   static_cast<long long>(r.stamp_ns), static_cast<long long>(r.scheduled_ns),
                   static_cast<long long>(r.woke_ns), static_cast<long long>(r.started_ns),
                   static_cast<long long>(r.stamped_ns), static_cast<long long>(r.snapshot_ns),
                   static_cast<long long>(r.command_ns), static_cast<long long>(r.published_ns),
                   static_cast<long long>(r.done_ns), r.involuntary_switches,
                   r.voluntary_switches, r.overruns, static_cast<long long>(r.before_plan_ns),
                   static_cast<long long>(r.plan_ns), static_cast<long long>(r.after_plan_ns));
    }
    return std::fclose(f) == 0;
  }

 private:
  std::string path_;
  std::vector<CycleTiming> records_;
};

}  // namespace coopnav::daemon
