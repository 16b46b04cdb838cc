#pragma once
// The built-in solvers: one list drives both their instantiation (the
// instances_<N><d|f>.cpp files, one translation unit per dimension and value type so that the
// heavy instantiations compile in parallel) and their registration
// (builtin_solvers.cpp). Adding a solver is adding its kind here.

#include "eikon/solvers/auto_solver.hpp"
#include "eikon/solvers/fim_solver.hpp"
#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/registry.hpp"
#include "eikon/solvers/solver_kind.hpp"
#include "eikon/solvers/split_ufmm_solver.hpp"
#include "eikon/solvers/sweeping_solver.hpp"
#include "eikon/solvers/ufmm_solver.hpp"

#include <vector>

namespace eikon::solvers {

/// What users choose between, in the order `eikon solvers` lists them. `fmm`
/// uses the queue benchmarks/fmm_heaps finds fastest (the radix heap); the
/// other heaps are that benchmark's own (heap_variants.hpp). `auto` comes
/// last: it creates the others by name when it first chooses them.
using BuiltinKinds = KindList<FmmKind<RadixHeapPolicy>, FmmKind<BinaryHeapPolicy>, UfmmKind, SplitUfmmKind,
                              SweepingKind<false>, SweepingKind<true>, FimKind, AutoKind>;

/// The built-in kinds' factories for @p GridT.
template <class GridT>
std::vector<SolverFactory<GridT>> builtinFactories() {
  return kindFactories<GridT>(BuiltinKinds{});
}

// Instantiated only where instances_<N><d|f>.cpp say so: one dimension and
// value type a translation unit, so that the heavy instantiations compile in parallel.
#define EIKON_BUILTIN_FACTORIES(GRID) extern template std::vector<SolverFactory<GRID>> builtinFactories<GRID>();
EIKON_BUILTIN_FACTORIES(engine::DenseGrid2d)
EIKON_BUILTIN_FACTORIES(engine::DenseGrid3d)
EIKON_BUILTIN_FACTORIES(engine::DenseGrid4d)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid2d)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid3d)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid4d)
#if EIKON_FLOAT_FIELDS
EIKON_BUILTIN_FACTORIES(engine::DenseGrid2f)
EIKON_BUILTIN_FACTORIES(engine::DenseGrid3f)
EIKON_BUILTIN_FACTORIES(engine::DenseGrid4f)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid2f)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid3f)
EIKON_BUILTIN_FACTORIES(engine::TiledGrid4f)
#endif
#undef EIKON_BUILTIN_FACTORIES

}  // namespace eikon::solvers
