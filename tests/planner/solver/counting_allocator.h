// Test helper: counts heap allocations in a test binary. Include from exactly ONE source file
// of a test binary: it replaces the global operator new/delete *and* interposes
// malloc/calloc/realloc/free (forwarding to glibc's __libc_* entry points), because Eigen
// allocates with std::malloc and CHOLMOD through SuiteSparse_config's malloc, neither of which
// goes through operator new, so counting operator new alone would miss them.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void __libc_free(void* p);
}

namespace counting_allocator {
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};
std::atomic<bool> g_counting{false};
// Out of line so a debugger can break on exactly the counted allocations
// (gdb -ex 'break NoteMalloc' ...) to find which call allocates.
[[gnu::noinline]] inline void NoteMalloc() { g_malloc_calls.fetch_add(1); }
}  // namespace counting_allocator

using counting_allocator::g_counting;
using counting_allocator::g_malloc_calls;
using counting_allocator::g_new_calls;
using counting_allocator::NoteMalloc;

extern "C" {
void* malloc(size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) NoteMalloc();
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) NoteMalloc();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) NoteMalloc();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

void* operator new(size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_new_calls.fetch_add(1);
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }

namespace counting_allocator {

struct Counts {
  long news = 0;
  long mallocs = 0;
};

// Runs f and returns the allocations it made (on this or any thread).
template <typename F>
Counts CountAllocations(F&& f) {
  g_new_calls = 0;
  g_malloc_calls = 0;
  g_counting = true;
  f();
  g_counting = false;
  return {g_new_calls.load(), g_malloc_calls.load()};
}

}  // namespace counting_allocator
