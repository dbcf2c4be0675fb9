#include "daemon/malloc_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <barrier>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace coopnav::daemon {
namespace {

std::map<std::string, std::string>* fake_env = nullptr;

const char* FakeGetenv(const char* name) {
  const auto it = fake_env->find(name);
  return it == fake_env->end() ? nullptr : it->second.c_str();
}

using Vars = std::map<std::string, std::string>;

struct FakeEnv {
  explicit FakeEnv(Vars vars) : vars_(std::move(vars)) {
    fake_env = &vars_;
  }
  ~FakeEnv() { fake_env = nullptr; }
  FakeEnv(const FakeEnv&) = delete;
  FakeEnv& operator=(const FakeEnv&) = delete;
  Vars vars_;
};

TEST(MallocPolicy, AnyGlibcMallocVariableMeansTheUserDecides) {
  {
    FakeEnv env(Vars{{"PATH", "/usr/bin"}, {"GLIBC_TUNABLES", "glibc.rtld.nns=2"}});
    EXPECT_EQ(UserMallocSetting(&FakeGetenv), "");
  }
  for (const char* name : {"MALLOC_ARENA_MAX", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_"}) {
    FakeEnv env(Vars{{name, "2"}});
    EXPECT_EQ(UserMallocSetting(&FakeGetenv), name);
    const MallocPolicyResult r = ApplyMallocPolicy(MallocPolicy{}, &FakeGetenv);
    EXPECT_FALSE(r.applied);
    EXPECT_NE(r.reason.find(name), std::string::npos) << r.reason;
  }
  FakeEnv env(Vars{{"GLIBC_TUNABLES", "glibc.malloc.arena_max=2"}});
  EXPECT_EQ(UserMallocSetting(&FakeGetenv), "GLIBC_TUNABLES");
}

// Allocates `bytes`, touches them (so the pair is not optimised away), reports whether glibc
// served the block by mmap (mallinfo2's count of mmapped blocks went up), frees it.
bool ServedByMmap(size_t bytes) {
  const size_t before = mallinfo2().hblks;
  auto* p = static_cast<volatile char*>(std::malloc(bytes));
  EXPECT_NE(p, nullptr);
  p[0] = 1;
  p[bytes - 1] = 2;
  const bool mapped = mallinfo2().hblks > before;
  std::free(const_cast<char*>(p));
  return mapped;
}

int CountArenas() {
  char* text = nullptr;
  size_t size = 0;
  FILE* f = open_memstream(&text, &size);
  malloc_info(0, f);
  std::fclose(f);
  int arenas = 0;
  for (const char* s = text; (s = std::strstr(s, "<heap nr=")) != nullptr; ++s) ++arenas;
  std::free(text);
  return arenas;
}

// glibc's default, in a child process so that this one stays untouched: the first large block
// is mapped, and freeing it raises the threshold to its size, so the same block afterwards comes
// from the arena and stays resident once freed (the RSS steps coopnavd showed).
TEST(MallocPolicy, GlibcDefaultKeepsALargeBlockInTheArenaAfterTheFirst) {
  if (!UserMallocSetting().empty()) GTEST_SKIP() << UserMallocSetting() << " is set";
  GTEST_FLAG_SET(death_test_style, "fast");
  EXPECT_EXIT(
      {
        const bool first = ServedByMmap(512 * 1024);
        const bool second = ServedByMmap(512 * 1024);
        std::exit(first && !second ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
}

// The policy, applied (as coopnavd does) before any large block or thread: mallopt changes the
// whole process, so this is one test.
TEST(MallocPolicy, LargeBlocksStayMappedAndArenasAreCapped) {
  if (!UserMallocSetting().empty()) GTEST_SKIP() << UserMallocSetting() << " is set";
  constexpr size_t kBlock = 512 * 1024;
  const MallocPolicy policy;
  const MallocPolicyResult r = ApplyMallocPolicy(policy);
  ASSERT_TRUE(r.applied) << r.reason;
  EXPECT_NE(r.reason.find("256 kB"), std::string::npos) << r.reason;

  // With the policy, a block at or above 256 kB is mapped every time.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(ServedByMmap(kBlock)) << i;
  EXPECT_TRUE(ServedByMmap(policy.mmap_threshold_bytes + 4096));
  EXPECT_FALSE(ServedByMmap(64 * 1024));

  // Twelve threads allocating at the same time share at most arena_max arenas (glibc's default
  // allows 8 per core, and a new thread gets a new arena while under that limit).
  constexpr int kThreads = 12;
  std::barrier sync(kThreads + 1);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&sync] {
      auto* p = static_cast<volatile char*>(std::malloc(1000));
      p[0] = 1;
      sync.arrive_and_wait();  // every thread holds a block: all arenas exist now
      sync.arrive_and_wait();  // the main thread has counted
      std::free(const_cast<char*>(p));
    });
  }
  sync.arrive_and_wait();
  const int arenas = CountArenas();
  sync.arrive_and_wait();
  for (auto& th : threads) th.join();
  EXPECT_GE(arenas, 1);
  EXPECT_LE(arenas, policy.arena_max);
}

double ResidentMb() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  long size = 0, resident = 0;
  EXPECT_EQ(std::fscanf(f, "%ld %ld", &size, &resident), 2);
  std::fclose(f);
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// Fragmentation, as in the soak: 64 MB of 64 kB blocks (below the mmap threshold, so in the
// arena) with a small long-lived block after each; freeing the large ones leaves 64 MB of free
// chunks that glibc keeps resident, because each is fenced in by a block still in use.
// ReleaseFreeMemory gives their pages back.
TEST(MallocPolicy, ReleaseFreeMemoryReturnsFragmentedFreeChunks) {
  constexpr int kBlocks = 1024;
  constexpr size_t kLarge = 64 * 1024;
  std::vector<char*> large, fences;
  for (int i = 0; i < kBlocks; ++i) {
    large.push_back(static_cast<char*>(std::malloc(kLarge)));
    std::memset(large.back(), 1, kLarge);  // resident
    fences.push_back(static_cast<char*>(std::malloc(64)));
    fences.back()[0] = 1;
  }
  for (char* p : large) std::free(p);
  const double before = ResidentMb();
  EXPECT_TRUE(ReleaseFreeMemory());
  const double after = ResidentMb();
  EXPECT_GT(before - after, 48.0) << before << " -> " << after << " MB";
  for (char* p : fences) std::free(p);
}

}  // namespace
}  // namespace coopnav::daemon
