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
/// every extent is at least 36). On 256³, lsm with 2 threads at 32 took 0.91x
/// (unit speed), 0.955x (sine) and 0.96x (barriers) the time at 16, medians of
/// three runs; on 128³ 16 was faster. In 4-D, 12 took 0.92x the time at 8 on
/// 48⁴ and 0.94x (unit), 0.96x (barriers, sine) on 36⁴; on 24⁴ 8 was faster.

#include "eikon/solvers/allocation_tally.hpp"
#include "eikon/solvers/block_sweep.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/scratch.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace eikon::solvers {

/// @brief Fast sweeping (LockingT = false) or locking sweeping (LockingT = true).
template <engine::FieldGrid GridT, bool LockingT>
class SweepingSolver final : public EikonalSolver<GridT> {
  static constexpr int n = GridT::dims;

 public:
  static constexpr std::int64_t defaultBlock = n == 2 ? 64 : n == 3 ? 16 : 8;

  static std::vector<ParamSpec> paramSpecs() {
    return {{"tolerance", "1e-12", "a sweep whose largest relative change is at most this ends the solve"},
            {"block", "64 (2-D), 16 (3-D; 32 when every extent is >= 256), 8 (4-D; 12 when every extent is >= 36)",
             "cells per block side of the parallel ordering"}};
  }

  /// @throw eikon::InvalidArgument if `tolerance` is outside [0, 0.1] or `block` outside [2, 4096].
  SweepingSolver(SolverInfo info, const ParamSet& params)
      : info_(std::move(info)),
        tolerance_(params.getDouble("tolerance", 1e-12, 0.0, 0.1)),
        block_(params.has("block") ? params.getInt("block", defaultBlock, 2, 4096) : 0) {}

  const SolverInfo& info() const override { return info_; }

 protected:
  SolveReport doSolve(const Problem<GridT>& problem, GridT& arrival, const SolveContext& context) override {
    using Value = typename GridT::value_type;
    const ProblemStats& stats = context.stats;
    const GridT& speed = problem.speed();
    const auto& layout = speed.layout();
    std::array<double, n> invH2;
    for (int a = 0; a < n; ++a) invH2[a] = 1.0 / (layout.geometry().spacing()[a] * layout.geometry().spacing()[a]);

    SolveReport report;
    const std::int64_t block = blockFor(layout.shape());
    const BlockSweepPlan<n> plan(layout.shape(), block);
    // Per cell: free, fixed (sources - Dirichlet data - and obstacles: a sweep
    // never updates them), and for lsm pending (a neighbour it could use
    // changed since its last visit).
    auto& state = state_.getUninitialised(layout);
    forEachIndexOn(layout, context.threads, [&](Index i) { state.set(i, speed.get(i) > 0 ? freeCell : fixedCell); });
    for (const Source& s : problem.sources()) {
      // A duplicate source keeps the smaller value.
      arrival.set(s.index, static_cast<Value>(std::min(s.value, static_cast<double>(arrival.get(s.index)))));
      state.set(s.index, fixedCell);
    }
    report.peakBytes = state.bytes();

    // lsm: a block is visited only while it holds a pending cell.
    std::vector<std::uint8_t> blockPending;
    engine::Coord<n> blockStrides{};
    if constexpr (LockingT) {
      std::int64_t total = 1;
      for (int a = n - 1; a >= 0; --a) {
        blockStrides[a] = total;
        total *= plan.blocks()[a];
      }
      blockPending.assign(static_cast<std::size_t>(total), 0);
      for (const Source& s : problem.sources()) {
        const engine::Coord<n> c = layout.cellOf(s.index);
        for (int a = 0; a < n; ++a) {
          for (int d = -1; d <= 1; d += 2) {
            if (c[a] + d < 0 || c[a] + d >= layout.shape()[a]) continue;
            engine::Coord<n> cj = c;
            cj[a] += d;
            const Index j = layout.indexOf(cj);
            if (state.get(j) != freeCell) continue;
            state.set(j, pendingCell);
            blockPending[blockIndex(cj, blockStrides, block)] = 1;
          }
        }
      }
      report.peakBytes += blockPending.size();
    }

    const double tol = tolerance_;
    std::int64_t changedInSweep = 0;
    bool anyPending = false;
    std::int64_t updates = 0;
    int sweeps = 0;

    // Cells that became finite (values only decrease, so each does once), and
    // the sources: the reached count without another pass over the grid.
    std::int64_t reachedNow = 0;
#pragma omp parallel num_threads(context.threads) reduction(+ : updates, reachedNow)
    {
      for (int sweep = 0;; ++sweep) {
        const unsigned direction = static_cast<unsigned>(sweep) % (1u << n);
        std::int64_t changed = 0;
        for (std::size_t k = 0; k < plan.hyperplaneCount(); ++k) {
          const auto blocks = plan.hyperplane(k);
#pragma omp for schedule(dynamic, 1)
          for (std::size_t q = 0; q < blocks.size(); ++q) {
            const engine::Coord<n> b = plan.oriented(blocks[q], direction);
            std::size_t bk = 0;
            // The block's cell range, to tell a neighbour in another block.
            engine::Coord<n> lo, hi;
            if constexpr (LockingT) {
              for (int a = 0; a < n; ++a) bk += static_cast<std::size_t>(b[a] * blockStrides[a]);
              if (blockPending[bk] == 0) continue;
              blockPending[bk] = 0;
              for (int a = 0; a < n; ++a) {
                lo[a] = b[a] * block;
                hi[a] = std::min(lo[a] + block, layout.shape()[a]) - 1;
              }
            }
            // Bak et al.'s unlocking, restricted to the neighbours that can use
            // the new value: a neighbour j with T_j <= T_i cannot (an upwind
            // update depends only on smaller values, and values only
            // decrease), so it stays locked. A pending neighbour in this block
            // that the sweep has passed (upstream on its axis) keeps the block
            // pending; one in another block marks that block. Blocks sharing a
            // hyperplane share no face, so only idempotent stores of 1 race.
            bool stillPending = false;
            auto unlock = [&](auto&& stateAt, auto&& markCell, Index j, double tNew, double tj, bool otherBlock,
                              std::size_t otherBk, bool upstream) {
              if (stateAt(j) != freeCell || !(tNew < tj)) return;
              markCell(j);
              if (otherBlock) {
                std::atomic_ref<std::uint8_t>(blockPending[otherBk]).store(1, std::memory_order_relaxed);
              } else if (upstream) {
                stillPending = true;
              }
            };
            if constexpr (isDenseGrid<GridT>) {
              // Dense fast path: raw arrays and coordinates from the strip walk
              // (no index-to-cell maths). The terms and their order are
              // upwindUpdate's, so the bits agree with the generic path below.
              const double* f = speed.data();
              Value* t = arrival.data();
              std::uint8_t* st = state.data();
              const auto& strides = layout.strides();
              const auto& shape = layout.shape();
              // A neighbour's state in another block: two blocks of the
              // hyperplane may reach one cell of a third (a corner), so it is
              // read and written atomically (relaxed: only 1s are stored, and
              // the block's mark is stored by whichever thread marks it).
              auto stateAt = [st](Index j) {
                return std::atomic_ref<std::uint8_t>(st[j]).load(std::memory_order_relaxed);
              };
              auto markCell = [st](Index j) {
                std::atomic_ref<std::uint8_t>(st[j]).store(pendingCell, std::memory_order_relaxed);
              };
              // One cell: x its coordinate on the last axis, y on the second-last.
              auto visit = [&](Index i, std::int64_t x, std::int64_t y, const engine::Coord<n>& c0) {
                if constexpr (LockingT) {
                  if (st[i] != pendingCell) return;
                  st[i] = freeCell;
                } else {
                  if (st[i] != freeCell) return;
                }
                ++updates;
                std::array<UpwindTerm, n> terms;
                int count = 0;
                auto coordOf = [&](int a) { return a == n - 1 ? x : a == n - 2 ? y : c0[a]; };
                for (int a = 0; a < n; ++a) {
                  const std::int64_t ca = coordOf(a);
                  double best = std::numeric_limits<double>::infinity();
                  if (ca > 0) best = std::min(best, static_cast<double>(t[i - strides[a]]));
                  if (ca + 1 < shape[a] && static_cast<double>(t[i + strides[a]]) < best) best = t[i + strides[a]];
                  if (best < std::numeric_limits<double>::infinity()) terms[count++] = {best, invH2[a]};
                }
                const double fi = static_cast<double>(f[i]);
                const double tNew = solveUpwind(terms.data(), count, 1.0 / (fi * fi));
                const double old = static_cast<double>(t[i]);
                if (!(tNew < old)) return;
                t[i] = static_cast<Value>(tNew);
                reachedNow += old == std::numeric_limits<double>::infinity();
                if (!(old - tNew > tol * tNew)) return;
                ++changed;
                if constexpr (LockingT) {
                  const double stored = static_cast<double>(t[i]);
                  for (int a = 0; a < n; ++a) {
                    const std::int64_t ca = coordOf(a);
                    const bool down = (direction >> a) & 1u;
                    if (ca > 0) {
                      const Index j = i - strides[a];
                      unlock(stateAt, markCell, j, stored, static_cast<double>(t[j]), ca == lo[a],
                             bk - static_cast<std::size_t>(blockStrides[a]), !down);
                    }
                    if (ca + 1 < shape[a]) {
                      const Index j = i + strides[a];
                      unlock(stateAt, markCell, j, stored, static_cast<double>(t[j]), ca == hi[a],
                             bk + static_cast<std::size_t>(blockStrides[a]), down);
                    }
                  }
                }
              };
              // Strips of rows by anti-diagonals: in row order each update waits
              // for the one before it (its upwind neighbour); the cells of a
              // diagonal are independent, so their updates overlap in the core.
              constexpr std::int64_t stripRows = 8;
              const Index rowStride = strides[n - 2];
              plan.forEachStrip(layout, b, direction, stripRows,
                                [&](Index first, const engine::Coord<n>& c0, std::int64_t rowStep, std::int64_t rows,
                                    std::int64_t step, std::int64_t length) {
                                  const Index rowDelta = rowStep * rowStride;
                                  for (std::int64_t d = 0; d < rows + length - 1; ++d) {
                                    const std::int64_t kLo = std::max<std::int64_t>(0, d - (length - 1));
                                    const std::int64_t kHi = std::min(rows - 1, d);
                                    for (std::int64_t r = kLo; r <= kHi; ++r) {
                                      const std::int64_t m = d - r;
                                      visit(first + r * rowDelta + m * step, c0[n - 1] + m * step,
                                            c0[n - 2] + r * rowStep, c0);
                                    }
                                  }
                                });
            } else {
              const auto& shape = layout.shape();
              // Blocks of a hyperplane may share a tile (a block side that is
              // not a multiple of the tile side): the grids' shared accessors.
              auto value = [&arrival](Index j) { return static_cast<double>(arrival.getShared(j)); };
              auto always = [](Index) { return true; };
              // Atomic, as on the dense path (and the tile may be new to both).
              auto stateAt = [&state](Index j) { return state.getRelaxed(j); };
              auto markCell = [&state](Index j) { state.setRelaxed(j, pendingCell); };
              plan.forEachCell(layout, b, direction, [&](Index i, const engine::Coord<n>& c) {
                if constexpr (LockingT) {
                  if (state.getShared(i) != pendingCell) return;
                  state.setShared(i, freeCell);
                } else {
                  if (state.getShared(i) != freeCell) return;
                }
                ++updates;
                const double t = upwindUpdate(layout, i, c, static_cast<double>(speed.get(i)), invH2, 1, value, always);
                const double old = static_cast<double>(arrival.getShared(i));
                if (!(t < old)) return;
                arrival.setShared(i, static_cast<Value>(t));
                reachedNow += old == std::numeric_limits<double>::infinity();
                if (old - t > tol * t) {
                  ++changed;
                  if constexpr (LockingT) {
                    const double stored = static_cast<double>(arrival.getShared(i));
                    for (int a = 0; a < n; ++a) {
                      const bool down = (direction >> a) & 1u;
                      if (c[a] > 0) {
                        const Index j = layout.step(i, c, a, -1);
                        unlock(stateAt, markCell, j, stored, value(j), c[a] == lo[a],
                               bk - static_cast<std::size_t>(blockStrides[a]), !down);
                      }
                      if (c[a] + 1 < shape[a]) {
                        const Index j = layout.step(i, c, a, +1);
                        unlock(stateAt, markCell, j, stored, value(j), c[a] == hi[a],
                               bk + static_cast<std::size_t>(blockStrides[a]), down);
                      }
                    }
                  }
                }
              });
            }
            if constexpr (LockingT) {
              if (stillPending) blockPending[bk] = 1;
            }
          }
        }
#pragma omp atomic
        changedInSweep += changed;
#pragma omp barrier
        if constexpr (LockingT) {
          // lsm ends when no cell is pending: every cell is then consistent
          // with its neighbours, so no confirming sweep is needed.
#pragma omp single
          anyPending = std::find(blockPending.begin(), blockPending.end(), std::uint8_t{1}) != blockPending.end();
        }
        const bool done = LockingT ? !anyPending : changedInSweep == 0;
#pragma omp barrier
#pragma omp single
        {
          sweeps = sweep + 1;
          changedInSweep = 0;
        }
        if (done) break;
      }
    }
    report.iterations = sweeps;
    report.updates = updates;

    std::vector<Index> sourceCells;
    for (const Source& src : problem.sources()) {
      if (std::isfinite(static_cast<double>(arrival.get(src.index)))) sourceCells.push_back(src.index);
    }
    std::sort(sourceCells.begin(), sourceCells.end());
    const std::int64_t reached =
        reachedNow + (std::unique(sourceCells.begin(), sourceCells.end()) - sourceCells.begin());
    report.acceptedCells = reached;
    report.unreachableCells = stats.passable - reached;
    report.status = report.unreachableCells > 0 ? SolveStatus::Unreachable : SolveStatus::Converged;
    return report;
  }

 private:
  // The whole-grid passes around the sweeps (they were a third of a 4096^2
  // solve): parallel on dense grids, where each index is its own cell; tiled
  // grids allocate tiles on write, so they stay serial.
  template <class LayoutT, class FnT>
  static void forEachIndexOn(const LayoutT& layout, int threads, FnT&& fn) {
    if constexpr (isDenseGrid<GridT>) {
      const Index total = layout.indexSpace();
#pragma omp parallel for num_threads(threads) schedule(static)
      for (Index i = 0; i < total; ++i) fn(i);
    } else {
      layout.forEachIndex(fn);
    }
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

  static std::size_t blockIndex(const engine::Coord<n>& cell, const engine::Coord<n>& strides, std::int64_t block) {
    std::int64_t k = 0;
    for (int a = 0; a < n; ++a) k += (cell[a] / block) * strides[a];
    return static_cast<std::size_t>(k);
  }

  SolverInfo info_;
  double tolerance_;
  std::int64_t block_;  // 0: blockFor's default
  static constexpr std::uint8_t freeCell = 0;
  static constexpr std::uint8_t pendingCell = 1;
  static constexpr std::uint8_t fixedCell = 2;
  Scratch<typename GridT::template Rebind<std::uint8_t>> state_;
};

}  // namespace eikon::solvers
