#include "builtin_instances.hpp"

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
using Fsm = SweepingSolver<GridT, false>;
template <class GridT>
using Lsm = SweepingSolver<GridT, true>;
template <class GridT>
using FmmLazyBinary = FmmSolver<GridT, LazyBinaryHeapPolicy>;
template <class GridT>
using FmmLazyQuaternary = FmmSolver<GridT, LazyQuaternaryHeapPolicy>;
template <class GridT>
using FmmRadix = FmmSolver<GridT, RadixHeapPolicy>;

SolverInfo fmmInfo(std::string name, std::string queue) {
  return SolverInfo{std::move(name), "fast marching (Sethian 1996), " + std::move(queue),
                    SolverTraits{.parallel = false, .exact = true, .order = 2, .earlyStop = true, .scratchBytesPerCell = 40},
                    FmmSolver<engine::DenseGrid2d, BinaryHeapPolicy>::paramSpecs()};
}

}  // namespace

void registerBuiltinSolvers(Registry& registry) {
  // Scratch estimates (bytes a cell) are the peaks `eikon solve --json`
  // reports on random speeds from 2-D to 4-D (fmm 17-35, ufmm/pufmm 16-24,
  // fim 2-9, lsm 1), rounded up.
  // `fmm` uses the queue benchmarks/fmm_heaps found fastest: the radix heap,
  // 0.47-0.80x the Boost binary heap's time from 2-D to 4-D (4-ary within 10 %
  // of binary; Fibonacci, pairing and lazy Boost heaps 1.1-2.2x slower). Every
  // variant accepts cells in the same order, so the field is the same; the
  // others stay registered so that the choice can be re-measured.
  registry.add<FmmRadix>(fmmInfo("fmm", "radix heap (Ahuja et al. 1990) with lazy deletion"));
  registry.add<FmmBinary>(fmmInfo("fmm-binary", "Boost binary heap with decrease-key"));
#if EIKON_HEAP_VARIANTS
  registry.add<FmmQuaternary>(fmmInfo("fmm-4ary", "Boost 4-ary heap with decrease-key"));
  registry.add<FmmFibonacci>(fmmInfo("fmm-fib", "Boost Fibonacci heap"));
  registry.add<FmmPairing>(fmmInfo("fmm-pairing", "Boost pairing heap"));
  registry.add<FmmLazyBinary>(fmmInfo("fmm-lazy-binary", "Boost binary heap with lazy deletion"));
  registry.add<FmmLazyQuaternary>(fmmInfo("fmm-lazy-4ary", "Boost 4-ary heap with lazy deletion"));
#endif
  registry.add<FmmRadix>(fmmInfo("fmm-radix", "radix heap (Ahuja et al. 1990) with lazy deletion"));
  registry.add<UfmmSolver>(SolverInfo{
      "ufmm", "untidy-queue fast marching (Yatziv, Bartesaghi, Sapiro 2006): bucket queue, O(n)",
      SolverTraits{.parallel = false, .exact = false, .order = 1, .earlyStop = true, .scratchBytesPerCell = 32},
      UfmmSolver<engine::DenseGrid2d>::paramSpecs()});
  registry.add<SplitUfmmSolver>(SolverInfo{
      "pufmm", "ufmm on two halves of the grid at once, bucket by bucket (domain decomposition), 2 threads",
      SolverTraits{.parallel = true, .exact = false, .order = 1, .earlyStop = false, .scratchBytesPerCell = 32},
      SplitUfmmSolver<engine::DenseGrid2d>::paramSpecs()});
  // Sweepers keep a state byte (lsm) or nothing; fim's active list peaks near 9 B a cell in 4-D.
  const SolverTraits sweeping{.parallel = true, .exact = true, .order = 1, .earlyStop = false, .scratchBytesPerCell = 2};
  SolverTraits fim = sweeping;
  fim.scratchBytesPerCell = 16;
  registry.add<Fsm>(SolverInfo{"fsm", "fast sweeping (Zhao 2005), parallel by block-hyperplanes (Detrixhe et al. 2013)",
                               sweeping, Fsm<engine::DenseGrid2d>::paramSpecs()});
  registry.add<Lsm>(SolverInfo{"lsm", "locking sweeping (Bak, McLaughlin, Renzi 2010), parallel by block-hyperplanes",
                               sweeping, Lsm<engine::DenseGrid2d>::paramSpecs()});
  registry.add<FimSolver>(SolverInfo{"fim", "fast iterative method (Jeong, Whitaker 2008), Jacobi updates of an active list",
                                     fim, FimSolver<engine::DenseGrid2d>::paramSpecs()});
}

}  // namespace eikon::solvers
