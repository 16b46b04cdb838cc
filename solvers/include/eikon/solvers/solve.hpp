#pragma once
/// @file
/// @brief One-call solve by solver name.

#include "eikon/engine/memory.hpp"
#include "eikon/solvers/registry.hpp"

#include <limits>
#include <string_view>

namespace eikon::solvers {

/// @brief Bytes a solve on @p geometry with the solver @p info needs at most,
/// the speed grid included: speed and arrival (8 bytes a cell each) and the
/// solver's scratch (SolverTraits::scratchBytesPerCell over the grid padded by
/// a cell on each side). For tiled grids, the dense worst case.
template <int N>
double estimateSolveBytes(const SolverInfo& info, const engine::GridGeometry<N>& geometry) {
  double padded = 1.0;
  for (int a = 0; a < N; ++a) padded *= static_cast<double>(geometry.extent(a) + 2);
  return 16.0 * static_cast<double>(geometry.cellCount()) + info.traits.scratchBytesPerCell * padded;
}

/// The arrival field and report of a solve.
template <engine::FieldGrid GridT>
struct Solution {
  GridT arrival;
  SolveReport report;
};

/// @brief Solves @p problem with the registered solver @p solverName.
///
/// The stateful alternative, for repeated solves without re-creating the
/// solver: `auto s = Registry::global().create<GridT>(name, params); s->solve(p, arrival);`
/// @throw eikon::InvalidArgument as Registry::create and EikonalSolver::solve;
///        eikon::ResourceError if a dense solve's estimate (estimateSolveBytes,
///        less the speed grid that exists already) exceeds the memory available.
template <engine::FieldGrid GridT>
Solution<GridT> solve(const Problem<GridT>& problem, std::string_view solverName = "fmm",
                      const ParamSet& params = {}, const SolveOptions& options = {}) {
  auto solver = Registry::global().create<GridT>(solverName, params);
  if constexpr (requires { problem.speed().data(); }) {
    const auto& g = problem.speed().geometry();
    engine::checkAllocation(estimateSolveBytes(solver->info(), g) - 8.0 * static_cast<double>(g.cellCount()),
                            "a " + std::string(solverName) + " solve on the " + engine::shapeString<GridT::dims>(g.shape()) +
                                " grid (arrival and the solver's scratch)");
  }
  GridT arrival(problem.layout(), std::numeric_limits<typename GridT::value_type>::infinity());
  const SolveReport report = solver->solve(problem, arrival, options);
  return Solution<GridT>{std::move(arrival), report};
}

}  // namespace eikon::solvers
