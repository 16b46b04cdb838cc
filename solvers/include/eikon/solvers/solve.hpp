#pragma once
/// @file
/// @brief One-call solve by solver name.

#include "eikon/solvers/registry.hpp"

#include <limits>
#include <string_view>

namespace eikon::solvers {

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
/// @throw eikon::InvalidArgument as Registry::create and EikonalSolver::solve.
template <engine::FieldGrid GridT>
Solution<GridT> solve(const Problem<GridT>& problem, std::string_view solverName = "fmm",
                      const ParamSet& params = {}, const SolveOptions& options = {}) {
  auto solver = Registry::global().create<GridT>(solverName, params);
  GridT arrival(problem.layout(), std::numeric_limits<typename GridT::value_type>::infinity());
  const SolveReport report = solver->solve(problem, arrival, options);
  return Solution<GridT>{std::move(arrival), report};
}

}  // namespace eikon::solvers
