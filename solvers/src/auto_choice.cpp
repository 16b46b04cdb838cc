#include "eikon/solvers/auto_choice.hpp"

#include <cstdio>
#include <limits>

namespace eikon::solvers {

namespace {

std::string formatted(const char* prefix, double value, const char* suffix) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g", value);
  return std::string(prefix) + text + suffix;
}

// An untidy queue: pufmm from @p parallelFrom cells, ufmm below; fmm if exact
// ordering is required or the queue cannot number the buckets.
SolverChoice queue(const ProblemFeatures& f, bool exactRequired, const std::string& why, std::int64_t parallelFrom) {
  if (exactRequired) return {"fmm", why + ": fmm, exact ordering"};
  if (!f.untidyFits) return {"fmm", why + ": fmm (the speed contrast is beyond the untidy queue's buckets)"};
  if (f.cells >= parallelFrom) return {"pufmm", why + ": pufmm, untidy queues on two halves of the grid at once"};
  return {"ufmm", why + ": ufmm, the untidy queue, O(n)"};
}

// ufmm only: stop conditions need early stop, which pufmm lacks, and in 4-D
// with obstacles ufmm measured faster than pufmm at every size.
constexpr std::int64_t serialOnly = std::numeric_limits<std::int64_t>::max();

}  // namespace

AutoRules measuredAutoRules() {
  // Fitted by benchmarks/derive_auto_rules.py to benchmarks/results/auto.jsonl
  // and the two 4-D runs auto_4d_r2.jsonl and auto_4d_r3.jsonl, whose winners
  // differ where fim's two-thread speed varies from run to run (the table:
  // benchmarks/results/auto_rules.md).
  return {.roughSweeps = 0.0478,
          .parallelQueueCells = {1048576, 741455, 32768},
          .fimUniformBelow = 262144,
          .fimObstaclesFrom = 262144};
}

SolverChoice chooseSolver(const ProblemFeatures& f, bool exactRequired, const AutoRules& rules) {
  if (f.metric) return {"fmm", "a Riemannian metric: fmm, exact ordering on adaptive stencils"};
  if (f.stop) return queue(f, exactRequired, "a stop condition needs a marching solver", serialOnly);
  const std::int64_t parallelFrom = rules.parallelQueueCells[static_cast<std::size_t>(f.dims - 2)];
  if (f.roughness > rules.roughSweeps) {
    return queue(f, exactRequired, formatted("rough speed (roughness ", f.roughness, "): too many bends to sweep"),
                 parallelFrom);
  }
  const std::string smooth = formatted("smooth speed (roughness ", f.roughness, ")");
  if (f.dims < 4) return {"lsm", smooth + ": lsm, locking sweeps"};
  const bool obstacles = f.passable < f.cells;
  if (f.contrast == 1.0 && f.sources == 1) {
    if (obstacles && f.cells >= rules.fimObstaclesFrom) {
      return {"fim", "a uniform speed from one source round obstacles on a large 4-D grid: fim"};
    }
    if (!obstacles && f.cells < rules.fimUniformBelow) {
      return {"fim", "a uniform speed from one source on a small 4-D grid: fim"};
    }
    if (!obstacles) return {"lsm", "a uniform speed from one source on a large 4-D grid: lsm, locking sweeps"};
  }
  if (obstacles) return queue(f, exactRequired, smooth + " with obstacles in 4-D", serialOnly);
  return queue(f, exactRequired, smooth + " in 4-D, where a sweep round needs 16 orderings", parallelFrom);
}

}  // namespace eikon::solvers
