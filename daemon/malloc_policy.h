// The daemon's glibc malloc settings, applied once at start-up before any thread exists.
//
// Why: a long-running coopnavd showed its resident memory growing in steps (bench_soak,
// docs/reliability.md "RSS: what the steps are") while its live heap stayed flat at ~23 MB.
// Each step was a transient allocation peak (a structure rebuild of the optimiser with many
// people, OMPL growing its roadmap) whose memory glibc kept after it was freed, for two reasons:
//   1. glibc's mmap threshold is dynamic: freeing an mmapped chunk raises the threshold to its
//      size (up to 32 MB on 64-bit), so from then on blocks that large come from an arena's heap,
//      and an arena only gives back the top of its heap, never fragmented free chunks;
//   2. each thread that allocates gets its own arena (up to 8 per core), and every arena keeps
//      its own high-water mark.
// Fixing the mmap threshold keeps large, short-lived blocks out of the arenas (they are mapped
// and unmapped, returning their pages at once), and a small arena cap keeps the number of
// high-water marks small. Neither is on the steady-state cycle's path: a warm cycle allocates
// nothing (planner_allocation_test).
//
// What the policy cannot prevent is fragmentation: free chunks inside an arena, between blocks
// still in use, stay resident (bench_soak: 11 MB free in the arenas after 10 minutes, from OMPL
// growing and rebuilding its roadmap among longer-lived allocations). ReleaseFreeMemory hands
// their pages back (malloc_trim); coopnavd's planning loop calls it every
// loop.memory_trim_period_s in its slack after a cycle's publication. It takes each arena's lock
// in turn while it walks that arena's free chunks, so it runs on the real-time loop thread itself
// (which nothing preempts there) rather than on a normal-priority thread that the loop could end
// up waiting for.
//
// A user who sets glibc's own knobs (MALLOC_ARENA_MAX, MALLOC_MMAP_THRESHOLD_,
// MALLOC_TRIM_THRESHOLD_ or GLIBC_TUNABLES with a glibc.malloc tunable) keeps them: nothing is
// applied then, so the environment always wins.
#pragma once

#include <cstddef>
#include <string>

namespace coopnav::daemon {

struct MallocPolicy {
  int arena_max = 4;                        // loop, global worker, DDS readers, main
  size_t mmap_threshold_bytes = 256 * 1024;  // blocks from this size are mapped, never in an arena
  size_t trim_threshold_bytes = 1024 * 1024;  // an arena returns a free top above this size
};

struct MallocPolicyResult {
  bool applied = false;
  std::string reason;  // why not applied, or the settings applied (for the start-up log)
};

// Which environment variable, if any, means the user configured glibc malloc themselves.
// `getenv` is injectable for tests; nullptr = the process environment.
std::string UserMallocSetting(const char* (*getenv_fn)(const char*) = nullptr);

// Applies `policy` with mallopt unless the environment configures malloc. Must be called before
// any thread is started (mallopt's arena cap only affects arenas created afterwards).
MallocPolicyResult ApplyMallocPolicy(const MallocPolicy& policy,
                                     const char* (*getenv_fn)(const char*) = nullptr);

// Returns the pages of free chunks inside the arenas to the system (malloc_trim(0)); true if
// any memory was released.
bool ReleaseFreeMemory();

}  // namespace coopnav::daemon
