#pragma once
/// @file
/// @brief Exact accounting of what a solver's containers allocate.
///
/// Boost.Heap builds its allocator by default construction, so the allocator
/// cannot carry a pointer to its tally; it reports to the tally made active on
/// the calling thread by a ScopedTally for the duration of a solve.

#include <algorithm>
#include <cstddef>
#include <memory>

namespace eikon::solvers {

/// Bytes currently allocated and the peak, as seen by CountingAllocator.
struct AllocationTally {
  std::size_t current = 0;
  std::size_t peak = 0;
};

namespace detail {
inline thread_local AllocationTally* activeTally = nullptr;
}

/// Makes @p tally the active one on this thread for the scope's lifetime.
class ScopedTally {
 public:
  explicit ScopedTally(AllocationTally& tally) : previous_(detail::activeTally) {
    detail::activeTally = &tally;
  }
  ~ScopedTally() { detail::activeTally = previous_; }
  ScopedTally(const ScopedTally&) = delete;
  ScopedTally& operator=(const ScopedTally&) = delete;

 private:
  AllocationTally* previous_;
};

/// @brief std::allocator that reports to the thread's active tally.
/// Containers using it must be destroyed inside the ScopedTally they were filled under.
template <class T>
class CountingAllocator {
 public:
  using value_type = T;

  CountingAllocator() = default;
  template <class U>
  CountingAllocator(const CountingAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    T* p = std::allocator<T>{}.allocate(n);
    if (AllocationTally* t = detail::activeTally) {
      t->current += n * sizeof(T);
      t->peak = std::max(t->peak, t->current);
    }
    return p;
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (AllocationTally* t = detail::activeTally) t->current -= std::min(t->current, n * sizeof(T));
    std::allocator<T>{}.deallocate(p, n);
  }

  template <class U>
  friend bool operator==(const CountingAllocator&, const CountingAllocator<U>&) noexcept {
    return true;
  }
};

}  // namespace eikon::solvers
