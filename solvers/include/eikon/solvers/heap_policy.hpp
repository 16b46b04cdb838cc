#pragma once
/// @file
/// @brief Priority-queue policies for the marching solvers (Boost.Heap).
///
/// A policy names a Boost heap, the solver name it is registered under
/// (`solverName`, `queue` for its summary) and how a queued cell's arrival is lowered:
/// - mutable policies (`lazy = false`) decrease the key in place through a
///   handle kept per cell (8 bytes a cell, a node allocation per push);
/// - lazy policies (`lazy = true`) push the cell again with the lower value and
///   skip the stale entry when it surfaces (Jones, Baerentzen, Sramek, "3D
///   distance fields: a survey", IEEE TVCG 2006, calls this the simplified FMM):
///   no handles, a flat array heap, at most 2N entries per cell.
/// The queue holds (arrival, index) pairs ordered by arrival then index, a total
/// order, so every policy accepts cells in the same sequence and gives a
/// bitwise-identical field.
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
  static constexpr const char* solverName = ArityT == 2 ? "fmm-binary" : "fmm-4ary";
  static constexpr const char* queue = ArityT == 2 ? "Boost binary heap with decrease-key" : "Boost 4-ary heap with decrease-key";
  static constexpr bool lazy = false;
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::d_ary_heap<NodeT, boost::heap::arity<ArityT>, boost::heap::mutable_<true>,
                                       boost::heap::compare<CompareT>, boost::heap::allocator<AllocT>>;
};
using BinaryHeapPolicy = DaryHeapPolicy<2>;
using QuaternaryHeapPolicy = DaryHeapPolicy<4>;

struct FibonacciHeapPolicy {
  static constexpr const char* solverName = "fmm-fib";
  static constexpr const char* queue = "Boost Fibonacci heap";
  static constexpr bool lazy = false;
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::fibonacci_heap<NodeT, boost::heap::compare<CompareT>,
                                           boost::heap::allocator<AllocT>>;
};

struct PairingHeapPolicy {
  static constexpr const char* solverName = "fmm-pairing";
  static constexpr const char* queue = "Boost pairing heap";
  static constexpr bool lazy = false;
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::pairing_heap<NodeT, boost::heap::compare<CompareT>,
                                         boost::heap::allocator<AllocT>>;
};

/// A d-ary heap without handles, for lazy deletion.
template <unsigned ArityT>
struct LazyDaryHeapPolicy {
  static constexpr const char* solverName = ArityT == 2 ? "fmm-lazy-binary" : "fmm-lazy-4ary";
  static constexpr const char* queue =
      ArityT == 2 ? "Boost binary heap with lazy deletion" : "Boost 4-ary heap with lazy deletion";
  static constexpr bool lazy = true;
  template <class NodeT, class CompareT, class AllocT>
  using Heap = boost::heap::d_ary_heap<NodeT, boost::heap::arity<ArityT>, boost::heap::compare<CompareT>,
                                       boost::heap::allocator<AllocT>>;
};
using LazyBinaryHeapPolicy = LazyDaryHeapPolicy<2>;
using LazyQuaternaryHeapPolicy = LazyDaryHeapPolicy<4>;

}  // namespace eikon::solvers
