#pragma once
/// @file
/// @brief Fast sweeping and locking sweeping, parallel with OpenMP.
///
/// - `fsm`: Zhao, "A fast sweeping method for Eikonal equations", Math. Comp.
///   74(250), 2005. Gauss–Seidel sweeps of the upwind update in the 2^N
///   alternating orderings until a sweep changes no value by more than the
///   tolerance.
/// - `lsm`: Bak, McLaughlin, Renzi, "Some improvements for the fast sweeping
///   method", SIAM J. Sci. Comput. 32(5), 2010: the same sweeps, visiting only
///   cells unlocked since their last visit. A cell whose value changes unlocks
///   just the neighbours that could use the new value (those with a larger
///   value: an upwind update depends only on smaller ones, and values only
///   decrease), so a skipped update could not have changed anything and lsm
///   reaches fsm's fixed point. Blocks without an unlocked cell are skipped,
///   and the solve ends when no cell is unlocked (no confirming sweep). On a
///   2-D point source that is 1.25 updates a cell in 4 sweeps (unlocking every
///   neighbour: 2.25 in 5); 3-D 1.9 in 8, 4-D 3.9 in 16.
///
/// Both are parallel by block-hyperplanes (block_sweep.hpp), so the field is
/// bitwise identical for any number of threads. Inside a block, strips of 8
/// rows go by anti-diagonals: the same bits as row order (every neighbour pair
/// keeps its order), but independent updates in flight instead of a chain in
/// which each waits for the one before it. Both converge to the exact
/// solution of the first-order discrete scheme, up to the tolerance (trait
/// `exact`). Values are final only at convergence, so neither supports stop
/// conditions. Parameters: `tolerance` (largest relative change of a sweep that
/// ends the solve, default 1e-12), `block` (cells per block side, default 64 in
/// 2-D; 16 in 3-D, 32 when every extent is at least 256; 8 in 4-D, 12 when
/// every extent is at least 36; the measurements behind these defaults are in
/// benchmarks/results/NOTES.md).
///
/// Structure: doSolve sets up the cell states, then each sweep walks the
/// block-hyperplanes; a block visitor (sweepBlock) walks one block's cells —
/// by anti-diagonal strips on dense grids, cell by cell through the layout on
/// tiled ones — and calls the one per-cell kernel (visit) through a cell
/// access (DenseCells or TiledCells) that reads and writes cells its grid's
/// way. The upwind terms come from upwindGather, as in every solver.
///
/// Riemannian problems (2-D): the sweeps update the ring scheme
/// (ring_scheme.hpp, Hopf–Lax on the eight neighbours) instead, which follows
/// straight characteristics in 2^N sweeps for any anisotropy, where the
/// adaptive stencils of fmm and fim would need O(n). The blocks are ordered
/// by hyperplanes that keep blocks sharing a corner apart (BlockSweepPlan's
/// `diagonals`), so the field stays bitwise the same for any thread count;
/// lsm unlocks the ring neighbours RingScheme::unlock allows, and keeps
/// per cell which of them changed (RingScheme::update's `changed`). On a
/// periodic axis the ring wraps, and the block side is raised where two
/// blocks touching across the border would share a hyperplane.

#include "eikon/solvers/block_sweep.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/ring_scheme.hpp"
#include "eikon/solvers/scratch.hpp"
#include "eikon/solvers/solver_kind.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

namespace eikon::solvers {

template <engine::FieldGrid GridT, bool LockingT>
class SweepingSolver;

/// `fsm` (LockingT = false) and `lsm` (LockingT = true) as the registry lists them.
template <bool LockingT>
struct SweepingKind {
  template <class GridT>
  using Solver = SweepingSolver<GridT, LockingT>;
  static ParamSpec toleranceSpec() {
    return {.name = "tolerance", .type = ParamType::Real, .defaultValue = 1e-12, .min = 0.0, .max = 0.1,
            .description = "a sweep whose largest relative change is at most this ends the solve"};
  }
  /// Default 0: chosen from the grid (SweepingSolver::blockFor).
  static ParamSpec blockSpec() {
    return {.name = "block", .type = ParamType::Integer, .defaultValue = 0, .min = 2, .max = 4096,
            .description = "cells per block side of the parallel ordering",
            .defaultNote = "64 (2-D), 16 (3-D; 32 when every extent is >= 256), 8 (4-D; 12 when every extent is >= 36)"};
  }
  static SolverInfo info() {
    // Scratch: a state byte a cell (and a byte a block for lsm).
    const SolverTraits traits{.parallel = true, .exact = true, .order = 1, .earlyStop = false, .riemannian = true,
                              .riemannianDims = 2, .metricScheme = MetricSchemeKind::HopfLaxRing, .periodic = true,
                              .scratchBytesPerCell = 2};
    if (LockingT) {
      return {"lsm",
              "locking sweeping (Bak, McLaughlin, Renzi 2010), parallel by block-hyperplanes, and for 2-D metrics Hopf-Lax on "
              "eight neighbours (Tsai et al. 2003)",
              traits, {toleranceSpec(), blockSpec()}};
    }
    return {"fsm",
            "fast sweeping (Zhao 2005), parallel by block-hyperplanes (Detrixhe et al. 2013), and for 2-D metrics Hopf-Lax on "
            "eight neighbours (Tsai et al. 2003)",
            traits, {toleranceSpec(), blockSpec()}};
  }
};

/// @brief Fast sweeping (LockingT = false) or locking sweeping (LockingT = true).
template <engine::FieldGrid GridT, bool LockingT>
class SweepingSolver final : public EikonalSolver<GridT> {
  static constexpr int n = GridT::dims;
  using Value = typename GridT::value_type;
  using StateGrid = typename GridT::template Rebind<std::uint8_t>;
  using Layout = typename GridT::LayoutType;

 public:
  static constexpr std::int64_t defaultBlock = n == 2 ? 64 : n == 3 ? 16 : 8;

  /// @throw eikon::InvalidArgument if `tolerance` is outside [0, 0.1] or `block` outside [2, 4096].
  SweepingSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)),
        tolerance_(params.get(SweepingKind<LockingT>::toleranceSpec())),
        block_(static_cast<std::int64_t>(params.get(SweepingKind<LockingT>::blockSpec()))) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    // Periodic axes get their own instance of the sweeps: in the plain one no
    // test of the wrap is left (a test per read, or per cell, slowed the plain
    // sweeps: benchmarks/results/NOTES.md, "periodic axes").
    const bool periodic = problem.speed().geometry().anyPeriodic();
    if (problem.metric() != nullptr) {
      if constexpr (n == 2) {
        ring_.build(problem.speed(), *problem.metric(), context.stats.minSpeed, context.stats.maxSpeed);
        SolveReport report = sweepAll<false, true>(problem, arrival, context);
        report.peakBytes += ring_.bytes();
        return report;
      } else {
        // solve() refuses a metric in more dimensions than riemannianDims.
        throw InvalidArgument("solver '" + info_.name + "' solves Riemannian problems in 2-D only");
      }
    }
    if (periodic) return sweepAll<true, false>(problem, arrival, context);
    return sweepAll<false, false>(problem, arrival, context);
  }

 private:
  template <bool WrapT, bool RingT>
  SolveReport sweepAll(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) {
    const Layout& layout = problem.speed().layout();
    const std::int64_t side = RingT ? ringBlockFor(layout) : blockFor(layout.shape());
    Sweep<WrapT, RingT> sweep{problem.speed(), arrival, layout, state_.getUninitialised(layout),
                BlockSweepPlan<n>(layout.shape(), side, RingT), inverseSquaredSpacing(layout),
                tolerance_, {}, {}, ringScheme(), RingT && LockingT ? &mask_.get(layout, 0) : nullptr, {}, {}, {}};
    sweep.initialise(problem, context.threads);
    SolveReport report;
    report.peakBytes = sweep.state.bytes() + sweep.blockPending.size();
    Counters total;
    report.iterations = sweep.run(context, total);
    if (total.cancelled) report.stopReason = StopReason::Cancelled;
    report.updates = total.updates;
    // Cells that became finite (values only decrease, so each does once), and the sources.
    report.acceptedCells = total.reached + static_cast<std::int64_t>(context.stats.distinctSources);
    return report;
  }

  static constexpr std::uint8_t freeCell = 0;
  static constexpr std::uint8_t pendingCell = 1;  // lsm: a neighbour it could use changed since its last visit
  static constexpr std::uint8_t fixedCell = 2;    // sources and obstacles: never updated
  static constexpr double inf = std::numeric_limits<double>::infinity();

  /// What one thread counts during the sweeps.
  struct Counters {
    std::int64_t updates = 0;
    std::int64_t reached = 0;  // cells whose value became finite
    std::int64_t changed = 0;  // cells whose value changed by more than the tolerance (this sweep)
    bool cancelled = false;    // the observer stopped the sweeps
  };

  /// The block being visited: where its cells end, and its pending flag's index (lsm).
  struct BlockSpan {
    engine::Coord<n> lo{}, hi{};
    std::size_t index = 0;
    unsigned direction = 0;
    bool stillPending = false;  // a pending cell the sweep has passed
  };

  /// Dense cells: raw arrays and strides. A neighbour's state in another block
  /// is read and written atomically: two blocks of a hyperplane may reach one
  /// cell of a third (a corner); relaxed, since only 1s are stored.
  struct DenseCells {
    const Value* f;
    Value* t;
    std::uint8_t* st;
    const engine::Coord<n>& strides;
    std::uint8_t* mk;  // lsm with a metric: the ring directions whose neighbour changed
    std::uint8_t mask(Index i) const { return mk[i]; }
    void setMask(Index i, std::uint8_t m) const { mk[i] = m; }
    // A cell of another block: every direction, stored atomically (idempotent, like markPending).
    void flagAll(Index j) const {
      std::atomic_ref<std::uint8_t> m(mk[j]);
      if (m.load(std::memory_order_relaxed) != 0xFF) m.store(0xFF, std::memory_order_relaxed);
    }
    std::uint8_t state(Index i) const { return st[i]; }
    void setState(Index i, std::uint8_t s) const { st[i] = s; }
    std::uint8_t neighbourState(Index j) const {
      return std::atomic_ref<std::uint8_t>(st[j]).load(std::memory_order_relaxed);
    }
    void markPending(Index j) const {
      std::atomic_ref<std::uint8_t>(st[j]).store(pendingCell, std::memory_order_relaxed);
    }
    double value(Index j) const { return static_cast<double>(t[j]); }
    void setValue(Index i, double v) const { t[i] = static_cast<Value>(v); }
    double speed(Index i) const { return static_cast<double>(f[i]); }
  };

  /// Tiled cells: blocks of a hyperplane may share a tile (a block side that
  /// is not a multiple of the tile side), so cells go through the grids'
  /// shared accessors, neighbour states through the relaxed ones.
  template <class TiledT>  // a template: only tiled grids have the shared accessors
  struct TiledCells {
    using StatesT = typename TiledT::template Rebind<std::uint8_t>;
    const TiledT& speedGrid;
    TiledT& arrival;
    StatesT& st;
    const Layout& layout;
    StatesT* mk;
    std::uint8_t mask(Index i) const { return mk->getShared(i); }
    void setMask(Index i, std::uint8_t m) const { mk->setShared(i, m); }
    void flagAll(Index j) const {
      if (mk->getRelaxed(j) != 0xFF) mk->setRelaxed(j, 0xFF);
    }
    std::uint8_t state(Index i) const { return st.getShared(i); }
    void setState(Index i, std::uint8_t s) const { st.setShared(i, s); }
    std::uint8_t neighbourState(Index j) const { return st.getRelaxed(j); }
    void markPending(Index j) const { st.setRelaxed(j, pendingCell); }
    double value(Index j) const { return static_cast<double>(arrival.getShared(j)); }
    void setValue(Index i, double v) const { arrival.setShared(i, static_cast<Value>(v)); }
    double speed(Index i) const { return static_cast<double>(speedGrid.get(i)); }
  };

  /// The UpwindAccess of one cell through a cell access: every neighbour's
  /// current value is usable (Gauss–Seidel), first order. With @p WrapT the
  /// steps wrap on periodic axes (engine::axisStep): used for the cells on a
  /// periodic border only.
  template <class CellsT, bool WrapT>
  struct CellUpwind {
    static constexpr int dims = n;
    const CellsT& cells;
    const Layout& layout;
    Index i;
    const engine::Coord<n>& c;
    const std::array<double, n>& h2;
    double rhs_;
    double rhs() const { return rhs_; }
    double invH2(int a) const { return h2[a]; }
    // First order: only the face neighbours are asked for.
    bool known(int a, int side, int /*steps*/) const {
      const std::int64_t ca = c[a] + side;
      if constexpr (WrapT) return (ca >= 0 && ca < layout.shape()[a]) || layout.geometry().periodic(a);
      return ca >= 0 && ca < layout.shape()[a];
    }
    double value(int a, int side, int /*steps*/) const {
      if constexpr (WrapT) {
        Index j = 0;
        engine::axisStep(layout, i, c, a, side, 1, j);
        return cells.value(j);
      }
      return cells.value(layout.step(i, c, a, side));
    }
  };

  /// One solve's sweeps: the grids, the plan and (lsm) the pending blocks;
  /// with @p WrapT, on a grid with periodic axes; with @p RingT, the ring
  /// scheme of a metric problem (2-D).
  template <bool WrapT, bool RingT>
  struct Sweep {
    const GridT& speed;
    GridT& arrival;
    const Layout& layout;
    StateGrid& state;
    BlockSweepPlan<n> plan;
    std::array<double, n> invH2;
    double tol;
    std::vector<std::uint8_t> blockPending;  // lsm: a block is visited only while it holds a pending cell
    engine::Coord<n> blockStrides;
    const RingScheme<GridT>* ring;  // RingT: the metric's scheme
    StateGrid* mask;                 // RingT and lsm: a cell's ring directions whose neighbour changed since its update
    std::array<Index, 8> ringSteps;  // RingT, dense grids: the index step to each ring neighbour
    std::array<RingUnlock, 8> unlockBounds;  // RingT: RingScheme::unlock
    std::array<std::uint8_t, 4> passedMask;    // RingT: bit k, whether ring[k] comes before in direction d

    bool onPeriodicBorder(const engine::Coord<n>& c) const {
      for (int a = 0; a < n; ++a) {
        if (layout.geometry().periodic(a) && (c[a] == 0 || c[a] == layout.shape()[a] - 1)) return true;
      }
      return false;
    }

    /// Cell states: free, or fixed for obstacles and sources; for lsm the
    /// sources' free neighbours pending, and their blocks.
    void initialise(const Problem<GridT>& problem, int threads) {
      forEachIndexOn(layout, threads, [&](Index i) { state.set(i, speed.get(i) > 0 ? freeCell : fixedCell); });
      for (const Source& s : problem.sources()) state.set(s.index, fixedCell);
      if constexpr (LockingT) {
        std::int64_t total = 1;
        for (int a = n - 1; a >= 0; --a) {
          blockStrides[a] = total;
          total *= plan.blocks()[a];
        }
        blockPending.assign(static_cast<std::size_t>(total), 0);
        for (const Source& s : problem.sources()) {
          const engine::Coord<n> c = layout.cellOf(s.index);
          if constexpr (RingT) {
            forEachRingNeighbour(c, [&](int k, const engine::Coord<n>& cj, bool) {
              const Index j = layout.indexOf(cj);
              if (state.get(j) != freeCell) return;
              // The source is at ring[k + 4] from j.
              mask->set(j, static_cast<std::uint8_t>(mask->get(j) | (1u << ((k + 4) & 7))));
              blockPending[blockOf(cj)] = 1;
            });
          } else {
            engine::forEachFaceNeighbour(layout, s.index, c, [&](Index j, const engine::Coord<n>& cj, int, int) {
              if (state.get(j) != freeCell) return;
              state.set(j, pendingCell);
              blockPending[blockOf(cj)] = 1;
            });
          }
        }
      }
      if constexpr (RingT) {
        for (int k = 0; k < 8; ++k) {
          const auto& r = RingScheme<GridT>::ring[static_cast<std::size_t>(k)];
          if constexpr (isDenseGrid<GridT>) {
            ringSteps[static_cast<std::size_t>(k)] = r[0] * layout.strides()[0] + r[1] * layout.strides()[1];
          }
          unlockBounds[static_cast<std::size_t>(k)] = ring->unlock(k);
        }
        for (unsigned d = 0; d < 4; ++d) {
          passedMask[d] = 0;
          for (int k = 0; k < 8; ++k) {
            if (passed(RingScheme<GridT>::ring[static_cast<std::size_t>(k)], d)) passedMask[d] |= static_cast<std::uint8_t>(1u << k);
          }
        }
      }
    }

    /// Calls fn(k, neighbour, wrapped) for each ring neighbour c + ring[k] in
    /// the grid (RingT); on a periodic axis across the border, wrapped.
    template <class FnT>
    void forEachRingNeighbour(const engine::Coord<n>& c, FnT&& fn) const {
      for (int k = 0; k < 8; ++k) {
        const auto& r = RingScheme<GridT>::ring[static_cast<std::size_t>(k)];
        engine::Coord<n> y = c;
        y[0] += r[0];
        y[1] += r[1];
        if (y[0] >= 0 && y[1] >= 0 && y[0] < layout.shape()[0] && y[1] < layout.shape()[1]) {
          fn(k, y, false);
        } else if (layout.geometry().wrap(y)) {
          fn(k, y, true);
        }
      }
    }

    /// Marks block @p index pending, from any thread: a relaxed store of 1,
    /// made only if the flag is not set already. The flags of all blocks sit
    /// in a few cache lines both threads read; a store to a line the other
    /// core holds takes it away, a load of it does not.
    void markBlock(std::size_t index) {
      std::atomic_ref<std::uint8_t> flag(blockPending[index]);
      if (flag.load(std::memory_order_relaxed) == 0) flag.store(1, std::memory_order_relaxed);
    }

    std::size_t blockOf(const engine::Coord<n>& cell) const {
      std::int64_t k = 0;
      for (int a = 0; a < n; ++a) k += (cell[a] / plan.side()) * blockStrides[a];
      return static_cast<std::size_t>(k);
    }

    /// Sweeps in the 2^N alternating directions until done (fsm: a sweep
    /// changes nothing beyond the tolerance; lsm: no cell is pending) or the
    /// observer, polled after each sweep, cancels.
    /// @return the number of sweeps; @p total the counts over all threads.
    int run(const SolveContext& context, Counters& total) {
      const int threads = context.threads;
      std::int64_t changedInSweep = 0;
      bool anyPending = false;
      bool cancelled = false;
      int sweeps = 0;
      std::int64_t updates = 0, reached = 0;
#pragma omp parallel num_threads(threads) reduction(+ : updates, reached)
      {
        Counters mine;
        for (int sweep = 0;; ++sweep) {
          const unsigned direction = static_cast<unsigned>(sweep) % (1u << n);
          mine.changed = 0;
          for (std::size_t k = 0; k < plan.hyperplaneCount(); ++k) {
            const auto blocks = plan.hyperplane(k);
#pragma omp for schedule(dynamic, 1)
            for (std::size_t q = 0; q < blocks.size(); ++q) sweepBlock(plan.oriented(blocks[q], direction), direction, mine);
          }
#pragma omp atomic
          changedInSweep += mine.changed;
#pragma omp barrier
          if constexpr (LockingT) {
#pragma omp single
            anyPending = std::find(blockPending.begin(), blockPending.end(), std::uint8_t{1}) != blockPending.end();
          }
          const bool done = LockingT ? !anyPending : changedInSweep == 0;
#pragma omp barrier
#pragma omp single
          {
            sweeps = sweep + 1;
            changedInSweep = 0;
            cancelled = !done && context.pollCancelled(0, sweeps);
          }
          if (done || cancelled) break;
        }
        updates += mine.updates;
        reached += mine.reached;
      }
      total.updates = updates;
      total.reached = reached;
      total.cancelled = cancelled;
      return sweeps;
    }

    /// The block visitor: block @p b's cells in the sweep's order, each through visit().
    void sweepBlock(const engine::Coord<n>& b, unsigned direction, Counters& counters) {
      BlockSpan span;
      span.direction = direction;
      if constexpr (LockingT) {
        for (int a = 0; a < n; ++a) span.index += static_cast<std::size_t>(b[a] * blockStrides[a]);
        if (blockPending[span.index] == 0) return;
        blockPending[span.index] = 0;
        for (int a = 0; a < n; ++a) {
          span.lo[a] = b[a] * plan.side();
          span.hi[a] = std::min(span.lo[a] + plan.side(), layout.shape()[a]) - 1;
        }
      }
      // Only the blocks on a periodic border visit their cells with the wrap
      // test; the others run the plain kernel (a test per cell cost the
      // interior 1.25-1.56x per update: NOTES, "periodic axes").
      if constexpr (WrapT) {
        if (touchesPeriodicBorder(b)) {
          visitCells<true>(b, direction, span, counters);
        } else {
          visitCells<false>(b, direction, span, counters);
        }
      } else {
        visitCells<false>(b, direction, span, counters);
      }
      if constexpr (LockingT) {
        if (span.stillPending) blockPending[span.index] = 1;
      }
    }

    /// Whether block @p b has a cell on the first or last layer of a periodic axis.
    bool touchesPeriodicBorder(const engine::Coord<n>& b) const {
      for (int a = 0; a < n; ++a) {
        if (layout.geometry().periodic(a) && (b[a] == 0 || b[a] == plan.blocks()[a] - 1)) return true;
      }
      return false;
    }

    /// Block @p b's cells in the sweep's order, each through visit(); with
    /// @p BorderT the cells on a periodic border read across it.
    template <bool BorderT>
    void visitCells(const engine::Coord<n>& b, unsigned direction, BlockSpan& span, Counters& counters) {
      if constexpr (isDenseGrid<GridT>) {
        const DenseCells cells{speed.data(), arrival.data(), state.data(), layout.strides(),
                               mask != nullptr ? mask->data() : nullptr};
        const auto fn = [&](Index i, const engine::Coord<n>& c) { visitAny<BorderT>(cells, i, c, span, counters); };
        // A ring wrapping around a periodic last axis within one block pairs
        // cell (r, last) with (r + 1, 0): the strips' diagonals would visit
        // them in the other order than rows do. Those blocks go by rows.
        if (RingT && layout.geometry().periodic(n - 1) && plan.blocks()[n - 1] == 1) {
          plan.forEachCell(layout, b, direction, fn);
        } else {
          walkStrips(b, direction, fn);
        }
      } else {
        const TiledCells<GridT> cells{speed, arrival, state, layout, mask};
        plan.forEachCell(layout, b, direction,
                         [&](Index i, const engine::Coord<n>& c) { visitAny<BorderT>(cells, i, c, span, counters); });
      }
    }

    template <bool BorderT, class CellsT>
    [[gnu::always_inline]] void visitAny(const CellsT& cells, Index i, const engine::Coord<n>& c, BlockSpan& span,
                                         Counters& counters) {
      if constexpr (RingT) {
        visitRing(cells, i, c, span, counters);
      } else {
        visit<BorderT>(cells, i, c, span, counters);
      }
    }

    /// Strips of rows by anti-diagonals: in row order each update waits for
    /// the one before it (its upwind neighbour); the cells of a diagonal are
    /// independent, so their updates overlap in the core. The same bits as
    /// row order (block_sweep.hpp).
    template <class FnT>
    void walkStrips(const engine::Coord<n>& b, unsigned direction, FnT&& fn) const {
      constexpr std::int64_t stripRows = 8;
      const Index rowStride = layout.strides()[n - 2];
      plan.forEachStrip(layout, b, direction, stripRows,
                        [&](Index first, const engine::Coord<n>& c0, std::int64_t rowStep, std::int64_t rows,
                            std::int64_t step, std::int64_t length) {
                          engine::Coord<n> c = c0;
                          for (std::int64_t d = 0; d < rows + length - 1; ++d) {
                            const std::int64_t kLo = std::max<std::int64_t>(0, d - (length - 1));
                            const std::int64_t kHi = std::min(rows - 1, d);
                            for (std::int64_t r = kLo; r <= kHi; ++r) {
                              const std::int64_t m = d - r;
                              c[n - 1] = c0[n - 1] + m * step;
                              c[n - 2] = c0[n - 2] + r * rowStep;
                              fn(first + r * rowStride * rowStep + m * step, c);
                            }
                          }
                        });
    }

    /// The per-cell kernel: the upwind update of cell @p i (coordinates @p c);
    /// for lsm, the unlocking of the neighbours that can use a changed value.
    template <bool BorderT, class CellsT>
    void visit(const CellsT& cells, Index i, const engine::Coord<n>& c, BlockSpan& span, Counters& counters) {
      if constexpr (LockingT) {
        if (cells.state(i) != pendingCell) return;
        cells.setState(i, freeCell);
      } else {
        if (cells.state(i) != freeCell) return;
      }
      ++counters.updates;
      const double fi = cells.speed(i);
      const double rhs = 1.0 / (fi * fi);
      const double tNew = roundToField<Value>(
          BorderT && onPeriodicBorder(c) ? upwindGather(CellUpwind<CellsT, true>{cells, layout, i, c, invH2, rhs}, 1)
                                         : upwindGather(CellUpwind<CellsT, false>{cells, layout, i, c, invH2, rhs}, 1));
      const double old = cells.value(i);
      if (!(tNew < old)) return;
      cells.setValue(i, tNew);
      counters.reached += old == inf;
      if (!(old - tNew > tol * std::abs(tNew))) return;  // |t|: source values may be negative
      ++counters.changed;
      if constexpr (LockingT) unlockNeighbours<BorderT>(cells, i, c, span);
    }

    /// The per-cell kernel of a metric problem (RingT): the ring scheme's
    /// update of cell @p i; for lsm, the unlocking of the ring neighbours
    /// whose segments through @p i could now give them less.
    template <class CellsT>
    void visitRing(const CellsT& cells, Index i, const engine::Coord<n>& c, BlockSpan& span, Counters& counters) {
      unsigned changed = 0xFF;  // fsm: every segment
      if constexpr (LockingT) {
        changed = cells.mask(i);  // only free cells get one
        if (changed == 0) return;
        cells.setMask(i, 0);
      } else {
        if (cells.state(i) != freeCell) return;
      }
      ++counters.updates;
      std::array<double, 8> t;
      const bool inner = c[0] > 0 && c[1] > 0 && c[0] + 1 < layout.shape()[0] && c[1] + 1 < layout.shape()[1];
      if (isDenseGrid<GridT> && inner) {
        for (int k = 0; k < 8; ++k) t[static_cast<std::size_t>(k)] = cells.value(i + ringSteps[static_cast<std::size_t>(k)]);
      } else {
        t.fill(inf);
        forEachRingNeighbour(c, [&](int k, const engine::Coord<n>& y, bool) {
          t[static_cast<std::size_t>(k)] = cells.value(layout.indexOf(y));
        });
      }
      const double old = cells.value(i);
      const double tNew = roundToField<Value>(RingScheme<GridT>::update(ring->at(i), cells.speed(i), t, old, changed));
      if (!(tNew < old)) return;
      cells.setValue(i, tNew);
      counters.reached += old == inf;
      if (!(old - tNew > tol * std::abs(tNew))) return;
      ++counters.changed;
      if constexpr (LockingT) unlockRing(cells, i, c, inner, t, span);
    }

    /// lsm's unlocking of cell @p i's ring neighbours that can use its new
    /// value (RingScheme::Unlock), from @p t, the ring's values; @p inner:
    /// none of them is outside the grid. A cell inside its block (not on the block's border) has its ring
    /// in the block: which of them the sweep has passed is a mask of the
    /// direction.
    template <class CellsT>
    void unlockRing(const CellsT& cells, Index i, const engine::Coord<n>& c, bool inner, const std::array<double, 8>& t,
                    BlockSpan& span) {
      const double stored = cells.value(i);
      // j = i + ring[k] sees i at ring[k + 4]. A neighbour across a periodic
      // border counts as another block's, even in this one: whether the sweep
      // has passed it is not its offset's.
      const auto unlock = [&](int k, Index j, const engine::Coord<n>& y, bool blockInner, bool wrapped) {
        if (cells.neighbourState(j) != freeCell) return;
        const auto& u = unlockBounds[static_cast<std::size_t>(k)];
        const double tj = cells.value(j);
        if (!(stored < tj + u.exceed)) return;
        if (!(stored + u.alone < tj || t[static_cast<std::size_t>(RingScheme<GridT>::viaNeighbour(k, 0))] + u.via[0] < tj ||
              t[static_cast<std::size_t>(RingScheme<GridT>::viaNeighbour(k, 1))] + u.via[1] < tj)) {
          return;
        }
        bool otherBlock = wrapped;
        if (!blockInner) {
          for (int a = 0; a < n; ++a) otherBlock = otherBlock || y[a] < span.lo[a] || y[a] > span.hi[a];
        }
        if (otherBlock) {
          cells.flagAll(j);
          markBlock(blockOf(y));
          return;
        }
        cells.setMask(j, static_cast<std::uint8_t>(cells.mask(j) | (1u << ((k + 4) & 7))));
        span.stillPending = span.stillPending || ((passedMask[span.direction] >> k) & 1u) != 0;
      };
      if constexpr (isDenseGrid<GridT>) {
        const bool blockInner = c[0] > span.lo[0] && c[0] < span.hi[0] && c[1] > span.lo[1] && c[1] < span.hi[1];
        if (inner && blockInner) {
          for (int k = 0; k < 8; ++k) unlock(k, i + ringSteps[static_cast<std::size_t>(k)], c, true, false);
          return;
        }
      }
      forEachRingNeighbour(c, [&](int k, const engine::Coord<n>& y, bool wrapped) {
        unlock(k, layout.indexOf(y), y, false, wrapped);
      });
    }

    /// Whether the cell at @p offset from the current one comes before it in
    /// the sweep's order (rows along the last axis, axis 0 outermost).
    static bool passed(const std::array<int, 2>& offset, unsigned direction) {
      for (int a = 0; a < n; ++a) {
        const int o = ((direction >> a) & 1u) ? -offset[static_cast<std::size_t>(a)] : offset[static_cast<std::size_t>(a)];
        if (o != 0) return o < 0;
      }
      return false;
    }

    /// Bak et al.'s unlocking, restricted to the neighbours that can use the
    /// new value: a neighbour j with T_j <= T_i cannot (an upwind update
    /// depends only on smaller values, and values only decrease), so it stays
    /// locked. A pending neighbour in this block that the sweep has passed
    /// (upstream on its axis) keeps the block pending; one in another block
    /// marks that block. Blocks sharing a hyperplane share no face, so only
    /// idempotent stores of 1 race. Across a periodic border the neighbour's
    /// block is the last (first) along the axis: its hyperplane differs from
    /// this one's unless it is this block.
    template <bool BorderT, class CellsT>
    void unlockNeighbours(const CellsT& cells, Index i, const engine::Coord<n>& c, BlockSpan& span) {
      const double stored = cells.value(i);
      const auto& shape = layout.shape();
      for (int a = 0; a < n; ++a) {
        const bool down = (span.direction >> a) & 1u;
        const auto stride = static_cast<std::size_t>(blockStrides[a]);
        if (c[a] > 0) {
          unlock(cells, layout.step(i, c, a, -1), stored, c[a] == span.lo[a], span.index - stride, !down, span);
        } else if (BorderT && layout.geometry().periodic(a)) {
          unlockAcross(cells, i, c, a, -1, stored, span);
        }
        if (c[a] + 1 < shape[a]) {
          unlock(cells, layout.step(i, c, a, +1), stored, c[a] == span.hi[a], span.index + stride, down, span);
        } else if (BorderT && layout.geometry().periodic(a)) {
          unlockAcross(cells, i, c, a, +1, stored, span);
        }
      }
    }

    // The neighbour across a periodic border: in the first (last) block along the axis.
    template <class CellsT>
    void unlockAcross(const CellsT& cells, Index i, const engine::Coord<n>& c, int a, int side, double stored,
                      BlockSpan& span) {
      Index j = 0;
      engine::axisStep(layout, i, c, a, side, 1, j);
      unlock(cells, j, stored, true, blockOf(engine::axisStepCell<n>(c, layout.shape(), a, side, 1)), false, span);
    }

    // Inlined by force: with two kernels per periodic solve GCC stopped
    // inlining it, which cost lsm 4-D on a torus 1.14x.
    template <class CellsT>
    [[gnu::always_inline]] void unlock(const CellsT& cells, Index j, double tNew, bool otherBlock, std::size_t otherIndex, bool upstream,
                BlockSpan& span) {
      if (cells.neighbourState(j) != freeCell || !(tNew < cells.value(j))) return;
      cells.markPending(j);
      if (otherBlock) {
        markBlock(otherIndex);
      } else if (upstream) {
        span.stillPending = true;
      }
    }
  };

  // The whole-grid passes around the sweeps: parallel on dense grids, where
  // each index is its own cell; tiled grids allocate tiles on write, so they stay serial.
  template <class FnT>
  static void forEachIndexOn(const Layout& layout, int threads, FnT&& fn) {
    if constexpr (isDenseGrid<GridT>) {
      const Index total = layout.indexSpace();
#pragma omp parallel for num_threads(threads) schedule(static)
      for (Index i = 0; i < total; ++i) fn(i);
    } else {
      layout.forEachIndex(fn);
    }
  }

  const RingScheme<GridT>* ringScheme() const {
    if constexpr (n == 2) return &ring_;
    return nullptr;
  }

  // The block side of the ring scheme's plan: blockFor's, made larger while
  // two blocks that touch across a periodic border would share a hyperplane
  // (BlockSweepPlan::diagonalsMeetAcrossBorder): they would be swept at once.
  std::int64_t ringBlockFor(const Layout& layout) const {
    std::int64_t side = blockFor(layout.shape());
    const auto& g = layout.geometry();
    if (!g.anyPeriodic()) return side;
    while (BlockSweepPlan<n>::diagonalsMeetAcrossBorder(layout.shape(), side, g.periodicity())) ++side;
    return side;
  }

  // The block side: the parameter if given, else the default for the grid.
  std::int64_t blockFor(const engine::Coord<n>& shape) const {
    if (block_ > 0) return block_;
    if constexpr (n == 3) {
      if (*std::min_element(shape.begin(), shape.end()) >= 256) return 32;
    }
    if constexpr (n == 4) {
      if (*std::min_element(shape.begin(), shape.end()) >= 36) return 12;
    }
    return defaultBlock;
  }

  SolverInfo info_;
  double tolerance_;
  std::int64_t block_;  // 0: blockFor's default
  Scratch<StateGrid> state_;
  Scratch<StateGrid> mask_;  // lsm with a metric: Sweep::mask
  struct NoRing {};
  [[no_unique_address]] std::conditional_t<n == 2, RingScheme<GridT>, NoRing> ring_;  // a metric problem's scheme
};

}  // namespace eikon::solvers
