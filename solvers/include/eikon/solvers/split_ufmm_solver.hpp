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
/// count, so the field is bitwise the same for 1 and 2 threads.
///
/// Contract: as `ufmm` (a cell may be accepted before another whose value is
/// up to the bucket width δ smaller, the same error bound: only the order
/// inside a bucket differs), first order; no stop conditions (the halves
/// would have to agree on where to stop). Parameter `width` as in `ufmm`.
/// It pays where a march is bound by memory latency, as in 4-D, and where the
/// front lies in both halves for most of the solve: against ufmm on one thread,
/// same run, random U[1,10] 2048² 0.35 → 0.21 s, 128³ 0.42 → 0.25 s, 36⁴
/// 0.62 → 0.33 s, unit 48⁴ 1.63 → 0.94 s, the 64⁴ FML arm's second wave
/// 7.1–7.7 → 3.8–5.0 s. A thin front in one half (a 2-D maze) runs on one
/// thread at about ufmm's time. The two threads meet at every bucket both
/// halves hold, so a host that takes one of them away costs the most here.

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
            SolverTraits{.parallel = true, .exact = false, .order = 1, .earlyStop = false, .scratchBytesPerCell = 32},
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
    using Key = typename Access::Key;
    using Neighbour = typename Access::Neighbour;
    // Plain allocators: both threads fill the queues, and a vector's capacity
    // never shrinks, so the capacities at the end are the peak.
    constexpr std::size_t prefetchAhead = 8;

    const auto& layout = problem.speed().layout();

    SolveReport report;
    Access& acc = access_;
    acc.begin(problem.speed(), arrival);

    const UntidyBuckets geometry = UntidyBuckets::of(problem, context.stats, width_);  // ufmm's

    // The cut: half 0 holds first-axis coordinates below `cut`. Zone 2 is the
    // two layers beside it (c0 = cut - 1 and cut). Below 4 layers, no cut.
    const std::int64_t extent0 = layout.shape()[0];
    const std::int64_t cut = extent0 >= 4 ? extent0 / 2 : extent0;
    auto outer = [&](Key k) {
      if constexpr (isDenseGrid<GridT>) {
        return k;  // keys are ordered by the first coordinate: compare keys with outerKey
      } else {
        return acc.outerCoord(k);
      }
    };
    auto bound = [&](std::int64_t c0) {
      if constexpr (isDenseGrid<GridT>) {
        return acc.outerKey(c0);
      } else {
        return c0;
      }
    };
    const auto zoneLow = cut < extent0 ? bound(cut - 1) : std::numeric_limits<std::int64_t>::max();
    const auto zoneMid = cut < extent0 ? bound(cut) : std::numeric_limits<std::int64_t>::max();
    const auto zoneHigh = cut < extent0 ? bound(cut + 1) : std::numeric_limits<std::int64_t>::max();
    auto zoneOf = [&](Key k) {
      const auto o = outer(k);
      return o < zoneLow ? 0 : o < zoneHigh ? 2 : 1;
    };
    auto ownerOf = [&](Key k) { return outer(k) < zoneMid ? 0 : 1; };

    struct Half {
      explicit Half(const UntidyBuckets& geometry) : queue(geometry) {}
      UntidyQueue<Key> queue;
      std::size_t read = 0;           // entries of the current bucket already taken
      std::vector<Neighbour> outbox;  // neighbours in zone 2
      std::int64_t accepted = 0;
      std::int64_t updates = 0;
    };
    std::array<Half, 2> halves{Half(geometry), Half(geometry)};

    auto offer = [&](Half& half, Key j, double t) {
      if (!(t < acc.value(j))) return;
      acc.setValue(j, t);
      half.queue.push(j, t);
      acc.setState(j, CellState::Narrow);
    };
    acc.seedSources(problem.sources(),
                    [&](Key k, double t) { halves[static_cast<std::size_t>(ownerOf(k))].queue.push(k, t); });

    // A half's pass over the current bucket: its own cells only. A zone-2
    // cell's neighbours, and any neighbour in zone 2, wait in the outbox.
    auto pass = [&](Half& half) {
      auto& bucket = half.queue.currentBucket();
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
    };
    // Between passes, one thread: the updates across the cut, half 0's first.
    auto exchange = [&] {
      for (Half& from : halves) {
        for (const Neighbour& nb : from.outbox) {
          if (!acc.open(nb)) continue;
          const Key j = Access::neighbourKey(nb);
          ++from.updates;
          offer(halves[static_cast<std::size_t>(ownerOf(j))], j, acc.update(nb, 1));
        }
        from.outbox.clear();
      }
    };

    auto currentBucket = [&](Half& half) -> auto& { return half.queue.currentBucket(); };
    // Moves on to the next bucket holding anything (one thread): empty buckets
    // cost no barrier, which matters where the front is thin (a maze). Both
    // halves' queues stand at the same bucket throughout.
    bool started = false;
    bool done = false;
    auto nextBucket = [&] {
      if (started) {
        for (Half& half : halves) half.queue.advance();
        ++report.iterations;  // buckets emptied
      }
      started = true;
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
        for (Half& half : halves) half.queue.advance();
        ++report.iterations;
      }
    };

    auto step = [&] {
      exchange();
      bool left = false;
      for (Half& half : halves) left = left || half.read < currentBucket(half).size();
      return left;
    };
    bool more = false;
#pragma omp parallel num_threads(std::min(context.threads, 2))
    {
      while (true) {
        // One thread runs the buckets that only one half has work in (a thin
        // front costs no barriers then); a bucket both halves hold is passed
        // in parallel. Either way the same passes in the same order: the same bits.
#pragma omp single
        while (true) {
          nextBucket();
          if (done || (!currentBucket(halves[0]).empty() && !currentBucket(halves[1]).empty())) break;
          do {
            for (Half& half : halves) pass(half);
          } while (step());
        }
        if (done) break;
        while (true) {
#pragma omp for schedule(static, 1)
          for (int p = 0; p < 2; ++p) pass(halves[static_cast<std::size_t>(p)]);
#pragma omp single
          more = step();
          if (!more) break;
        }
      }
    }

    acc.finish(false, [](auto&&) {});
    std::size_t queueBytes = 0;
    for (const Half& half : halves) {
      report.acceptedCells += half.accepted;
      report.updates += half.updates;
      queueBytes += half.queue.bytes() + half.outbox.capacity() * sizeof(Neighbour);
    }
    report.peakBytes = acc.bytes() + queueBytes;
    return report;
  }

 private:
  // Shared tiles: where the cut crosses a tile, both halves write cells of it at once.
  using Access = MarchAccess<GridT, true>;
  SolverInfo info_;
  double width_;
  Access access_;
};

}  // namespace eikon::solvers
