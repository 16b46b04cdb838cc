#pragma once
/// @file
/// @brief What a problem says about itself, for choosing a solver (`auto`).

#include "eikon/solvers/problem.hpp"
#include "eikon/solvers/untidy_buckets.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>

namespace eikon::solvers {

/// @brief The facts `auto` chooses a solver from (auto_choice.hpp), read from
/// a problem without solving it.
struct ProblemFeatures {
  int dims = 2;
  std::int64_t cells = 0;         ///< cells of the grid
  std::int64_t passable = 0;      ///< cells with F > 0
  double contrast = 1.0;          ///< largest over smallest passable speed (1 without passable cells)
  /// Of the sampled pairs of face neighbours that are both passable, the
  /// fraction whose speeds differ by more than roughStep (a ratio): 0 for
  /// smooth speeds, 1/p for tiles p cells wide, near 1 for per-cell noise.
  /// Sweeping needs more sweeps the more often characteristics bend, which is
  /// what this counts. Left 0 when a metric or a stop condition decides the choice.
  double roughness = 0.0;
  std::size_t sources = 0;        ///< distinct source cells
  bool metric = false;            ///< a Riemannian problem
  bool stop = false;              ///< a stop condition is set (target, time budget, arrival limit)
  bool periodic = false;          ///< some axis wraps
  /// The untidy queue (ufmm, pufmm at their default width) can number the
  /// buckets: false for extreme speed contrasts over many cells (UntidyBuckets::fits).
  bool untidyFits = true;
};

/// Speeds of two neighbours whose ratio exceeds this count as a rough step.
inline constexpr double roughStep = 1.1;
/// ProblemFeatures::roughness samples this many runs of roughnessRun
/// consecutive cells (along the last axis, contiguous in a dense grid): 8192
/// cells whose reads cost about 1000 cache misses on a grid far larger than
/// the cache, a millisecond at most; all cells of a smaller grid.
inline constexpr std::int64_t roughnessRuns = 1024;
inline constexpr std::int64_t roughnessRun = 8;

namespace detail {

// A step through [0, n) that visits every position once (coprime with n), near
// n times the golden ratio's fraction so that consecutive samples lie far apart
// and no periodic pattern of the speed aliases with the sampling.
inline std::int64_t coprimeStep(std::int64_t n) {
  std::int64_t step = std::max<std::int64_t>(1, static_cast<std::int64_t>(static_cast<double>(n) * 0.6180339887));
  while (std::gcd(step, n) != 1) ++step;
  return step;
}

}  // namespace detail

/// @brief The roughness of @p speed (ProblemFeatures::roughness) from
/// roughnessRuns runs of roughnessRun cells at fixed, spread-out positions:
/// deterministic, O(N · roughnessRuns · roughnessRun).
template <engine::FieldGrid GridT>
double speedRoughness(const GridT& speed) {
  constexpr int n = GridT::dims;
  const auto& geometry = speed.geometry();
  const engine::Coord<n>& shape = geometry.shape();
  const std::int64_t cells = geometry.cellCount();
  if (cells == 0) return 0.0;
  const bool all = cells <= roughnessRuns * roughnessRun;
  const std::int64_t runs = all ? 1 : roughnessRuns;
  const std::int64_t run = all ? cells : roughnessRun;
  const std::int64_t step = detail::coprimeStep(cells);
  const auto& layout = speed.layout();
  std::int64_t pairs = 0;
  std::int64_t rough = 0;
  for (std::int64_t r = 0, start = 0; r < runs; ++r, start = (start + step) % cells) {
    for (std::int64_t k = 0; k < run; ++k) {
      // Row-major position: the last axis fastest, as a dense grid stores it.
      std::int64_t rest = (start + k) % cells;
      engine::Coord<n> cell{};
      for (int a = n - 1; a >= 0; --a) {
        cell[a] = rest % shape[a];
        rest /= shape[a];
      }
      const double f = static_cast<double>(speed.get(layout.indexOf(cell)));
      if (!(f > 0.0)) continue;
      for (int a = 0; a < n; ++a) {
        if (cell[a] + 1 >= shape[a]) continue;
        engine::Coord<n> next = cell;
        ++next[a];
        const double g = static_cast<double>(speed.get(layout.indexOf(next)));
        if (!(g > 0.0)) continue;
        ++pairs;
        if (std::max(f, g) > roughStep * std::min(f, g)) ++rough;
      }
    }
  }
  return pairs == 0 ? 0.0 : static_cast<double>(rough) / static_cast<double>(pairs);
}

/// @brief The features of @p problem, given the stats validateProblem found.
/// O(sources) plus speedRoughness's O(N · 8192), which it skips where a metric
/// or a stop condition decides the choice alone. The thread count is not a
/// feature: `auto` gives the same bits with any.
template <engine::FieldGrid GridT>
ProblemFeatures describeProblem(const Problem<GridT>& problem, const ProblemStats& stats) {
  ProblemFeatures f;
  f.dims = GridT::dims;
  f.cells = problem.speed().geometry().cellCount();
  f.passable = stats.passable;
  f.contrast = stats.passable > 0 ? stats.maxSpeed / stats.minSpeed : 1.0;
  f.sources = stats.distinctSources;
  f.metric = problem.metric() != nullptr;
  f.stop = problem.stop().any();
  f.periodic = problem.speed().geometry().anyPeriodic();
  f.untidyFits = stats.passable == 0 || UntidyBuckets::fits(problem, stats, UntidyBuckets::widthSpec().defaultValue);
  if (!f.metric && !f.stop) f.roughness = speedRoughness(problem.speed());
  return f;
}

}  // namespace eikon::solvers
