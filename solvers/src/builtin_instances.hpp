#pragma once
// The solver class templates the built-in registrations instantiate, for every
// grid in SupportedGrids. builtin_solvers.cpp declares them extern and the
// instances_<N>d.cpp files define them, so that the heavy instantiations
// compile in parallel instead of in one translation unit.

#include "eikon/solvers/fim_solver.hpp"
#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/split_ufmm_solver.hpp"
#include "eikon/solvers/sweeping_solver.hpp"
#include "eikon/solvers/ufmm_solver.hpp"

// The Boost heaps other than the binary one exist for benchmarks/fmm_heaps
// (they accept cells in the same order, so the field is the same): a build
// with EIKON_HEAP_VARIANTS=OFF (the sanitizer builds) leaves them out, more
// than half of all instantiations.
#if EIKON_HEAP_VARIANTS
#define EIKON_HEAP_VARIANT_CLASSES(X, GridT)          \
  X(FmmSolver<GridT, QuaternaryHeapPolicy>)           \
  X(FmmSolver<GridT, FibonacciHeapPolicy>)            \
  X(FmmSolver<GridT, PairingHeapPolicy>)              \
  X(FmmSolver<GridT, LazyBinaryHeapPolicy>)           \
  X(FmmSolver<GridT, LazyQuaternaryHeapPolicy>)
#else
#define EIKON_HEAP_VARIANT_CLASSES(X, GridT)
#endif

#define EIKON_BUILTIN_SOLVER_CLASSES(X, GridT)        \
  X(FmmSolver<GridT, BinaryHeapPolicy>)               \
  EIKON_HEAP_VARIANT_CLASSES(X, GridT)                \
  X(FmmSolver<GridT, RadixHeapPolicy>)                \
  X(UfmmSolver<GridT>)                                \
  X(SplitUfmmSolver<GridT>)                           \
  X(SweepingSolver<GridT, false>)                     \
  X(SweepingSolver<GridT, true>)                      \
  X(FimSolver<GridT>)

#define EIKON_EXTERN_SOLVER(...) extern template class __VA_ARGS__;
#define EIKON_INSTANTIATE_SOLVER(...) template class __VA_ARGS__;

#define EIKON_BUILTIN_SOLVERS_FOR_DIMS(X, N)            \
  EIKON_BUILTIN_SOLVER_CLASSES(X, engine::DenseGrid##N##d) \
  EIKON_BUILTIN_SOLVER_CLASSES(X, engine::TiledGrid##N##d)

namespace eikon::solvers {
EIKON_BUILTIN_SOLVERS_FOR_DIMS(EIKON_EXTERN_SOLVER, 2)
EIKON_BUILTIN_SOLVERS_FOR_DIMS(EIKON_EXTERN_SOLVER, 3)
EIKON_BUILTIN_SOLVERS_FOR_DIMS(EIKON_EXTERN_SOLVER, 4)
}  // namespace eikon::solvers
