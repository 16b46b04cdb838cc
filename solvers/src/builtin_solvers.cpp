#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/registry.hpp"

namespace eikon::solvers {

namespace {

template <class GridT>
using FmmBinary = FmmSolver<GridT, BinaryHeapPolicy>;
template <class GridT>
using FmmQuaternary = FmmSolver<GridT, QuaternaryHeapPolicy>;
template <class GridT>
using FmmFibonacci = FmmSolver<GridT, FibonacciHeapPolicy>;
template <class GridT>
using FmmPairing = FmmSolver<GridT, PairingHeapPolicy>;
template <class GridT>
using FmmLazyBinary = FmmSolver<GridT, LazyBinaryHeapPolicy>;
template <class GridT>
using FmmLazyQuaternary = FmmSolver<GridT, LazyQuaternaryHeapPolicy>;

SolverInfo fmmInfo(std::string name, std::string heap) {
  return SolverInfo{std::move(name),
                    "fast marching (Sethian 1996) with a " + std::move(heap) + " (Boost.Heap)",
                    SolverTraits{.parallel = false, .exact = true, .order = 2, .earlyStop = true},
                    FmmSolver<engine::DenseGrid2d, BinaryHeapPolicy>::paramSpecs()};
}

}  // namespace

void registerBuiltinSolvers(Registry& registry) {
  // `fmm` is the heap the heap benchmark (benchmarks/fmm_heaps) found fastest;
  // the others stay registered so that the choice can be re-measured.
  registry.add<FmmQuaternary>(fmmInfo("fmm", "4-ary heap"));
  registry.add<FmmBinary>(fmmInfo("fmm-binary", "binary heap"));
  registry.add<FmmQuaternary>(fmmInfo("fmm-4ary", "4-ary heap"));
  registry.add<FmmFibonacci>(fmmInfo("fmm-fib", "Fibonacci heap"));
  registry.add<FmmPairing>(fmmInfo("fmm-pairing", "pairing heap"));
  registry.add<FmmLazyBinary>(fmmInfo("fmm-lazy-binary", "binary heap, lazy deletion instead of decrease-key,"));
  registry.add<FmmLazyQuaternary>(fmmInfo("fmm-lazy-4ary", "4-ary heap, lazy deletion instead of decrease-key,"));
}

}  // namespace eikon::solvers
