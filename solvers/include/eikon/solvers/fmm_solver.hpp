#pragma once
/// @file
/// @brief Fast marching; the priority queue a policy (a Boost.Heap of
/// heap_policy.hpp, or the radix heap of radix_heap.hpp that `fmm` uses).
///
/// Sethian, "A fast marching level set method for monotonically advancing
/// fronts", PNAS 93(4), 1996; Tsitsiklis, "Efficient algorithms for globally
/// optimal trajectories", IEEE TAC 40(9), 1995.
///
/// Contract: cells are accepted in increasing arrival order; a cell's value is
/// computed from accepted (frozen) neighbours only, with the upwind update of
/// local_update.hpp, so the result is the exact solution of the discrete
/// upwind scheme (trait `exact`). O(n log n) for n reached cells with a
/// comparison heap; with the radix heap O(n · 128) at worst, and in practice
/// a few moves per entry. Every policy gives the same acceptance order.
/// Parameters: `order` (1 or 2, default 1).
///
/// With a metric (Problem::setMetric) the same loop marches the Riemannian
/// scheme of metric_scheme.hpp (Mirebeau 2019: Selling's stencils in 2-D and
/// 3-D, Voronoi's reduction in 4-D) through MetricMarch: still exact for its
/// discrete scheme, still causal (early stop works), first order. Chosen over
/// the ordered upwind method (Sethian & Vladimirsky 2003), whose update
/// searches a front band of radius κh: these stencils have N(N+1)/2 (4-D: up
/// to 12) terms whatever the anisotropy, and the isotropic local solver.

#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/allocation_tally.hpp"
#include "eikon/solvers/cell_state.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/heap_policy.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/metric_march.hpp"
#include "eikon/solvers/radix_heap.hpp"
#include "eikon/solvers/scratch.hpp"
#include "eikon/solvers/solver_kind.hpp"
#include "eikon/solvers/stop_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace eikon::solvers {

/// Per-key heap handles for mutable heaps (kept between solves; a handle is
/// written before it is read, so a reused store needs no reset); nothing for
/// lazy heaps. Dense problems index handles by padded key (a flat array),
/// others by grid index (a grid of the same kind, tiled for tiled problems).
template <class GridT, class HeapT, bool LazyT>
struct HandleStore {
  using Handle = typename HeapT::handle_type;
  struct Flat {
    Handle get(engine::Index k) const { return (*v)[static_cast<std::size_t>(k)]; }
    void set(engine::Index k, const Handle& h) { (*v)[static_cast<std::size_t>(k)] = h; }
    std::vector<Handle>* v;
  };
  using Grid = typename GridT::template Rebind<Handle>;

  template <class AccessT>
  decltype(auto) prepare(const typename GridT::LayoutType& layout, const AccessT& access) {
    if constexpr (isDenseGrid<GridT>) {
      if (flat.size() != access.keyCount()) flat.assign(access.keyCount(), Handle{});
      return Flat{&flat};
    } else {
      return static_cast<Grid&>(grid.getUninitialised(layout));
    }
  }
  std::size_t bytes() const { return grid.bytes() + flat.capacity() * sizeof(Handle); }
  Scratch<Grid> grid;
  std::vector<Handle> flat;
};

template <class GridT, class HeapT>
struct HandleStore<GridT, HeapT, true> {
  struct None {};
  template <class AccessT>
  None prepare(const typename GridT::LayoutType& /*layout*/, const AccessT& /*access*/) {
    return {};
  }
  std::size_t bytes() const { return 0; }
};

template <engine::FieldGrid GridT, class HeapPolicyT>
class FmmSolver;

/// `fmm` (radix heap), `fmm-binary` and the heap benchmark's variants: the
/// name and queue come from the heap policy.
template <class HeapPolicyT>
struct FmmKind {
  template <class GridT>
  using Solver = FmmSolver<GridT, HeapPolicyT>;
  /// `order`: 1, or 2 (second-order upwind where two frozen neighbours allow).
  static ParamSpec orderSpec() {
    return {.name = "order", .type = ParamType::Integer, .defaultValue = 1, .min = 1, .max = 2,
            .description = "accuracy order: 1, or 2 (second-order upwind where two frozen neighbours allow)"};
  }
  static SolverInfo info() {
    // Scratch: the padded cells (16 B), handles or lazy duplicates, the queue.
    return {HeapPolicyT::solverName, std::string("fast marching (Sethian 1996), ") + HeapPolicyT::queue,
            SolverTraits{.parallel = false, .exact = true, .order = 2, .earlyStop = true, .riemannian = true,
                         .periodic = true, .scratchBytesPerCell = 40},
            {orderSpec()}};
  }
};

/// @brief Sethian's fast marching method on any grid, the heap a policy.
/// @tparam GridT the field grid type.
/// @tparam HeapPolicyT one of the heap policies of heap_policy.hpp.
template <engine::FieldGrid GridT, class HeapPolicyT>
class FmmSolver final : public EikonalSolver<GridT> {
 public:
  /// @throw eikon::InvalidArgument if `order` is not 1 or 2.
  FmmSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), order_(static_cast<int>(params.get(FmmKind<HeapPolicyT>::orderSpec()))) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    if (problem.metric() != nullptr) {
      if (order_ != 1) {
        throw InvalidArgument("solver '" + info_.name + "' solves a Riemannian metric at order 1 only, not order " +
                              std::to_string(order_));
      }
      metricAccess_.begin(problem, arrival);
      return march(problem, context, metricAccess_);
    }
    access_.begin(problem.speed(), arrival);
    return march(problem, context, access_);
  }

 private:
  template <class AccessT>
  SolveReport march(const Problem<GridT>& problem, const SolveContext& context, AccessT& acc) {
    constexpr bool lazy = HeapPolicyT::lazy;
    using Key = typename AccessT::Key;
    using Access = AccessT;

    const StopCondition& stop = problem.stop();

    SolveReport report;
    AllocationTally tally;
    const ScopedTally scope(tally);
    StopTracker tracker(stop, context, [&](Index i) { return acc.keyOf(i); });
    auto&& handleStore = handles_.prepare(problem.speed().layout(), acc);
    Heap heap;

    // Insert, or lower a queued value; the working values always hold the
    // smallest value offered so far.
    auto offer = [&](Key j, double t) {
      if (!(t < acc.value(j))) return;
      const CellState sj = acc.state(j);
      acc.setValue(j, t);
      if constexpr (lazy) {
        heap.push(HeapNode{t, j});
      } else if (sj == CellState::Far) {
        handleStore.set(j, heap.push(HeapNode{t, j}));
      } else {
        heap.increase(handleStore.get(j), HeapNode{t, j});
      }
      acc.setState(j, CellState::Narrow);
    };

    // Sources are boundary data: queued with their values, which updates from
    // neighbours never replace.
    acc.seedSources(problem.sources(), [&](Key k, double t) {
      if constexpr (lazy) {
        heap.push(HeapNode{t, k});
      } else {
        handleStore.set(k, heap.push(HeapNode{t, k}));
      }
    });

    while (!heap.empty()) {
      HeapNode top;
      if constexpr (requires(bool (*live)(const HeapNode&)) { heap.top(live); }) {
        const HeapNode* live = heap.top([&](const HeapNode& n) { return acc.state(n.index) != CellState::Frozen; });
        if (live == nullptr) break;
        top = *live;
      } else {
        top = heap.top();
      }
      if (stop.arrivalLimit && top.value > *stop.arrivalLimit) {
        report.stopReason = StopReason::ArrivalLimit;
        break;
      }
      heap.pop();
      ++report.iterations;
      if constexpr (lazy) {
        if (acc.state(top.index) == CellState::Frozen) continue;  // a stale duplicate
      }
      acc.setState(top.index, CellState::Frozen);
      ++report.acceptedCells;
      report.stopReason = tracker.onAccepted(top.index, report.acceptedCells);
      if (report.stopReason != StopReason::None) break;
      acc.forEachOpenNeighbour(top.index, [&](const auto& nb) {
        ++report.updates;
        offer(Access::neighbourKey(nb), acc.update(nb, order_));
      });
    }

    const bool stopped = report.stopReason != StopReason::None;
    // Queued values are tentative: cleared, so that every finite value is final.
    acc.finish(stopped, [&](auto&& fn) {
      if constexpr (requires(void (*visit)(const HeapNode&)) { heap.forEach(visit); }) {
        heap.forEach([&](const HeapNode& node) { fn(node.index); });
      } else {
        for (const HeapNode& node : heap) fn(node.index);
      }
    });
    report.peakBytes = acc.bytes() + handles_.bytes() + tally.peak;
    return report;
  }

  using Heap = typename HeapPolicyT::template Heap<HeapNode, HeapNodeCompare, CountingAllocator<HeapNode>>;
  SolverInfo info_;
  int order_;
  MarchAccess<GridT> access_;
  MetricMarch<GridT> metricAccess_;
  HandleStore<GridT, Heap, HeapPolicyT::lazy> handles_;
};

}  // namespace eikon::solvers
