#pragma once
/// @file
/// @brief The fast-marching heap variants that benchmarks/fmm_heaps compares:
/// `fmm` (radix heap), `fmm-binary`, and Boost's 4-ary, Fibonacci and pairing
/// heaps with decrease-key and its binary and 4-ary heaps with lazy deletion.
/// Every variant accepts cells in the same order (heap_policy.hpp), so each
/// gives `fmm`'s field to the bit. Only the first two are in the global
/// registry (what users choose between); this is the benchmark's own list,
/// instantiated for just the grid types its caller asks for, so that the heap
/// table can be reproduced without compiling every variant into the library.

#include "eikon/solvers/fmm_solver.hpp"
#include "eikon/solvers/registry.hpp"

#include <vector>

namespace eikon::solvers {

/// Every fmm heap policy, the two built-in ones first.
using HeapVariantKinds =
    KindList<FmmKind<RadixHeapPolicy>, FmmKind<BinaryHeapPolicy>, FmmKind<QuaternaryHeapPolicy>,
             FmmKind<FibonacciHeapPolicy>, FmmKind<PairingHeapPolicy>, FmmKind<LazyBinaryHeapPolicy>,
             FmmKind<LazyQuaternaryHeapPolicy>>;

/// A heap variant: what it is, and how to create it for one grid type.
template <class GridT>
struct HeapVariant {
  SolverInfo info;
  SolverFactory<GridT> factory;
  std::unique_ptr<EikonalSolver<GridT>> create(const ParamSet& params = {}) const {
    params.checkKnown(info.name, info.params);
    return factory(info, params);
  }
};

/// The variants of @p kinds for @p GridT, in its order.
template <class GridT, SolverKind... KindTs>
std::vector<HeapVariant<GridT>> heapVariants(KindList<KindTs...> kinds) {
  const std::vector<SolverFactory<GridT>> factories = kindFactories<GridT>(kinds);
  const std::vector<SolverInfo> infos{KindTs::info()...};
  std::vector<HeapVariant<GridT>> out;
  for (std::size_t k = 0; k < infos.size(); ++k) out.push_back({infos[k], factories[k]});
  return out;
}

/// The variants of HeapVariantKinds for @p GridT, in its order.
template <class GridT>
std::vector<HeapVariant<GridT>> heapVariants() {
  return heapVariants<GridT>(HeapVariantKinds{});
}

}  // namespace eikon::solvers
