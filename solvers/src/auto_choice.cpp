#include "eikon/solvers/auto_choice.hpp"

#include <cstdio>

namespace eikon::solvers {

namespace {

std::string formatted(const char* prefix, double value, const char* suffix) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g", value);
  return std::string(prefix) + text + suffix;
}

SolverChoice exactMarcher(const std::string& why) { return {"fmm", why + ": fmm, exact ordering"}; }

// An untidy queue, the serial one or the split one by size.
SolverChoice queue(const ProblemFeatures& f, bool exactRequired, const AutoRules& rules, const std::string& why) {
  if (exactRequired) return exactMarcher(why);
  if (!f.untidyFits) return {"fmm", why + ": fmm (the speed contrast is beyond the untidy queue's buckets)"};
  if (f.cells >= rules.parallelQueueCells[static_cast<std::size_t>(f.dims - 2)]) {
    return {"pufmm", why + ": pufmm, untidy queues on two halves of the grid at once"};
  }
  return {"ufmm", why + ": ufmm, the untidy queue, O(n)"};
}

SolverChoice serialQueue(const ProblemFeatures& f, bool exactRequired, const std::string& why) {
  if (exactRequired) return exactMarcher(why);
  if (!f.untidyFits) return {"fmm", why + ": fmm (the speed contrast is beyond the untidy queue's buckets)"};
  return {"ufmm", why + ": ufmm, the untidy queue, O(n)"};
}

}  // namespace

AutoRules measuredAutoRules() {
  // Fitted by benchmarks/derive_auto_rules.py to benchmarks/results/auto.jsonl
  // (the table: benchmarks/results/auto_rules.md).
  return {.roughSweeps = 0.048, .parallelQueueCells = {1048576, 741455, 32768}};
}

SolverChoice chooseSolver(const ProblemFeatures& f, bool exactRequired, const AutoRules& rules) {
  if (f.metric) return {"fmm", "a Riemannian metric: fmm, exact ordering on adaptive stencils"};
  if (f.stop) return serialQueue(f, exactRequired, "a stop condition needs a marching solver");
  if (f.roughness > rules.roughSweeps) {
    return queue(f, exactRequired, rules, formatted("rough speed (roughness ", f.roughness, "): too many bends to sweep"));
  }
  const std::string smooth = formatted("smooth speed (roughness ", f.roughness, ")");
  if (f.dims < 4) return {"lsm", smooth + ": lsm, locking sweeps"};
  if (f.passable < f.cells) return serialQueue(f, exactRequired, smooth + " with obstacles in 4-D");
  if (f.contrast == 1.0 && f.sources == 1) return {"fim", "a uniform speed from one source in 4-D: fim"};
  return queue(f, exactRequired, rules, smooth + " in 4-D, where a sweep round needs 16 orderings");
}

}  // namespace eikon::solvers
