// Storage for the terms of one problem structure, reused across structure rebuilds: New()
// constructs a term in it, Clear() destroys them all and keeps the memory. Once the largest
// structure has been built, a rebuild allocates nothing for its terms. Before, every term of
// every rebuild was its own heap allocation: in the 20-person soak the people in bands change
// often, and HumanObstacleTerm alone was ~10 k allocations a second, growing glibc's
// per-thread pools (docs/reliability.md).
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "planner/solver/term.h"

namespace coopnav::planner {

class TermArena {
 public:
  TermArena() = default;
  ~TermArena() { Clear(); }
  TermArena(const TermArena&) = delete;
  TermArena& operator=(const TermArena&) = delete;
  TermArena(TermArena&& other) noexcept = default;
  TermArena& operator=(TermArena&& other) noexcept {
    Clear();
    chunks_ = std::move(other.chunks_);
    live_ = std::move(other.live_);
    return *this;
  }

  // The term lives until Clear() or the arena's destruction.
  template <typename T, typename... Args>
  T* New(Args&&... args) {
    static_assert(std::is_base_of_v<Term, T>);
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
    size_t offset = 0;
    if (!chunks_.empty()) {
      const Chunk& c = chunks_.back();
      offset = (c.used + alignof(T) - 1) / alignof(T) * alignof(T);
    }
    if (chunks_.empty() || offset + sizeof(T) > chunks_.back().size) {
      const size_t last = chunks_.empty() ? 0 : chunks_.back().size;
      AddChunk(std::max<size_t>({kMinChunkBytes, 2 * last, sizeof(T)}));
      offset = 0;
    }
    Chunk& c = chunks_.back();
    T* term = new (c.data.get() + offset) T(std::forward<Args>(args)...);
    c.used = offset + sizeof(T);
    live_.push_back(term);
    return term;
  }

  // Destroys every term; keeps the storage (merged into one chunk of the total size, so the
  // next structure of the same size fits without allocating).
  void Clear() {
    for (Term* t : live_) t->~Term();
    live_.clear();
    if (chunks_.size() > 1) {
      size_t total = 0;
      for (const Chunk& c : chunks_) total += c.size;
      chunks_.clear();
      AddChunk(total);
    }
    if (!chunks_.empty()) chunks_.back().used = 0;
  }

  size_t size() const { return live_.size(); }
  size_t capacity_bytes() const {
    size_t total = 0;
    for (const Chunk& c : chunks_) total += c.size;
    return total;
  }

 private:
  static constexpr size_t kMinChunkBytes = 64 * 1024;
  struct Chunk {
    std::unique_ptr<std::byte[]> data;
    size_t size = 0;
    size_t used = 0;
  };
  void AddChunk(size_t bytes) {
    chunks_.push_back(Chunk{std::make_unique<std::byte[]>(bytes), bytes, 0});
  }

  std::vector<Chunk> chunks_;
  std::vector<Term*> live_;
};

}  // namespace coopnav::planner
