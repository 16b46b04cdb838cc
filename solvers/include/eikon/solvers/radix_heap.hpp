#pragma once
/// @file
/// @brief A monotone priority queue over (arrival, index) keys: a radix heap.
///
/// Ahuja, Mehlhorn, Orlin, Tarjan, "Faster algorithms for the shortest path
/// problem", J. ACM 37(2), 1990. Fast marching extracts arrivals in increasing
/// order and a cell's new arrival is never below the one just accepted, the
/// setting radix heaps are made for. Keys are 128 bits: the bit pattern of the
/// arrival made monotone (keyOf: negative values order too) then the index,
/// so the pop order is the (arrival, index) order of HeapNodeCompare, the same
/// as every other heap policy's. Bucket b > 0 holds keys whose highest bit
/// differing from the last minimum is bit b - 1; a pop from an empty bucket 0
/// scans the lowest non-empty bucket for its minimum and spreads that bucket
/// over strictly lower ones, so a key moves O(128) times at most and, on a
/// marching front whose arrivals span a few cell widths, a handful in practice.
///
/// Contract: push() accepts any key; a key below the last popped minimum (the
/// second-order update can propose one) goes to a small side heap that pops
/// first, so the order stays exact. No decrease-key: the fast marching solver
/// uses it with lazy deletion. Iteration order (forEach) is unspecified.

#include "eikon/solvers/heap_policy.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include <boost/heap/priority_queue.hpp>

namespace eikon::solvers {

/// @tparam AllocT an allocator of HeapNode (the solvers' CountingAllocator).
template <class AllocT>
class RadixHeap {
 public:
  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }

  void push(const HeapNode& node) {
    const Key k = keyOf(node);
    ++size_;
    if (less(k, last_)) {
      early_.push(node);
      return;
    }
    put(bucketOf(k), node);
  }

  /// The smallest node. Requires !empty().
  const HeapNode& top() {
    return *top([](const HeapNode&) { return true; });
  }

  /// The smallest node for which live(node) holds, dropping others met on the
  /// way (lazy deletion's stale entries); nullptr, and empty(), if none is left.
  template <class LiveT>
  const HeapNode* top(LiveT&& live) {
    for (;;) {
      if (!early_.empty()) {
        if (live(early_.top())) return &early_.top();
        early_.pop();
        --size_;
      } else if (!buckets_[0].empty()) {
        if (live(buckets_[0].back())) return &buckets_[0].back();
        buckets_[0].pop_back();
        --size_;
      } else if (used_[0] == 0 && used_[1] == 0) {
        return nullptr;
      } else {
        refill(live);
      }
    }
  }

  /// Removes the node top() returned. Requires a top() call since the last push or pop.
  void pop() {
    --size_;
    if (!early_.empty()) {
      early_.pop();
      return;
    }
    buckets_[0].pop_back();
  }

  template <class FnT>
  void forEach(FnT&& fn) const {
    for (const HeapNode& n : early_) fn(n);
    for (const auto& b : buckets_)
      for (const HeapNode& n : b) fn(n);
  }

 private:
  struct Key {
    std::uint64_t hi;  // bit pattern of the arrival
    std::uint64_t lo;  // index
  };
  static constexpr int bucketCount = 129;

  static Key keyOf(const HeapNode& n) noexcept {
    // + 0.0 turns -0.0 into +0.0. Patterns of non-negative doubles order like
    // the values, those of negative ones in reverse: flipping every bit of a
    // negative and the sign bit of the rest orders all of them (source values may
    // be negative). Positive arrivals all get the top bit, which leaves the
    // bucket of a key (its highest bit differing from the last minimum) as it was.
    const std::uint64_t u = std::bit_cast<std::uint64_t>(n.value + 0.0);
    const std::uint64_t ordered = (u >> 63) != 0 ? ~u : (u | (std::uint64_t{1} << 63));
    return Key{ordered, static_cast<std::uint64_t>(n.index)};
  }
  static bool less(const Key& a, const Key& b) noexcept { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }

  int bucketOf(const Key& k) const noexcept {
    const std::uint64_t dh = k.hi ^ last_.hi;
    if (dh != 0) return 128 - std::countl_zero(dh);
    const std::uint64_t dl = k.lo ^ last_.lo;
    return dl == 0 ? 0 : 64 - std::countl_zero(dl);
  }

  // Bucket 0 is empty and so is the side heap: move the minimum of the lowest
  // non-empty bucket into bucket 0 and the rest of that bucket lower down.
  template <class LiveT>
  void refill(LiveT&& live) {
    const int b = used_[0] != 0 ? 1 + std::countr_zero(used_[0]) : 65 + std::countr_zero(used_[1]);
    used_[(b - 1) >> 6] &= ~(std::uint64_t{1} << ((b - 1) & 63));
    Bucket& from = buckets_[b];
    std::size_t kept = 0;
    Key m{~std::uint64_t{0}, ~std::uint64_t{0}};
    for (const HeapNode& n : from) {
      if (!live(n)) continue;
      from[kept++] = n;
      const Key k = keyOf(n);
      if (less(k, m)) m = k;
    }
    size_ -= from.size() - kept;
    from.resize(kept);
    if (kept == 0) return;
    last_ = m;
    for (const HeapNode& n : from) put(bucketOf(keyOf(n)), n);
    from.clear();
  }

  void put(int b, const HeapNode& n) {
    buckets_[b].push_back(n);
    if (b != 0) used_[(b - 1) >> 6] |= std::uint64_t{1} << ((b - 1) & 63);
  }

  using Bucket = std::vector<HeapNode, AllocT>;
  std::array<Bucket, bucketCount> buckets_{};
  boost::heap::priority_queue<HeapNode, boost::heap::compare<HeapNodeCompare>, boost::heap::allocator<AllocT>>
      early_;
  std::array<std::uint64_t, 2> used_{};  // bit b - 1: bucket b > 0 is not empty
  Key last_{0, 0};
  std::size_t size_ = 0;
};

/// Lazy deletion over a radix heap.
struct RadixHeapPolicy {
  static constexpr const char* solverName = "fmm";
  static constexpr const char* queue = "radix heap (Ahuja et al. 1990) with lazy deletion";
  static constexpr bool lazy = true;
  template <class NodeT, class CompareT, class AllocT>
  using Heap = RadixHeap<AllocT>;
};

}  // namespace eikon::solvers
