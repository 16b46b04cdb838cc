#pragma once
/// @file
/// @brief Priority-queue policies for the marching solvers (Boost.Heap).
///
/// Each policy names a mutable Boost heap, one that can lower a queued cell's
/// arrival in place (decrease-key through a handle kept per cell). The queue
/// holds (arrival, index) pairs ordered by arrival then index, a total order,
/// so every policy pops the same sequence and gives a bitwise-identical field.
///
/// Complexities (push / pop / decrease-key): binary and 4-ary heaps
/// O(log n) / O(log n) / O(log n); Fibonacci O(1) / O(log n) amortised / O(1)
/// amortised; pairing O(1) / O(log n) amortised / o(log n) amortised.

#include <boost/heap/d_ary_heap.hpp>
#include <boost/heap/fibonacci_heap.hpp>
#include <boost/heap/pairing_heap.hpp>

#include "eikon/engine/coord.hpp"

namespace eikon::solvers {

/// A queued cell.
struct HeapNode {
  double value;
  engine::Index index;
};

/// Boost heaps are max-heaps: "greater" puts the smallest arrival on top.
/// Ties break on the index so that the pop order is the same for every heap.
struct HeapNodeCompare {
  bool operator()(const HeapNode& x, const HeapNode& y) const noexcept {
    return x.value > y.value || (x.value == y.value && x.index > y.index);
  }
};

template <unsigned ArityT>
struct DaryHeapPolicy {
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::d_ary_heap<NodeT, boost::heap::arity<ArityT>, boost::heap::mutable_<true>,
                                       boost::heap::compare<CompareT>, boost::heap::allocator<AllocT>>;
};
using BinaryHeapPolicy = DaryHeapPolicy<2>;
using QuaternaryHeapPolicy = DaryHeapPolicy<4>;

struct FibonacciHeapPolicy {
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::fibonacci_heap<NodeT, boost::heap::compare<CompareT>,
                                           boost::heap::allocator<AllocT>>;
};

struct PairingHeapPolicy {
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::pairing_heap<NodeT, boost::heap::compare<CompareT>,
                                         boost::heap::allocator<AllocT>>;
};

}  // namespace eikon::solvers
