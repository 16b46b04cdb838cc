#pragma once
/// @file
/// @brief Fast sweeping and locking sweeping, parallel with OpenMP.
///
/// - `fsm`: Zhao, "A fast sweeping method for Eikonal equations", Math. Comp.
///   74(250), 2005. Gauss–Seidel sweeps of the upwind update in the 2^N
///   alternating orderings until a sweep changes no value by more than the
///   tolerance.
/// - `lsm`: Bak, McLaughlin, Renzi, "Some improvements for the fast sweeping
///   method", SIAM J. Sci. Comput. 32(5), 2010: the same sweeps, skipping every
///   cell none of whose neighbours changed since the cell was last visited
///   (and every block none of whose cells or face-adjacent blocks did).
///
/// Both are parallel by block-hyperplanes (block_sweep.hpp), so the field is
/// bitwise identical for any number of threads. Both converge to the exact
/// solution of the first-order discrete scheme, up to the tolerance (trait
/// `exact`). Values are final only at convergence, so neither supports stop
/// conditions. Parameters: `tolerance` (largest relative change of a sweep that
/// ends the solve, default 1e-12), `block` (cells per block side, default 64 in
/// 2-D, 16 in 3-D or 32 when every extent is at least 256, 8 in 4-D: on 256³,
/// lsm with 2 threads at 32 took 0.91x (unit speed), 0.955x (sine) and 0.96x
/// (barriers) the time at 16, medians of three runs; on 128³ 16 was faster).

#include "eikon/solvers/allocation_tally.hpp"
#include "eikon/solvers/block_sweep.hpp"
#include "eikon/solvers/eikonal_solver.hpp"
#include "eikon/solvers/local_update.hpp"
#include "eikon/solvers/march_access.hpp"
#include "eikon/solvers/scratch.hpp"

#include <omp.h>

#include <algorithm>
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
            {"block", "64 (2-D), 16 (3-D; 32 when every extent is >= 256), 8 (4-D)",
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
    // Cells a sweep never updates: sources (Dirichlet data) and obstacles.
    auto& fixed = fixed_.getUninitialised(layout);
    forEachIndexOn(layout, context.threads, [&](Index i) { fixed.set(i, speed.get(i) > 0 ? 0 : 1); });
    for (const Source& s : problem.sources()) {
      // A duplicate source keeps the smaller value.
      arrival.set(s.index, static_cast<Value>(std::min(s.value, static_cast<double>(arrival.get(s.index)))));
      fixed.set(s.index, 1);
    }
    report.peakBytes = fixed.bytes();

    const std::int64_t block = blockFor(layout.shape());
    const BlockSweepPlan<n> plan(layout.shape(), block);
    // Locking: the sweep in which each cell (and each block) last changed.
    constexpr std::int32_t never = INT32_MIN / 2;
    using StampGrid = typename GridT::template Rebind<std::int32_t>;
    StampGrid* cellStamp = nullptr;
    std::vector<std::int32_t> blockStamp;
    engine::Coord<n> blockStrides{};
    if constexpr (LockingT) {
      cellStamp = &stamps_.getUninitialised(layout);
      forEachIndexOn(layout, context.threads, [&](Index i) { cellStamp->set(i, never); });
      for (const Source& s : problem.sources()) cellStamp->set(s.index, -1);
      std::int64_t total = 1;
      for (int a = n - 1; a >= 0; --a) {
        blockStrides[a] = total;
        total *= plan.blocks()[a];
      }
      blockStamp.assign(static_cast<std::size_t>(total), never);
      for (const Source& s : problem.sources()) blockStamp[blockIndex(layout.cellOf(s.index), blockStrides, block)] = -1;
      report.peakBytes += cellStamp->bytes() + blockStamp.size() * sizeof(std::int32_t);
    }

    auto value = [&](Index j) { return static_cast<double>(arrival.get(j)); };
    auto always = [](Index) { return true; };
    const double tol = tolerance_;
    std::int64_t changedInSweep = 0;
    std::int64_t updates = 0;
    int sweeps = 0;

#pragma omp parallel num_threads(context.threads) reduction(+ : updates)
    {
      for (int sweep = 0;; ++sweep) {
        const unsigned direction = static_cast<unsigned>(sweep) % (1u << n);
        std::int64_t changed = 0;
        for (std::size_t k = 0; k < plan.hyperplaneCount(); ++k) {
          const auto blocks = plan.hyperplane(k);
#pragma omp for schedule(dynamic, 1)
          for (std::size_t q = 0; q < blocks.size(); ++q) {
            const engine::Coord<n> b = plan.oriented(blocks[q], direction);
            if constexpr (LockingT) {
              if (!blockActive(b, blockStamp, blockStrides, plan.blocks(), sweep)) continue;
            }
            if constexpr (isDenseGrid<GridT>) {
              // Dense fast path: raw arrays, and the border tests of the outer
              // axes hoisted out of the row (they are the same for all its cells).
              // The terms and their order are upwindUpdate's, so the bits agree.
              const double* f = speed.data();
              Value* t = arrival.data();
              const std::uint8_t* fx = fixed.data();
              std::int32_t* stamp = nullptr;
              std::size_t bk = 0;
              if constexpr (LockingT) {
                stamp = cellStamp->data();
                for (int a = 0; a < n; ++a) bk += static_cast<std::size_t>(b[a] * blockStrides[a]);
              }
              const auto& strides = layout.strides();
              const auto& shape = layout.shape();
              plan.forEachRow(layout, b, direction, [&](Index first, const engine::Coord<n>& c0, std::int64_t step,
                                                         std::int64_t length) {
                std::array<bool, n> hasLo, hasHi;
                for (int a = 0; a < n - 1; ++a) {
                  hasLo[a] = c0[a] > 0;
                  hasHi[a] = c0[a] + 1 < shape[a];
                }
                const std::int64_t lastInner = shape[n - 1] - 1;
                for (std::int64_t m = 0; m < length; ++m) {
                  const Index i = first + m * step;
                  const std::int64_t x = c0[n - 1] + m * step;
                  if (fx[i] != 0) continue;
                  hasLo[n - 1] = x > 0;
                  hasHi[n - 1] = x < lastInner;
                  if constexpr (LockingT) {
                    const std::int32_t recent = sweep - 1;
                    bool any = false;
                    for (int a = 0; a < n && !any; ++a) {
                      any = (hasLo[a] && stamp[i - strides[a]] >= recent) || (hasHi[a] && stamp[i + strides[a]] >= recent);
                    }
                    if (!any) continue;
                  }
                  ++updates;
                  std::array<UpwindTerm, n> terms;
                  int count = 0;
                  for (int a = 0; a < n; ++a) {
                    double best = std::numeric_limits<double>::infinity();
                    if (hasLo[a]) best = std::min(best, static_cast<double>(t[i - strides[a]]));
                    if (hasHi[a] && static_cast<double>(t[i + strides[a]]) < best) best = t[i + strides[a]];
                    if (best < std::numeric_limits<double>::infinity()) terms[count++] = {best, invH2[a]};
                  }
                  const double fi = static_cast<double>(f[i]);
                  const double tNew = solveUpwind(terms.data(), count, 1.0 / (fi * fi));
                  const double old = static_cast<double>(t[i]);
                  if (!(tNew < old)) continue;
                  t[i] = static_cast<Value>(tNew);
                  if (old - tNew > tol * tNew) {
                    ++changed;
                    if constexpr (LockingT) {
                      stamp[i] = sweep;
                      blockStamp[bk] = sweep;
                    }
                  }
                }
              });
            } else {
            plan.forEachCell(layout, b, direction, [&](Index i, const engine::Coord<n>& c) {
              if (fixed.get(i) != 0) return;
              if constexpr (LockingT) {
                if (!neighbourChanged(layout, *cellStamp, i, c, sweep)) return;
              }
              ++updates;
              const double t = upwindUpdate(layout, i, c, static_cast<double>(speed.get(i)), invH2, 1, value, always);
              const double old = static_cast<double>(arrival.get(i));
              if (!(t < old)) return;
              arrival.set(i, static_cast<Value>(t));
              if (old - t > tol * t) {
                ++changed;
                if constexpr (LockingT) {
                  cellStamp->set(i, sweep);
                  blockStamp[blockIndex(c, blockStrides, block)] = sweep;
                }
              }
            });
            }
          }
        }
#pragma omp atomic
        changedInSweep += changed;
#pragma omp barrier
        const bool done = changedInSweep == 0;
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

    std::int64_t reached = 0;
    if constexpr (isDenseGrid<GridT>) {
      const Value* t = arrival.data();
      const Index total = layout.indexSpace();
#pragma omp parallel for num_threads(context.threads) reduction(+ : reached) schedule(static)
      for (Index i = 0; i < total; ++i) reached += std::isfinite(static_cast<double>(t[i]));
    } else {
      layout.forEachIndex([&](Index i) { reached += std::isfinite(static_cast<double>(arrival.get(i))); });
    }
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
    return defaultBlock;
  }

  static std::size_t blockIndex(const engine::Coord<n>& cell, const engine::Coord<n>& strides, std::int64_t block) {
    std::int64_t k = 0;
    for (int a = 0; a < n; ++a) k += (cell[a] / block) * strides[a];
    return static_cast<std::size_t>(k);
  }

  // A block needs a visit if it or a face-adjacent block changed since the last sweep.
  static bool blockActive(const engine::Coord<n>& b, const std::vector<std::int32_t>& stamps,
                          const engine::Coord<n>& strides, const engine::Coord<n>& blocks, int sweep) {
    std::int64_t k = 0;
    for (int a = 0; a < n; ++a) k += b[a] * strides[a];
    if (stamps[static_cast<std::size_t>(k)] >= sweep - 1) return true;
    for (int a = 0; a < n; ++a) {
      if (b[a] > 0 && stamps[static_cast<std::size_t>(k - strides[a])] >= sweep - 1) return true;
      if (b[a] + 1 < blocks[a] && stamps[static_cast<std::size_t>(k + strides[a])] >= sweep - 1) return true;
    }
    return false;
  }

  template <class LayoutT, class StampGridT>
  static bool neighbourChanged(const LayoutT& layout, const StampGridT& stamps, Index i, const engine::Coord<n>& c,
                               int sweep) {
    const auto& shape = layout.shape();
    for (int a = 0; a < n; ++a) {
      if (c[a] > 0 && stamps.get(layout.step(i, c, a, -1)) >= sweep - 1) return true;
      if (c[a] + 1 < shape[a] && stamps.get(layout.step(i, c, a, +1)) >= sweep - 1) return true;
    }
    return false;
  }

  SolverInfo info_;
  double tolerance_;
  std::int64_t block_;  // 0: blockFor's default
  Scratch<typename GridT::template Rebind<std::uint8_t>> fixed_;
  Scratch<typename GridT::template Rebind<std::int32_t>> stamps_;
};

}  // namespace eikon::solvers
