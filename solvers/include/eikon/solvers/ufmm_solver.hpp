#pragma once
/// @file
/// @brief Fast marching with an untidy priority queue: O(n) instead of O(n log n).
///
/// Yatziv, Bartesaghi, Sapiro, "O(N) implementation of the fast marching
/// algorithm", Journal of Computational Physics 212(2), 2006.
///
/// Contract: the heap of `fmm` is replaced by a circular array of FIFO buckets
/// of width δ; cells are accepted bucket by bucket, in insertion order within a
/// bucket, so a cell may be accepted before another whose value is up to δ
/// smaller. The field is therefore an approximation of the exact discrete
/// solution (trait `exact = false`), with an error that shrinks with δ.
///
/// δ and the number of buckets come from the problem, never from constants:
/// - the natural width w = 1 / (F_max · sqrt(Σ_a 1/h_a²)) is the smallest
///   increment a first-order update can add to its smallest upwind value, so
///   at δ ≤ w no cell shares a bucket with the neighbour it was computed from;
/// - a queued value lies at most h_max / F_min above the front (the largest
///   one-dimensional step), so ceil(h_max / (F_min δ)) + 1 buckets cover every
///   value in flight. Values beyond the array (sources far apart in value, or a
///   capped array for extreme speed ratios) wait in an overflow heap and enter
///   the array when the front comes within range: none is dropped or misplaced.
///
/// Parameters: `width` (δ as a multiple of w, default 0.5; smaller is more
/// accurate, larger faster). On uniform speed no cell ever shares a bucket with
/// its parent, so the field is fmm's; elsewhere the shared solver harness
/// asserts a relative difference to fmm below 1 % (measured differences per
/// speed field: benchmarks/results/NOTES.md).

#include "eikon/engine/stencil.hpp"
#include "eikon/solvers/allocation_tally.hpp"
#include "eikon/solvers/cell_state.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/untidy_queue.hpp"
#include "eikon/solvers/scratch.hpp"
#include "eikon/solvers/solver_kind.hpp"
#include "eikon/solvers/stop_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace eikon::solvers {

template <engine::FieldGrid GridT>
class UfmmSolver;

/// `ufmm` as the registry lists it.
struct UfmmKind {
  template <class GridT>
  using Solver = UfmmSolver<GridT>;
  static SolverInfo info() {
    // Scratch: the padded cells (16 B) and the bucket entries.
    return {"ufmm", "untidy-queue fast marching (Yatziv, Bartesaghi, Sapiro 2006): bucket queue, O(n)",
            SolverTraits{.parallel = false, .exact = false, .order = 1, .earlyStop = true, .periodic = true, .scratchBytesPerCell = 32},
            {UntidyBuckets::widthSpec()}};
  }
};

/// @brief Untidy-queue fast marching (Yatziv et al. 2006) on any grid.
template <engine::FieldGrid GridT>
class UfmmSolver final : public EikonalSolver<GridT> {
 public:
  /// @throw eikon::InvalidArgument if `width` is not in [1e-3, 100].
  UfmmSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), width_(UntidyBuckets::widthOf(params)) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    using Key = typename Access::Key;
    // How many entries ahead of the one being accepted the bucket prefetches.
    constexpr std::size_t prefetchAhead = 8;
    const StopCondition& stop = problem.stop();

    SolveReport report;
    AllocationTally tally;
    const ScopedTally scope(tally);
    Access& acc = access_;
    acc.begin(problem.speed(), arrival);
    UntidyQueue<Key, CountingAllocator<Key>> queue(UntidyBuckets::of(problem, context.stats, width_));
    // As in fmm: lower a value and (re)queue the cell; a lowered cell's older
    // entry lies in a later bucket and is skipped there, the cell being frozen.
    auto offer = [&](Key j, double t) {
      if (!(t < acc.value(j))) return;
      acc.setValue(j, t);
      queue.push(j, t);
      acc.setState(j, CellState::Narrow);
    };
    acc.seedSources(problem.sources(), [&](Key k, double t) { queue.push(k, t); });

    StopTracker tracker(stop, context, [&](Index i) { return acc.keyOf(i); });
    std::vector<Key> overLimit;  // cells of the bucket that straddles the arrival limit: left tentative
    while (report.stopReason == StopReason::None && !queue.empty()) {
      queue.seek(queue.arrayEmpty() ? queue.overflowFront() : queue.current());  // jump over empty space
      if (stop.arrivalLimit && queue.currentStart() > *stop.arrivalLimit) {
        report.stopReason = StopReason::ArrivalLimit;
        break;
      }
      auto& bucket = queue.currentBucket();
      // FIFO; cells queued into this bucket while it is emptied are taken too.
      for (std::size_t q = 0; q < bucket.size(); ++q) {
        const Key i = bucket[q];
        if (q + prefetchAhead < bucket.size()) acc.prefetch(bucket[q + prefetchAhead]);
        if (acc.state(i) == CellState::Frozen) continue;
        if (stop.arrivalLimit && acc.value(i) > *stop.arrivalLimit) {
          overLimit.push_back(i);
          continue;
        }
        acc.setState(i, CellState::Frozen);
        ++report.acceptedCells;
        report.stopReason = tracker.onAccepted(i, report.acceptedCells);
        if (report.stopReason != StopReason::None) break;
        acc.forEachOpenNeighbour(i, [&](const auto& nb) {
          ++report.updates;
          offer(Access::neighbourKey(nb), acc.update(nb, 1));
        });
      }
      if (report.stopReason != StopReason::None) break;
      queue.advance();
      ++report.iterations;  // buckets emptied
    }

    if (report.stopReason == StopReason::None && !overLimit.empty()) report.stopReason = StopReason::ArrivalLimit;
    // Queued values are tentative: cleared, so that every finite value is
    // final (sources keep theirs: Dirichlet data).
    acc.finish(report.stopReason != StopReason::None, [&](auto&& fn) {
      queue.forEach(fn);
      for (const Key k : overLimit) fn(k);
    });
    report.peakBytes = acc.bytes() + queue.arrayBytes() + tally.peak;
    return report;
  }

 private:
  SolverInfo info_;
  double width_;
  using Access = MarchAccess<GridT>;
  Access access_;
};

}  // namespace eikon::solvers
