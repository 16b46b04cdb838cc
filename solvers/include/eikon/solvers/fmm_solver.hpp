#pragma once
/// @file
/// @brief Fast marching with a Boost.Heap priority queue.
///
/// Sethian, "A fast marching level set method for monotonically advancing
/// fronts", PNAS 93(4), 1996; Tsitsiklis, "Efficient algorithms for globally
/// optimal trajectories", IEEE TAC 40(9), 1995.
///
/// Contract: cells are accepted in increasing arrival order; a cell's value is
/// computed from accepted (frozen) neighbours only, with the upwind update of
/// local_update.hpp, so the result is the exact solution of the discrete
/// upwind scheme (trait `exact`). O(n log n) for n reached cells.
/// Parameters: `order` (1 or 2, default 1).

#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/allocation_tally.hpp"
#include "eikon/solvers/cell_state.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/heap_policy.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/scratch.hpp"
#include "eikon/solvers/stop_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace eikon::solvers {

/// Per-cell heap handles for mutable heaps (kept between solves; a handle is
/// written before it is read, so a reused grid needs no reset); nothing for lazy heaps.
template <class GridT, class HeapT, bool LazyT>
struct HandleStore {
  using Grid = typename GridT::template Rebind<typename HeapT::handle_type>;
  Grid& prepare(const typename GridT::LayoutType& layout) { return scratch.getUninitialised(layout); }
  std::size_t bytes() const { return scratch.bytes(); }
  Scratch<Grid> scratch;
};

template <class GridT, class HeapT>
struct HandleStore<GridT, HeapT, true> {
  struct None {};
  None prepare(const typename GridT::LayoutType& /*layout*/) { return {}; }
  std::size_t bytes() const { return 0; }
};

/// @brief Sethian's fast marching method on any grid, the heap a policy.
/// @tparam GridT the field grid type.
/// @tparam HeapPolicyT one of the heap policies of heap_policy.hpp.
template <engine::FieldGrid GridT, class HeapPolicyT>
class FmmSolver final : public EikonalSolver<GridT> {
 public:
  /// The parameters FmmSolver reads.
  static std::vector<ParamSpec> paramSpecs() {
    return {{"order", "1", "accuracy order: 1, or 2 (second-order upwind where two frozen neighbours allow)"}};
  }

  /// @throw eikon::InvalidArgument if `order` is not 1 or 2.
  FmmSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), order_(static_cast<int>(params.getInt("order", 1, 1, 2))) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    constexpr int n = GridT::dims;
    constexpr double inf = std::numeric_limits<double>::infinity();
    using StateGrid = typename GridT::template Rebind<CellState>;
    constexpr bool lazy = HeapPolicyT::lazy;

    const std::int64_t passable = context.stats.passable;
    const GridT& speed = problem.speed();
    const auto& layout = speed.layout();
    const StopCondition& stop = problem.stop();

    std::array<double, n> invH2;
    for (int a = 0; a < n; ++a) invH2[a] = 1.0 / (layout.geometry().spacing()[a] * layout.geometry().spacing()[a]);

    StopTracker tracker(stop, context);

    SolveReport report;
    AllocationTally tally;
    const ScopedTally scope(tally);
    StateGrid& state = state_.get(layout, CellState::Far);
    auto&& handleGrid = handles_.prepare(layout);
    Heap heap;

    // Insert, or lower a queued value; the arrival grid always holds the
    // smallest value offered so far.
    auto offer = [&](Index j, double t) {
      if (!(t < static_cast<double>(arrival.get(j)))) return;
      const bool isSource = state.get(j) == CellState::Fixed;
      arrival.set(j, static_cast<typename GridT::value_type>(t));
      if constexpr (lazy) {
        heap.push(HeapNode{t, j});
      } else if (state.get(j) == CellState::Far) {
        handleGrid.set(j, heap.push(HeapNode{t, j}));
      } else {
        heap.increase(handleGrid.get(j), HeapNode{t, j});
      }
      if (!isSource) state.set(j, CellState::Narrow);
    };

    // Sources are boundary data: queued with their values, which updates from
    // neighbours never replace (a duplicate source keeps the smaller value).
    for (const Source& s : problem.sources()) {
      offer(s.index, s.value);
      state.set(s.index, CellState::Fixed);
    }

    auto known = [&](Index j) { return state.get(j) == CellState::Frozen; };
    auto value = [&](Index j) { return static_cast<double>(arrival.get(j)); };

    while (!heap.empty()) {
      const HeapNode top = heap.top();
      if (stop.arrivalLimit && top.value > *stop.arrivalLimit) {
        report.stopReason = StopReason::ArrivalLimit;
        break;
      }
      heap.pop();
      ++report.iterations;
      if constexpr (lazy) {
        if (state.get(top.index) == CellState::Frozen) continue;  // a stale duplicate
      }
      state.set(top.index, CellState::Frozen);
      ++report.acceptedCells;
      report.stopReason = tracker.onAccepted(top.index, report.acceptedCells);
      if (report.stopReason != StopReason::None) break;
      const engine::Coord<n> cell = layout.cellOf(top.index);
      engine::forEachFaceNeighbour(layout, top.index, cell,
                                   [&](Index j, const engine::Coord<n>& nbCell, int, int) {
        const CellState sj = state.get(j);
        if (sj == CellState::Frozen || sj == CellState::Fixed) return;
        const double f = static_cast<double>(speed.get(j));
        if (f <= 0.0) return;
        ++report.updates;
        offer(j, upwindUpdate(layout, j, nbCell, f, invH2, order_, value, known));
      });
    }

    if (report.stopReason != StopReason::None) {
      // Queued values are tentative; clear them so that every finite value is final.
      for (const HeapNode& node : heap) {
        // Keep accepted cells (a lazy heap also holds their stale entries) and
        // sources (Dirichlet data, final by definition).
        const CellState sn = state.get(node.index);
        if (sn != CellState::Frozen && sn != CellState::Fixed) {
          arrival.set(node.index, static_cast<typename GridT::value_type>(inf));
        }
      }
      report.status = SolveStatus::StoppedEarly;
    } else {
      report.unreachableCells = passable - report.acceptedCells;
      report.status = report.unreachableCells > 0 ? SolveStatus::Unreachable : SolveStatus::Converged;
    }
    report.peakBytes = state.bytes() + handles_.bytes() + tally.peak;
    return report;
  }

 private:
  using Heap = typename HeapPolicyT::template Heap<HeapNode, HeapNodeCompare, CountingAllocator<HeapNode>>;
  SolverInfo info_;
  int order_;
  Scratch<typename GridT::template Rebind<CellState>> state_;
  HandleStore<GridT, Heap, HeapPolicyT::lazy> handles_;
};

}  // namespace eikon::solvers
