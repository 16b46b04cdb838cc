#pragma once
/// @file
/// @brief `pufmm`: untidy-queue fast marching on two halves of the grid at once.
///
/// The queue of Yatziv, Bartesaghi, Sapiro, "O(N) implementation of the fast
/// marching algorithm", J. Comput. Phys. 212(2), 2006 (see ufmm_solver.hpp),
/// run bucket-synchronously on a fixed domain decomposition: the grid is cut
/// in two halves across its first axis, each with its own bucket array, and
/// both halves empty the same bucket at once, one thread each. A half's
/// interior cells are touched by its own thread only. The two layers at the
/// cut (whose updates read the other half) are updated between the halves'
/// passes, serially and in a fixed order; a bucket is done when neither half
/// has anything left in it. The decomposition does not depend on the thread
/// count, so the field is bitwise the same for 1 and 2 threads. A periodic
/// first axis joins the halves at its ends too: those two layers are
/// updated between the passes as well.
///
/// Contract: as `ufmm` (a cell may be accepted before another whose value is
/// up to the bucket width δ smaller, the same error bound: only the order
/// inside a bucket differs), first order; no stop conditions (the halves
/// would have to agree on where to stop). Parameter `width` as in `ufmm`.
/// It pays where a march is bound by memory latency, as in 4-D, and where the
/// front lies in both halves for most of the solve; a thin front in one half
/// (a 2-D maze) runs on one thread. The two threads meet at every bucket both
/// halves hold, so a host that takes one of them away costs the most here.
/// (Measurements: benchmarks/results/NOTES.md.)

#include "eikon/solvers/cell_state.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/solver_kind.hpp"
#include "eikon/solvers/untidy_queue.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace eikon::solvers {

template <engine::FieldGrid GridT>
class SplitUfmmSolver;

/// `pufmm` as the registry lists it.
struct SplitUfmmKind {
  template <class GridT>
  using Solver = SplitUfmmSolver<GridT>;
  static SolverInfo info() {
    return {"pufmm", "ufmm on two halves of the grid at once, bucket by bucket (domain decomposition), 2 threads",
            SolverTraits{.parallel = true, .exact = false, .order = 1, .earlyStop = false, .periodic = true, .scratchBytesPerCell = 32},
            {UntidyBuckets::widthSpec()}};
  }
};

/// @brief Bucket-synchronous untidy-queue fast marching on two halves of the grid.
template <engine::FieldGrid GridT>
class SplitUfmmSolver final : public EikonalSolver<GridT> {
 public:
  /// @throw eikon::InvalidArgument if `width` is not in [1e-3, 100].
  SplitUfmmSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)), width_(UntidyBuckets::widthOf(params)) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    access_.begin(problem.speed(), arrival);
    Split split(access_, problem.speed().layout().shape()[0], problem.speed().geometry().periodic(0),
                UntidyBuckets::of(problem, context.stats, width_), context);
    access_.seedSources(problem.sources(), [&](Key k, double t) { split.halfOf(k).queue.push(k, t); });
    split.run();
    // Only a cancelled solve leaves cells queued: their values are tentative.
    access_.finish(split.report.stopReason == StopReason::Cancelled, [&](auto&& fn) {
      for (const Half& half : split.halves) half.queue.forEach(fn);
    });
    SolveReport report = split.report;
    std::size_t queueBytes = 0;
    for (const Half& half : split.halves) {
      report.acceptedCells += half.accepted;
      report.updates += half.updates;
      queueBytes += half.queue.bytes() + half.outbox.capacity() * sizeof(Neighbour);
    }
    report.peakBytes = access_.bytes() + queueBytes;
    return report;
  }

 private:
  // Shared tiles: where the cut crosses a tile, both halves write cells of it at once.
  using Access = MarchAccess<GridT, true>;
  using Key = typename Access::Key;
  using Neighbour = typename Access::Neighbour;
  // How many entries ahead of the one being accepted a pass prefetches.
  static constexpr std::size_t prefetchAhead = 8;

  /// One half of the grid: its queue (plain allocator: both threads fill the
  /// queues, and capacities never shrink, so those at the end are the peak).
  struct Half {
    explicit Half(const UntidyBuckets& geometry) : queue(geometry) {}
    UntidyQueue<Key> queue;
    std::size_t read = 0;           // entries of the current bucket already taken
    std::vector<Neighbour> outbox;  // neighbours in zone 2
    std::int64_t accepted = 0;
    std::int64_t updates = 0;
  };

  /// One solve on the two halves.
  struct Split {
    Access& acc;
    std::array<Half, 2> halves;
    const SolveContext& context;
    SolveReport report;
    // Zone bounds on the outer order (dense: keys, ordered by the first
    // coordinate; tiled: the first coordinate): half 0 below `mid`, zone 2
    // the two layers [low, high) beside the cut.
    std::int64_t low, mid, high;
    // A periodic first axis joins the halves a second time, at its ends: the
    // first layer (below `edgeLow`) and the last (from `edgeHigh`) are zone 2 too.
    std::int64_t edgeLow, edgeHigh;
    bool started = false;
    bool done = false;
    std::int64_t polledAt = 0;  // accepted cells at the last poll of the observer

    /// The cut: half 0 holds first-axis coordinates below extent0 / 2; below 4 layers, no cut.
    Split(Access& access, std::int64_t extent0, bool periodic0, const UntidyBuckets& geometry,
          const SolveContext& solveContext)
        : acc(access), halves{Half(geometry), Half(geometry)}, context(solveContext) {
      const std::int64_t cut = extent0 >= 4 ? extent0 / 2 : extent0;
      constexpr auto never = std::numeric_limits<std::int64_t>::max();
      low = cut < extent0 ? bound(cut - 1) : never;
      mid = cut < extent0 ? bound(cut) : never;
      high = cut < extent0 ? bound(cut + 1) : never;
      const bool seam = periodic0 && cut < extent0;
      edgeLow = seam ? bound(1) : std::numeric_limits<std::int64_t>::min();
      edgeHigh = seam ? bound(extent0 - 1) : never;
    }

    std::int64_t bound(std::int64_t c0) const {
      if constexpr (isDenseGrid<GridT>) {
        return acc.outerKey(c0);
      } else {
        return c0;
      }
    }
    std::int64_t outer(Key k) const {
      if constexpr (isDenseGrid<GridT>) {
        return k;
      } else {
        return acc.outerCoord(k);
      }
    }
    int zoneOf(Key k) const {
      const auto o = outer(k);
      if (o < edgeLow || o >= edgeHigh) return 2;
      return o < low ? 0 : o < high ? 2 : 1;
    }
    Half& halfOf(Key k) { return halves[outer(k) < mid ? 0 : 1]; }
    auto& currentBucket(Half& half) { return half.queue.currentBucket(); }
    bool bothHold() { return !currentBucket(halves[0]).empty() && !currentBucket(halves[1]).empty(); }

    void offer(Half& half, Key j, double t) {
      if (!(t < acc.value(j))) return;
      acc.setValue(j, t);
      half.queue.push(j, t);
      acc.setState(j, CellState::Narrow);
    }

    /// A half's pass over the current bucket: its own cells only. A zone-2
    /// cell's neighbours, and any neighbour in zone 2, wait in the outbox.
    void pass(Half& half) {
      auto& bucket = currentBucket(half);
      for (std::size_t q = half.read; q < bucket.size(); ++q) {
        const Key i = bucket[q];
        if (q + prefetchAhead < bucket.size()) acc.prefetch(bucket[q + prefetchAhead]);
        if (acc.state(i) == CellState::Frozen) continue;
        acc.setState(i, CellState::Frozen);
        ++half.accepted;
        if (zoneOf(i) == 2) {
          acc.forEachNeighbour(i, [&](const Neighbour& nb) { half.outbox.push_back(nb); });
          continue;
        }
        acc.forEachOpenNeighbour(i, [&](const Neighbour& nb) {
          const Key j = Access::neighbourKey(nb);
          if (zoneOf(j) == 2) {
            half.outbox.push_back(nb);
            return;
          }
          ++half.updates;
          offer(half, j, acc.update(nb, 1));
        });
      }
      half.read = bucket.size();
    }

    /// Between passes, one thread: the updates across the cut, half 0's
    /// first. @return whether either half has entries left in the bucket.
    bool exchange() {
      for (Half& from : halves) {
        for (const Neighbour& nb : from.outbox) {
          if (!acc.open(nb)) continue;
          const Key j = Access::neighbourKey(nb);
          ++from.updates;
          offer(halfOf(j), j, acc.update(nb, 1));
        }
        from.outbox.clear();
      }
      return halves[0].read < currentBucket(halves[0]).size() || halves[1].read < currentBucket(halves[1]).size();
    }

    /// Moves on to the next bucket holding anything (one thread): empty
    /// buckets cost no barrier, which matters where the front is thin (a
    /// maze). Both halves' queues stand at the same bucket throughout. Polls
    /// the observer once pollCells more cells are accepted. Sets `done` at the end.
    void nextBucket() {
      if (started) advanceBoth();
      started = true;
      if (pollDue() && context.pollCancelled(polledAt, report.iterations)) {
        report.stopReason = StopReason::Cancelled;
        done = true;
        return;
      }
      while (true) {
        std::int64_t target = halves[0].queue.current();
        if (halves[0].queue.arrayEmpty() && halves[1].queue.arrayEmpty()) {
          target = std::min(halves[0].queue.overflowFront(), halves[1].queue.overflowFront());
          if (target == UntidyQueue<Key>::none) {
            done = true;
            return;
          }
        }
        for (Half& half : halves) {
          half.queue.seek(target);  // jump over empty space
          half.read = 0;
        }
        if (!currentBucket(halves[0]).empty() || !currentBucket(halves[1]).empty()) return;
        advanceBoth();
      }
    }
    void advanceBoth() {
      for (Half& half : halves) half.queue.advance();
      ++report.iterations;  // buckets emptied
    }
    bool pollDue() {
      const std::int64_t accepted = halves[0].accepted + halves[1].accepted;
      if (accepted - polledAt < SolveObserver::pollCells) return false;
      polledAt = accepted;
      return true;
    }

    /// One thread runs the buckets that only one half has work in (a thin
    /// front costs no barriers then); a bucket both halves hold is passed in
    /// parallel. Either way the same passes in the same order: the same bits.
    void run() {
      bool more = false;
#pragma omp parallel num_threads(std::min(context.threads, 2))
      {
        while (true) {
#pragma omp single
          while (true) {
            nextBucket();
            if (done || bothHold()) break;
            do {
              for (Half& half : halves) pass(half);
            } while (exchange());
          }
          if (done) break;
          while (true) {
#pragma omp for schedule(static, 1)
            for (int p = 0; p < 2; ++p) pass(halves[static_cast<std::size_t>(p)]);
#pragma omp single
            more = exchange();
            if (!more) break;
          }
        }
      }
    }
  };

  SolverInfo info_;
  double width_;
  Access access_;
};

}  // namespace eikon::solvers
