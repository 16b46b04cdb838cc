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
#include <new>
#include <vector>

namespace eikon::solvers {

/// Bytes currently allocated and the peak, as seen by CountingAllocator,
/// and a free list of single-node blocks for the duration of one solve.
///
/// Node-based heaps (Boost.Heap's mutable heaps keep their handles in a list)
/// allocate one node per push and free it at the pop; recycling the nodes of
/// one solve turns those malloc/free pairs into vector pushes and pops.
struct AllocationTally {
  std::size_t current = 0;
  std::size_t peak = 0;
  std::size_t blockSize = 0;  ///< node size the free list holds (the first single allocation's)
  std::vector<void*> freeBlocks;

  AllocationTally() = default;
  AllocationTally(const AllocationTally&) = delete;
  AllocationTally& operator=(const AllocationTally&) = delete;
  ~AllocationTally() {
    for (void* p : freeBlocks) ::operator delete(p);
  }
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

  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "over-aligned nodes are not pooled");

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    AllocationTally* t = detail::activeTally;
    void* p = nullptr;
    if (t != nullptr && n == 1 && (t->blockSize == 0 || t->blockSize == sizeof(T))) {
      t->blockSize = sizeof(T);
      if (!t->freeBlocks.empty()) {
        p = t->freeBlocks.back();
        t->freeBlocks.pop_back();
      }
    }
    if (p == nullptr) p = ::operator new(n * sizeof(T));
    if (t != nullptr) {
      t->current += n * sizeof(T);
      t->peak = std::max(t->peak, t->current);
    }
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    AllocationTally* t = detail::activeTally;
    if (t != nullptr) {
      t->current -= std::min(t->current, n * sizeof(T));
      if (n == 1 && t->blockSize == sizeof(T)) {
        try {
          t->freeBlocks.push_back(p);
          return;
        } catch (...) {
          // No room to recycle it: free it instead.
        }
      }
    }
    ::operator delete(p);
  }

  template <class U>
  friend bool operator==(const CountingAllocator&, const CountingAllocator<U>&) noexcept {
    return true;
  }
};

}  // namespace eikon::solvers
