#pragma once
/// @file
/// @brief The untidy priority queue of Yatziv, Bartesaghi, Sapiro, "O(N)
/// implementation of the fast marching algorithm", J. Comput. Phys. 212(2),
/// 2006: a circular array of FIFO buckets of width δ, and an overflow heap for
/// values beyond the array. The one bucket queue `ufmm` and each half of
/// `pufmm` run on; its sizing is UntidyBuckets (untidy_buckets.hpp).
///
/// Contract: push() files a key under the bucket of its value (never before
/// the current one); the caller empties the current bucket in FIFO order
/// (entries pushed into it meanwhile included), then advance()s. Entries of
/// keys whose value was lowered later stay behind as stale duplicates: the
/// caller skips them (their cell is frozen by then). push O(1) into the array,
/// O(log m) into the overflow heap of m entries; seek O(k log m) for the k
/// entries it moves in.

#include "eikon/solvers/untidy_buckets.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

namespace eikon::solvers {

/// @brief Buckets of keys by value; @p AllocT allocates the buckets' and the
/// overflow's entries (a counting allocator measures the peak).
template <class KeyT, class AllocT = std::allocator<KeyT>>
class UntidyQueue {
 public:
  using Bucket = std::vector<KeyT, AllocT>;
  /// No bucket: what overflowFront() returns when the overflow is empty.
  static constexpr std::int64_t none = std::numeric_limits<std::int64_t>::max();

  explicit UntidyQueue(const UntidyBuckets& geometry)
      : geometry_(geometry), buckets_(static_cast<std::size_t>(geometry.count), Bucket(AllocT{})) {}

  /// Files @p key under the bucket of @p t (the current one at the earliest).
  void push(KeyT key, double t) {
    const std::int64_t b = geometry_.bucketOf(t, current_);
    if (b < current_ + geometry_.count) {
      slot(b).push_back(key);
      ++queued_;
    } else {
      overflow_.push({b, key});
    }
  }

  /// Whether no entry is left, stale ones included.
  bool empty() const { return queued_ == 0 && overflow_.empty(); }
  /// Whether the array (not the overflow) holds no entry.
  bool arrayEmpty() const { return queued_ == 0; }
  /// The absolute number of the bucket being emptied.
  std::int64_t current() const { return current_; }
  /// The value at which the current bucket starts.
  double currentStart() const { return geometry_.origin + static_cast<double>(current_) * geometry_.delta; }
  /// The first absolute bucket the overflow holds, or `none`.
  std::int64_t overflowFront() const { return overflow_.empty() ? none : overflow_.top().first; }

  /// Makes @p bucket (not before the current one) current and moves the
  /// overflow entries the array now covers into it, in (bucket, key) order.
  void seek(std::int64_t bucket) {
    current_ = bucket;
    while (!overflow_.empty() && overflow_.top().first < current_ + geometry_.count) {
      slot(overflow_.top().first).push_back(overflow_.top().second);
      ++queued_;
      overflow_.pop();
    }
  }

  /// The current bucket: the caller reads it front to back while pushing.
  Bucket& currentBucket() { return slot(current_); }

  /// Drops the current bucket's entries (all taken) and moves to the next bucket.
  void advance() {
    Bucket& bucket = slot(current_);
    queued_ -= static_cast<std::int64_t>(bucket.size());
    bucket.clear();
    ++current_;
  }

  /// Calls fn(key) for every entry still queued, stale ones included.
  template <class FnT>
  void forEach(FnT&& fn) const {
    for (const Bucket& b : buckets_) {
      for (const KeyT k : b) fn(k);
    }
    for (auto o = overflow_; !o.empty(); o.pop()) fn(o.top().second);
  }

  /// Bytes of the bucket array itself (its entries come from AllocT).
  std::size_t arrayBytes() const { return buckets_.capacity() * sizeof(Bucket); }
  /// Bytes held now: the array, the entries' capacity and the overflow's.
  std::size_t bytes() const {
    std::size_t total = arrayBytes() + overflow_.capacity() * sizeof(Entry);
    for (const Bucket& b : buckets_) total += b.capacity() * sizeof(KeyT);
    return total;
  }

 private:
  using Entry = std::pair<std::int64_t, KeyT>;  // (absolute bucket, key)
  using EntryAlloc = typename std::allocator_traits<AllocT>::template rebind_alloc<Entry>;
  struct Overflow : std::priority_queue<Entry, std::vector<Entry, EntryAlloc>, std::greater<>> {
    std::size_t capacity() const { return this->c.capacity(); }
  };

  Bucket& slot(std::int64_t b) { return buckets_[static_cast<std::size_t>(b % geometry_.count)]; }

  UntidyBuckets geometry_;
  std::vector<Bucket> buckets_;
  Overflow overflow_;
  std::int64_t current_ = 0;
  std::int64_t queued_ = 0;  // entries in the array, stale ones included
};

}  // namespace eikon::solvers
