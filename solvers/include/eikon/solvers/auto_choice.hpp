#pragma once
/// @file
/// @brief The rules by which the `auto` solver picks a registered solver.

#include "eikon/solvers/problem_features.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace eikon::solvers {

/// A solver chosen for a problem, and why (one short sentence).
struct SolverChoice {
  std::string solver;
  std::string reason;
};

/// @brief The thresholds of chooseSolver. They come from one `eikon bench`
/// run of every scenario in 2-D to 4-D at two sizes each (4-D: three), with 1 and 2
/// threads (benchmarks/run_auto.sh): benchmarks/results/auto_rules.md holds
/// the table, and benchmarks/derive_auto_rules.py fits these numbers to the
/// rows of the machine's thread count (2) again from
/// benchmarks/results/auto.jsonl.
struct AutoRules {
  /// Above this roughness (ProblemFeatures::roughness) sweeping needs so many
  /// sweeps that an untidy queue is faster.
  double roughSweeps = 0.0;
  /// Problems for a queue with at least this many cells go to pufmm (two
  /// halves of the grid at once), smaller ones to ufmm; by dimension, 2-D first.
  std::array<std::int64_t, 3> parallelQueueCells{};
  /// 4-D, a uniform speed from one source without obstacles: fim below this
  /// many cells, lsm from it (fim's active list wins on small grids, the
  /// locking sweeps on large ones).
  std::int64_t fimUniformBelow = 0;
  /// 4-D, a uniform speed from one source round obstacles: fim from this
  /// many cells, ufmm below (a speed that varies goes to ufmm: no measured
  /// row had fim faster there).
  std::int64_t fimObstaclesFrom = 0;
};
/// The rules measured on this project's benchmark machine (see AutoRules).
AutoRules measuredAutoRules();

/// @brief The solver `auto` runs for a problem with features @p f.
///
/// In order, the first that applies:
/// 1. a metric: fmm (the only Riemannian solver with exact ordering; fim was
///    slower on every measured metric);
/// 2. a stop condition: a marcher, ufmm (fmm if @p exactRequired);
/// 3. rough speeds (roughness > roughSweeps): a queue, pufmm from
///    parallelQueueCells cells, ufmm below (fmm if @p exactRequired);
/// 4. 2-D and 3-D: lsm;
/// 5. 4-D, where sweeps need 16 orderings a round: a uniform speed from one
///    source, fim below fimUniformBelow cells and lsm from it, or with
///    obstacles fim from fimObstaclesFrom cells; any other speed with
///    obstacles (and a uniform one on a smaller grid), ufmm; else a queue as in 3.
/// A queue is fmm where the untidy queue cannot number the buckets
/// (ProblemFeatures::untidyFits). Only solvers that honour the request are
/// chosen: stop conditions go to `earlyStop` solvers, a metric to `riemannian`
/// ones, @p exactRequired to `exact` ones.
/// @param exactRequired choose only solvers that converge to the exact
///        discrete solution (traits `exact`): never an untidy queue.
/// Deterministic: the same features always give the same choice. The thread
/// count is not among them, so that `auto`, like every parallel solver, gives
/// the same bits with any number of threads; the rules are fitted for two.
SolverChoice chooseSolver(const ProblemFeatures& f, bool exactRequired, const AutoRules& rules = measuredAutoRules());

}  // namespace eikon::solvers
