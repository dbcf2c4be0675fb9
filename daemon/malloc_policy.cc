#include "daemon/malloc_policy.h"

#include <malloc.h>

#include <cstdlib>
#include <string_view>

namespace coopnav::daemon {
namespace {

const char* ProcessGetenv(const char* name) { return std::getenv(name); }

}  // namespace

std::string UserMallocSetting(const char* (*getenv_fn)(const char*)) {
  if (getenv_fn == nullptr) getenv_fn = &ProcessGetenv;
  for (const char* name : {"MALLOC_ARENA_MAX", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_",
                           "MALLOC_TOP_PAD_", "MALLOC_MMAP_MAX_"}) {
    if (getenv_fn(name) != nullptr) return name;
  }
  const char* tunables = getenv_fn("GLIBC_TUNABLES");
  if (tunables != nullptr && std::string_view(tunables).find("glibc.malloc.") != std::string_view::npos) {
    return "GLIBC_TUNABLES";
  }
  return "";
}

MallocPolicyResult ApplyMallocPolicy(const MallocPolicy& policy,
                                     const char* (*getenv_fn)(const char*)) {
  MallocPolicyResult result;
  const std::string user = UserMallocSetting(getenv_fn);
  if (!user.empty()) {
    result.reason = "left to the environment (" + user + " is set)";
    return result;
  }
  // mallopt returns 1 on success. Setting M_MMAP_THRESHOLD or M_TRIM_THRESHOLD also turns off
  // glibc's dynamic adjustment of both, which is the point (see the header).
  const bool ok = mallopt(M_ARENA_MAX, policy.arena_max) == 1 &&
                  mallopt(M_MMAP_THRESHOLD, static_cast<int>(policy.mmap_threshold_bytes)) == 1 &&
                  mallopt(M_TRIM_THRESHOLD, static_cast<int>(policy.trim_threshold_bytes)) == 1;
  if (!ok) {
    result.reason = "mallopt refused a setting";
    return result;
  }
  result.applied = true;
  result.reason = "arenas at most " + std::to_string(policy.arena_max) + ", blocks from " +
                  std::to_string(policy.mmap_threshold_bytes / 1024) +
                  " kB mapped, trim above " + std::to_string(policy.trim_threshold_bytes / 1024) +
                  " kB";
  return result;
}

bool ReleaseFreeMemory() { return malloc_trim(0) == 1; }

}  // namespace coopnav::daemon
