#include "planner/solver/term_arena.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/planner/solver/counting_allocator.h"
#include "tests/planner/solver/test_terms.h"

namespace coopnav::planner {
namespace {

// A term that counts its destructions (the arena must run every destructor on Clear).
int g_destroyed = 0;
class CountedTerm final : public SizedTerm<1, kTimeBlockSize> {
 public:
  explicit CountedTerm(double v) : v_(v) {}
  ~CountedTerm() override { ++g_destroyed; }
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    r[0] = p[0][0] - v_;
    if (j != nullptr && j[0] != nullptr) j[0][0] = 1.0;
    return true;
  }
  const char* name() const override { return "counted"; }
  double v() const { return v_; }

 private:
  double v_;
};

TEST(TermArena, TermsAreUsableAlignedAndDestroyedOnClear) {
  TermArena arena;
  std::vector<CountedTerm*> terms;
  for (int k = 0; k < 5000; ++k) terms.push_back(arena.New<CountedTerm>(k));
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(terms[k]->v(), k);  // none overwritten by a later one
    ASSERT_EQ(reinterpret_cast<uintptr_t>(terms[k]) % alignof(CountedTerm), 0u);
  }
  const double x = 7.0;
  const double* params[1] = {&x};
  double r = 0.0;
  ASSERT_TRUE(terms[3]->Evaluate(params, &r, nullptr));
  EXPECT_EQ(r, 4.0);
  g_destroyed = 0;
  arena.Clear();
  EXPECT_EQ(g_destroyed, 5000);
  EXPECT_EQ(arena.size(), 0u);
}

// After the largest structure has been built once, rebuilding one of that size or smaller
// allocates nothing: the point of the arena.
TEST(TermArena, RebuildsOfTheSameSizeDoNotAllocate) {
  TermArena arena;
  for (int k = 0; k < 3000; ++k) arena.New<CountedTerm>(k);
  arena.Clear();
  for (int k = 0; k < 3000; ++k) arena.New<CountedTerm>(k);
  arena.Clear();  // the chunks are merged into one now
  const size_t capacity = arena.capacity_bytes();
  g_new_calls = 0;
  g_malloc_calls = 0;
  g_counting = true;
  for (int round = 0; round < 10; ++round) {
    for (int k = 0; k < 3000 - 100 * round; ++k) arena.New<CountedTerm>(k);
    arena.Clear();
  }
  g_counting = false;
  EXPECT_EQ(g_new_calls.load(), 0);
  EXPECT_EQ(g_malloc_calls.load(), 0);
  EXPECT_EQ(arena.capacity_bytes(), capacity);
}

TEST(TermArena, MovingKeepsTheTermsAlive) {
  TermArena a;
  CountedTerm* t = a.New<CountedTerm>(2.5);
  TermArena b;
  b = std::move(a);
  EXPECT_EQ(t->v(), 2.5);
  g_destroyed = 0;
  a.Clear();  // moved from: nothing left
  EXPECT_EQ(g_destroyed, 0);
  b.Clear();
  EXPECT_EQ(g_destroyed, 1);
}

}  // namespace
}  // namespace coopnav::planner
