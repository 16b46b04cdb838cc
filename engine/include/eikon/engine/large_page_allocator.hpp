#pragma once
/// @file
/// @brief An allocator that asks the kernel for transparent huge pages for large blocks.
///
/// A 4-D grid's neighbours along the outer axes lie megabytes apart, so with
/// 4 KiB pages nearly every stencil access of a marching front misses the TLB,
/// and a fresh 100 MiB field takes 25 600 page faults. Blocks of at least
/// `largePageThreshold` bytes are therefore 2 MiB-aligned and advised
/// MADV_HUGEPAGE (Linux; a hint the kernel may ignore, e.g. when transparent
/// huge pages are disabled). Smaller blocks come from operator new.
///
/// Blocks from `minReusableBlock` up to `largePageThreshold` that a thread
/// frees are kept for its next blocks of the same size: at most
/// `maxReusableBlocks` of them and `maxReusableBytes` in all, the oldest
/// freed first when a new one would exceed either; a thread's blocks are
/// freed when it ends. Why: glibc returns such blocks to the kernel (mmap, or
/// trimming the heap's top) and the next grid of the same size takes a page
/// fault for every 4 KiB again: repeated learns, solves and reproductions on
/// one grid reuse the blocks instead (benchmarks/results/NOTES.md, stop 31).
/// Under AddressSanitizer every block is freed at once (reusesFreedBlocks).

#include <cstddef>
#include <new>
#include <vector>

namespace eikon::engine {

/// Blocks from this size up are huge-page candidates.
inline constexpr std::size_t largePageThreshold = std::size_t{8} << 20;
/// Whether freed blocks are kept for reuse: not under AddressSanitizer, which
/// must see every block freed to report a use after it.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool reusesFreedBlocks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool reusesFreedBlocks = false;
#else
inline constexpr bool reusesFreedBlocks = true;
#endif
#else
inline constexpr bool reusesFreedBlocks = true;
#endif
/// Freed blocks from this size up (and below largePageThreshold) are kept for reuse by the thread.
inline constexpr std::size_t minReusableBlock = std::size_t{32} << 10;
/// At most this many blocks are kept per thread...
inline constexpr std::size_t maxReusableBlocks = 16;
/// ... and at most this many bytes.
inline constexpr std::size_t maxReusableBytes = std::size_t{32} << 20;
static_assert(largePageThreshold <= maxReusableBytes, "every reusable block fits the cache alone");

/// @throw std::bad_alloc if the memory cannot be had.
void* allocateLarge(std::size_t bytes);
/// Frees a block from allocateLarge of the same @p bytes.
void deallocateLarge(void* p, std::size_t bytes) noexcept;

/// A stateless std::allocator replacement over allocateLarge.
template <class T>
class LargePageAllocator {
 public:
  using value_type = T;
  LargePageAllocator() noexcept = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>& /*other*/) noexcept {}  // NOLINT: rebinding must be implicit

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocateLarge(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { deallocateLarge(p, n * sizeof(T)); }

  template <class U>
  bool operator==(const LargePageAllocator<U>& /*other*/) const noexcept {
    return true;
  }
};

/// A vector whose blocks come from allocateLarge: large per-cell lists
/// (a tube's cells) reuse their blocks as grids do.
template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace eikon::engine
